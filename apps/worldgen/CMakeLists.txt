vmnav_add_app(vmnav-worldgen SOURCES main.cpp SIM)
