# One library link against the module order, run with cmake -P:
#   -DVMNAV_SOURCE_DIR=<source tree> -DFROM=<module> -DTO=<module>
# fails (as the configure would) unless module FROM may link module TO.
cmake_minimum_required(VERSION 3.16)
set(VMNAV_LAYERS_ROOT ${VMNAV_SOURCE_DIR})
include(${VMNAV_SOURCE_DIR}/cmake/VmnavLayers.cmake)
vmnav_check_module_link(${FROM} ${TO})
message(STATUS "vmnav_${FROM} may link vmnav_${TO}")
