# The Bullet wrapper against analytic mechanics: free fall, arm kinematics, joint-torque dynamics,
# stepping, and the upper wheel's static press force in the meshed pipe.
add_executable(test_physics test_world.cpp test_wheel_lateral.cpp test_contact_problem.cpp)
target_link_libraries(test_physics PRIVATE inpipe::physics inpipe::sim inpipe::config GTest::gtest_main)
gtest_discover_tests(test_physics)
