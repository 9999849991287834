# `smp graph` draws a shipped skill's state machine: an SVG naming every state, the DOT text with
# a timeout as "after ...", and a bad --format is refused (exit 2) before anything is drawn.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
execute_process(COMMAND ${SMP} graph ${SKILL} --format svg --out ${OUT}/states.svg
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "smp graph exited ${rc}:\n${out}${err}")
endif()
file(READ ${OUT}/states.svg svg)
foreach(state find_edge lift_clear insert insert_wide enter seating mated no_edge over_force
              timed_out)
  if(NOT svg MATCHES ">${state}</text>")
    message(FATAL_ERROR "states.svg does not name the state '${state}'")
  endif()
endforeach()
execute_process(COMMAND ${SMP} graph ${SKILL} --format dot --out ${OUT}/states.dot
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ ${OUT}/states.dot dot)
if(NOT rc EQUAL 0 OR NOT dot MATCHES "\"insert\" -> \"insert_wide\" \\[label=\"after 10 s\"\\]")
  message(FATAL_ERROR "the DOT text lacks insert's timeout (exit ${rc}):\n${dot}")
endif()
execute_process(COMMAND ${SMP} graph ${SKILL} --format jpg --out ${OUT}/states.jpg
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR EXISTS ${OUT}/states.jpg)
  message(FATAL_ERROR "--format jpg: expected exit 2 and no file, got ${rc}:\n${out}${err}")
endif()
message("smp graph: svg, dot and the refusal as expected")
