vmnav_add_app(vmnav-trials SOURCES main.cpp SIM)
