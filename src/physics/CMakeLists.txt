add_library(inpipe_physics STATIC world.cpp wheel_lateral.cpp wheel_creep_solver.cpp)
target_include_directories(inpipe_physics PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(inpipe_physics PUBLIC inpipe_core Eigen3::Eigen PRIVATE PkgConfig::BULLET64)
