# Fuzzing of the file loaders (memory index, world, paths, cameras).
# - vmnav_fuzz_loaders: the shared loader entry points (fuzz_loaders.h).
# - fuzz_replay_test (label unit, any compiler): replays corpus/ and regressions/.
# - fuzz_<target> libFuzzer executables, with -DVMNAV_BUILD_FUZZERS=ON and clang
#   (scripts/fuzz.sh configures and runs them).
option(VMNAV_BUILD_FUZZERS "Build the libFuzzer targets in test/fuzz (clang only)" OFF)

if(NOT VMNAV_BUILD_SIM)
  return()  # the world and path loaders live in vmnav::sim
endif()

add_library(vmnav_fuzz_loaders STATIC fuzz_loaders.cpp)
target_compile_options(vmnav_fuzz_loaders PRIVATE ${VMNAV_WARNINGS})
target_include_directories(vmnav_fuzz_loaders PUBLIC ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(vmnav_fuzz_loaders PUBLIC vmnav::vmnav vmnav::sim)
target_compile_definitions(vmnav_fuzz_loaders PRIVATE VMNAV_FUZZ_SHARE_DIR="${VMNAV_SOURCE_SHARE_DIR}")

vmnav_add_test(NAME fuzz_replay_test SOURCES fuzz_replay_test.cpp LABELS unit LIBS vmnav_fuzz_loaders)
target_compile_definitions(fuzz_replay_test PRIVATE VMNAV_FUZZ_INPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

if(VMNAV_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VMNAV_BUILD_FUZZERS needs clang (libFuzzer); use scripts/fuzz.sh")
  endif()
  foreach(t memory world paths camera_yaml camera_xml)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_compile_options(fuzz_${t} PRIVATE ${VMNAV_WARNINGS} -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${t} PRIVATE vmnav_fuzz_loaders)
  endforeach()
endif()
