# Test-only consumer of vmnav::sim: checks that the static library's private link
# dependencies (ODE, OSMesa, yaml-cpp) resolve through the installed package.
cmake_minimum_required(VERSION 3.16)
project(vmnav_sim_consumer LANGUAGES CXX)
find_package(vmnav 0.1 REQUIRED COMPONENTS core sim eval)
add_executable(sim_consumer main.cpp)
target_link_libraries(sim_consumer PRIVATE vmnav::sim)
target_compile_definitions(sim_consumer PRIVATE VMNAV_PACKAGE_DATA_DIR="${vmnav_DATA_DIR}")
