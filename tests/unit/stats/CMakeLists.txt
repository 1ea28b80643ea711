# stats: distribution functions against tabulated values and closed forms; Wilson rates and critical
# heights against hand-worked curves; paired comparisons against hand-worked tables; Sobol and Morris designs against analytic indices (linear, Ishigami) and an enumeration of the Morris design; subset simulation against closed-form failure probabilities over 200 seeds; the Sobol sequence against its defining properties.
add_executable(test_stats test_distributions.cpp test_rates.cpp test_paired.cpp test_sensitivity.cpp test_subset.cpp test_sobol_sequence.cpp)
target_link_libraries(test_stats PRIVATE inpipe::stats GTest::gtest_main)
gtest_discover_tests(test_stats)
