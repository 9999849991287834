find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary for the unit tests. tests/support/ replaces the global operator new so that
# any test can assert that a block of code makes no heap allocation.
file(GLOB_RECURSE SMP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# The simulated cell's, the Monte Carlo trials' and the videos' tests are smp_sim_tests
# (sim/CMakeLists.txt).
list(FILTER SMP_TEST_SOURCES EXCLUDE REGEX "/tests/(sim|montecarlo|identify|render|ur|ursim)/")
add_executable(smp_tests ${SMP_TEST_SOURCES} support/alloc_counter.cc support/fault_injector.cc)
add_test(NAME layers_respected
         COMMAND ${CMAKE_COMMAND} -DSMP_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
# src/ too: the skill loader's passes (src/skill/passes.h) are tested one by one.
target_include_directories(smp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(smp_tests PRIVATE smp::smp smp::report GTest::gtest GTest::gtest_main fmt::fmt)
target_compile_options(smp_tests PRIVATE -Wall -Wextra)
target_compile_definitions(smp_tests PRIVATE SMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(smp_tests DISCOVERY_TIMEOUT 60)
# The tests that run threads (the trace's ring and writer thread, replay, the real-time runner and
# its watchdog, a thread moved to SCHED_FIFO, the live printer of the states), alone: the
# ThreadSanitizer stage of CI builds this instead of every test (.ci/run). Not built by default;
# ctest runs them in smp_tests.
set(SMP_THREAD_TEST_SOURCES trace/record_ring_test.cc trace/trace_recorder_test.cc
    trace/trace_recorder_memory_test.cc trace/replay_test.cc control/realtime_runner_test.cc
    control/fifo_thread_test.cc
    report/live_transitions_test.cc)
add_executable(smp_thread_tests EXCLUDE_FROM_ALL ${SMP_THREAD_TEST_SOURCES}
               support/alloc_counter.cc support/fault_injector.cc)
target_include_directories(smp_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(smp_thread_tests PRIVATE smp::smp smp::report GTest::gtest GTest::gtest_main
                      fmt::fmt)
target_compile_options(smp_thread_tests PRIVATE -Wall -Wextra)
target_compile_definitions(smp_thread_tests PRIVATE SMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_subdirectory(install)
if(TARGET smp::sim AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)  # smp_sim_tests: the simulated cell
endif()
if(SMP_WITH_UR AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ur/CMakeLists.txt)
  add_subdirectory(ur)  # smp_ur_tests: the UR driver, and the emulator against UR's own clients
endif()
if(SMP_WITH_UR AND TARGET smp::ursim AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ursim/CMakeLists.txt)
  add_subdirectory(ursim)  # smp_ursim_tests: the controller emulator, against UR's own clients
endif()
