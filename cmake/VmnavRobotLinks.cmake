# What the robot-side programs link (test robot_links, label "unit"): they must
# not link the simulator modules (vmnav_sim, vmnav_eval; docs/design.md §3.1),
# so that they build with VMNAV_BUILD_SIM=OFF. Included by the top-level
# CMakeLists.txt after every target is defined: writes, per robot-side target,
# the closure of its link libraries and its source files to
# ${CMAKE_BINARY_DIR}/test/layers/robot_links.cmake; the test
# (test/layers/robot_links_check.cmake) reads it, and the sources' includes,
# at test time.
#
# Robot-side targets: the apps' VMNAV_ROBOT_TARGETS (apps/CMakeLists.txt: the
# non-simulator apps and the recorded-run objects of vmnav-teach and
# vmnav-navigate), the ROS nodes that drive a robot and the bag library.

# The targets `target` links, directly or through its dependencies (aliases
# resolved, $<LINK_ONLY:...> unwrapped, other generator expressions dropped),
# in `out`.
function(vmnav_link_closure target out)
  set(seen)
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    if(NOT TARGET ${t})
      continue()
    endif()
    get_target_property(real ${t} ALIASED_TARGET)
    if(real)
      set(t ${real})
    endif()
    if(t IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(type ${t} TYPE)
    set(deps)
    if(NOT type STREQUAL "INTERFACE_LIBRARY" OR t STREQUAL target)
      get_target_property(direct ${t} LINK_LIBRARIES)
      if(direct)
        list(APPEND deps ${direct})
      endif()
    endif()
    get_target_property(iface ${t} INTERFACE_LINK_LIBRARIES)
    if(iface)
      list(APPEND deps ${iface})
    endif()
    foreach(d IN LISTS deps)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" d "${d}")
      if(NOT d MATCHES "\\$<")
        list(APPEND todo ${d})
      endif()
    endforeach()
  endwhile()
  list(REMOVE_ITEM seen ${target})
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

get_property(vmnav_robot_targets GLOBAL PROPERTY VMNAV_ROBOT_TARGETS)
get_property(vmnav_robot_sources GLOBAL PROPERTY VMNAV_ROBOT_SOURCES)
list(APPEND vmnav_robot_targets vmnav vmnav_navigate_node vmnav_teach_node vmnav_ros_bag)
set(content "# Written by cmake/VmnavRobotLinks.cmake: the robot-side targets.\n")
set(checked)
foreach(t IN LISTS vmnav_robot_targets)
  if(NOT TARGET ${t})
    continue()
  endif()
  list(APPEND checked ${t})
  vmnav_link_closure(${t} links)
  get_target_property(dir ${t} SOURCE_DIR)
  get_target_property(srcs ${t} SOURCES)
  if(NOT srcs)
    set(srcs)
  endif()
  set(abs)
  foreach(s IN LISTS srcs)
    if(s MATCHES "\\$<")
      continue()
    endif()
    if(NOT IS_ABSOLUTE ${s})
      set(s ${dir}/${s})
    endif()
    list(APPEND abs ${s})
  endforeach()
  string(APPEND content "set(\"LINKS_${t}\" \"${links}\")\nset(\"SOURCES_${t}\" \"${abs}\")\n")
endforeach()
string(APPEND content "set(ROBOT_TARGETS \"${checked}\")\nset(ROBOT_SOURCES \"${vmnav_robot_sources}\")\n")
file(WRITE ${CMAKE_BINARY_DIR}/test/layers/robot_links.cmake "${content}")
# The check's own check: a target that links vmnav_sim must fail it.
file(WRITE ${CMAKE_BINARY_DIR}/test/layers/robot_links_bad.cmake
     "set(ROBOT_TARGETS fake_robot_app)\nset(LINKS_fake_robot_app \"vmnav_core;vmnav_sim\")\n")

add_test(NAME robot_links
  COMMAND ${CMAKE_COMMAND} -DLINKS_FILE=${CMAKE_BINARY_DIR}/test/layers/robot_links.cmake
          -P ${PROJECT_SOURCE_DIR}/test/layers/robot_links_check.cmake)
add_test(NAME robot_links_refuses_sim
  COMMAND ${CMAKE_COMMAND} -DLINKS_FILE=${CMAKE_BINARY_DIR}/test/layers/robot_links_bad.cmake
          -P ${PROJECT_SOURCE_DIR}/test/layers/robot_links_check.cmake)
set_tests_properties(robot_links robot_links_refuses_sim PROPERTIES LABELS unit TIMEOUT 60)
set_tests_properties(robot_links_refuses_sim PROPERTIES WILL_FAIL TRUE)
