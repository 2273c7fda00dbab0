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

# Teaching from a bag (teach_from_bag_test.py): the default world's teach drive
# recorded to one bag per path by the in-process teach itself (vmnav-teach
# --record-bag, the closed-loop fixture's command), taught again with --bag and
# compared; the default mission in the simulator on the bag-taught memory; an
# offline replay of a bag; bad inputs. No rosmaster.
if(VMNAV_ROS_BAG_BUILT AND TARGET vmnav-teach AND TARGET vmnav-navigate)
  set(bag_work ${CMAKE_CURRENT_BINARY_DIR}/bag_work)
  set(bag_steps record:ros_bag_record_teach_drive teach:ros_bag_teach navigate:ros_bag_navigate_default_mission
                replay:ros_bag_replay bad:ros_bag_bad_inputs segments:ros_bag_segments)
  foreach(s IN LISTS bag_steps)
    string(REPLACE ":" ";" parts ${s})
    list(GET parts 0 step)
    list(GET parts 1 name)
    add_test(NAME ${name}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/teach_from_bag_test.py ${step}
              $<TARGET_FILE:vmnav-teach> $<TARGET_FILE:vmnav-navigate> ${bag_work})
    set_tests_properties(${name} PROPERTIES LABELS ros TIMEOUT 900
      ENVIRONMENT "VMNAV_DATA_DIR=${VMNAV_SOURCE_SHARE_DIR}")
  endforeach()
  set_tests_properties(ros_bag_record_teach_drive PROPERTIES FIXTURES_SETUP ros_bags)
  set_tests_properties(ros_bag_teach PROPERTIES FIXTURES_REQUIRED ros_bags FIXTURES_SETUP ros_bag_memory)
  set_tests_properties(ros_bag_navigate_default_mission ros_bag_replay ros_bag_bad_inputs ros_bag_segments PROPERTIES
    FIXTURES_REQUIRED "ros_bags;ros_bag_memory")

  # vmnav_teach_node taught live from P2.bag over a real master (rosbag play),
  # compared with vmnav-teach --bag of the same bag (teach_node_bag_test.py).
  find_program(VMNAV_ROSBAG_EXE rosbag)
  if(TARGET vmnav_teach_node AND VMNAV_ROSBAG_EXE)
    add_test(NAME ros_teach_node_from_bag
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/teach_node_bag_test.py
              $<TARGET_FILE:vmnav_teach_node> $<TARGET_FILE:vmnav-teach> ${bag_work} ${CMAKE_CURRENT_BINARY_DIR}/teach_node_work)
    set_tests_properties(ros_teach_node_from_bag PROPERTIES LABELS ros TIMEOUT 900 FIXTURES_REQUIRED ros_bags
      ENVIRONMENT "VMNAV_DATA_DIR=${VMNAV_SOURCE_SHARE_DIR};PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
endif()

# The default mission over ROS topics (sim_node_mission_test.py): vmnav_sim_node
# in lock-step against vmnav_navigate_node on the closed-loop fixture's
# perspective memory, compared with the in-process mission (vmnav-navigate).
if(TARGET vmnav_sim_node AND TARGET vmnav-navigate AND TARGET vmnav-teach)
  add_test(NAME ros_sim_node_default_mission
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/sim_node_mission_test.py
            $<TARGET_FILE:vmnav_sim_node> $<TARGET_FILE:vmnav_navigate_node> $<TARGET_FILE:vmnav-navigate>
            ${CMAKE_BINARY_DIR}/test/closed_loop/work/memory_perspective ${CMAKE_CURRENT_BINARY_DIR}/sim_work)
  set_tests_properties(ros_sim_node_default_mission PROPERTIES LABELS ros TIMEOUT 1200
    FIXTURES_REQUIRED teach_perspective
    ENVIRONMENT "VMNAV_DATA_DIR=${VMNAV_SOURCE_SHARE_DIR};PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}")
endif()
