# Randomized trials (label trials): thread safety of the simulator, the trials'
# safety properties on a few missions, and the success-rate acceptance.
if(NOT VMNAV_BUILD_SIM)
  return()
endif()
vmnav_add_test(NAME sim_threads_test SOURCES sim_threads_test.cpp LABELS trials LIBS vmnav::eval Threads::Threads
  TIMEOUT 300)

# The missions below reuse the perspective memory taught by the closed-loop
# fixture (test/closed_loop/CMakeLists.txt).
if(NOT VMNAV_BUILD_APPS)
  return()
endif()
set(trials_cl_dir ${CMAKE_BINARY_DIR}/test/closed_loop/work)

# Tracking loss: view blocked for 3 s mid-route -> stop, relocalize, resume, goal.
vmnav_add_test(NAME tracking_loss_test SOURCES tracking_loss_test.cpp LABELS trials closed_loop LIBS vmnav::eval
  TIMEOUT 600)
target_compile_definitions(tracking_loss_test PRIVATE VMNAV_CL_DIR="${trials_cl_dir}")
set_tests_properties(tracking_loss_test PROPERTIES FIXTURES_REQUIRED teach_perspective)

# Goal retry: stopped off the goal -> back up, approach again, goal within the tolerances.
vmnav_add_test(NAME goal_retry_test SOURCES goal_retry_test.cpp LABELS trials closed_loop LIBS vmnav::eval
  TIMEOUT 600)
target_compile_definitions(goal_retry_test PRIVATE VMNAV_CL_DIR="${trials_cl_dir}")
set_tests_properties(goal_retry_test PROPERTIES FIXTURES_REQUIRED teach_perspective)

# Blocked: an unknown box on the path -> stop with "blocked", not a push until the timeout.
vmnav_add_test(NAME blocked_test SOURCES blocked_test.cpp LABELS trials closed_loop LIBS vmnav::eval
  TIMEOUT 600)
target_compile_definitions(blocked_test PRIVATE VMNAV_CL_DIR="${trials_cl_dir}")
set_tests_properties(blocked_test PROPERTIES FIXTURES_REQUIRED teach_perspective)

# vmnav-trials end to end. name : gtest filter : fixture
add_executable(trials_test trials_test.cpp)
target_compile_options(trials_test PRIVATE ${VMNAV_WARNINGS})
target_link_libraries(trials_test PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(trials_test PRIVATE
  VMNAV_TRIALS_BIN="$<TARGET_FILE:vmnav-trials>"
  VMNAV_CL_DIR="${trials_cl_dir}"
  VMNAV_TRIALS_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(trials_test vmnav-trials)
set(trials_cases
  "safety_perspective:Trials.PerspectiveSafetyAndDeterminism:teach_perspective:600"
  "safety_catadioptric:Trials.CatadioptricSafetyAndDeterminism:teach_catadioptric:900"
  "bad_inputs:Trials.BadInputsExitWith2AndLeaveTheOutput:teach_perspective:300"
  "fatal_signal:Trials.FatalSignalPrintsTheCallStack:teach_perspective:120"
  "lens:Trials.LensFromTheTeachRecord:teach_perspective:600"
  "shards:Trials.ShardsMergeToTheSingleRun:teach_perspective:900"
  "generated_world:Trials.GeneratedWorldTaughtAndNavigated:teach_perspective:1800"
  "acceptance_perspective:Trials.PerspectiveSuccessRate:teach_perspective:5400"
  "regressions_catadioptric:Trials.CatadioptricRegressions:teach_catadioptric:1200"
  "regressions_perspective:Trials.PerspectiveRegressions:teach_perspective:600")
# acceptance_perspective runs the first 8 trials of seed 1 (every one must
# succeed, >= 98 %); the full run of the reliability issue, 50 trials (about
# 25 min with 2 jobs on this 2-core machine), is
#   VMNAV_ACCEPTANCE_TRIALS=50 ctest -R trials_acceptance_perspective
# Measured at commit cba4a20: 50/50 (100 %), see the README.
set(trials_disabled)
foreach(c ${trials_cases})
  string(REPLACE ":" ";" parts ${c})
  list(GET parts 0 name)
  list(GET parts 1 filter)
  list(GET parts 2 fixture)
  list(GET parts 3 timeout)
  add_test(NAME trials_${name} COMMAND trials_test --gtest_filter=${filter})
  set_tests_properties(trials_${name} PROPERTIES LABELS trials TIMEOUT ${timeout}
    FIXTURES_REQUIRED ${fixture} ENVIRONMENT "VMNAV_DATA_DIR=${VMNAV_SOURCE_SHARE_DIR}")
  if(name IN_LIST trials_disabled)
    set_tests_properties(trials_${name} PROPERTIES DISABLED ON)
  endif()
endforeach()
