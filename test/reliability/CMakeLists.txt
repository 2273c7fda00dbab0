# Reliability: hand-made bad files for every loader and app, and a teach process
# killed while saving.
if(NOT VMNAV_BUILD_SIM)
  return()
endif()

add_executable(save_child save_child.cpp)
target_compile_options(save_child PRIVATE ${VMNAV_WARNINGS})
target_include_directories(save_child PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(save_child PRIVATE vmnav::vmnav)

vmnav_add_test(NAME save_interrupt_test SOURCES save_interrupt_test.cpp LABELS unit TIMEOUT 300)
target_compile_definitions(save_interrupt_test PRIVATE VMNAV_SAVE_CHILD="$<TARGET_FILE:save_child>")
add_dependencies(save_interrupt_test save_child)

vmnav_add_test(NAME bad_files_test SOURCES bad_files_test.cpp LABELS unit LIBS vmnav::sim TIMEOUT 300)
foreach(app teach navigate memory sim-view worldgen)
  if(TARGET vmnav-${app})
    string(REPLACE "-" "_" def ${app})
    string(TOUPPER ${def} def)
    target_compile_definitions(bad_files_test PRIVATE VMNAV_APP_${def}="$<TARGET_FILE:vmnav-${app}>")
    add_dependencies(bad_files_test vmnav-${app})
  endif()
endforeach()
