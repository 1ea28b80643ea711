add_library(inpipe_report STATIC run_files.cpp)
inpipe_module(report)
target_link_libraries(inpipe_report PUBLIC inpipe::sim inpipe::config inpipe::stats PRIVATE nlohmann_json::nlohmann_json)
# Negotiation rates: Wilson intervals and the critical height (benches/obstacle_sweep).
target_sources(inpipe_report PRIVATE rates.cpp)
