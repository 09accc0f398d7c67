cfebi_add_test(test_io SOURCES test_vtk.cpp test_gmsh.cpp test_wamit.cpp)
