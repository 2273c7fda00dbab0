# The ROS 1 nodes (install component `ros`): thin adapters over ROS-free
# classes of the library (vmnav::NavigationSession). Plain CMake, no catkin
# workspace: the ROS packages' CMake configs, as Debian 12 ships them
# (scripts/setup.sh installs them). Built when VMNAV_BUILD_ROS is ON (the
# default) and ROS 1 is found; tests of label `ros` (ros/test/) then.

# ROS's CMake configs run Python through PYTHON_EXECUTABLE (catkin) and
# Python3::Interpreter (ament_cmake, via pluginlib): the system Python, which
# holds catkin_pkg and ament_package, whatever python3 comes first on PATH.
if(NOT DEFINED PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of the ROS CMake configs")
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of the ROS CMake configs")
endif()
# catkin declares option(BUILD_SHARED_LIBS ... ON) when found; keep vmnav's
# libraries as they are (static unless asked otherwise).
if(NOT DEFINED CACHE{BUILD_SHARED_LIBS})
  set(BUILD_SHARED_LIBS OFF CACHE BOOL "Build vmnav's libraries shared")
endif()

# catkin comes with them: it must not install its workspace files (setup.sh,
# env.sh, .catkin...) into vmnav's prefix, nor add its own test targets.
set(CATKIN_INSTALL_INTO_PREFIX_ROOT FALSE)
set(CATKIN_ENABLE_TESTING OFF)

set(VMNAV_ROS_PACKAGES roscpp std_msgs std_srvs sensor_msgs nav_msgs geometry_msgs cv_bridge image_transport)
# In dependency order, up to the first missing one (the later configs require
# the earlier packages).
set(missing)
foreach(p IN LISTS VMNAV_ROS_PACKAGES)
  find_package(${p} QUIET CONFIG)
  if(NOT ${p}_FOUND)
    set(missing ${p})
    break()
  endif()
endforeach()
if(missing)
  message(STATUS "vmnav: ROS 1 not found (no CMake config of ${missing}); the nodes in ros/ "
                 "are not built (scripts/setup.sh installs ROS 1 from Debian 12's packages)")
  set(VMNAV_ROS_BUILT OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "vmnav: ROS 1 ${roscpp_VERSION} found: building the nodes in ros/ (VMNAV_BUILD_ROS)")
set(VMNAV_ROS_BUILT ON PARENT_SCOPE)

# The ROS include directories and libraries of the packages above (each
# config lists its dependencies' as well).
set(VMNAV_ROS_INCLUDE_DIRS)
set(VMNAV_ROS_LIBRARIES)
foreach(p IN LISTS VMNAV_ROS_PACKAGES)
  list(APPEND VMNAV_ROS_INCLUDE_DIRS ${${p}_INCLUDE_DIRS})
  list(APPEND VMNAV_ROS_LIBRARIES ${${p}_LIBRARIES})
endforeach()
list(REMOVE_DUPLICATES VMNAV_ROS_INCLUDE_DIRS)

add_executable(vmnav_navigate_node navigate_node.cpp)
target_compile_options(vmnav_navigate_node PRIVATE ${VMNAV_WARNINGS})
target_include_directories(vmnav_navigate_node SYSTEM PRIVATE ${VMNAV_ROS_INCLUDE_DIRS})
target_link_libraries(vmnav_navigate_node PRIVATE vmnav::vmnav ${VMNAV_ROS_LIBRARIES})
install(TARGETS vmnav_navigate_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ros)

# Teaching one path live (vmnav::LiveRecording): robot-side, no simulator.
add_executable(vmnav_teach_node teach_node.cpp)
target_compile_options(vmnav_teach_node PRIVATE ${VMNAV_WARNINGS})
target_include_directories(vmnav_teach_node SYSTEM PRIVATE ${VMNAV_ROS_INCLUDE_DIRS})
target_link_libraries(vmnav_teach_node PRIVATE vmnav::vmnav ${VMNAV_ROS_LIBRARIES})
install(TARGETS vmnav_teach_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ros)

# The simulator as a node (vmnav::SimRobot): it links the simulator modules
# (vmnav::eval), which the navigate node does not.
if(TARGET vmnav_eval)
  add_executable(vmnav_sim_node sim_node.cpp)
  target_compile_options(vmnav_sim_node PRIVATE ${VMNAV_WARNINGS})
  target_include_directories(vmnav_sim_node SYSTEM PRIVATE ${VMNAV_ROS_INCLUDE_DIRS})
  target_link_libraries(vmnav_sim_node PRIVATE vmnav::eval vmnav::vmnav ${VMNAV_ROS_LIBRARIES})
  install(TARGETS vmnav_sim_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ros)
endif()

# The navigate node's time per image around Navigator::step, without a master
# (Google Benchmark, as bench/): build/ros/vmnav_bench_ros_node.
if(TARGET benchmark::benchmark)
  add_executable(vmnav_bench_ros_node ${PROJECT_SOURCE_DIR}/bench/ros/node_latency_bench.cpp)
  target_compile_options(vmnav_bench_ros_node PRIVATE ${VMNAV_WARNINGS})
  target_include_directories(vmnav_bench_ros_node SYSTEM PRIVATE ${VMNAV_ROS_INCLUDE_DIRS})
  target_link_libraries(vmnav_bench_ros_node PRIVATE vmnav::vmnav benchmark::benchmark ${VMNAV_ROS_LIBRARIES})
endif()

# Bag reading and writing (rosbag::View, rosbag::Bag): a library of its own, so
# that vmnav::vmnav stays free of ROS. vmnav-teach and vmnav-navigate and their
# recorded-run objects link it (their --bag and --record-bag options,
# VMNAV_WITH_ROSBAG); built without it, those options exit with 2, saying so.
find_package(rosbag QUIET CONFIG)
if(rosbag_FOUND)
  add_library(vmnav_ros_bag STATIC bag_run.cpp bag_run_writer.cpp drive_bag_recorder.cpp)
  target_compile_options(vmnav_ros_bag PRIVATE ${VMNAV_WARNINGS})
  target_include_directories(vmnav_ros_bag PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(vmnav_ros_bag SYSTEM PRIVATE ${VMNAV_ROS_INCLUDE_DIRS} ${rosbag_INCLUDE_DIRS})
  target_link_libraries(vmnav_ros_bag PUBLIC vmnav::vmnav PRIVATE ${rosbag_LIBRARIES} ${VMNAV_ROS_LIBRARIES})
  foreach(app vmnav-teach vmnav-navigate vmnav-teach_recorded vmnav-navigate_recorded)
    if(TARGET ${app})
      target_link_libraries(${app} PRIVATE vmnav_ros_bag)
      target_compile_definitions(${app} PRIVATE VMNAV_WITH_ROSBAG=1)
    endif()
  endforeach()
  set(VMNAV_ROS_BAG_BUILT ON)
else()
  message(STATUS "vmnav: rosbag not found: vmnav-teach and vmnav-navigate are built without --bag")
  set(VMNAV_ROS_BAG_BUILT OFF)
endif()

if(BUILD_TESTING)
  add_subdirectory(test)
endif()
