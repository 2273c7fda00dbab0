# Install rules and the exported package: find_package(vmnav) gives vmnav::vmnav
# (what a robot links: every module up to navigate), one vmnav::<module> per
# module, vmnav::sim and vmnav::eval when built. Layout under the prefix:
#   include/vmnav/...            public headers
#   lib/libvmnav_<module>        one library per module
#   bin/vmnav-*                  apps (installed by apps/CMakeLists.txt)
#   share/vmnav/                 worlds, paths, cameras, textures
#   lib/cmake/vmnav/             vmnavConfig.cmake, version file, targets
include(CMakePackageConfigHelpers)
set(VMNAV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vmnav)
set(VMNAV_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/vmnav)
get_property(vmnav_install_targets GLOBAL PROPERTY VMNAV_MODULE_TARGETS)
list(APPEND vmnav_install_targets vmnav)
set(VMNAV_PACKAGE_MODULES)
foreach(t IN LISTS vmnav_install_targets)
  string(REGEX REPLACE "^vmnav_" "" m ${t})
  list(APPEND VMNAV_PACKAGE_MODULES ${m})
endforeach()
install(TARGETS ${vmnav_install_targets} EXPORT vmnavTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/vmnav DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/share/ DESTINATION ${VMNAV_INSTALL_DATA_DIR})
install(EXPORT vmnavTargets NAMESPACE vmnav:: DESTINATION ${VMNAV_CMAKE_DIR})

set(VMNAV_PACKAGE_HAS_SIM ${VMNAV_BUILD_SIM})
string(REPLACE ";" " " VMNAV_PACKAGE_COMPONENTS "${VMNAV_PACKAGE_MODULES}")
string(REPLACE ";" " " VMNAV_VISP_COMPONENTS "${VMNAV_VISP_COMPONENTS_LIST}")
string(REPLACE ";" " " VMNAV_OPENCV_COMPONENTS "${VMNAV_OPENCV_COMPONENTS_LIST}")
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vmnavConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/vmnavConfig.cmake INSTALL_DESTINATION ${VMNAV_CMAKE_DIR}
  PATH_VARS VMNAV_INSTALL_DATA_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vmnavConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vmnavConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/vmnavConfigVersion.cmake DESTINATION ${VMNAV_CMAKE_DIR})
