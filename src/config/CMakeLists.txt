# Module config: scenarios and robot files, loaded strictly and written back resolved.
# The only module that includes yaml-cpp, and privately: its public headers are yaml-free.

# The default scenario and its robot are compiled in (raw string literals), so that a binary needs
# no files at run time. Editing either file re-runs CMake, which regenerates the source.
set(_embed_scenario ${PROJECT_SOURCE_DIR}/benches/scenarios/default.yaml)
set(_embed_robot ${PROJECT_SOURCE_DIR}/robots/smartcrawler.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_embed_scenario} ${_embed_robot})
file(READ ${_embed_scenario} INPIPE_EMBED_SCENARIO)
file(READ ${_embed_robot} INPIPE_EMBED_ROBOT)
foreach(_var IN ITEMS INPIPE_EMBED_SCENARIO INPIPE_EMBED_ROBOT)
  string(FIND "${${_var}}" ")inpipe_embed\"" _pos)
  if(NOT _pos EQUAL -1)
    message(FATAL_ERROR "${_var}: the embedded file contains the raw-string delimiter )inpipe_embed\"")
  endif()
endforeach()
configure_file(embedded_default.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_default.cpp @ONLY)

add_library(inpipe_config STATIC
  scenario.cpp
  load.cpp
  load_detail.cpp
  load_robot.cpp
  load_network.cpp
  robot_schema.cpp
  units.cpp
  write.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_default.cpp)
target_include_directories(inpipe_config PUBLIC ${PROJECT_SOURCE_DIR}/src)
# robot/params.hpp is header-only plain data: no link to inpipe_robot.
# network_spec.hpp is plain data; obstacles gives the kinds' names.
target_link_libraries(inpipe_config PUBLIC inpipe_core inpipe_obstacles Eigen3::Eigen PRIVATE yaml-cpp)
