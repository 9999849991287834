# A DE-9 plug started 3 deg tilted about x jams in the shell (docs/results.md, section 6.1): the
# skill must end in its `jammed` failure state, not declare the goal, and the plug not be seated.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SMP} run ${SKILL} --out ${OUT} --no-figures --quiet --seed 30110
                        --set start.rotation_error.x=3deg --set start.rotation_error.y=0deg
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
file(READ ${OUT}/summary.json summary)
string(JSON final_state GET "${summary}" final_state)
string(JSON seated GET "${summary}" seated)
if(NOT rc EQUAL 1 OR NOT final_state STREQUAL "jammed" OR NOT seated STREQUAL "OFF")
  message(FATAL_ERROR "expected a failure in 'jammed', not seated (exit ${rc}):\n${summary}")
endif()
