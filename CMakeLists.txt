cmake_minimum_required(VERSION 3.16)
project(vmnav VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Visual-memory navigation for wheeled robots")

option(BUILD_TESTING "Build the GoogleTest suites" ON)
option(VMNAV_BUILD_SIM "Build vmnav::sim and vmnav::eval (ODE physics, OSMesa rendering) and the simulator apps" ON)
option(VMNAV_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(VMNAV_BUILD_APPS "Build the applications in apps/" ON)
option(VMNAV_BUILD_ROS "Build the ROS 1 nodes in ros/ when ROS 1 is found (a status line tells when it is not)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
# Module order (core < camera < ... < sim < eval): an include against it fails
# the configure here, and the build through the vmnav_layers target below; a
# library link against it fails the configure in src/CMakeLists.txt.
include(VmnavLayers)
include(GNUInstallDirs)
include(VmnavDependencies)
include(VmnavHelpers)

# Directory holding worlds, paths, cameras and textures in the build tree.
set(VMNAV_SOURCE_SHARE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/share)

# The module order again at every build, so an include added after configuring
# fails the next build before the libraries compile: every module library
# depends on this target (src/CMakeLists.txt).
add_custom_target(vmnav_layers ALL
  COMMAND ${CMAKE_COMMAND} -DVMNAV_LAYERS_ROOT=${CMAKE_CURRENT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/VmnavLayers.cmake
  COMMENT "Checking the module order (cmake/VmnavLayers.cmake)"
  VERBATIM)

add_subdirectory(src)

# Every module of VMNAV_LAYERS is a library (sim and eval when the simulator is built).
foreach(m IN LISTS VMNAV_MODULES)
  if(NOT TARGET vmnav_${m} AND (VMNAV_BUILD_SIM OR NOT m MATCHES "^(sim|eval)$"))
    message(FATAL_ERROR "module ${m} of VMNAV_LAYERS has no library vmnav_${m} (src/CMakeLists.txt)")
  endif()
endforeach()
if(VMNAV_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(test)
endif()
if(VMNAV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The ROS 1 nodes (ros/CMakeLists.txt sets VMNAV_ROS_BUILT).
set(VMNAV_ROS_BUILT OFF)
if(VMNAV_BUILD_ROS)
  add_subdirectory(ros)
else()
  message(STATUS "vmnav: VMNAV_BUILD_ROS is OFF: the ROS 1 nodes in ros/ are not built")
endif()

include(VmnavInstall)

# The robot-side programs link no simulator module (test robot_links), checked
# once every target is defined.
if(BUILD_TESTING)
  include(VmnavRobotLinks)
endif()

# API documentation: `cmake --build build --target doc` (needs doxygen). Fails on
# any undocumented public item in include/vmnav/.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(VMNAV_DOC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/doc)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/docs/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(doc
    COMMAND ${CMAKE_COMMAND} -E make_directory ${VMNAV_DOC_OUTPUT_DIR}
    COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "API documentation -> ${VMNAV_DOC_OUTPUT_DIR}/html/index.html"
    VERBATIM)
  if(BUILD_TESTING)
    # Every public item documented: the doc target fails on any doxygen warning.
    add_test(NAME api_docs COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target doc)
    set_tests_properties(api_docs PROPERTIES LABELS docs TIMEOUT 600)
  endif()
endif()
