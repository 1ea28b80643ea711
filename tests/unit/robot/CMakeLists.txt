add_executable(test_robot
  test_spring.cpp
  test_drag.cpp
  test_gear_motor.cpp
  test_wheel_motor_sets.cpp
  test_winch.cpp
  test_mass_properties.cpp)
# inpipe::config for the robot files' wheel motors (test_wheel_motor_sets.cpp).
target_link_libraries(test_robot PRIVATE inpipe::robot inpipe::config GTest::gtest_main)
target_compile_definitions(test_robot PRIVATE INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_robot)
