find_package(benchmark REQUIRED)
file(GLOB SMP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
add_executable(smp_bench ${SMP_BENCH_SOURCES})
target_link_libraries(smp_bench PRIVATE smp::smp benchmark::benchmark benchmark::benchmark_main)
target_link_libraries(smp_bench PRIVATE smp::sim)  # bench/sim_bench.cc: the simulated cell
target_link_libraries(smp_bench PRIVATE smp::montecarlo)  # bench/sweep_bench.cc: a sweep's trials
# bench/cycle_bench.cc: the recorded sensing of the supervisor's campaign (tests/sim/) and the
# allocation counter of the tests (it replaces operator new in this binary: it only counts).
target_sources(smp_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/alloc_counter.cc)
target_include_directories(smp_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(smp_bench PRIVATE SMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
