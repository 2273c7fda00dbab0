# Every test/<module>/CMakeLists.txt registers its suites with vmnav_add_test
# (cmake/VmnavHelpers.cmake). Labels: unit, closed_loop, trials, package (ros: ros/test/).
file(GLOB test_dirs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(f ${test_dirs})
  get_filename_component(d ${f} DIRECTORY)
  add_subdirectory(${d})
endforeach()
