# Module order check: fails on any include, or any library link, that goes
# against the module order.
#
# VMNAV_LAYERS is the order, lowest first. Each element is one layer; sibling
# modules share a layer, separated by commas ("teach,navigate": neither may
# include the other). A module may include its own headers and those of the
# modules of earlier layers, nothing else. Each module is one library,
# vmnav::<module> (src/CMakeLists.txt); vmnav::vmnav links the layers up to
# teach,navigate (what a robot links); sim and eval are the simulator's.
set(VMNAV_LAYERS
  core              # the base: error, data and output dirs, YAML reader, planar
                    # pose, velocity command, ViSP <-> Eigen, options, task pool
  camera
  geometry
  control
  robot             # the robot interface: Drive, Odometry, ImageSource, ImageSequence
  tracking
  memory
  teach,navigate    # siblings
  sim
  eval)
#
# What is checked: every file under include/vmnav/<m>/ and src/<m>/ (for every
# module m) of the root. Its lines
#   #include "vmnav/<n>/..."          (a public header of module n)
#   #include "<n>/..._internal.h"     (a private header of module n, src/<n>/)
# are edges m -> n (the <...> forms are read too). An edge to a module of a later
# layer, or to a sibling, is a back edge; the check lists every back edge as
#   <file>:<line>: module <m> includes <n> (allowed: <modules m may include>)
# (file relative to the root) and fails with message(FATAL_ERROR). A module
# directory or an included module that is not in VMNAV_LAYERS fails too, so the
# list stays the complete set of modules. Apps, tests, benches and examples are
# not checked: they may include anything.
#
# Use:
#   include(VmnavLayers)        at configure time: checks ${PROJECT_SOURCE_DIR}
#                               (or ${VMNAV_LAYERS_ROOT} if set)
#   cmake [-DVMNAV_LAYERS_ROOT=<dir>] -P cmake/VmnavLayers.cmake
#                               by hand or at build time (target vmnav_layers);
#                               the root defaults to the tree holding this script
#   vmnav_check_module_link(<m> <n>)
#                               fails the configure unless module <m> may link
#                               module <n> (src/CMakeLists.txt, for every link)
if(CMAKE_SCRIPT_MODE_FILE)
  cmake_minimum_required(VERSION 3.16)  # -P only: included, keep the project's policies
endif()

# VMNAV_MODULES (every module, in order), VMNAV_LAYER_OF_<m> (its layer index)
# and VMNAV_ALLOWED_<m> (what it may include: the modules of earlier layers,
# then itself), in the scope that includes this file.
set(VMNAV_MODULES)
set(_vmnav_level 0)
foreach(_vmnav_layer IN LISTS VMNAV_LAYERS)
  string(REPLACE "," ";" _vmnav_siblings "${_vmnav_layer}")
  foreach(_vmnav_m IN LISTS _vmnav_siblings)
    set(VMNAV_LAYER_OF_${_vmnav_m} ${_vmnav_level})
    list(APPEND VMNAV_MODULES ${_vmnav_m})
  endforeach()
  math(EXPR _vmnav_level "${_vmnav_level} + 1")
endforeach()
foreach(_vmnav_m IN LISTS VMNAV_MODULES)
  set(VMNAV_ALLOWED_${_vmnav_m})
  foreach(_vmnav_n IN LISTS VMNAV_MODULES)
    if(VMNAV_LAYER_OF_${_vmnav_n} LESS VMNAV_LAYER_OF_${_vmnav_m} OR _vmnav_n STREQUAL _vmnav_m)
      list(APPEND VMNAV_ALLOWED_${_vmnav_m} ${_vmnav_n})
    endif()
  endforeach()
endforeach()
unset(_vmnav_level)
unset(_vmnav_layer)
unset(_vmnav_siblings)
unset(_vmnav_m)
unset(_vmnav_n)

# Fails unless the library of module <m> may link that of module <n>: <n> is in
# an earlier layer.
function(vmnav_check_module_link m n)
  foreach(x ${m} ${n})
    if(NOT DEFINED VMNAV_LAYER_OF_${x})
      message(FATAL_ERROR "vmnav module order: ${x} is not a module of VMNAV_LAYERS (cmake/VmnavLayers.cmake)")
    endif()
  endforeach()
  if(NOT VMNAV_LAYER_OF_${n} LESS VMNAV_LAYER_OF_${m})
    list(REMOVE_ITEM VMNAV_ALLOWED_${m} ${m})
    string(REPLACE ";" ", " allowed "${VMNAV_ALLOWED_${m}}")
    message(FATAL_ERROR "vmnav module order broken: vmnav_${m} links vmnav_${n}; "
      "module ${m} may link only modules of earlier layers (${allowed}). "
      "The order is VMNAV_LAYERS in cmake/VmnavLayers.cmake.")
  endif()
