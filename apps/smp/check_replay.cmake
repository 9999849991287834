# `smp replay` on a run of the DE-9 skill in the simulated cell: with the skill stored in the
# trace it matches bit for bit (exit 0); with goal detection turned off it differs (exit 1) in
# the cycle the run declared the goal; a file that is no trace is bad input (exit 2).
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SMP} run ${SKILL} --out ${OUT} --no-figures --quiet --seed 3
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "smp run exited ${rc}:\n${out}${err}")
endif()

execute_process(COMMAND ${SMP} replay ${OUT}/trace.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "identical: all [0-9]+ cycles match bit for bit")
  message(FATAL_ERROR "the replay of the run's own skill should match (exit ${rc})")
endif()

execute_process(COMMAND ${SMP} replay ${OUT}/trace.csv ${SKILL} --set goal_detection=false
                        --out ${OUT}/no_goal.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 1 OR NOT out MATCHES "differs: first at row [0-9]+ \\(t [0-9.]+ s\\), column state: recorded 'mated'")
  message(FATAL_ERROR "without goal detection the replay should differ where the goal was declared (exit ${rc})")
endif()

execute_process(COMMAND ${SMP} replay ${SKILL}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "not a trace")
  message(FATAL_ERROR "a skill file given as the trace should be bad input (exit ${rc}):\n${out}${err}")
endif()
