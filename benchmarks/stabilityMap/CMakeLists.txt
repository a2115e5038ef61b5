# Stability map of the DEM core (issue 6): stand-alone programs run by benchmarks/stabilityMap/run,
# never by ctest. Built with the project (./Allwmake) into build/benchmarks/stabilityMap.
add_executable(stabilityImpactStep impactStep.cpp)
target_link_libraries(stabilityImpactStep PRIVATE pneuBendDEMCore)
add_executable(stabilityRollingFriction rollingFriction.cpp)
target_link_libraries(stabilityRollingFriction PRIVATE pneuBendDEMCore)
