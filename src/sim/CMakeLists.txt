add_library(inpipe_sim STATIC stance.cpp assets.cpp run.cpp two_wheel.cpp wall_gaps.cpp physics_drive.cpp analytic_wall.cpp)
inpipe_module(sim)
target_link_libraries(inpipe_sim PUBLIC inpipe::core inpipe::config inpipe::network inpipe::obstacles inpipe::robot inpipe::control inpipe::physics inpipe::clearance)