endfunction()

# Checks the tree at <root>; FATAL_ERROR listing every back edge.
function(vmnav_check_layers root)
  get_filename_component(root "${root}" ABSOLUTE)
  if(NOT IS_DIRECTORY "${root}/include/vmnav" OR NOT IS_DIRECTORY "${root}/src")
    message(FATAL_ERROR "VmnavLayers: ${root} has no include/vmnav/ or src/")
  endif()

  set(modules ${VMNAV_MODULES})
  foreach(m IN LISTS modules)
    set(level_of_${m} ${VMNAV_LAYER_OF_${m}})
    set(allowed_${m} ${VMNAV_ALLOWED_${m}})
  endforeach()

  set(errors)
  set(nback 0)
  set(nunknown 0)
  set(nfiles 0)
  set(nedges 0)

  # Module directories not in the list.
  file(GLOB dirs LIST_DIRECTORIES true RELATIVE "${root}" "${root}/include/vmnav/*" "${root}/src/*")
  foreach(d IN LISTS dirs)
    get_filename_component(m "${d}" NAME)
    if(IS_DIRECTORY "${root}/${d}" AND NOT DEFINED level_of_${m})
      list(APPEND errors "  ${d}/: module ${m} is not in VMNAV_LAYERS (cmake/VmnavLayers.cmake)")
      math(EXPR nunknown "${nunknown} + 1")
    endif()
  endforeach()

  set(include_re "^[ \t]*#[ \t]*include[ \t]*[\"<]([^\">]+)[\">]")
  foreach(m IN LISTS modules)
    file(GLOB_RECURSE files RELATIVE "${root}" "${root}/include/vmnav/${m}/*" "${root}/src/${m}/*")
    list(SORT files)
    string(REPLACE ";" ", " allowed "${allowed_${m}}")
    foreach(f IN LISTS files)
      math(EXPR nfiles "${nfiles} + 1")
      file(READ "${root}/${f}" text)
      # One list element per line: first take out what CMake lists treat
      # specially (";" separates, "\" escapes, "[...]" protects).
      string(REPLACE "\\" "/" text "${text}")
      string(REPLACE ";" ":" text "${text}")
      string(REPLACE "[" "(" text "${text}")
      string(REPLACE "]" ")" text "${text}")
      string(REPLACE "\n" ";" lines "${text}")
      set(lineno 0)
      foreach(line IN LISTS lines)
        math(EXPR lineno "${lineno} + 1")
        if(NOT line MATCHES "${include_re}")
          continue()
        endif()
        set(path "${CMAKE_MATCH_1}")
        if(path MATCHES "^vmnav/([^/]+)/")
          set(n "${CMAKE_MATCH_1}")
        elseif(path MATCHES "^([^/]+)/.*_internal\\.h$")
          set(n "${CMAKE_MATCH_1}")
        else()
          continue()
        endif()
        math(EXPR nedges "${nedges} + 1")
        if(NOT DEFINED level_of_${n})
          list(APPEND errors "  ${f}:${lineno}: module ${m} includes ${n}, which is not in VMNAV_LAYERS (cmake/VmnavLayers.cmake)")
          math(EXPR nunknown "${nunknown} + 1")
        elseif(NOT n IN_LIST allowed_${m})
          list(APPEND errors "  ${f}:${lineno}: module ${m} includes ${n} (allowed: ${allowed})")
          math(EXPR nback "${nback} + 1")
        endif()
      endforeach()
    endforeach()
  endforeach()

  string(REPLACE ";" " < " order "${VMNAV_LAYERS}")
  if(errors)
    set(what "${nback} back edge(s)")
    if(nunknown GREATER 0)
      string(APPEND what ", ${nunknown} unknown module(s)")
    endif()
    string(REPLACE ";" "\n" errors "${errors}")
    # Indented lines are printed as they are (CMake reflows the others).
    message(FATAL_ERROR
      "vmnav module order broken: ${what} in\n"
      "  ${root}/\n"
      "${errors}\n"
      "Order, lowest first (a module includes only its own and earlier modules' headers):\n"
      "  ${order}\n"
      "The order is VMNAV_LAYERS in cmake/VmnavLayers.cmake.")
  endif()
  message(STATUS "vmnav module order: ${nfiles} files, ${nedges} module includes, no back edge (${order})")
endfunction()

if(DEFINED VMNAV_LAYERS_ROOT)
  vmnav_check_layers("${VMNAV_LAYERS_ROOT}")
elseif(CMAKE_SCRIPT_MODE_FILE)
  get_filename_component(_vmnav_layers_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
  vmnav_check_layers("${_vmnav_layers_root}")
  unset(_vmnav_layers_root)
else()
  vmnav_check_layers("${PROJECT_SOURCE_DIR}")
endif()
