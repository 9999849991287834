# `smp run SKILL ARGS` must end as EXPECT says: `seated` (a success with the plug seated) or the
# name of a final failure state (`jammed`, `blocked`: a failure there, not seated); and, given any of FROM_STATE, TO_STATE and EVENT,
# take a transition that matches all of those given (a jammed plug backed out: enter -> back_out
# on tilted.limit; what led to the final state: TO_STATE=jammed EVENT=tilted.limit).
# ARGS: `smp run` arguments separated by '|'.
cmake_policy(SET CMP0054 NEW)  # if(): quoted strings are not variables
file(REMOVE_RECURSE ${OUT})
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND ${SMP} run ${SKILL} --out ${OUT} --no-figures --quiet ${args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
file(READ ${OUT}/summary.json summary)
string(JSON result GET "${summary}" result)
string(JSON final_state GET "${summary}" final_state)
string(JSON is_seated GET "${summary}" seated)
if(EXPECT STREQUAL "seated")
  if(NOT (rc EQUAL 0 AND result STREQUAL "success" AND is_seated STREQUAL "ON"))
    message(FATAL_ERROR "expected a seated success (exit ${rc}):\n${summary}")
  endif()
elseif(EXPECT)
  if(NOT (rc EQUAL 1 AND result STREQUAL "failure" AND final_state STREQUAL EXPECT AND
          is_seated STREQUAL "OFF"))
    message(FATAL_ERROR "expected a failure in '${EXPECT}', not seated (exit ${rc}):\n${summary}")
  endif()
else()
  message(FATAL_ERROR "EXPECT must be seated or a failure state's name")
endif()
if(NOT DEFINED FROM_STATE AND NOT DEFINED TO_STATE AND NOT DEFINED EVENT)
  return()
endif()
string(JSON n LENGTH "${summary}" transitions)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON from GET "${summary}" transitions ${i} from)
  string(JSON to GET "${summary}" transitions ${i} to)
  string(JSON event GET "${summary}" transitions ${i} event)
  if((NOT DEFINED FROM_STATE OR from STREQUAL FROM_STATE) AND
     (NOT DEFINED TO_STATE OR to STREQUAL TO_STATE) AND (NOT DEFINED EVENT OR event STREQUAL EVENT))
    return()
  endif()
endforeach()
message(FATAL_ERROR "no transition ${FROM_STATE} -> ${TO_STATE} on ${EVENT}:\n${summary}")
