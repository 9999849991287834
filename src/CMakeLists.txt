# The libraries (docs/architecture.md; cmake/check_layers.cmake checks their layering):
#   smp::smp         the real-time core: every module but those below (Eigen, fmt,
#                    yaml-cpp, nlohmann-json; no simulator, gnuplot or shell)
#   smp::report      report/: the figures through gnuplot, the live printing of a run's states
#   smp::sim         sim/: the MuJoCo cell (src/sim/CMakeLists.txt)
#   smp::render      render/: videos of runs, from their traces (MuJoCo's renderer, EGL, ffmpeg)
#   smp::ur          ur/: the UR e-series driver on UR's client library (where it is found)
#   smp::ursim       ursim/: the UR controller emulator on the cell (with smp::ur)
#   smp::ursweep     ursweep/: a sweep's trials over UR's protocols, on emulated controllers
#   smp::identify    identify/: the cell's servo and sensor fitted to a robot's identification run
#                    (`smp identify`), by replaying its commands through the cell
#   smp::montecarlo  montecarlo/: trials drawn from a sweep file and run in the cell, their
#                    statistics and reports, a sweep's shards and their merge (OpenSSL's
#                    libcrypto for the digests, private), and the tuner of skill parameters
#                    (pagmo2's CMA-ES, private)
# Sources mirror include/smp/ folder by folder.
set(SMP_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

file(GLOB_RECURSE SMP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER SMP_SOURCES EXCLUDE REGEX "/src/(sim|report|montecarlo|identify|render|ur|ursim|ursweep)/")
add_library(smp ${SMP_SOURCES})
add_library(smp::smp ALIAS smp)
target_include_directories(smp PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(yaml-cpp REQUIRED)
# yaml-cpp is public: smp/config/ (the skill and world file readers) exposes its nodes.
find_package(Threads REQUIRED)  # the trace's writer thread
# nlohmann-json is public: smp/trace/json.h (the reports' JSON) exposes its type.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(smp PUBLIC Eigen3::Eigen yaml-cpp Threads::Threads nlohmann_json::nlohmann_json
                      PRIVATE fmt::fmt)
set_source_files_properties(version.cc PROPERTIES COMPILE_DEFINITIONS SMP_VERSION="${PROJECT_VERSION}")
target_compile_options(smp PRIVATE ${SMP_WARNINGS})
set_target_properties(smp PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME smp)

# smp_library(NAME FOLDER DEPENDENCIES...): smp::NAME from src/FOLDER/*.cc.
function(smp_library name folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cc)
  add_library(smp_${name} ${sources})
  add_library(smp::${name} ALIAS smp_${name})
  target_link_libraries(smp_${name} ${ARGN})
  target_compile_options(smp_${name} PRIVATE ${SMP_WARNINGS})
  set_target_properties(smp_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
endfunction()

smp_library(report report PUBLIC smp::smp PRIVATE fmt::fmt)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()
smp_library(identify identify PUBLIC smp::sim smp::smp PRIVATE fmt::fmt Threads::Threads)
# smp::render: a run's video from its trace, by MuJoCo's renderer in a headless EGL context
# (Mesa), encoded by ffmpeg (a child process).
find_package(mujoco 2.2.2 REQUIRED CONFIG)
find_package(OpenGL REQUIRED COMPONENTS EGL)
smp_library(render render PUBLIC smp::sim smp::smp PRIVATE mujoco::mujoco OpenGL::EGL fmt::fmt)
find_package(Pagmo REQUIRED)  # libpagmo-dev: CMA-ES for `smp tune` (montecarlo/cmaes_search.cc)
# libssl-dev: the SHA-256 digests a sweep shard records in shard.json (montecarlo/file_digest.cc)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
smp_library(montecarlo montecarlo PUBLIC smp::sim smp::report smp::smp
            PRIVATE fmt::fmt Pagmo::pagmo OpenSSL::Crypto)
# pagmo's cmaes holds Eigen vectors that libpagmo allocates and our inline destructor frees: both
# must agree that malloc is aligned, as Debian's libpagmo was built (glibc, x86_64). Eigen assumes
# the opposite under -fsanitize=address, and ASan then reports the free as an overflow.
set_source_files_properties(montecarlo/cmaes_search.cc PROPERTIES COMPILE_DEFINITIONS
                            EIGEN_MALLOC_ALREADY_ALIGNED=1)
# smp::ur: a UR e-series arm behind RobotIo, on UR's client library (RTDE and the reverse
# interface). Only where the library is found (the top CMakeLists.txt says which).
if(SMP_WITH_UR AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ur)
  smp_library(ur ur PUBLIC smp::smp PRIVATE ur_client_library::urcl fmt::fmt)
  # The script the driver sends (headless mode): the library's own external_control.urscript.
  cmake_path(SET ur_script NORMALIZE
             "${ur_client_library_DIR}/../../../share/ur_client_library/resources/external_control.urscript")
  if(NOT EXISTS ${ur_script})
    message(FATAL_ERROR "UR client library without its external_control.urscript (${ur_script})")
  endif()
  target_compile_definitions(smp_ur PRIVATE SMP_UR_SCRIPT_FILE="${ur_script}")
  set(SMP_UR_SCRIPT_FILE ${ur_script} PARENT_SCOPE)
endif()
# smp::ursim: the UR controller emulator (`smp ursim`): UR's protocols from UR's documents, on the
# cell; never UR's client library (it is the driver's side of the wire, and the tests' peer).
# Its servers (RTDE, primary interface, dashboard: docs/ursim.md) and external_control.urscript.
if(SMP_WITH_UR AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ursim)
  smp_library(ursim ursim PUBLIC smp::sim smp::smp PRIVATE fmt::fmt Threads::Threads)
endif()
# smp::ursweep: a sweep's trials over UR's protocols in real time, each on an emulated controller
# of its world with the driver against it (`smp sweep FILE --ursim ROBOT`).
if(TARGET smp_ur AND TARGET smp_ursim)
  smp_library(ursweep ursweep PUBLIC smp::montecarlo smp::ur smp::ursim smp::smp PRIVATE fmt::fmt)
endif()
