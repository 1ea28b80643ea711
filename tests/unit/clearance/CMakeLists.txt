add_executable(test_clearance test_clearance.cpp test_oracle_octree.cpp test_oracle_mesh.cpp
               test_fcl_pitfalls.cpp oracle.cpp builders.cpp)
target_link_libraries(test_clearance PRIVATE inpipe::clearance GTest::gtest_main Threads::Threads)
# The pitfall tests call FCL directly, to pin the behaviour the module works around.
target_link_libraries(test_clearance PRIVATE PkgConfig::FCL octomap)
gtest_discover_tests(test_clearance)
