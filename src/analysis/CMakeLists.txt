# analysis: the comparisons with the paper behind `inpipe statics` (Sec. III, eq. 1-5, Fig. 4) and
# `inpipe torques` (Sec. IV-C, Fig. 6, from the simulation), and their gnuplot plots.
find_package(Threads REQUIRED)
add_library(inpipe_analysis STATIC statics.cpp fig6.cpp plot.cpp format.cpp)
target_include_directories(inpipe_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(inpipe_analysis PUBLIC inpipe_sim inpipe_config
                      PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
