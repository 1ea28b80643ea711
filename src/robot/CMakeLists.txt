# Module robot: the robot's mechanics as plain functions (Eigen only; no Bullet, no yaml).
add_library(inpipe_robot STATIC
  spring.cpp
  drag.cpp
  gear_motor.cpp
  winch.cpp
  mass_properties.cpp)
target_include_directories(inpipe_robot PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(inpipe_robot PUBLIC inpipe_core Eigen3::Eigen)
