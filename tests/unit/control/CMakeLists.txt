add_executable(test_control
  test_rigid_body_model.cpp
  test_linearize.cpp
  test_riccati.cpp
  test_stabilizer.cpp
  test_wheel_layout.cpp
  test_odometry.cpp
  test_phase_machine.cpp
  test_rescue_machine.cpp
  test_two_wheel_balance.cpp
  test_slip_detector.cpp
  test_localization.cpp
  test_arm_contacts.cpp)
target_link_libraries(test_control PRIVATE inpipe::control GTest::gtest_main)
gtest_discover_tests(test_control)
