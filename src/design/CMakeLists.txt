# Module design: the parametric robot family and the design study (docs/design-study.md): static
# constraints, trials on the study runner, NLopt's derivative-free search, designs.csv and report.
# NLopt (Debian libnlopt-dev) is linked here only, privately.
find_library(INPIPE_NLOPT_LIBRARY nlopt)
find_path(INPIPE_NLOPT_INCLUDE_DIR nlopt.h)
if(NOT INPIPE_NLOPT_LIBRARY OR NOT INPIPE_NLOPT_INCLUDE_DIR)
  message(FATAL_ERROR "NLopt not found: install the Debian package libnlopt-dev (scripts/install-deps.sh)")
endif()
add_library(inpipe_design STATIC statics.cpp evaluate.cpp study.cpp report.cpp)
inpipe_module(design)
target_include_directories(inpipe_design PRIVATE ${INPIPE_NLOPT_INCLUDE_DIR})
target_link_libraries(inpipe_design PUBLIC inpipe::core inpipe::config inpipe::robot inpipe::study
                      PRIVATE inpipe::sim inpipe::stats inpipe::analysis ${INPIPE_NLOPT_LIBRARY})
