cmake_minimum_required(VERSION 3.16)
project(vmnav VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Visual-memory navigation for wheeled robots")

option(BUILD_TESTING "Build the GoogleTest suites" ON)
option(VMNAV_BUILD_SIM "Build vmnav::sim (ODE physics, OSMesa rendering) and the simulator apps" ON)
option(VMNAV_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(VMNAV_BUILD_APPS "Build the applications in apps/" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(VmnavDependencies)
include(VmnavHelpers)

# Directory holding worlds, paths, cameras and textures in the build tree.
set(VMNAV_SOURCE_SHARE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/share)

add_subdirectory(src)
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

include(VmnavInstall)
