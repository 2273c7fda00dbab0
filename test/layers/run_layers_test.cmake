# Module order test, run with cmake -P (see CMakeLists.txt for the variables):
# cmake/VmnavLayers.cmake must fail on a copy of fake_tree/ (three back edges,
# each listed with its file, line and both modules) and pass on the source tree.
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
    "src/teach/t.cpp:5: module teach includes navigate (allowed: core, camera, geometry, control, tracking, memory, teach)"
    "src/core/c.cpp:2: module core includes tracking (allowed: core)"
    "broken: 3 back edge(s)")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "missing from the check's output: '${expected}'")
  endif()
endforeach()
string(REGEX MATCHALL "\n  [^\n]*:[0-9]+: module [^\n]*" reported "${out}")
list(LENGTH reported nreported)
if(NOT nreported EQUAL 3)
  message(FATAL_ERROR "${nreported} back edges reported, not 3")
endif()
# Allowed includes (lower modules, own module, core's private header) and the
# commented-out include are not reported.
foreach(unexpected "a.h:2:" "a.h:4:" "a.h:5:" "t.cpp:1:" "t.cpp:3:" "t.cpp:4:" "c.cpp:1:")
  string(FIND "${out}" "${unexpected}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "an allowed line was reported: '${unexpected}'")
  endif()
endforeach()

# 2. The real tree: passes.
run_layers(${VMNAV_SOURCE_DIR} rc out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the source tree breaks the module order:\n${out}")
endif()
message(STATUS "layers test passed")
