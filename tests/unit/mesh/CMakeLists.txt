# DEM core on the tutorials' blockMesh bend meshes (wall patch read from an ascii
# polyMesh). The mesh tests skip unless PNEUBEND_TEST_MESH_R1 / PNEUBEND_TEST_MESH_R0
# name the meshes; tests/cases/dem_wallMeshes.sh makes them and runs this program
# (ctest runs it only there: registered on its own, every test would skip)
add_executable(demWallMeshTests FoamPolyMeshReader.cpp WallMeshCaseTest.cpp)
target_include_directories(demWallMeshTests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(demWallMeshTests PRIVATE pneuBendDEMCore GTest::gtest GTest::gtest_main)
