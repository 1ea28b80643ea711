# control: stabilizer design and the paper's rigid-body model. Eigen only: no Bullet, YAML or physics.
add_library(inpipe_control STATIC
  rigid_body_model.cpp
  linearize.cpp
  riccati.cpp
  stabilizer.cpp)
target_link_libraries(inpipe_control PUBLIC inpipe_core)
