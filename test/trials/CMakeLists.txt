# Randomized trials (label trials): thread safety of the simulator, the trials'
# safety properties on a few missions, and the success-rate acceptance.
if(NOT VMNAV_BUILD_SIM)
  return()
endif()
vmnav_add_test(NAME sim_threads_test SOURCES sim_threads_test.cpp LABELS trials LIBS vmnav::sim Threads::Threads
  TIMEOUT 300)

# The missions below reuse the perspective memory taught by the closed-loop
# fixture (test/closed_loop/CMakeLists.txt).
if(NOT VMNAV_BUILD_APPS)
  return()
endif()
set(trials_cl_dir ${CMAKE_BINARY_DIR}/test/closed_loop/work)

# Tracking loss: view blocked for 3 s mid-route -> stop, relocalize, resume, goal.
vmnav_add_test(NAME tracking_loss_test SOURCES tracking_loss_test.cpp LABELS trials closed_loop LIBS vmnav::sim
  TIMEOUT 600)
target_compile_definitions(tracking_loss_test PRIVATE VMNAV_CL_DIR="${trials_cl_dir}")
set_tests_properties(tracking_loss_test PROPERTIES FIXTURES_REQUIRED teach_perspective)

