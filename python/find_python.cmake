# The Python the module `smp` is built for and its tests run in: one that imports numpy
# (scripts/setup.sh installs python3-numpy and python3-pytest for Debian's python3), and
# pybind11. When the first python3 on PATH lacks numpy (a pyenv or conda one), Debian's is taken
# instead; -DPython_EXECUTABLE=... chooses another. Sets SMP_PYTHON_FOUND and SMP_PYTEST_FOUND.
set(SMP_PYTHON_FOUND OFF)
set(SMP_PYTEST_FOUND OFF)

# smp_python_imports(PYTHON MODULES OUT): OUT is ON when PYTHON imports every one of MODULES.
function(smp_python_imports python modules out)
  execute_process(COMMAND ${python} -c "import ${modules}" RESULT_VARIABLE rc OUTPUT_QUIET
                  ERROR_QUIET)
  if(rc EQUAL 0)
    set(${out} ON PARENT_SCOPE)
  else()
    set(${out} OFF PARENT_SCOPE)
  endif()
endfunction()

if(NOT Python_EXECUTABLE)
  find_program(SMP_PYTHON_ON_PATH NAMES python3 NO_CACHE)
  if(SMP_PYTHON_ON_PATH)
    smp_python_imports(${SMP_PYTHON_ON_PATH} numpy on_path_has_numpy)
    if(NOT on_path_has_numpy AND EXISTS /usr/bin/python3)
      set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python of the module smp")
    endif()
  endif()
endif()
find_package(Python 3.8 QUIET COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 2.6 QUIET CONFIG)
  smp_python_imports(${Python_EXECUTABLE} numpy has_numpy)
  if(pybind11_FOUND AND has_numpy)
    set(SMP_PYTHON_FOUND ON)
  endif()
  smp_python_imports(${Python_EXECUTABLE} "numpy, pytest" SMP_PYTEST_FOUND)
endif()
