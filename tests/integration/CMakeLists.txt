# Full-loop tests: the Bullet robot, the controller and the monitor together.
add_executable(test_integration test_drive.cpp test_oracle.cpp test_recovery.cpp test_determinism.cpp test_rescue_actuator.cpp)
target_link_libraries(test_integration PRIVATE inpipe_sim inpipe_config inpipe_report GTest::gtest_main)
gtest_discover_tests(test_integration PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)
