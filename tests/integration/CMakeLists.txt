# Full-loop tests: the Bullet robot, the controller and the monitor together.
add_executable(test_integration test_drive.cpp test_wheel_creep.cpp test_oracle.cpp test_recovery.cpp test_determinism.cpp test_rescue_actuator.cpp test_monitor.cpp test_forces.cpp test_networks.cpp test_rescue_loop.cpp test_wall_gaps.cpp test_slip_loop.cpp test_fused_loop.cpp test_insertion.cpp test_topology.cpp)
target_compile_definitions(test_integration PRIVATE INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INPIPE_CLI_BINARY="$<TARGET_FILE:inpipe>")
add_dependencies(test_integration inpipe)  # test_rescue_loop.cpp runs `inpipe run --rescue`
# test_networks.cpp reads a deposit's octree resolution through OctoMap.
target_link_libraries(test_integration PRIVATE inpipe::sim inpipe::config inpipe::report octomap GTest::gtest_main)
gtest_discover_tests(test_integration PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)
# The CLI as a user runs it: the real binary, exit codes, stderr and the files it writes.
add_executable(test_cli test_cli.cpp)
target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_cli PRIVATE INPIPE_CLI_BINARY="$<TARGET_FILE:inpipe>"
  INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" INPIPE_CLI_FIXTURES="${PROJECT_SOURCE_DIR}/tests/data/cli")
add_dependencies(test_cli inpipe)
# `inpipe --version` and every bench's --help (test_cli.cpp).
target_compile_definitions(test_cli PRIVATE INPIPE_PROJECT_VERSION="${PROJECT_VERSION}" INPIPE_BENCH_DIR="${PROJECT_BINARY_DIR}/benches")
add_dependencies(test_cli obstacle_sweep monte_carlo bench_tick bench_mesh bench_clearance bench_network_tick bench_trials contact_probe topology_drive)
gtest_discover_tests(test_cli PROPERTIES LABELS integration)
if(INPIPE_WITH_VIEW)
  # `inpipe view` as a user runs it: the page, its screenshot in headless Chromium (skipped when
  # Chromium is missing), bad input. libpng decodes the screenshot when the build finds it.
  add_executable(test_view test_view.cpp)
  target_link_libraries(test_view PRIVATE GTest::gtest_main)
  target_compile_definitions(test_view PRIVATE INPIPE_CLI_BINARY="$<TARGET_FILE:inpipe>" INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  find_package(PNG QUIET)
  if(PNG_FOUND)
    target_link_libraries(test_view PRIVATE PNG::PNG)
    target_compile_definitions(test_view PRIVATE INPIPE_TEST_HAVE_PNG)
  endif()
  add_dependencies(test_view inpipe)
  gtest_discover_tests(test_view PROPERTIES LABELS integration)
endif()
# Pipe networks, routes, obstacles and sediment deposits as a user gives them to `inpipe run`: bad
# input names its file and key path; a small network scenario runs.
add_executable(test_network_cli test_network_cli.cpp)
target_link_libraries(test_network_cli PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_network_cli PRIVATE INPIPE_CLI_BINARY="$<TARGET_FILE:inpipe>"
  INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" INPIPE_CLI_FIXTURES="${PROJECT_SOURCE_DIR}/tests/data/cli")
add_dependencies(test_network_cli inpipe)
gtest_discover_tests(test_network_cli PROPERTIES LABELS integration)
# benches/obstacle_sweep as a user runs it: a tiny sweep on 1 and 2 threads (same bytes), a trial's
# replay command, bad studies and command lines; the compiled-in default study.
add_executable(test_obstacle_sweep test_obstacle_sweep.cpp)
target_link_libraries(test_obstacle_sweep PRIVATE inpipe::config nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(test_obstacle_sweep PRIVATE INPIPE_SWEEP_BINARY="$<TARGET_FILE:obstacle_sweep>"
  INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_obstacle_sweep obstacle_sweep inpipe)
gtest_discover_tests(test_obstacle_sweep PROPERTIES LABELS integration)
# benches/monte_carlo as a user runs it: 1 vs 2 threads and two shard processes + merge give the same
# trials.csv, an interrupted run resumes, bad input exits 2.
add_executable(test_monte_carlo test_monte_carlo.cpp)
target_link_libraries(test_monte_carlo PRIVATE GTest::gtest_main)
target_compile_definitions(test_monte_carlo PRIVATE INPIPE_MC_BINARY="$<TARGET_FILE:monte_carlo>"
  INPIPE_CLI_BINARY="$<TARGET_FILE:inpipe>")
add_dependencies(test_monte_carlo monte_carlo inpipe)
gtest_discover_tests(test_monte_carlo PROPERTIES LABELS integration)
# The cross-engine check: the exported MJCF in MuJoCo 2.2.2 against inpipe's Bullet model (Fig. 6
# torques, arm angles, normal forces at rest); skipped without libmujoco-dev.
add_executable(test_cross_engine test_cross_engine.cpp)
target_link_libraries(test_cross_engine PRIVATE inpipe::export inpipe::analysis inpipe::sim inpipe::config GTest::gtest_main)
if(INPIPE_MUJOCO_LIBRARY)
  target_link_libraries(test_cross_engine PRIVATE ${INPIPE_MUJOCO_LIBRARY})
  target_include_directories(test_cross_engine PRIVATE ${INPIPE_MUJOCO_INCLUDE_DIR})
  target_compile_definitions(test_cross_engine PRIVATE INPIPE_TEST_HAVE_MUJOCO)
endif()
gtest_discover_tests(test_cross_engine PROPERTIES LABELS integration)
# benches/slurm without a cluster: submit.sh against a stand-in sbatch, the Monte Carlo array and
# merge scripts as plain shell scripts (TRIALS given without editing the study).
add_test(NAME slurm.Scripts COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_scripts.sh ${PROJECT_SOURCE_DIR}
                                    $<TARGET_FILE:monte_carlo> ${CMAKE_CURRENT_BINARY_DIR}/slurm_scripts)
set_tests_properties(slurm.Scripts PROPERTIES LABELS integration)
