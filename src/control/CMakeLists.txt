# control: stabilizer design, the paper's rigid-body model, odometry, slip detection, localization and the phase/rescue decision logic. Eigen only: no Bullet, YAML or physics.
add_library(inpipe_control STATIC
  rigid_body_model.cpp
  linearize.cpp
  riccati.cpp
  stabilizer.cpp
  wheel_layout.cpp
  odometry.cpp
  phase_machine.cpp
  rescue_machine.cpp
  two_wheel_balance.cpp
  slip_detector.cpp
  localization.cpp
  arm_contacts.cpp)
inpipe_module(control)
target_link_libraries(inpipe_control PUBLIC inpipe::core)
