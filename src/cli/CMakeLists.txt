add_executable(inpipe main.cpp)
target_link_libraries(inpipe PRIVATE inpipe::analysis inpipe::report inpipe::sim inpipe::config inpipe::export)
# `inpipe --version` prints the project version of the top-level CMakeLists.txt.
target_compile_definitions(inpipe PRIVATE INPIPE_VERSION="${PROJECT_VERSION}")
# 'inpipe view' and 'run --view' exist only in a build with the viewer (INPIPE_WITH_VIEW).
if(INPIPE_WITH_VIEW)
  target_link_libraries(inpipe PRIVATE inpipe::view)
  target_compile_definitions(inpipe PRIVATE INPIPE_WITH_VIEW=1)
endif()
# The CLI lives at build/inpipe (the README's commands rely on it).
set_target_properties(inpipe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS inpipe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
