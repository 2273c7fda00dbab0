# Randomized trials (label trials): thread safety of the simulator, the trials'
# safety properties on a few missions, and the success-rate acceptance.
if(NOT VMNAV_BUILD_SIM)
  return()
endif()
vmnav_add_test(NAME sim_threads_test SOURCES sim_threads_test.cpp LABELS trials LIBS vmnav::sim Threads::Threads
  TIMEOUT 300)
