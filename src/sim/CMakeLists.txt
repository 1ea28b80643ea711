add_library(inpipe_sim STATIC stance.cpp assets.cpp run.cpp two_wheel.cpp wall_gaps.cpp)
target_include_directories(inpipe_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(inpipe_sim PUBLIC inpipe_core inpipe_network inpipe_obstacles inpipe_robot inpipe_control inpipe_physics inpipe_clearance)
