# study: the row store (metadata, journal lines with their checksums, the lock, merge checks)
# against hand-written files; the runner in-process on a tiny list of short trials (1 and 2
# threads give the rows of direct runs, shards merge to the same rows, a cut journal resumes with
# only the missing trials); the sweep and the Monte Carlo kinds end to end on tiny studies (merged
# shards equal the single run byte for byte); resume after a kill at 50 journal offsets per kind;
# the scenario-set kind against hand-checked counts on a tiny study.
add_executable(test_study test_store.cpp test_columns.cpp test_runner.cpp test_sweep.cpp test_mc_kind.cpp test_resume.cpp
               test_margins.cpp test_scenario_set.cpp)
target_link_libraries(test_study PRIVATE inpipe::study inpipe::stats inpipe::config inpipe::sim GTest::gtest_main)
target_compile_definitions(test_study PRIVATE INPIPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_study DISCOVERY_TIMEOUT 60)
