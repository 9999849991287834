# The command-line tool, build/bin/smp.
# smp_run_dconnector_9pin: the main job (seed 1) must seat the DE-9 and say so.
find_package(CLI11 REQUIRED)
add_executable(smp_cli main.cc describe.cc plot.cc replay.cc run.cc sweep.cc validate.cc)
find_package(Threads REQUIRED)
set_target_properties(smp_cli PROPERTIES OUTPUT_NAME smp)
target_link_libraries(smp_cli PRIVATE smp::smp smp::sim CLI11::CLI11 fmt::fmt Threads::Threads)
target_compile_options(smp_cli PRIVATE -Wall -Wextra)
install(TARGETS smp_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(SMP_BUILD_TESTS)
  # docs/primitives.md is what `smp describe --markdown` prints: the reference cannot go stale.
  add_test(NAME primitives_reference_up_to_date
           COMMAND ${CMAKE_COMMAND} -DSMP=$<TARGET_FILE:smp_cli>
                   -DREFERENCE=${PROJECT_SOURCE_DIR}/docs/primitives.md
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_reference.cmake)
endif()
if(SMP_BUILD_TESTS)
  add_test(NAME smp_run_dconnector_9pin
           COMMAND ${CMAKE_COMMAND} -DSMP=$<TARGET_FILE:smp_cli>
                   -DSKILL=${PROJECT_SOURCE_DIR}/skills/dconnector_9pin.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/run_dconnector_9pin -DEXPECT_SEATED=ON
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_run.cmake)
endif()
if(SMP_BUILD_TESTS)
  # `smp run --realtime` for 3 s of wall-clock time: the runner's counts on screen and in
  # summary.json, its warnings when SCHED_FIFO or locked memory are refused.
  add_test(NAME smp_run_realtime
           COMMAND ${CMAKE_COMMAND} -DSMP=$<TARGET_FILE:smp_cli>
                   -DSKILL=${PROJECT_SOURCE_DIR}/skills/dconnector_9pin.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/run_realtime
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_realtime.cmake)
endif()
if(SMP_BUILD_TESTS)
  add_test(NAME smp_sweep_same_results_for_any_jobs
           COMMAND ${CMAKE_COMMAND} -DSMP=$<TARGET_FILE:smp_cli>
                   -DSWEEP=${PROJECT_SOURCE_DIR}/tests/sweep_files/smoke.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/sweep_smoke
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sweep.cmake)
endif()
if(SMP_BUILD_TESTS)
  # SIGTERM, SIGINT and SIGKILL during a run: the trace reads back whole, seq without a gap.
  add_test(NAME smp_run_interrupted
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_interrupt.sh $<TARGET_FILE:smp_cli>
                   ${PROJECT_SOURCE_DIR}/skills/dconnector_9pin.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/run_interrupted)
endif()
if(SMP_BUILD_TESTS)
  add_test(NAME smp_replay_matches_its_run
           COMMAND ${CMAKE_COMMAND} -DSMP=$<TARGET_FILE:smp_cli>
                   -DSKILL=${PROJECT_SOURCE_DIR}/skills/dconnector_9pin.yaml
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/replay_dconnector_9pin
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_replay.cmake)
endif()
