# The Python module `smp` (docs/python.md), build/python/smp.*.so: used from the build tree with
# PYTHONPATH=build/python, installed into SMP_PYTHON_INSTALL_DIR under the install prefix.
pybind11_add_module(smp_python MODULE module.cc convert.cc interrupt.cc skill.cc describe.cc
                    trace.cc run.cc sweep.cc tune.cc)
set_target_properties(smp_python PROPERTIES OUTPUT_NAME smp
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(smp_python PRIVATE smp::smp smp::sim smp::montecarlo)
target_compile_options(smp_python PRIVATE -Wall -Wextra)
# The interpreter it is built for, said at import when another one lacks numpy (module.cc).
target_compile_definitions(smp_python PRIVATE SMP_PYTHON_EXECUTABLE="${Python_EXECUTABLE}"
                           SMP_PYTHON_VERSION="${Python_VERSION}")

# <prefix>/lib/python3.N/site-packages: where the Python of the build finds it for
# `cmake --install build --prefix "$HOME/.local"` (its user site) or a virtual environment's
# prefix; for Debian's /usr/local use -DSMP_PYTHON_INSTALL_DIR=lib/python3/dist-packages.
set(SMP_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the module smp, under the prefix")
install(TARGETS smp_python LIBRARY DESTINATION ${SMP_PYTHON_INSTALL_DIR})

# tests/python/ with pytest, one ctest test per file: the module against the CLI's own outputs.
if(SMP_BUILD_TESTS)
  if(NOT SMP_PYTEST_FOUND)
    message(WARNING "no pytest for ${Python_EXECUTABLE}: the Python module's tests are not run "
                    "(scripts/setup.sh installs python3-pytest)")
  else()
    file(GLOB SMP_PYTHON_TESTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/python/test_*.py)
    foreach(test_file IN LISTS SMP_PYTHON_TESTS)
      get_filename_component(name ${test_file} NAME_WE)
      add_test(NAME python_${name}
               COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      set_tests_properties(python_${name} PROPERTIES ENVIRONMENT
        "PYTHONPATH=${PROJECT_BINARY_DIR}/python;SMP_CLI=$<TARGET_FILE:smp_cli>;PYTHONDONTWRITEBYTECODE=1;SMP_BUILD_DIR=${PROJECT_BINARY_DIR};SMP_CMAKE=${CMAKE_COMMAND}")
    endforeach()
  endif()
endif()
