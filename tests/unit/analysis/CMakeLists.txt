# The analysis reports: the statics against hand arithmetic and an independent bisection, the JSON
# schemas, and the paper's four Fig. 6 cases from the simulation.
add_executable(test_analysis test_statics.cpp test_fig6.cpp)
target_link_libraries(test_analysis PRIVATE inpipe::analysis inpipe::config nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(test_analysis)
