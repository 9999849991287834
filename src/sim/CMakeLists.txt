# smp::sim: the simulated assembly cell on MuJoCo 2.2.2 (Debian's libmujoco-dev). A separate
# library so that the core smp::smp needs no simulator.
find_package(mujoco 2.2.2 REQUIRED CONFIG)

file(GLOB SMP_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(smp_sim ${SMP_SIM_SOURCES})
add_library(smp::sim ALIAS smp_sim)
target_link_libraries(smp_sim PUBLIC smp::smp PRIVATE mujoco::mujoco fmt::fmt)
target_compile_options(smp_sim PRIVATE ${SMP_WARNINGS})
set_target_properties(smp_sim PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME sim)
