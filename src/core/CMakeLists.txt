add_library(inpipe_core STATIC error.cpp rng.cpp euler.cpp text.cpp)
target_include_directories(inpipe_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(inpipe_core PUBLIC Eigen3::Eigen)
