add_executable(test_config test_load.cpp test_write.cpp test_errors.cpp test_schema.cpp test_text_errors.cpp)
target_link_libraries(test_config PRIVATE inpipe::config yaml-cpp GTest::gtest_main)
target_compile_definitions(test_config PRIVATE
  INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INPIPE_CONFIG_FIXTURES="${PROJECT_SOURCE_DIR}/tests/data/config")
gtest_discover_tests(test_config)

# The CLI prints the same reference: `inpipe schema --markdown` against the committed file.
add_test(NAME ScenarioReference.CliOutputIsTheCommittedFile
         COMMAND ${CMAKE_COMMAND} -DINPIPE=$<TARGET_FILE:inpipe> -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/scenario-reference.md
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/scenario-reference.generated.md
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_reference.cmake)
