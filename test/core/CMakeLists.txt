vmnav_add_test(NAME core_test SOURCES core_test.cpp LABELS unit)
vmnav_add_test(NAME planar_pose_test SOURCES planar_pose_test.cpp LABELS unit)
vmnav_add_test(NAME parallel_for_test SOURCES parallel_for_test.cpp LABELS unit)
# The atomic directory writer is private to core (src/core/atomic_directory_internal.h).
vmnav_add_test(NAME atomic_directory_test SOURCES atomic_directory_test.cpp LABELS unit)
target_include_directories(atomic_directory_test PRIVATE ${PROJECT_SOURCE_DIR}/src)
vmnav_add_test(NAME visp_eigen_test SOURCES visp_eigen_test.cpp LABELS unit)
vmnav_add_test(NAME visp_planar_pose_test SOURCES visp_planar_pose_test.cpp LABELS unit)
