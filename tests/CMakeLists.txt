include(GoogleTest)
# MuJoCo 2.2.2 (Debian libmujoco-dev) for the export and cross-engine tests; they skip without it.
find_library(INPIPE_MUJOCO_LIBRARY mujoco)
find_path(INPIPE_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(NOT INPIPE_MUJOCO_INCLUDE_DIR)
  unset(INPIPE_MUJOCO_LIBRARY CACHE)
  set(INPIPE_MUJOCO_LIBRARY "")
endif()
# Unit tests mirror src/: tests/unit/<module>/ for every module that is built.
foreach(m IN LISTS INPIPE_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${m}/CMakeLists.txt)
    add_subdirectory(unit/${m})
  endif()
endforeach()
# `--target unit_tests`: the unit tests alone (.ci/run's sanitizer step); ScenarioReference runs inpipe.
# Every target a unit directory defines (a module may have more than its test_<m>, e.g. design's
# test_design_study): a test executable left out would be discovered as <name>_NOT_BUILT and fail.
add_custom_target(unit_tests)
add_dependencies(unit_tests inpipe)
foreach(m IN LISTS INPIPE_MODULES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${m}/CMakeLists.txt)
    get_property(unit_targets DIRECTORY unit/${m} PROPERTY BUILDSYSTEM_TARGETS)
    if(unit_targets)
      add_dependencies(unit_tests ${unit_targets})
    endif()
  endif()
endforeach()
add_subdirectory(integration)
if(INPIPE_PYTHON_BUILT)
  add_subdirectory(python)
endif()
add_subdirectory(negotiation)
# The catalog over seeds against its pinned outcomes (label catalog).
add_subdirectory(catalog)
# The loaders against malformed input (tests/fuzz/README.md).
add_subdirectory(fuzz)
# The installed library as a downstream project uses it (tests/consumer): cmake --install, then
# find_package(inpipe), build, run a scenario and compare with inpipe run.
add_test(NAME install.ConsumerProject
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -DSCENARIO=${PROJECT_SOURCE_DIR}/benches/scenarios/default.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_install.cmake)
set_tests_properties(install.ConsumerProject PROPERTIES LABELS install)
# The structure a newcomer reads: no function in src/ longer than 120 lines (issue 17).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME structure.FunctionLengths
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/function-lengths.py --max 120 ${PROJECT_SOURCE_DIR}/src)
  # The check can fail: with a 5-line limit src/core has longer functions.
  add_test(NAME structure.FunctionLengthsFailsOverTheLimit
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/function-lengths.py --max 5 ${PROJECT_SOURCE_DIR}/src/core)
  set_tests_properties(structure.FunctionLengths structure.FunctionLengthsFailsOverTheLimit PROPERTIES LABELS structure)
  set_tests_properties(structure.FunctionLengthsFailsOverTheLimit PROPERTIES WILL_FAIL TRUE)
endif()
