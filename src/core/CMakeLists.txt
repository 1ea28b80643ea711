# core: errors, seeded random numbers, Euler angles, text helpers (Eigen only).
add_library(inpipe_core STATIC error.cpp rng.cpp euler.cpp text.cpp)
inpipe_module(core)
target_link_libraries(inpipe_core PUBLIC Eigen3::Eigen)
