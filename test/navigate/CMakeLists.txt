if(VMNAV_BUILD_SIM)
  vmnav_add_test(NAME key_state_estimator_test SOURCES key_state_estimator_test.cpp LABELS unit LIBS vmnav::sim)
endif()
vmnav_add_test(NAME navigator_test SOURCES navigator_test.cpp LABELS unit)
