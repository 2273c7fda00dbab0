vmnav_add_test(NAME core_test SOURCES core_test.cpp LABELS unit)
