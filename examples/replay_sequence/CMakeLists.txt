# Replays a recorded image sequence against a visual memory with vmnav::vmnav only (no simulator)
# and prints the (V, omega) the navigator would send, one line per frame.
cmake_minimum_required(VERSION 3.16)
project(vmnav_replay_sequence LANGUAGES CXX)
find_package(vmnav 0.1 REQUIRED)
add_executable(replay_sequence main.cpp)
target_link_libraries(replay_sequence PRIVATE vmnav::vmnav)
