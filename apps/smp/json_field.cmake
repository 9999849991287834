# Prints one value of a JSON file (for the shell checks): cmake -DFILE=summary.json
# -DFIELD="trace;records" -P json_field.cmake. Booleans print as ON/OFF, null as nothing; a
# missing field or a file that is no JSON is an error (exit 1).
file(READ ${FILE} text)
string(JSON value ERROR_VARIABLE error GET "${text}" ${FIELD})
if(error)
  message(FATAL_ERROR "${FILE}: ${error}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E echo "${value}")
