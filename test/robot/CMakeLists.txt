vmnav_add_test(NAME robot_test SOURCES robot_test.cpp LABELS unit)
vmnav_add_test(NAME robot_odometry_test SOURCES odometry_test.cpp LABELS unit)
vmnav_add_test(NAME robot_run_segments_test SOURCES run_segments_test.cpp LABELS unit)
