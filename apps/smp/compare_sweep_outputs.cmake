# Two sweep output folders hold the same sweep: results.csv and states.dot byte for byte, and
# summary.json byte for byte but for its wall-clock fields (jobs, wall_time_s,
# trials_per_minute), which a merge of shards sets from the shards' (docs/scale-out.md).
# cmake -DA=<folder> -DB=<folder> -P compare_sweep_outputs.cmake; fails naming the file.
cmake_minimum_required(VERSION 3.25)
foreach(name results.csv states.dot summary.json)
  foreach(side A B)
    if(NOT EXISTS ${${side}}/${name})
      message(FATAL_ERROR "${${side}} has no ${name}")
    endif()
    file(READ ${${side}}/${name} ${side}_text)
    if(name STREQUAL "summary.json")
      string(REGEX REPLACE "\n  \"(jobs|wall_time_s|trials_per_minute)\": [^\n]*" "\n  \"\\1\": <wall clock>,"
                           ${side}_text "${${side}_text}")
    endif()
  endforeach()
  if(NOT A_text STREQUAL B_text)
    message(FATAL_ERROR "${name} differs between ${A} and ${B}:\n${A_text}\n---\n${B_text}")
  endif()
  message(STATUS "${name}: the same in ${A} and ${B}")
endforeach()
