# Runs `INPIPE schema --markdown` and fails unless its output equals REFERENCE byte for byte.
execute_process(COMMAND ${INPIPE} schema --markdown OUTPUT_FILE ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "inpipe schema --markdown exited with ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${REFERENCE} RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "${REFERENCE} differs from `inpipe schema --markdown` (${OUT}); regenerate it with "
                      "build/inpipe schema --markdown > docs/scenario-reference.md")
endif()
