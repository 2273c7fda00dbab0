# Module order check: fails on any include that goes against the module order.
#
# VMNAV_LAYERS is the order, lowest first. Each element is one layer; sibling
# modules share a layer, separated by commas ("teach,navigate": neither may
# include the other). A module may include its own headers and those of the
# modules of earlier layers, nothing else. vmnav::core is the layers up to
# teach,navigate (what a robot links); vmnav::sim adds sim and eval.
set(VMNAV_LAYERS
  core              # error, data dir, YAML reader, planar pose, velocity command;
                    # for now also the robot interface (drive, image_source, ...)
  camera
  geometry
  control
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
if(CMAKE_SCRIPT_MODE_FILE)
  cmake_minimum_required(VERSION 3.16)  # -P only: included, keep the project's policies
endif()

# Checks the tree at <root>; FATAL_ERROR listing every back edge.
function(vmnav_check_layers root)
  get_filename_component(root "${root}" ABSOLUTE)
  if(NOT IS_DIRECTORY "${root}/include/vmnav" OR NOT IS_DIRECTORY "${root}/src")
    message(FATAL_ERROR "VmnavLayers: ${root} has no include/vmnav/ or src/")
  endif()

  # Module -> layer index, and the modules of each layer.
  set(modules)
  set(level 0)
  foreach(layer IN LISTS VMNAV_LAYERS)
    string(REPLACE "," ";" siblings "${layer}")
    foreach(m IN LISTS siblings)
      set(level_of_${m} ${level})
      list(APPEND modules ${m})
    endforeach()
    math(EXPR level "${level} + 1")
  endforeach()
  # What each module may include: the modules of earlier layers, then itself.
  foreach(m IN LISTS modules)
    set(allowed_${m})
    foreach(n IN LISTS modules)
      if(level_of_${n} LESS level_of_${m} OR n STREQUAL m)
        list(APPEND allowed_${m} ${n})
      endif()
    endforeach()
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
