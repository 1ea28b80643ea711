# The settled V stance and the arm-to-wall solution against hand-worked geometry; the run spec
# against hand arithmetic on the scenario; the monitors' rules and order on hand-set run states
# (they include sim's private headers).
# The reactive rescue's current threshold from the robot file's wheel motor against a hand computation.
add_executable(test_sim test_stance.cpp test_run_spec.cpp test_monitors.cpp test_route_map.cpp test_imu.cpp
  test_rescue_threshold.cpp)
target_link_libraries(test_sim PRIVATE inpipe::sim inpipe::config GTest::gtest_main)
target_include_directories(test_sim PRIVATE ${PROJECT_SOURCE_DIR}/src/sim)
target_compile_definitions(test_sim PRIVATE INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_sim)
