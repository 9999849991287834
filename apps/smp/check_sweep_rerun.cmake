# `smp sweep rerun OUT TRIAL` must reproduce a trial of a sweep: a 3-trial sweep, then trial 2
# run again from results.csv's rerun column, whose summary.json must hold the row's result,
# final state and simulated time; with its trace and figures. A missing folder, a folder without
# results.csv and a trial not in it are refused (exit 2) saying what exists.
# Run with -DSMP=<smp> -DSWEEP=<sweep file with 3 trials> -DOUT=<folder>.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SMP} sweep ${SWEEP} -j 2 --out ${OUT}/sweep --no-figures --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "smp sweep exited ${rc}:\n${out}${err}")
endif()

# Trial 2's row of results.csv: its cells up to the rerun column (the last; the parameters here
# hold no comma).
file(STRINGS ${OUT}/sweep/results.csv rows)
list(GET rows 0 header)
string(REPLACE "," ";" columns "${header}")
list(GET columns -1 last)
if(NOT last STREQUAL "rerun")
  message(FATAL_ERROR "results.csv's last column is '${last}', not rerun:\n${header}")
endif()
set(row "")
foreach(line IN LISTS rows)
  if(line MATCHES "^2,")
    set(row "${line}")
  endif()
endforeach()
if(NOT row MATCHES ",(\"?)smp run ([^\n]*)$")
  message(FATAL_ERROR "trial 2 has no rerun command in results.csv:\n${row}")
endif()
if(NOT row MATCHES "--seed 42 " OR NOT row MATCHES "--set 'approach_speed=6 mm/s'"
   OR NOT row MATCHES "--set start\\.position_error\\.x=-?[0-9.e-]+ " OR NOT row MATCHES "--max-time 2\"?$")
  message(FATAL_ERROR "trial 2's rerun command lacks its seed, a quoted --set, the drawn value "
                      "or the time limit:\n${row}")
endif()
string(REGEX REPLACE ",\"?smp run .*$" "" cells "${row}")
string(REPLACE "," ";" cells "${cells}")
foreach(name result final_state sim_time_s)
  list(FIND columns ${name} i)
  list(GET cells ${i} csv_${name})
endforeach()

execute_process(COMMAND ${SMP} sweep rerun ${OUT}/sweep 2 RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
message("${out}${err}")
set(expected 1)
if(csv_result STREQUAL "success")
  set(expected 0)
endif()
if(NOT rc EQUAL expected OR NOT out MATCHES "trial 2 reproduced: ")
  message(FATAL_ERROR "smp sweep rerun exited ${rc} (the trial's result: ${csv_result}, exit "
                      "${expected} expected) or did not say it reproduced the trial")
endif()
set(dir ${OUT}/sweep/trials/002)
foreach(f trace.csv summary.json fig5a_velocity_commands.png)
  if(NOT EXISTS ${dir}/${f})
    message(FATAL_ERROR "the rerun wrote no ${f} into ${dir}")
  endif()
endforeach()
file(READ ${dir}/summary.json summary)
string(JSON result GET "${summary}" result)
string(JSON final_state GET "${summary}" final_state)
string(JSON sim_time GET "${summary}" sim_time_s)
string(JSON seed GET "${summary}" seed)
# EQUAL compares numbers as doubles: 17 digits in results.csv, the shortest text in the JSON.
if(NOT result STREQUAL csv_result OR NOT final_state STREQUAL csv_final_state
   OR NOT sim_time EQUAL csv_sim_time_s OR NOT seed EQUAL 42)
  message(FATAL_ERROR "the rerun of trial 2 ended ${result} in '${final_state}' after ${sim_time} s "
                      "(seed ${seed}); results.csv has ${csv_result} in '${csv_final_state}' "
                      "after ${csv_sim_time_s} s (seed 42)")
endif()
# The trace's own rerun line is the same command.
file(STRINGS ${dir}/trace.csv trace_rerun REGEX "^# rerun: ")
string(REGEX REPLACE "^# rerun: " "" trace_rerun "${trace_rerun}")
string(REGEX MATCH "smp run [^\"]*" csv_rerun "${row}")
if(NOT trace_rerun STREQUAL csv_rerun)
  message(FATAL_ERROR "the trace's rerun line differs from results.csv's:\n${trace_rerun}\n${csv_rerun}")
endif()

include(${CMAKE_CURRENT_LIST_DIR}/refused.cmake)
refused("trial 812 is not in ${OUT}/sweep/results.csv (trials 0-2)" sweep rerun ${OUT}/sweep 812)
refused("${OUT}/sweep/trials has no results.csv, not a sweep's output folder (it holds 002/)"
        sweep rerun ${OUT}/sweep/trials 0)
refused("no folder ${OUT}/nothing (sweep output folders there: ${OUT}/sweep)"
        sweep rerun ${OUT}/nothing 0)
refused("file is required" sweep)
# TRIAL is a plain whole number: an empty one is not trial 0, -1 is not 18446744073709551615.
execute_process(COMMAND ${SMP} sweep rerun ${OUT}/sweep "" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE out)  # (refused() would drop the empty argument)
if(NOT rc EQUAL 2 OR NOT out MATCHES "trial '' is not a whole number 0 or more")
  message(FATAL_ERROR "smp sweep rerun OUT '': exit ${rc}, expected 2:\n${out}")
endif()
refused("trial '-1' is not a whole number 0 or more" sweep rerun ${OUT}/sweep -1)
refused("trial '2x' is not a whole number 0 or more" sweep rerun ${OUT}/sweep 2x)
# A rerun cell edited to another seed, or another drawn value, is not the trial's command.
file(READ ${OUT}/sweep/results.csv csv)
string(REPLACE "--seed 42 " "--seed 777 " edited "${csv}")
file(MAKE_DIRECTORY ${OUT}/edited)
file(WRITE ${OUT}/edited/results.csv "${edited}")
refused("the rerun command is not the trial's: --seed 777, the row's seed is 42"
        sweep rerun ${OUT}/edited 2)
string(REPLACE "'approach_speed=6 mm/s'" "'approach_speed=7 mm/s'" edited "${csv}")
file(WRITE ${OUT}/edited/results.csv "${edited}")
refused("the rerun command is not the trial's: --set approach_speed=7 mm/s, the row drew"
        sweep rerun ${OUT}/edited 2)
