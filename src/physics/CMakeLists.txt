add_library(inpipe_physics STATIC world.cpp wheel_lateral.cpp wheel_creep_solver.cpp contact_problem.cpp
            articulated_body.cpp direct_contact_solver.cpp analytic_wall.cpp analytic_wall_collision.cpp)
inpipe_module(physics)
target_link_libraries(inpipe_physics PUBLIC inpipe::core Eigen3::Eigen PRIVATE PkgConfig::BULLET64)
