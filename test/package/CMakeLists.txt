# Package test (label "package"): installs this build tree into
# ${CMAKE_BINARY_DIR}/package_prefix, builds examples/ against the installed
# package with find_package(vmnav) and runs them on the ViSP cube sequence.
set(VMNAV_CUBE_SEQUENCE_DIR /usr/share/visp-images-data/ViSP-images/cube
    CACHE PATH "Recorded image sequence used by the package test")
add_executable(vmnav_make_test_video make_video.cpp)
target_link_libraries(vmnav_make_test_video PRIVATE ${OpenCV_LIBS})
if(VMNAV_BUILD_APPS AND EXISTS ${VMNAV_CUBE_SEQUENCE_DIR})
  add_test(NAME package_examples
    COMMAND ${CMAKE_COMMAND}
      -DVMNAV_BINARY_DIR=${CMAKE_BINARY_DIR}
      -DVMNAV_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DVMNAV_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
      -DVMNAV_CUBE_DIR=${VMNAV_CUBE_SEQUENCE_DIR}
      -DVMNAV_CUBE_CAMERA=${CMAKE_CURRENT_SOURCE_DIR}/cube_camera.yaml
      -DVMNAV_MAKE_VIDEO=$<TARGET_FILE:vmnav_make_test_video>
      -DVMNAV_GENERATOR=${CMAKE_GENERATOR}
      -DVMNAV_HAS_SIM=${VMNAV_BUILD_SIM}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_package_test.cmake)
  set_tests_properties(package_examples PROPERTIES LABELS package TIMEOUT 1200)
endif()
