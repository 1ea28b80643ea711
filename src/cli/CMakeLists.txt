add_executable(inpipe main.cpp)
target_link_libraries(inpipe PRIVATE inpipe_analysis inpipe_view inpipe_report inpipe_sim inpipe_config)
# The CLI lives at build/inpipe (the README's commands rely on it).
set_target_properties(inpipe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
