vmnav_add_test(NAME camera_central_camera_test SOURCES central_camera_test.cpp LABELS unit)
vmnav_add_test(NAME camera_files_test SOURCES camera_files_test.cpp LABELS unit)
