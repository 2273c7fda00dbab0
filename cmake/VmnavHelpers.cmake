# Warnings used on vmnav's own targets.
set(VMNAV_WARNINGS -Wall -Wextra -Wpedantic -Wno-unused-parameter)

# vmnav_add_test(NAME <name> SOURCES <src...> LABELS <label...> [LIBS <lib...>] [TIMEOUT <s>])
# Builds a GoogleTest executable and registers it with ctest under the given labels
# (unit, closed_loop, trials, package...). Tests link vmnav::vmnav, and LIBS vmnav::sim or vmnav::eval when they need the simulator.
function(vmnav_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LABELS;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_compile_options(${T_NAME} PRIVATE ${VMNAV_WARNINGS})
  target_link_libraries(${T_NAME} PRIVATE vmnav::vmnav GTest::gtest GTest::gtest_main ${T_LIBS})
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/test)
  target_compile_definitions(${T_NAME} PRIVATE
    VMNAV_TEST_SHARE_DIR="${VMNAV_SOURCE_SHARE_DIR}"
    VMNAV_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
    ENVIRONMENT "VMNAV_DATA_DIR=${VMNAV_SOURCE_SHARE_DIR}")
endfunction()
