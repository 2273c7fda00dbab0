# A minimal real-robot loop: frames from cv::VideoCapture, commands to a callback.
cmake_minimum_required(VERSION 3.16)
project(vmnav_robot_loop LANGUAGES CXX)
find_package(vmnav 0.1 REQUIRED)
add_executable(robot_loop main.cpp)
target_link_libraries(robot_loop PRIVATE vmnav::vmnav)
