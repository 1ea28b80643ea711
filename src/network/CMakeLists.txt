add_library(inpipe_network STATIC straight_pipe.cpp mesh.cpp)
target_link_libraries(inpipe_network PUBLIC inpipe_core Eigen3::Eigen)
