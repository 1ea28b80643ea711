include(GoogleTest)
# Unit tests mirror src/: tests/unit/<module>/ for every module that is built.
foreach(m IN LISTS INPIPE_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${m}/CMakeLists.txt)
    add_subdirectory(unit/${m})
  endif()
endforeach()
add_subdirectory(integration)
add_subdirectory(negotiation)
