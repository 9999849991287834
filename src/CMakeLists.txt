# The core library, smp::smp (no simulator in it: a hardware user needs only Eigen and fmt).
# Sources mirror include/smp/ folder by folder; src/sim/ builds smp::sim on top of MuJoCo.
file(GLOB_RECURSE SMP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER SMP_SOURCES EXCLUDE REGEX "/src/sim/")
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
target_compile_options(smp PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
set_target_properties(smp PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME smp)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()
