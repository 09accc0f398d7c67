cfebi_add_test(test_mesh SOURCES test_block_mesher.cpp test_shapes.cpp test_quality.cpp test_semisubmersible.cpp)
