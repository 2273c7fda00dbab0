# vmnav::core = modules 1-6 (camera, geometry, control, tracking, memory, teach,
# navigate). vmnav::sim = modules 7-8 (sim, eval). Sources are picked up per
# module directory; a module's private headers are src/<module>/*_internal.h.
set(VMNAV_CORE_MODULES camera geometry control tracking memory teach navigate core)
set(VMNAV_SIM_MODULES sim eval)

set(core_sources)
foreach(m ${VMNAV_CORE_MODULES})
  file(GLOB m_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/*.cpp)
  list(APPEND core_sources ${m_src})
endforeach()

add_library(vmnav_core ${core_sources})
add_library(vmnav::core ALIAS vmnav_core)
set_target_properties(vmnav_core PROPERTIES EXPORT_NAME core OUTPUT_NAME vmnav_core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_compile_features(vmnav_core PUBLIC cxx_std_17)
target_compile_options(vmnav_core PRIVATE ${VMNAV_WARNINGS})
target_include_directories(vmnav_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(vmnav_core SYSTEM PUBLIC ${VISP_INCLUDE_DIRS})
# Boost (header-only Boost.Graph) is private: only src/memory/visual_memory.cpp
# uses it, behind VisualMemory's pimpl; no public header includes boost.
target_link_libraries(vmnav_core
  PUBLIC ${VISP_LIBRARIES} ${OpenCV_LIBS} Eigen3::Eigen
  PRIVATE Boost::boost ${VMNAV_YAML_TARGET} nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(vmnav_core PRIVATE
  VMNAV_BUILD_SHARE_DIR="${VMNAV_SOURCE_SHARE_DIR}"
  VMNAV_INSTALL_SHARE_SUBDIR="${CMAKE_INSTALL_DATADIR}/vmnav")

if(VMNAV_BUILD_SIM)
  set(sim_sources)
  foreach(m ${VMNAV_SIM_MODULES})
    file(GLOB m_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/*.cpp)
    list(APPEND sim_sources ${m_src})
  endforeach()
  add_library(vmnav_sim ${sim_sources})
  add_library(vmnav::sim ALIAS vmnav_sim)
  set_target_properties(vmnav_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME vmnav_sim
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  target_compile_options(vmnav_sim PRIVATE ${VMNAV_WARNINGS})
  target_include_directories(vmnav_sim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(vmnav_sim
    PUBLIC vmnav::core
    PRIVATE PkgConfig::ODE PkgConfig::OSMESA ${VMNAV_YAML_TARGET} nlohmann_json::nlohmann_json Threads::Threads)
  target_compile_definitions(vmnav_sim PRIVATE VMNAV_BUILD_SHARE_DIR="${VMNAV_SOURCE_SHARE_DIR}")
endif()
