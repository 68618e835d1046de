# Exported CMake package: find_package(polarscan) gives polarscan::common, ::registration, ::filters, ...
include(CMakePackageConfigHelpers)
set(POLARSCAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/polarscan)
install(EXPORT polarscanTargets NAMESPACE polarscan:: DESTINATION ${POLARSCAN_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/polarscanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/polarscanConfig.cmake INSTALL_DESTINATION ${POLARSCAN_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/polarscanConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/polarscanConfig.cmake ${PROJECT_BINARY_DIR}/polarscanConfigVersion.cmake
  DESTINATION ${POLARSCAN_CMAKE_DIR})
