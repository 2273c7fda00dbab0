# Closed-loop acceptance (label closed_loop): teach the default world once per
# camera (ctest fixtures), then run missions with the apps and check summary.json
# against the bounds of the teach/navigate issue. Figures are printed.
if(NOT VMNAV_BUILD_SIM OR NOT VMNAV_BUILD_APPS)
  return()
endif()
set(cl_dir ${CMAKE_CURRENT_BINARY_DIR}/work)
# An acceptance scenario that does not meet its bounds can be registered
# DISABLED (ctest lists it as "Not Run (Disabled)") by adding its name to the
# list below; none is at present.
set(cl_disabled)
foreach(cam perspective catadioptric)
  add_test(NAME closed_loop_teach_${cam}
    COMMAND ${CMAKE_COMMAND} -E env VMNAV_DATA_DIR=${VMNAV_SOURCE_SHARE_DIR}
            $<TARGET_FILE:vmnav-teach> --camera ${cam} --out ${cl_dir}/memory_${cam})
  set_tests_properties(closed_loop_teach_${cam} PROPERTIES LABELS closed_loop TIMEOUT 1200
    FIXTURES_SETUP teach_${cam})
endforeach()

# The paper's Hypothesis 2 as the paper states it: key images chosen by the
# condensation pattern tracker (vmnav-teach --tracker pattern).
add_test(NAME closed_loop_teach_pattern
  COMMAND ${CMAKE_COMMAND} -E env VMNAV_DATA_DIR=${VMNAV_SOURCE_SHARE_DIR}
          $<TARGET_FILE:vmnav-teach> --camera perspective --tracker pattern --out ${cl_dir}/memory_pattern)
set_tests_properties(closed_loop_teach_pattern PROPERTIES LABELS closed_loop TIMEOUT 1800
  FIXTURES_SETUP teach_pattern)

add_executable(closed_loop_test closed_loop_test.cpp)
target_compile_options(closed_loop_test PRIVATE ${VMNAV_WARNINGS})
target_link_libraries(closed_loop_test PRIVATE vmnav::vmnav GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(closed_loop_test PRIVATE
  VMNAV_NAVIGATE_BIN="$<TARGET_FILE:vmnav-navigate>"
  VMNAV_TEACH_BIN="$<TARGET_FILE:vmnav-teach>"
  VMNAV_CL_DIR="${cl_dir}"
  VMNAV_TEST_SHARE_DIR="${VMNAV_SOURCE_SHARE_DIR}")

# name : gtest filter : fixtures
set(cl_cases
  "perspective_mission:ClosedLoop.PerspectiveDefaultMission:teach_perspective"
  "catadioptric_mission:ClosedLoop.CatadioptricDefaultMission:teach_catadioptric"
  "calibration_error_perspective:ClosedLoop.PerspectiveCalibrationError:teach_perspective"
  "calibration_error_catadioptric:ClosedLoop.CatadioptricCalibrationError:teach_catadioptric"
  "pattern_tracker:ClosedLoop.PatternTracker:teach_perspective"
  "command_latency:ClosedLoop.CommandLatency:teach_perspective"
  "groundtruth_independence:ClosedLoop.GroundTruthIndependence:teach_perspective"
  "bearing_baseline:ClosedLoop.BearingBaseline:teach_perspective"
  "paper_method_perspective:ClosedLoop.PaperMethodPerspective:teach_perspective"
  "paper_method_catadioptric:ClosedLoop.PaperMethodCatadioptric:teach_catadioptric"
  "pattern_taught_memory:ClosedLoop.PatternTaughtMemory:teach_pattern"
  "mixed_cameras_same_centre:ClosedLoop.MixedCamerasSameCentre:teach_catadioptric"
  "mixed_cameras_lower_camera:ClosedLoop.MixedCamerasLowerCamera:teach_catadioptric"
  "mixed_cameras_perspective_memory:ClosedLoop.MixedCamerasPerspectiveMemory:teach_perspective"
  "mixed_cameras_two_perspective:ClosedLoop.MixedCamerasTwoPerspectiveCameras:teach_perspective"
  "bad_inputs:ClosedLoop.BadInputs:teach_perspective")
foreach(c ${cl_cases})
  string(REPLACE ":" ";" parts ${c})
  list(GET parts 0 name)
  list(GET parts 1 filter)
  list(GET parts 2 fixture)
  add_test(NAME closed_loop_${name} COMMAND closed_loop_test --gtest_filter=${filter})
  set_tests_properties(closed_loop_${name} PROPERTIES LABELS closed_loop TIMEOUT 1200
    FIXTURES_REQUIRED ${fixture} ENVIRONMENT "VMNAV_DATA_DIR=${VMNAV_SOURCE_SHARE_DIR}")
  if(name IN_LIST cl_disabled)
    set_tests_properties(closed_loop_${name} PROPERTIES DISABLED ON)
  endif()
endforeach()
