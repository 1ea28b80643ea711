# The settled V stance and the arm-to-wall solution against hand-worked geometry.
add_executable(test_sim test_stance.cpp)
target_link_libraries(test_sim PRIVATE inpipe::sim inpipe::config GTest::gtest_main)
gtest_discover_tests(test_sim)
