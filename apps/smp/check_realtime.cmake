# `smp run --realtime` end to end for a few seconds of wall-clock time: it must finish or run
# out of time (exit 0 or 1), say what the real-time runner measured, and write it into
# summary.json's `realtime` object. SCHED_FIFO and locked memory may be refused (a container):
# then stderr must say so. No timing is asserted (the machine may be shared).
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${SMP} run ${SKILL} --out ${OUT} --no-figures --max-time 3 --seed 1
                        --realtime
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT (rc EQUAL 0 OR rc EQUAL 1))
  message(FATAL_ERROR "smp run --realtime exited ${rc}: bad input or a crash")
endif()
if(NOT out MATCHES "real time: [0-9]+ cycles, [0-9]+ overruns, [0-9]+ missed periods, longest cycle")
  message(FATAL_ERROR "smp run --realtime did not print the runner's counts")
endif()
# The states, printed off the cycle's thread: the start and the edge contact (at 0.585 s), before
# the counts.
if(NOT out MATCHES "start in 'find_edge' \\(sensor tared for [0-9.]+ s\\)\n +[0-9.]+ s  find_edge -> lift_clear on edge.contact\n.*real time:")
  message(FATAL_ERROR "smp run --realtime did not print the states before its counts")
endif()
file(READ ${OUT}/summary.json summary)
string(JSON realtime ERROR_VARIABLE missing GET "${summary}" realtime)
if(missing)
  message(FATAL_ERROR "summary.json lacks the realtime object (${missing}):\n${summary}")
endif()
foreach(field cycles overruns missed_periods max_cycle_time_s max_lateness_s watchdog_fired
              watchdog_cycle realtime_scheduling memory_locked warnings)
  string(JSON ${field} ERROR_VARIABLE missing GET "${realtime}" ${field})
  if(missing)
    message(FATAL_ERROR "summary.json's realtime object lacks ${field}:\n${realtime}")
  endif()
endforeach()
# 3 s at 1 kHz: thousands of cycles, fewer if a slow (sanitizer) build misses periods.
if(cycles LESS 100)
  message(FATAL_ERROR "${cycles} cycles in 3 s at 1 kHz:\n${summary}")
endif()
if(NOT max_cycle_time_s GREATER 0 OR overruns LESS 0 OR missed_periods LESS 0)
  message(FATAL_ERROR "summary.json's realtime counts or times are not numbers:\n${realtime}")
endif()
string(JSON watchdog_cycle_type TYPE "${realtime}" watchdog_cycle)
if(watchdog_fired OR NOT watchdog_cycle_type STREQUAL "NULL")
  message(FATAL_ERROR "the watchdog fired:\n${realtime}")
endif()
if(NOT realtime_scheduling AND NOT err MATCHES "warning: SCHED_FIFO priority [0-9]+ refused")
  message(FATAL_ERROR "SCHED_FIFO was refused and smp run did not warn")
endif()
if(NOT memory_locked AND NOT err MATCHES "warning: memory")
  message(FATAL_ERROR "memory was not locked and smp run did not warn")
endif()
