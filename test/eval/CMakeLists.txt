if(VMNAV_BUILD_SIM)
  vmnav_add_test(NAME eval_test SOURCES eval_test.cpp LABELS unit LIBS vmnav::eval nlohmann_json::nlohmann_json)
endif()
