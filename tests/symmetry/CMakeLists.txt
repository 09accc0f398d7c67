cfebi_add_test(test_symmetry SOURCES test_group.cpp)
