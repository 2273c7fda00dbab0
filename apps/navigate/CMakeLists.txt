vmnav_add_app(vmnav-navigate SOURCES main.cpp SIM)
