# Unit tests of the DEM core (GoogleTest). Each test states its tolerance and why.
file(GLOB demCoreTestSources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(demCoreUnitTests ${demCoreTestSources})
target_link_libraries(demCoreUnitTests PRIVATE pneuBendDEMCore GTest::gtest GTest::gtest_main)
# The tests write their curves (restitution, oblique impact ...) into the working directory.
gtest_discover_tests(demCoreUnitTests
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS "unit" TIMEOUT 120
  DISCOVERY_TIMEOUT 60)
add_subdirectory(mesh)
