cfebi_add_test(test_symmetry SOURCES test_group.cpp)

# Composition errors are compile errors with a sentence: tables that are not a group in a slot
# that requires SymmetryGroup must not build.
add_executable(failtest_symmetry_not_a_group EXCLUDE_FROM_ALL failtest/not_a_group.cpp)
target_link_libraries(failtest_symmetry_not_a_group PRIVATE cfebi::cfebi)
add_test(NAME symmetry.failtest.not_a_group
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target failtest_symmetry_not_a_group)
set_tests_properties(symmetry.failtest.not_a_group PROPERTIES LABELS symmetry
  PASS_REGULAR_EXPRESSION "Symmetry must model cfebi::symmetry::SymmetryGroup")
