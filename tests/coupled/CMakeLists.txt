cfebi_add_test(test_coupled SOURCES test_manufactured.cpp test_hemisphere.cpp test_diffraction.cpp test_composition.cpp)
cfebi_add_test(test_truncated_cylinder SOURCES test_truncated_cylinder.cpp)
# Work in progress this session (the guards go once the files are committed).
foreach(t test_cylinder_array test_field)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}.cpp)
    cfebi_add_test(${t} SOURCES ${t}.cpp)
  endif()
endforeach()

# Composition errors are compile errors with a sentence: a 2-D rule as CoupledSystem's volume
# rule (case 1) and an unimplemented symmetry group in CoupledSolver (case 2) must not build.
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
  PASS_REGULAR_EXPRESSION "symmetry groups are not implemented yet")
