# analysis: the comparisons with the paper behind `inpipe statics` (Sec. III, eq. 1-5, Fig. 4) and
# `inpipe torques` (Sec. IV-C, Fig. 6, from the simulation), and their gnuplot plots.
add_library(inpipe_analysis STATIC statics.cpp fig6.cpp plot.cpp)
inpipe_module(analysis)
target_link_libraries(inpipe_analysis PUBLIC inpipe::sim inpipe::config
                      PRIVATE nlohmann_json::nlohmann_json)
