# A DE-9 whose pins rub 0.8 N each stalls short of the floor, and the correlation, low once the
# plug is in the shell, declares the goal (issue 15's measurement): `smp run` must say FALSE GOAL,
# exit 1, and write `goal: false_positive` to summary.json with the plug not seated.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SMP} run ${SKILL} --out ${OUT} --no-figures --quiet
                        --set dsub.pin_force_per_contact=0.8N
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
file(READ ${OUT}/summary.json summary)
string(JSON result GET "${summary}" result)
string(JSON goal GET "${summary}" goal)
string(JSON seated GET "${summary}" seated)
if(NOT rc EQUAL 1 OR NOT out MATCHES "FALSE GOAL in 'mated'" OR NOT result STREQUAL "success"
   OR NOT goal STREQUAL "false_positive" OR NOT seated STREQUAL "OFF")
  message(FATAL_ERROR "expected a FALSE GOAL line, exit 1, result success with goal "
                      "false_positive and not seated (exit ${rc}):\n${summary}")
endif()
