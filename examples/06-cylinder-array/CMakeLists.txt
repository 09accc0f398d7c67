# ctest example.06-cylinder-array: the pair at d/a = 1, level 1, ka = 1 and 2 (two solves); fails
# if any force or moment is more than 2e-3 from the exact solution (measured 9.3e-4 at ka = 2 by
# tests/coupled/test_cylinder_array.cpp, the same mesh).
cfebi_add_example(06-cylinder-array SOURCES main.cpp TEST_ARGS --level 1 --ka 1,2 --check 2e-3)
# ctest example.06-cylinder-array.reference: the example's own exact solution (section 1 of
# main.cpp, no mesh) against every row of the Python script's table, to 1e-10 of the largest
# force or moment of each group.
if(CFEBI_BUILD_TESTS)
  add_test(NAME example.06-cylinder-array.reference
           COMMAND 06-cylinder-array --reference-check ${PROJECT_SOURCE_DIR}/tests/data/linton_evans.csv)
  set_tests_properties(example.06-cylinder-array.reference PROPERTIES LABELS example)
endif()
