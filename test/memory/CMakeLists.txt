vmnav_add_test(NAME memory_route_test SOURCES visual_route_test.cpp LABELS unit)
