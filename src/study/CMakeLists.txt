# study: every study kind (obstacle sweep, Monte Carlo) over one runner: study specs -> trial
# scenarios -> a parallel, shardable, resumable runner -> rows (row store) -> CSV and reports.
add_library(inpipe_study STATIC
  files.cpp store.cpp columns.cpp runner.cpp run_info.cpp command_line.cpp replay.cpp
  sweep.cpp sweep_report.cpp monte_carlo.cpp mc_report.cpp margins.cpp artefact.cpp mc_design.cpp mc_subset.cpp
  scenario_set.cpp)
inpipe_module(study)
target_link_libraries(inpipe_study PUBLIC inpipe::core inpipe::config inpipe::sim inpipe::stats
                      PRIVATE inpipe::report inpipe::analysis nlohmann_json::nlohmann_json)
