# Each apps/<name>/CMakeLists.txt defines one executable. Apps stay thin: parse
# options, wire library parts.
#
# vmnav_add_app(<target> SOURCES ... [SIM])
#   SIM: a simulator app (links vmnav::eval), not built without the simulator.
# vmnav_add_app(<target> SOURCES ... RECORDED_SOURCES ... SIM_SOURCES ... NO_SIM_SOURCES ...)
#   An app that runs in the simulator and on recorded robot runs: its
#   RECORDED_SOURCES are an object library <target>_recorded that links only
#   vmnav::vmnav (no simulator; the link check test/layers/robot_links.cmake
#   holds it to that); SOURCES and RECORDED_SOURCES are always built, with
#   SIM_SOURCES (linking vmnav::eval) when the simulator is built, else with
#   NO_SIM_SOURCES (apps/common/simulator_commands.h).
function(vmnav_add_app target)
  cmake_parse_arguments(A "SIM" "" "SOURCES;RECORDED_SOURCES;SIM_SOURCES;NO_SIM_SOURCES" ${ARGN})
  if(A_SIM AND NOT VMNAV_BUILD_SIM)
    return()
  endif()
  set(libs vmnav::vmnav CLI11::CLI11 spdlog::spdlog nlohmann_json::nlohmann_json)
  set(sources ${A_SOURCES})
  if(VMNAV_BUILD_SIM)
    list(APPEND sources ${A_SIM_SOURCES})
  else()
    list(APPEND sources ${A_NO_SIM_SOURCES})
  endif()
  add_executable(${target} ${sources})
  if(A_RECORDED_SOURCES)
    add_library(${target}_recorded OBJECT ${A_RECORDED_SOURCES})
    target_compile_options(${target}_recorded PRIVATE ${VMNAV_WARNINGS})
    target_link_libraries(${target}_recorded PUBLIC ${libs})
    target_include_directories(${target}_recorded PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
    target_link_libraries(${target} PRIVATE ${target}_recorded)
    set_property(GLOBAL APPEND PROPERTY VMNAV_ROBOT_TARGETS ${target}_recorded)
    # The sources built with and without the simulator, for the include check.
    foreach(s IN LISTS A_SOURCES A_RECORDED_SOURCES A_NO_SIM_SOURCES)
      set_property(GLOBAL APPEND PROPERTY VMNAV_ROBOT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/${s})
    endforeach()
  endif()
  target_compile_options(${target} PRIVATE ${VMNAV_WARNINGS})
  target_link_libraries(${target} PRIVATE ${libs})
  if(A_SIM OR (A_SIM_SOURCES AND VMNAV_BUILD_SIM))
    target_link_libraries(${target} PRIVATE vmnav::eval)
  endif()
  if(NOT A_SIM AND (NOT A_SIM_SOURCES OR NOT VMNAV_BUILD_SIM))
    set_property(GLOBAL APPEND PROPERTY VMNAV_ROBOT_TARGETS ${target})
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  # Function names in the call stack that a fatal signal prints (app_util.h).
  set_target_properties(${target} PROPERTIES ENABLE_EXPORTS ON)
  install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
file(GLOB app_dirs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f ${app_dirs})
  get_filename_component(d ${f} DIRECTORY)
  add_subdirectory(${d})
endforeach()
