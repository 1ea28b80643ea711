# stats: the statistics a robustness report needs (docs/statistics.md): distributions, Wilson rates and
# critical heights with intervals, paired comparisons on common random numbers, Sobol and Morris
# sensitivity designs, subset simulation for rare failures. Eigen and core only.
add_library(inpipe_stats STATIC distributions.cpp rates.cpp paired.cpp parameters.cpp sensitivity.cpp sobol_sequence.cpp subset.cpp)
inpipe_module(stats)
target_link_libraries(inpipe_stats PUBLIC inpipe::core)
