# `smp draw` of every part kind writes a PNG of the part and its fixture: exit 0, and a drawing
# of some size (a blank 1400 x 640 PNG is under 10 kB; a drawing of a part, 40-90 kB). The
# D-sub from WORLD, the user's own part (an MJCF file) from MJCF_WORLD; each peg from a world file
# of its kind's defaults written here.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
set(worlds ${WORLD} ${MJCF_WORLD})
foreach(kind round_peg rect_peg)
  file(WRITE ${OUT}/${kind}.yaml
       "world: ${kind}\npart: {kind: ${kind}}\nstart: {position: [0, 0, 2 mm]}\n")
  list(APPEND worlds ${OUT}/${kind}.yaml)
endforeach()
foreach(world ${worlds})
  get_filename_component(name ${world} NAME_WE)
  execute_process(COMMAND ${SMP} draw ${world} --out ${OUT}/${name}.png
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "smp draw ${world} exited ${rc}:\n${out}${err}")
  endif()
  file(SIZE ${OUT}/${name}.png bytes)
  if(bytes LESS 20000)
    message(FATAL_ERROR "${name}.png is ${bytes} bytes: too small to hold the drawing")
  endif()
  message("${name}.png: ${bytes} bytes")
endforeach()
