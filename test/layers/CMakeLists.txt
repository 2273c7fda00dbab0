# Module order check (label "unit"): cmake/VmnavLayers.cmake fails on a fake tree
# with back edges, refuses library links against the order (link_check.cmake)
# and passes on this source tree. Needs nothing built.
add_test(NAME layers_check
  COMMAND ${CMAKE_COMMAND}
    -DVMNAV_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DVMNAV_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_layers_test.cmake)
set_tests_properties(layers_check PROPERTIES LABELS unit TIMEOUT 120)
