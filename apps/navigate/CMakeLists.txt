vmnav_add_app(vmnav-navigate SOURCES main.cpp RECORDED_SOURCES recorded_run.cpp
              SIM_SOURCES simulator.cpp NO_SIM_SOURCES no_simulator.cpp)
