# smp_sim_tests: the simulated cell's tests (issue 4's acceptance tests among them), apart from
# smp_tests so that the core tests need no simulator. The allocation counter is the one the core
# tests use (tests/support/), linked in here as well. One test checks the cell's wrench against
# MuJoCo's own force/torque sensors, so MuJoCo and src/sim's internal header are visible here.
find_package(mujoco 2.2.2 REQUIRED CONFIG)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)  # SHA-256 of traces (libssl-dev)

# The Monte Carlo trials' tests (tests/montecarlo/) are here too: they run trials in the cell;
# and the videos' (tests/render/: headless OpenGL and ffmpeg, both from scripts/setup.sh).
file(GLOB SMP_SIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/../montecarlo/*_test.cc ${CMAKE_CURRENT_SOURCE_DIR}/../render/*_test.cc
     ${CMAKE_CURRENT_SOURCE_DIR}/../identify/*_test.cc)
add_executable(smp_sim_tests ${SMP_SIM_TEST_SOURCES}
               ${CMAKE_CURRENT_SOURCE_DIR}/../support/alloc_counter.cc
               ${CMAKE_CURRENT_SOURCE_DIR}/../support/fault_injector.cc
               ${CMAKE_CURRENT_SOURCE_DIR}/../render/video_support.cc)
target_include_directories(smp_sim_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..
                           ${PROJECT_SOURCE_DIR}/src/sim)
target_link_libraries(smp_sim_tests PRIVATE smp::montecarlo smp::identify smp::render smp::sim mujoco::mujoco OpenSSL::Crypto
                      GTest::gtest GTest::gtest_main)
target_compile_options(smp_sim_tests PRIVATE -Wall -Wextra)
gtest_discover_tests(smp_sim_tests DISCOVERY_TIMEOUT 60)
target_compile_definitions(smp_sim_tests PRIVATE SMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
