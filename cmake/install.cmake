# Installs smp::smp, smp::report, smp::sim, smp::montecarlo, smp::identify and smp::render with an exported package so that find_package(smp) works for a consumer.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# A consumer compiles smp's headers, which need C++20 (std::span, defaulted operator==).
target_compile_features(smp PUBLIC cxx_std_20)

install(TARGETS smp smp_report smp_sim smp_montecarlo smp_identify smp_render EXPORT smpTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/smp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT smpTargets NAMESPACE smp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smp)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/smpConfig.cmake.in
  ${PROJECT_BINARY_DIR}/smpConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smp)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/smpConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/smpConfig.cmake ${PROJECT_BINARY_DIR}/smpConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smp)
