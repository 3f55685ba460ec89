# Runs `trajlab --screenshot OUT ARGS` and checks that it exits 2 with "trajlab: EXPECTED" and
# the usage on stderr (after whatever Qt says there), and writes no OUT.
file(REMOVE ${OUT})
execute_process(COMMAND ${TRAJLAB} --screenshot ${OUT} ${ARGS} RESULT_VARIABLE rc
                ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "trajlab ${ARGS} exited with ${rc}, not 2 (a usage error): ${err}")
endif()
string(FIND "${err}" "trajlab: ${EXPECTED}\n\nusage: trajlab " at)
if(at EQUAL -1)
  message(FATAL_ERROR "trajlab ${ARGS}: stderr is not \"trajlab: ${EXPECTED}\" and the usage: ${err}")
endif()
if(EXISTS ${OUT})
  message(FATAL_ERROR "trajlab ${ARGS} wrote a screenshot")
endif()
