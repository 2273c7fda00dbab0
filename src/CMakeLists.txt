# One static library per module (docs/design.md §3.1): vmnav_<module>, alias
# vmnav::<module>, its sources every src/<module>/*.cpp (private headers
# src/<module>/*_internal.h). Each links the modules below it that it uses,
# PUBLIC when its public headers include them, PRIVATE when only its sources do;
# vmnav_add_module() refuses a link to a module that is not below
# (VMNAV_LAYERS, cmake/VmnavLayers.cmake). Third-party libraries a module's
# public headers do not show (Boost, yaml-cpp, nlohmann_json, ODE, OSMesa,
# Threads) are PRIVATE.
#
# vmnav::vmnav links every module a robot uses (core ... navigate); the simulator
# modules are vmnav::sim and vmnav::eval.

# vmnav_add_module(<module> [PUBLIC <dep>...] [PRIVATE <dep>...])
# A <dep> that names a module (core, camera, ...) links vmnav_<dep>; anything
# else is passed to target_link_libraries as it is.
function(vmnav_add_module m)
  cmake_parse_arguments(M "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/*.cpp)
  add_library(vmnav_${m} ${sources})
  add_library(vmnav::${m} ALIAS vmnav_${m})
  set_target_properties(vmnav_${m} PROPERTIES EXPORT_NAME ${m} OUTPUT_NAME vmnav_${m}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  target_compile_features(vmnav_${m} PUBLIC cxx_std_17)
  target_compile_options(vmnav_${m} PRIVATE ${VMNAV_WARNINGS})
  target_include_directories(vmnav_${m}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(scope PUBLIC PRIVATE)
    set(libs)
    foreach(d IN LISTS M_${scope})
      if(DEFINED VMNAV_LAYER_OF_${d})
        vmnav_check_module_link(${m} ${d})
        list(APPEND libs vmnav_${d})
      else()
        list(APPEND libs ${d})
      endif()
    endforeach()
    target_link_libraries(vmnav_${m} ${scope} ${libs})
  endforeach()
  # The include check runs before any module compiles (top-level CMakeLists.txt).
  if(TARGET vmnav_layers)
    add_dependencies(vmnav_${m} vmnav_layers)
  endif()
  set_property(GLOBAL APPEND PROPERTY VMNAV_MODULE_TARGETS vmnav_${m})
endfunction()

# The base: errors, data and output directories, YAML reader, planar poses,
# velocity command, ViSP <-> Eigen, options validation, the task pool.
vmnav_add_module(core
  PUBLIC Eigen3::Eigen ${VISP_LIBRARIES}
  PRIVATE ${VMNAV_YAML_TARGET} Threads::Threads)
target_include_directories(vmnav_core SYSTEM PUBLIC ${VISP_INCLUDE_DIRS})
target_compile_definitions(vmnav_core PRIVATE
  VMNAV_BUILD_SHARE_DIR="${VMNAV_SOURCE_SHARE_DIR}"
  VMNAV_INSTALL_SHARE_SUBDIR="${CMAKE_INSTALL_DATADIR}/vmnav")

vmnav_add_module(camera
  PUBLIC ${VISP_LIBRARIES} ${OpenCV_LIBS} Eigen3::Eigen
  PRIVATE core ${VMNAV_YAML_TARGET})
vmnav_add_module(geometry
  PUBLIC ${VISP_LIBRARIES} Eigen3::Eigen
  PRIVATE core)
vmnav_add_module(control
  PUBLIC core geometry)
vmnav_add_module(robot
  PUBLIC core ${OpenCV_LIBS}
  PRIVATE ${VMNAV_YAML_TARGET})
vmnav_add_module(tracking
  PUBLIC camera geometry ${OpenCV_LIBS} Eigen3::Eigen
  PRIVATE core)
# Boost (header-only Boost.Graph) is private: only src/memory/visual_memory*.cpp
# uses it, behind VisualMemory's pimpl; no public header includes boost.
vmnav_add_module(memory
  PUBLIC camera geometry tracking ${OpenCV_LIBS} Eigen3::Eigen
  PRIVATE core Boost::boost ${VMNAV_YAML_TARGET} Threads::Threads)
vmnav_add_module(teach
  PUBLIC core camera geometry robot tracking memory ${OpenCV_LIBS})
vmnav_add_module(navigate
  PUBLIC core camera geometry control robot tracking memory ${OpenCV_LIBS}
  PRIVATE nlohmann_json::nlohmann_json)

# What a robot links.
add_library(vmnav INTERFACE)
add_library(vmnav::vmnav ALIAS vmnav)
set_target_properties(vmnav PROPERTIES EXPORT_NAME vmnav)
target_link_libraries(vmnav INTERFACE
  vmnav_core vmnav_camera vmnav_geometry vmnav_control vmnav_robot vmnav_tracking vmnav_memory
  vmnav_teach vmnav_navigate)

if(VMNAV_BUILD_SIM)
  vmnav_add_module(sim
    PUBLIC core camera robot ${VISP_LIBRARIES} ${OpenCV_LIBS} Eigen3::Eigen
    PRIVATE PkgConfig::ODE PkgConfig::OSMESA ${VMNAV_YAML_TARGET} nlohmann_json::nlohmann_json Threads::Threads)
  vmnav_add_module(eval
    PUBLIC camera geometry memory teach navigate sim ${VISP_LIBRARIES} ${OpenCV_LIBS}
    PRIVATE core ${VMNAV_YAML_TARGET} nlohmann_json::nlohmann_json Threads::Threads)
endif()
