add_library(inpipe_network STATIC straight_pipe.cpp mesh.cpp network.cpp crossing.cpp network_mesh.cpp)
inpipe_module(network)
target_link_libraries(inpipe_network PUBLIC inpipe::core Eigen3::Eigen)
# Shared rings must come out bitwise equal wherever they are computed: no fused multiply-add
# contraction that could differ between two inlined copies of the same formula.
target_compile_options(inpipe_network PRIVATE -ffp-contract=off)
