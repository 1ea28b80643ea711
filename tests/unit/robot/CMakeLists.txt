add_executable(test_robot
  test_spring.cpp
  test_drag.cpp
  test_gear_motor.cpp
  test_winch.cpp
  test_mass_properties.cpp)
target_link_libraries(test_robot PRIVATE inpipe::robot GTest::gtest_main)
gtest_discover_tests(test_robot)
