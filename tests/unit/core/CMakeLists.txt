# core: the thread pool (every index once, lowest failing index rethrown, results by index) and
# the text helpers (CSV quoting against hand-written records, shell words through /bin/sh, FNV-1a
# against its published test vectors).
add_executable(test_core test_parallel.cpp test_text.cpp)
target_link_libraries(test_core PRIVATE inpipe::core GTest::gtest_main)
gtest_discover_tests(test_core)
