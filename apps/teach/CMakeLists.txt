vmnav_add_app(vmnav-teach SOURCES main.cpp SIM)
