# Negotiation rates: the Wilson interval against hand-computed values, the critical height against a
# hand example; trajectory.csv's header and a row from a hand sample.
add_executable(test_report test_rates.cpp test_run_files.cpp)
target_link_libraries(test_report PRIVATE inpipe::report GTest::gtest_main)
gtest_discover_tests(test_report)
