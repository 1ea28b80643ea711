# The export module against the equations and the files' own readers: the description against
# the stance geometry, eq. 3 and the mass properties; STL round trips; the MJCF loaded by MuJoCo
# 2.2.2 (libmujoco-dev; those cases skip when it is missing) and the URDF checked by check_urdf
# (liburdfdom-tools; skipped when missing).
add_executable(test_export test_description.cpp test_mesh_files.cpp test_mjcf.cpp test_urdf.cpp)
target_link_libraries(test_export PRIVATE inpipe::export inpipe::sim inpipe::config GTest::gtest_main)
target_compile_definitions(test_export PRIVATE INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INPIPE_CLI_BINARY="$<TARGET_FILE:inpipe>")
add_dependencies(test_export inpipe)
if(INPIPE_MUJOCO_LIBRARY)
  target_link_libraries(test_export PRIVATE ${INPIPE_MUJOCO_LIBRARY})
  target_include_directories(test_export PRIVATE ${INPIPE_MUJOCO_INCLUDE_DIR})
  target_compile_definitions(test_export PRIVATE INPIPE_TEST_HAVE_MUJOCO)
endif()
gtest_discover_tests(test_export)
