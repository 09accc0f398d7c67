cfebi_add_test(test_hydro SOURCES test_hydrostatics.cpp test_motions.cpp test_automatic_mesh.cpp test_checks.cpp)
