# The negotiation gate: a fixed-seed obstacle sweep with exact expected counts (label negotiation).
add_executable(test_negotiation test_negotiation.cpp)
target_link_libraries(test_negotiation PRIVATE GTest::gtest_main)
target_compile_definitions(test_negotiation PRIVATE INPIPE_SWEEP_BINARY="$<TARGET_FILE:obstacle_sweep>"
  INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_negotiation obstacle_sweep inpipe)
gtest_discover_tests(test_negotiation PROPERTIES LABELS negotiation)
