vmnav_add_test(NAME robot_test SOURCES robot_test.cpp LABELS unit)
