vmnav_add_test(NAME core_test SOURCES core_test.cpp LABELS unit)
vmnav_add_test(NAME planar_pose_test SOURCES planar_pose_test.cpp LABELS unit)
vmnav_add_test(NAME parallel_for_test SOURCES parallel_for_test.cpp LABELS unit)
vmnav_add_test(NAME visp_eigen_test SOURCES visp_eigen_test.cpp LABELS unit)
