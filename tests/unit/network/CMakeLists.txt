add_executable(test_network test_straight_pipe.cpp test_mesh.cpp test_network.cpp test_network_mesh.cpp test_crossing.cpp)
target_link_libraries(test_network PRIVATE inpipe::network GTest::gtest_main)
gtest_discover_tests(test_network)
