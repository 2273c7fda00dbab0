# Trials on a Slurm cluster (label cluster): a single-node Slurm started on
# localhost by the test (munged, slurmctld, slurmd under a scratch directory,
# no systemd), scripts/slurm/submit.sh running a vmnav-trials run as an array of
# shards and a dependent merge, and the merged outputs compared with a
# single-process run of the same trials. Needs Debian's slurm-wlm and munge
# (scripts/setup.sh installs them) and root (slurmd).
if(NOT VMNAV_BUILD_APPS OR NOT VMNAV_BUILD_SIM)
  return()
endif()
find_program(VMNAV_SLURMCTLD slurmctld PATHS /usr/sbin)
find_program(VMNAV_SLURMD slurmd PATHS /usr/sbin)
find_program(VMNAV_MUNGED munged PATHS /usr/sbin)
find_program(VMNAV_SBATCH sbatch)
if(NOT VMNAV_SLURMCTLD OR NOT VMNAV_SLURMD OR NOT VMNAV_MUNGED OR NOT VMNAV_SBATCH)
  message(STATUS "vmnav: Slurm or munge not found: no cluster test (scripts/setup.sh installs slurm-wlm and munge)")
  return()
endif()
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME cluster_slurm_trials
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_trials_test.sh
    $<TARGET_FILE:vmnav-trials> ${CMAKE_BINARY_DIR}/test/closed_loop/work/memory_perspective
    ${CMAKE_CURRENT_BINARY_DIR}/work ${PROJECT_SOURCE_DIR}/scripts/slurm ${Python3_EXECUTABLE})
set_tests_properties(cluster_slurm_trials PROPERTIES LABELS cluster TIMEOUT 900
  FIXTURES_REQUIRED teach_perspective ENVIRONMENT "VMNAV_DATA_DIR=${VMNAV_SOURCE_SHARE_DIR}"
  SKIP_RETURN_CODE 77)
