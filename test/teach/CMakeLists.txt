vmnav_add_test(NAME teach_key_image_selector_test SOURCES key_image_selector_test.cpp LABELS unit)
if(VMNAV_BUILD_SIM)
  vmnav_add_test(NAME teach_sim_teach_test SOURCES sim_teach_test.cpp LABELS unit LIBS vmnav::sim)
endif()
