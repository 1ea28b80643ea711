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
# NO_EXTRAS: no link-time optimisation (its serial-LTRANS warning) and no stripping, like the rest.
pybind11_add_module(inpipe_python MODULE NO_EXTRAS bindings.cpp)
set_target_properties(inpipe_python PROPERTIES OUTPUT_NAME _inpipe LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/inpipe)
target_link_libraries(inpipe_python PRIVATE inpipe::study inpipe::report inpipe::sim inpipe::config inpipe::core)
target_compile_definitions(inpipe_python PRIVATE INPIPE_VERSION="${PROJECT_VERSION}")
# Where the build's interpreter finds NumPy, for an interpreter of the same version that lacks it
# (pyenv's python3 ahead of Debian's on PATH): inpipe/__init__.py adds it to sys.path then.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, os; print(os.path.dirname(os.path.dirname(numpy.__file__)))"
  OUTPUT_VARIABLE INPIPE_NUMPY_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
file(WRITE ${PROJECT_BINARY_DIR}/python/inpipe/_build_python.py
  "# Written by CMake: the Python the extension was built for and where it finds NumPy.\n"
  "version = (${Python3_VERSION_MAJOR}, ${Python3_VERSION_MINOR})\n"
  "numpy_dir = r\"${INPIPE_NUMPY_DIR}\"\n")
# The pure-Python part, copied beside the extension (configure_file re-runs CMake when it changes).
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/inpipe/__init__.py ${PROJECT_BINARY_DIR}/python/inpipe/__init__.py COPYONLY)
