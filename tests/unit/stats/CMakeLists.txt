# stats: distribution functions against tabulated values and closed forms; Wilson rates and critical
# heights against hand-worked curves; paired comparisons against hand-worked tables.
add_executable(test_stats test_distributions.cpp test_rates.cpp test_paired.cpp)
target_link_libraries(test_stats PRIVATE inpipe::stats GTest::gtest_main)
gtest_discover_tests(test_stats)
