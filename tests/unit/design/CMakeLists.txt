# design: the statics of a design against hand computations and sim's V stance; designed robots
# (overrides, provenance, the written file loads to the same robot); the design-study loader's
# refusals; design_study --quick on benches/studies/design_tiny.yaml: designs.csv the same bytes on
# 1 and 2 threads and as merged shards, bad input exit 2 (label design).
add_executable(test_design test_statics.cpp test_robot_design.cpp test_study_file.cpp test_designed_gate.cpp test_designed_launch.cpp)
target_link_libraries(test_design PRIVATE inpipe::design inpipe::config inpipe::sim inpipe::robot GTest::gtest_main)
target_compile_definitions(test_design PRIVATE INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_design PROPERTIES LABELS design)
add_executable(test_design_study test_design_study.cpp)
target_link_libraries(test_design_study PRIVATE GTest::gtest_main)
target_compile_definitions(test_design_study PRIVATE INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  INPIPE_DESIGN_STUDY="$<TARGET_FILE:design_study>")
add_dependencies(test_design_study design_study)
gtest_discover_tests(test_design_study PROPERTIES LABELS design DISCOVERY_TIMEOUT 60)
