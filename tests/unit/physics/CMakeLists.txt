# The Bullet wrapper against analytic mechanics: free fall, arm kinematics, joint-torque dynamics,
# stepping, and the upper wheel's static press force in the meshed pipe; the contact problem's
# solver; the direct contact solver's module-private pieces against Bullet's own (hence the
# private include directory and Bullet).
add_executable(test_physics test_world.cpp test_wheel_lateral.cpp test_contact_problem.cpp test_articulated_body.cpp
               test_direct_contact.cpp test_analytic_wall.cpp)
target_link_libraries(test_physics PRIVATE inpipe::physics inpipe::sim inpipe::config PkgConfig::BULLET64 GTest::gtest_main)
target_include_directories(test_physics PRIVATE ${PROJECT_SOURCE_DIR}/src/physics)
gtest_discover_tests(test_physics)
