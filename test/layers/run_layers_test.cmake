# Module order test, run with cmake -P (see CMakeLists.txt for the variables):
# cmake/VmnavLayers.cmake must fail on a copy of fake_tree/ (five back edges,
# each listed with its file, line and both modules), refuse every library link
# against the order (link_check.cmake) and pass on the source tree.
cmake_minimum_required(VERSION 3.16)
set(script ${VMNAV_SOURCE_DIR}/cmake/VmnavLayers.cmake)
set(work ${VMNAV_WORK_DIR})

# Runs the check on <root>; sets <rc_var> and <out_var> (stdout and stderr).
function(run_layers root rc_var out_var)
  execute_process(COMMAND ${CMAKE_COMMAND} -DVMNAV_LAYERS_ROOT=${root} -P ${script}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "$ cmake -DVMNAV_LAYERS_ROOT=${root} -P ${script}  -> ${rc}\n${out}${err}")
  set(${rc_var} ${rc} PARENT_SCOPE)
  set(${out_var} "${out}${err}" PARENT_SCOPE)
endfunction()

# 1. The fake tree: fails, naming every back edge and nothing else.
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work})
file(COPY ${CMAKE_CURRENT_LIST_DIR}/fake_tree/ DESTINATION ${work}/tree)
run_layers(${work}/tree rc out)
if(rc EQUAL 0)
  message(FATAL_ERROR "the check passed on a tree with back edges")
endif()
foreach(expected
    "include/vmnav/camera/a.h:3: module camera includes navigate (allowed: core, camera)"
    "src/teach/t.cpp:5: module teach includes navigate (allowed: core, camera, geometry, control, robot, tracking, memory, teach)"
    "src/core/c.cpp:2: module core includes tracking (allowed: core)"
    "src/control/x.cpp:2: module control includes robot (allowed: core, camera, geometry, control)"
    "include/vmnav/robot/r.h:4: module robot includes tracking (allowed: core, camera, geometry, control, robot)"
    "broken: 5 back edge(s)")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "missing from the check's output: '${expected}'")
  endif()
endforeach()
string(REGEX MATCHALL "\n  [^\n]*:[0-9]+: module [^\n]*" reported "${out}")
list(LENGTH reported nreported)
if(NOT nreported EQUAL 5)
  message(FATAL_ERROR "${nreported} back edges reported, not 5")
endif()
# Allowed includes (lower modules, own module, core's private header) and the
# commented-out include are not reported.
foreach(unexpected "a.h:2:" "a.h:4:" "a.h:5:" "t.cpp:1:" "t.cpp:3:" "t.cpp:4:" "c.cpp:1:" "x.cpp:1:" "x.cpp:3:"
                   "r.h:2:" "r.h:3:")
  string(FIND "${out}" "${unexpected}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "an allowed line was reported: '${unexpected}'")
  endif()
endforeach()

# 2. Library links (src/CMakeLists.txt checks each with vmnav_check_module_link):
# a module links only modules of earlier layers.
foreach(link "camera>navigate" "control>robot" "teach>navigate" "navigate>teach" "core>camera" "memory>memory"
             "navigate>sim" "sim>eval")
  string(REPLACE ">" ";" ft "${link}")
  list(GET ft 0 from)
  list(GET ft 1 to)
  execute_process(COMMAND ${CMAKE_COMMAND} -DVMNAV_SOURCE_DIR=${VMNAV_SOURCE_DIR} -DFROM=${from} -DTO=${to}
                          -P ${CMAKE_CURRENT_LIST_DIR}/link_check.cmake
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "the link vmnav_${from} -> vmnav_${to} was accepted")
  endif()
  string(FIND "${err}" "vmnav_${from} links vmnav_${to}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the refused link vmnav_${from} -> vmnav_${to} is not named:\n${err}")
  endif()
endforeach()
foreach(link "camera>core" "robot>control" "navigate>robot" "navigate>memory" "eval>sim" "eval>teach")
  string(REPLACE ">" ";" ft "${link}")
  list(GET ft 0 from)
  list(GET ft 1 to)
  execute_process(COMMAND ${CMAKE_COMMAND} -DVMNAV_SOURCE_DIR=${VMNAV_SOURCE_DIR} -DFROM=${from} -DTO=${to}
                          -P ${CMAKE_CURRENT_LIST_DIR}/link_check.cmake
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the link vmnav_${from} -> vmnav_${to} was refused:\n${err}")
  endif()
endforeach()

# 3. The real tree: passes.
run_layers(${VMNAV_SOURCE_DIR} rc out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the source tree breaks the module order:\n${out}")
endif()
message(STATUS "layers test passed")
