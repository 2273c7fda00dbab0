# Tests of label `ros`: each starts its own rosmaster on a free port with a
# scratch ROS_HOME (ros_harness.py) and stops everything it started. They run
# the system Python, which has rospy (python3-rospy).
add_executable(vmnav_ros_test_memory make_test_memory.cpp)
target_compile_options(vmnav_ros_test_memory PRIVATE ${VMNAV_WARNINGS})
target_link_libraries(vmnav_ros_test_memory PRIVATE vmnav::vmnav)

add_test(NAME ros_navigate_node_stop
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/navigate_node_stop_test.py
          $<TARGET_FILE:vmnav_navigate_node> $<TARGET_FILE:vmnav_ros_test_memory> ${CMAKE_CURRENT_BINARY_DIR}/work)
# RUN_SERIAL: its bounds are times (0.5 s to a zero Twist), not to be measured
# beside the closed-loop tests that load both cores.
set_tests_properties(ros_navigate_node_stop PROPERTIES LABELS ros TIMEOUT 180 RUN_SERIAL TRUE
  ENVIRONMENT "VMNAV_DATA_DIR=${VMNAV_SOURCE_SHARE_DIR};PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}")
