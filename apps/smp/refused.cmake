# refused(MESSAGE ARG...): `smp ARG...` exits 2 and its output holds MESSAGE (a plain string).
# Included by the check_*.cmake scripts that test refusals; needs SMP.
function(refused message)
  execute_process(COMMAND ${SMP} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out
                  TIMEOUT 60)
  string(FIND "${out}" "${message}" at)
  if(NOT rc EQUAL 2 OR at EQUAL -1)
    message(FATAL_ERROR "smp ${ARGN}: exit ${rc}, expected 2 with '${message}'; it printed:\n${out}")
  endif()
  message(STATUS "refused: smp ${ARGN}: ${message}")
endfunction()
