# The robot-side programs link no simulator module and include no simulator
# header (cmake/VmnavRobotLinks.cmake writes what they link), run with
#   cmake -DLINKS_FILE=<build>/test/layers/robot_links.cmake -P robot_links_check.cmake
# Fails listing every robot-side target that links vmnav_sim or vmnav_eval, and
# every robot-side source that includes vmnav/sim/, vmnav/eval/ or the apps'
# common/world_option.h (which loads worlds with vmnav::sim).
cmake_minimum_required(VERSION 3.16)
include(${LINKS_FILE})
set(bad)
foreach(t IN LISTS ROBOT_TARGETS)
  foreach(l IN LISTS LINKS_${t})
    if(l MATCHES "^vmnav_(sim|eval)$")
      list(APPEND bad "${t} links ${l}")
    endif()
  endforeach()
  list(APPEND ROBOT_SOURCES ${SOURCES_${t}})
endforeach()
list(REMOVE_DUPLICATES ROBOT_SOURCES)
foreach(s IN LISTS ROBOT_SOURCES)
  if(NOT EXISTS ${s})
    continue()
  endif()
  file(STRINGS ${s} incs REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<](vmnav/(sim|eval)/|common/world_option\\.h)")
  foreach(i IN LISTS incs)
    list(APPEND bad "${s} includes ${i}")
  endforeach()
endforeach()
if(bad)
  string(REPLACE ";" "\n  " text "${bad}")
  message(FATAL_ERROR "robot-side code depends on the simulator (it must build with VMNAV_BUILD_SIM=OFF):\n  ${text}")
endif()
list(LENGTH ROBOT_TARGETS n)
list(LENGTH ROBOT_SOURCES ns)
message(STATUS "${n} robot-side targets (${ROBOT_TARGETS}) and ${ns} sources: no simulator module")
