# A project that uses an installed smp the way a user would.
cmake_minimum_required(VERSION 3.25)
project(smp_consumer LANGUAGES CXX)

find_package(smp REQUIRED)
message(STATUS "smp ${smp_VERSION} from ${smp_DIR}")

# No C++ standard set here: smp::smp must bring C++20 with it. Each exported library is used.
add_executable(smp_consumer main.cc)
target_link_libraries(smp_consumer PRIVATE smp::smp smp::report smp::sim smp::montecarlo)
