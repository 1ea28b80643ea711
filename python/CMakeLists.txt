# inpipe's Python bindings: the package `inpipe` (inpipe/__init__.py) over the extension module
# inpipe._inpipe (bindings.cpp, pybind11). Optional like the viewer: built when pybind11 (Debian
# pybind11-dev) and the Python headers (python3-dev) are found, skipped with a message otherwise.
# The build lays the package out in build/python/inpipe/, so that
#   PYTHONPATH=build/python python3 -c "import inpipe"
# works from the repository root without installing anything.
# Debian's interpreter by default: python3-numpy, python3-pytest and pybind11-dev are packaged for it
# (a python3 earlier on PATH, e.g. pyenv's, may lack NumPy). -DPython3_EXECUTABLE=... overrides.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the bindings are built and tested for")
endif()
find_package(Python3 COMPONENTS Interpreter Development QUIET)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "inpipe: Python bindings not built (need python3-dev and pybind11-dev; scripts/install-deps.sh installs them)")
  set(INPIPE_PYTHON_BUILT OFF PARENT_SCOPE)
  return()
endif()
set(INPIPE_PYTHON_BUILT ON PARENT_SCOPE)
set(INPIPE_PYTHON_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)
set(INPIPE_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
pybind11_add_module(inpipe_python MODULE bindings.cpp)
set_target_properties(inpipe_python PROPERTIES OUTPUT_NAME _inpipe LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/inpipe)
target_link_libraries(inpipe_python PRIVATE inpipe::study inpipe::report inpipe::sim inpipe::config inpipe::core)
target_compile_definitions(inpipe_python PRIVATE INPIPE_VERSION="${PROJECT_VERSION}")
# The pure-Python part, copied beside the extension at build time.
add_custom_command(TARGET inpipe_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/inpipe/__init__.py ${PROJECT_BINARY_DIR}/python/inpipe/__init__.py
  VERBATIM)
