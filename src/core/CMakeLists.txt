# core: errors, seeded random numbers, Euler angles, text helpers, the thread pool (Eigen only).
add_library(inpipe_core STATIC error.cpp rng.cpp euler.cpp text.cpp parallel.cpp)
inpipe_module(core)
target_link_libraries(inpipe_core PUBLIC Eigen3::Eigen Threads::Threads)
