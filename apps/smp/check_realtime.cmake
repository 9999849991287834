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
set(number "-?[0-9.e+-]+")
if(NOT summary MATCHES "\"realtime\": {\"cycles\": ([0-9]+), \"overruns\": [0-9]+, \"missed_periods\": [0-9]+, \"max_cycle_time_s\": ${number}, \"max_lateness_s\": ${number},")
  message(FATAL_ERROR "summary.json lacks the realtime object:\n${summary}")
endif()
# 3 s at 1 kHz: thousands of cycles, fewer if a slow (sanitizer) build misses periods.
if(CMAKE_MATCH_1 LESS 100)
  message(FATAL_ERROR "${CMAKE_MATCH_1} cycles in 3 s at 1 kHz:\n${summary}")
endif()
if(NOT summary MATCHES "\"watchdog_fired\": false, \"watchdog_cycle\": null, \"realtime_scheduling\": (true|false), \"memory_locked\": (true|false)")
  message(FATAL_ERROR "summary.json's realtime object lacks its flags, or the watchdog fired:\n${summary}")
endif()
if(CMAKE_MATCH_1 STREQUAL "false" AND NOT err MATCHES "warning: SCHED_FIFO priority [0-9]+ refused")
  message(FATAL_ERROR "SCHED_FIFO was refused and smp run did not warn")
endif()
if(CMAKE_MATCH_2 STREQUAL "false" AND NOT err MATCHES "warning: memory")
  message(FATAL_ERROR "memory was not locked and smp run did not warn")
endif()
