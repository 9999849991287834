# `smp sweep compare REF OTHER...`: a sweep run twice on the same trials is the same as
# itself (exit 0, the table written by --markdown); a run of other trials (other seeds) and a
# folder that is not a sweep's output are refused (exit 2).
# Run with -DSMP=<smp> -DSWEEP=<sweep file> -DOTHER=<another sweep file> -DOUT=<folder>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${OUT})
foreach(run a b)
  execute_process(COMMAND ${SMP} sweep ${SWEEP} -j 2 --out ${OUT}/${run} --no-figures --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "smp sweep exited ${rc}:\n${out}${err}")
  endif()
endforeach()
execute_process(COMMAND ${SMP} sweep ${OTHER} -j 2 --out ${OUT}/other --no-figures --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)

execute_process(COMMAND ${SMP} sweep compare ${OUT}/a ${OUT}/b --markdown ${OUT}/compare.md
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0 OR NOT out MATCHES "the same as [^\n]* over 4 trials \\(drawn differently: nothing\\)"
   OR NOT out MATCHES "\\| 100.0 % \\| 0 vs 0: p = 1 ")
  message(FATAL_ERROR "a run compared with itself: exit ${rc}, not 'the same as' over 4 trials")
endif()
file(READ ${OUT}/compare.md table)
if(NOT table MATCHES "^\\| run \\| success")
  message(FATAL_ERROR "--markdown wrote no table:\n${table}")
endif()

execute_process(COMMAND ${SMP} sweep compare ${OUT}/a ${OUT}/other RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "not runs of the same trials")
  message(FATAL_ERROR "runs of other seeds: exit ${rc}, expected 2 saying so:\n${out}${err}")
endif()
execute_process(COMMAND ${SMP} sweep compare ${OUT}/a ${OUT} RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "results.csv: cannot read it")
  message(FATAL_ERROR "a folder without results.csv: exit ${rc}, expected 2:\n${out}${err}")
endif()
