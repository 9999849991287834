# smp_ur_tests: the UR driver's frames, robot file and driver, and the controller emulator against
# UR's own client library, on loopback. Only where UR's client library is found.
find_package(GTest REQUIRED)
file(GLOB SMP_UR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(smp_ur_tests ${SMP_UR_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/../support/alloc_counter.cc)
target_include_directories(smp_ur_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(smp_ur_tests PRIVATE smp::ursweep smp::ur smp::ursim smp::sim smp::smp ur_client_library::urcl GTest::gtest
                      GTest::gtest_main)
target_compile_options(smp_ur_tests PRIVATE -Wall -Wextra)
target_compile_definitions(smp_ur_tests PRIVATE SMP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SMP_UR_SCRIPT_FILE="${SMP_UR_SCRIPT_FILE}")
# One test runs the emulated UR5e cell in real time on the controller's own ports (an address of
# its own): the emulator tests' lock, and alone (under a parallel test's load the 500 Hz cell
# misses cycles). The binary's tests take about 5 s together.
gtest_discover_tests(smp_ur_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 60 RESOURCE_LOCK ur_controller_ports RUN_SERIAL TRUE)
