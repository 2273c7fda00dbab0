# Install rules and the exported package: find_package(vmnav) gives vmnav::core
# (and vmnav::sim when built).
include(CMakePackageConfigHelpers)
set(VMNAV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vmnav)
set(vmnav_install_targets vmnav_core)
if(VMNAV_BUILD_SIM)
  list(APPEND vmnav_install_targets vmnav_sim)
endif()
install(TARGETS ${vmnav_install_targets} EXPORT vmnavTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/vmnav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/share/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vmnav)
install(EXPORT vmnavTargets NAMESPACE vmnav:: DESTINATION ${VMNAV_CMAKE_DIR})
set(VMNAV_PACKAGE_HAS_SIM ${VMNAV_BUILD_SIM})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vmnavConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/vmnavConfig.cmake INSTALL_DESTINATION ${VMNAV_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vmnavConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vmnavConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/vmnavConfigVersion.cmake DESTINATION ${VMNAV_CMAKE_DIR})
