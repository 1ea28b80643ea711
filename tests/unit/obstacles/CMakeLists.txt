add_executable(test_obstacles
  test_sediment_octree.cpp
  test_sediment_surface.cpp
  test_sediment_file.cpp
  test_sediment_validate.cpp
  test_discrete.cpp)
# The octree tests walk OctoMap trees themselves.
target_link_libraries(test_obstacles PRIVATE inpipe::obstacles octomap GTest::gtest_main)
# Tests write scratch files; each gets its own name under the build tree.
target_compile_definitions(test_obstacles PRIVATE INPIPE_TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(test_obstacles)
