# Module robot: the robot's mechanics as plain functions (Eigen only; no Bullet, no yaml).
add_library(inpipe_robot STATIC
  spring.cpp
  drag.cpp
  gear_motor.cpp
  winch.cpp
  mass_properties.cpp)
inpipe_module(robot)
target_link_libraries(inpipe_robot PUBLIC inpipe::core Eigen3::Eigen)
