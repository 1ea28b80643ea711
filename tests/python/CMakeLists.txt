# The Python package's tests (pytest, Debian python3-pytest), run by ctest with the build's package
# on PYTHONPATH. The CLI and monte_carlo binaries are the oracles the bindings are compared with.
execute_process(COMMAND ${INPIPE_PYTHON_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(STATUS "inpipe: tests/python not run (${INPIPE_PYTHON_EXECUTABLE} lacks pytest or numpy: python3-pytest, python3-numpy)")
  return()
endif()
add_test(NAME python.pytest
         COMMAND ${INPIPE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES LABELS python
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${INPIPE_PYTHON_DIR};INPIPE_CLI=$<TARGET_FILE:inpipe>;INPIPE_MC=$<TARGET_FILE:monte_carlo>;INPIPE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
# The command docs/python.md gives, exactly (from the repository root).
add_test(NAME python.DefaultScenarioPasses
         COMMAND ${INPIPE_PYTHON_EXECUTABLE} -c "import inpipe; print(inpipe.run('benches/scenarios/default.yaml')['summary']['outcome'])"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.DefaultScenarioPasses PROPERTIES LABELS python ENVIRONMENT "PYTHONPATH=${INPIPE_PYTHON_DIR}"
  PASS_REGULAR_EXPRESSION "^passed\n$")
# The same command with whichever python3 is first on PATH (a pyenv interpreter of the same
# version without NumPy finds the build's through inpipe/_build_python.py); skipped without one.
find_program(INPIPE_PATH_PYTHON3 python3 NO_CACHE)
if(INPIPE_PATH_PYTHON3)
  add_test(NAME python.DefaultScenarioPassesWithPathPython3
           COMMAND ${INPIPE_PATH_PYTHON3} -c "import inpipe; print(inpipe.run('benches/scenarios/default.yaml')['summary']['outcome'])"
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.DefaultScenarioPassesWithPathPython3 PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${INPIPE_PYTHON_DIR}" PASS_REGULAR_EXPRESSION "^passed\n$")
endif()
