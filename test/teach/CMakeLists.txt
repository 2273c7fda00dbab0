vmnav_add_test(NAME teach_key_image_selector_test SOURCES key_image_selector_test.cpp LABELS unit)
vmnav_add_test(NAME teach_live_recording_test SOURCES live_recording_test.cpp LABELS unit)
if(VMNAV_BUILD_SIM)
  vmnav_add_test(NAME teach_sim_teach_test SOURCES sim_teach_test.cpp LABELS unit LIBS vmnav::sim)
endif()
# vmnav-teach --images --odometry on a run rendered by the simulator, and its replay.
if(VMNAV_BUILD_SIM AND VMNAV_BUILD_APPS)
  vmnav_add_test(NAME teach_recorded_test SOURCES recorded_teach_test.cpp LABELS unit
    LIBS vmnav::sim nlohmann_json::nlohmann_json)
  target_compile_definitions(teach_recorded_test PRIVATE
    VMNAV_TEACH_BIN="$<TARGET_FILE:vmnav-teach>" VMNAV_NAVIGATE_BIN="$<TARGET_FILE:vmnav-navigate>")
  add_dependencies(teach_recorded_test vmnav-teach vmnav-navigate)
endif()
