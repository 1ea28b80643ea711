add_executable(test_config test_load.cpp test_write.cpp test_errors.cpp)
target_link_libraries(test_config PRIVATE inpipe::config GTest::gtest_main)
target_compile_definitions(test_config PRIVATE
  INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INPIPE_CONFIG_FIXTURES="${PROJECT_SOURCE_DIR}/tests/data/config")
gtest_discover_tests(test_config)
