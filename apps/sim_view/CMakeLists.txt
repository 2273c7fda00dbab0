vmnav_add_app(vmnav-sim-view SOURCES main.cpp SIM)
