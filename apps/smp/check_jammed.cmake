# A plug jammed in the shell must end the skill in its `jammed` failure state, not declare the
# goal, and not be seated. By default a DE-9 plug started 3 deg tilted about x (docs/results.md,
# section 6.1).
# ARGS (optional): `smp run` arguments separated by '|', instead of that start.
# EVENT (optional): the event that must have led to `jammed`.
file(REMOVE_RECURSE ${OUT})
if(DEFINED ARGS)
  string(REPLACE "|" ";" args "${ARGS}")
else()
  set(args --seed 30110 --set start.rotation_error.x=3deg --set start.rotation_error.y=0deg)
endif()
execute_process(COMMAND ${SMP} run ${SKILL} --out ${OUT} --no-figures --quiet ${args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
file(READ ${OUT}/summary.json summary)
string(JSON final_state GET "${summary}" final_state)
string(JSON seated GET "${summary}" seated)
if(NOT rc EQUAL 1 OR NOT final_state STREQUAL "jammed" OR NOT seated STREQUAL "OFF")
  message(FATAL_ERROR "expected a failure in 'jammed', not seated (exit ${rc}):\n${summary}")
endif()
if(DEFINED EVENT)
  string(JSON n LENGTH "${summary}" transitions)
  math(EXPR last "${n} - 1")
  string(JSON event GET "${summary}" transitions ${last} event)
  if(NOT event STREQUAL EVENT)
    message(FATAL_ERROR "expected '${EVENT}' to lead to 'jammed', not '${event}'")
  endif()
endif()
