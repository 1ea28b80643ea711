# inpipe_module(<module>): the common settings of the static library inpipe_<module>, made with
# add_library before the call. Its public headers are src/<module>/include/inpipe/<module>/*.hpp,
# included as "inpipe/<module>/x.hpp"; headers beside the .cpp files are the module's own.
# The alias inpipe::<module> is the name other targets and installed projects link.
function(inpipe_module module)
  set(target inpipe_${module})
  add_library(inpipe::${module} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${module})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  install(TARGETS ${target} EXPORT inpipeTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
    install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endfunction()
