add_library(inpipe_report STATIC run_files.cpp)
target_include_directories(inpipe_report PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(inpipe_report PUBLIC inpipe_sim inpipe_config PRIVATE nlohmann_json::nlohmann_json)
# Negotiation rates: Wilson intervals and the critical height (benches/obstacle_sweep).
target_sources(inpipe_report PRIVATE rates.cpp)
