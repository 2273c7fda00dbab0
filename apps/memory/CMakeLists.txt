vmnav_add_app(vmnav-memory SOURCES main.cpp)
