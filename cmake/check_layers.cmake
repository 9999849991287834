# The layering of docs/architecture.md, checked (cmake -P; the ctest `layers_respected`).
# Every file under include/smp/<module>/ and src/<module>/ may include smp headers only from
# its own module and the modules below it listed here, and the real-time core may not reach
# the simulator, gnuplot or a shell. A violation names the file, the line and the rule.
#   SMP_SOURCE_DIR   required: the source tree
cmake_minimum_required(VERSION 3.25)
if(NOT SMP_SOURCE_DIR)
  message(FATAL_ERROR "check_layers.cmake: pass -DSMP_SOURCE_DIR=...")
endif()

# The core's modules, lowest first: each may include the modules before it in this list.
set(core_modules spatial diagnostics files robot config geometry primitives skill control trace)
set(below "")
foreach(module ${core_modules})
  set(allowed_${module} ${below})
  list(APPEND below ${module})
endforeach()
# Above the core: the figures, the simulated cell, the Monte Carlo trials that run in the cell
# and draw figures, and the identification that fits the cell to a robot's run.
set(allowed_report ${core_modules})
set(allowed_sim ${core_modules})
set(allowed_montecarlo ${core_modules} report sim)
set(allowed_identify ${core_modules} sim)
set(allowed_render ${core_modules} sim)
# The UR driver stands on the core alone; UR's controller emulator, on the cell (it is the
# controller's side of the wire: it never includes the driver, nor UR's client library).
set(allowed_ur ${core_modules})
set(allowed_ursim ${core_modules} sim)
# A sweep over UR's protocols stands on the trials, the driver and the emulator.
set(allowed_ursweep ${core_modules} report sim montecarlo ur ursim)
set(modules ${core_modules} report sim montecarlo identify render ur ursim ursweep)

# Headers outside the smp tree that only some modules may include (regex on the include line).
set(foreign_mujoco "#include <mujoco")
set(foreign_mujoco_modules sim render)
set(foreign_shell "popen|gnuplot\\.h")
set(foreign_shell_modules report montecarlo)
set(foreign_urcl "#include <ur_client_library")
set(foreign_urcl_modules ur)

set(violations "")
foreach(module ${modules})
  file(GLOB_RECURSE files LIST_DIRECTORIES false
       ${SMP_SOURCE_DIR}/include/smp/${module}/* ${SMP_SOURCE_DIR}/src/${module}/*)
  foreach(path ${files})
    file(STRINGS ${path} lines)
    file(RELATIVE_PATH shown ${SMP_SOURCE_DIR} ${path})
    set(n 0)
    foreach(line IN LISTS lines)
      math(EXPR n "${n} + 1")
      if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*[<\"]smp/([a-z_]+)/")
        set(used ${CMAKE_MATCH_1})
        if(NOT used STREQUAL module AND NOT used IN_LIST allowed_${module})
          string(APPEND violations
                 "${shown}:${n}: module '${module}' includes '${used}' (it may include: "
                 "${allowed_${module}})\n")
        endif()
      endif()
      foreach(foreign mujoco shell urcl)
        if(line MATCHES "${foreign_${foreign}}" AND NOT module IN_LIST foreign_${foreign}_modules)
          string(APPEND violations
                 "${shown}:${n}: '${CMAKE_MATCH_0}' belongs in ${foreign_${foreign}_modules} only\n")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()

# Every module folder is one of the above: a new folder must take its place in the layers.
file(GLOB entries LIST_DIRECTORIES true RELATIVE ${SMP_SOURCE_DIR}/include/smp
     ${SMP_SOURCE_DIR}/include/smp/*)
foreach(entry ${entries})
  if(IS_DIRECTORY ${SMP_SOURCE_DIR}/include/smp/${entry} AND NOT entry IN_LIST modules)
    string(APPEND violations "include/smp/${entry}: a module without a layer in check_layers.cmake\n")
  endif()
endforeach()

if(violations)
  message(FATAL_ERROR "layers: includes that climb a layer (docs/architecture.md):\n${violations}")
endif()
list(LENGTH modules count)
message(STATUS "layers: ${count} modules, every include within its layer")
