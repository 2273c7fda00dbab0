# Package test, run with cmake -P (see CMakeLists.txt for the variables):
# install the build tree, build examples/ against the installed package, run them.
cmake_minimum_required(VERSION 3.16)
set(prefix ${VMNAV_BINARY_DIR}/package_prefix)
set(work ${VMNAV_WORK_DIR})

function(run_checked)
  cmake_parse_arguments(R "" "RESULT;OUTPUT;WORKING_DIRECTORY" "COMMAND" ${ARGN})
  if(NOT R_WORKING_DIRECTORY)
    set(R_WORKING_DIRECTORY ${work})
  endif()
  execute_process(COMMAND ${R_COMMAND} WORKING_DIRECTORY ${R_WORKING_DIRECTORY}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REPLACE ";" " " cmd "${R_COMMAND}")
  message(STATUS "$ ${cmd}  -> ${rc}")
  if(R_RESULT)
    set(${R_RESULT} ${rc} PARENT_SCOPE)
  elseif(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  if(R_OUTPUT)
    set(${R_OUTPUT} "${out}" PARENT_SCOPE)
  endif()
  if(err)
    message(STATUS "stderr: ${err}")
  endif()
endfunction()

file(REMOVE_RECURSE ${prefix} ${work})
file(MAKE_DIRECTORY ${work})

# 1. Install.
run_checked(COMMAND ${CMAKE_COMMAND} --install ${VMNAV_BINARY_DIR} --prefix ${prefix})
set(apps vmnav-teach vmnav-navigate vmnav-memory)
if(VMNAV_HAS_SIM)
  list(APPEND apps vmnav-sim-view)
endif()
foreach(f include/vmnav/navigate/navigator.h lib/cmake/vmnav/vmnavConfig.cmake
          lib/cmake/vmnav/vmnavConfigVersion.cmake share/vmnav/worlds/default.yaml
          share/vmnav/paths/default.yaml share/vmnav/cameras/perspective.yaml share/vmnav/textures)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${prefix}/${f}")
  endif()
endforeach()
foreach(a ${apps})
  if(NOT EXISTS ${prefix}/bin/${a})
    message(FATAL_ERROR "not installed: ${prefix}/bin/${a}")
  endif()
  run_checked(COMMAND ${prefix}/bin/${a} --help)
endforeach()

# 2. Installed apps find their data from the prefix (no VMNAV_DATA_DIR, another cwd).
if(VMNAV_HAS_SIM)
  run_checked(COMMAND ${CMAKE_COMMAND} -E env --unset=VMNAV_DATA_DIR
                      ${prefix}/bin/vmnav-sim-view --out ${work}/view.png)
  if(NOT EXISTS ${work}/view.png)
    message(FATAL_ERROR "vmnav-sim-view wrote no image")
  endif()
endif()

# 3. A memory taught from a recorded sequence with the installed vmnav-teach.
file(GLOB frames ${VMNAV_CUBE_DIR}/image.*.pgm)
list(SORT frames)
list(LENGTH frames n)
if(n LESS 10)
  message(FATAL_ERROR "too few frames in ${VMNAV_CUBE_DIR}")
endif()
file(MAKE_DIRECTORY ${work}/cube)
file(COPY ${frames} DESTINATION ${work}/cube)
run_checked(COMMAND ${CMAKE_COMMAND} -E env --unset=VMNAV_DATA_DIR ${prefix}/bin/vmnav-teach
                    --images ${work}/cube --camera ${VMNAV_CUBE_CAMERA} --out ${work}/memory)
run_checked(COMMAND ${prefix}/bin/vmnav-memory info ${work}/memory OUTPUT info)
message(STATUS "${info}")

# 4. Build the examples (and the sim consumer) against the installed package.
set(projects replay_sequence=${VMNAV_SOURCE_DIR}/examples/replay_sequence
             robot_loop=${VMNAV_SOURCE_DIR}/examples/robot_loop)
if(VMNAV_HAS_SIM)
  list(APPEND projects sim_consumer=${VMNAV_SOURCE_DIR}/test/package/sim_consumer)
endif()
foreach(p ${projects})
  string(REPLACE "=" ";" p ${p})
  list(GET p 0 name)
  list(GET p 1 dir)
  run_checked(COMMAND ${CMAKE_COMMAND} -S ${dir} -B ${work}/build-${name} -G ${VMNAV_GENERATOR}
                      -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
  run_checked(COMMAND ${CMAKE_COMMAND} --build ${work}/build-${name})
endforeach()
if(VMNAV_HAS_SIM)
  run_checked(COMMAND ${work}/build-sim_consumer/sim_consumer)
endif()

# Every "cmd"/command line must hold finite numbers.
function(check_finite text what)
  if(text MATCHES "[Nn][Aa][Nn]|[Ii][Nn][Ff]")
    message(FATAL_ERROR "${what} printed a non-finite command:\n${text}")
  endif()
endfunction()

# 5. replay_sequence on the taught frames: exit 0 or 1, finite commands.
run_checked(COMMAND ${work}/build-replay_sequence/replay_sequence ${work}/memory ${work}/cube
            RESULT rc OUTPUT out)
message(STATUS "replay_sequence output:\n${out}")
if(NOT (rc EQUAL 0 OR rc EQUAL 1))
  message(FATAL_ERROR "replay_sequence exited with ${rc}")
endif()
string(REGEX MATCHALL "\n?[0-9]+ [^\n]*" lines "${out}")
list(LENGTH lines nlines)
if(nlines LESS 1)
  message(FATAL_ERROR "replay_sequence printed no command")
endif()
check_finite("${out}" replay_sequence)

# 6. robot_loop on a video made from the same frames: ends with a zero command.
run_checked(COMMAND ${VMNAV_MAKE_VIDEO} ${work}/cube ${work}/cube.avi)
run_checked(COMMAND ${work}/build-robot_loop/robot_loop ${work}/cube.avi ${work}/memory RESULT rc OUTPUT out)
message(STATUS "robot_loop output:\n${out}")
if(NOT (rc EQUAL 0 OR rc EQUAL 1))
  message(FATAL_ERROR "robot_loop exited with ${rc}")
endif()
check_finite("${out}" robot_loop)
string(REGEX MATCHALL "cmd [^\n]*" cmds "${out}")
list(LENGTH cmds ncmds)
if(ncmds LESS 2)
  message(FATAL_ERROR "robot_loop sent fewer than 2 commands")
endif()
list(GET cmds -1 last)
if(NOT last STREQUAL "cmd 0 0")
  message(FATAL_ERROR "robot_loop's last command is '${last}', not a stop")
endif()
message(STATUS "package test passed: ${ncmds} robot_loop commands, ${nlines} replay lines")
