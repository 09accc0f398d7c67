cfebi_add_test(test_coupled SOURCES test_manufactured.cpp test_hemisphere.cpp test_diffraction.cpp test_composition.cpp)
cfebi_add_test(test_truncated_cylinder SOURCES test_truncated_cylinder.cpp)
cfebi_add_test(test_cylinder_array SOURCES test_cylinder_array.cpp)
cfebi_add_test(test_truncated_cylinder_array SOURCES test_truncated_cylinder_array.cpp)
cfebi_add_test(test_field SOURCES test_field.cpp)

# Composition errors are compile errors with a sentence: a 2-D rule as CoupledSystem's volume
# rule (case 1) and a type that is not a symmetry group in CoupledSolver (case 2) must not build.
foreach(case 1 2)
  add_executable(failtest_composition_${case} EXCLUDE_FROM_ALL failtest/composition.cpp)
  target_link_libraries(failtest_composition_${case} PRIVATE cfebi::cfebi)
  target_compile_definitions(failtest_composition_${case} PRIVATE CFEBI_FAILTEST_CASE=${case})
  add_test(NAME coupled.failtest.composition_${case}
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target failtest_composition_${case})
endforeach()
set_tests_properties(coupled.failtest.composition_1 PROPERTIES
  PASS_REGULAR_EXPRESSION "VolumeRule must be a compile-time quadrature rule")
set_tests_properties(coupled.failtest.composition_2 PROPERTIES
  PASS_REGULAR_EXPRESSION "Symmetry must be a symmetry group")
cfebi_add_test(test_study SOURCES test_study.cpp)
cfebi_add_test(test_symmetric_system SOURCES test_symmetric_system.cpp)
cfebi_add_test(test_drift SOURCES test_drift.cpp)
