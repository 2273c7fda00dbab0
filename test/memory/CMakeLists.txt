vmnav_add_test(NAME memory_route_test SOURCES visual_route_test.cpp LABELS unit)
vmnav_add_test(NAME memory_storage_test SOURCES memory_storage_test.cpp LABELS unit LIBS ${VMNAV_YAML_TARGET})
