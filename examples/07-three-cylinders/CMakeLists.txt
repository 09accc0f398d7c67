# ctest example.07-three-cylinders: separate boxes, level 1, uniform cells (grading 1), ka = 0.5,
# one solve on the half mesh x >= 0 (12 s of processor time; 20 s wall on the loaded 2-core machine). Fails if any A,
# B or X entry (3 headings) is more than 0.1 from Kagemoto & Yue, relative to max(|ref|, 1 % of
# its group's largest). Measured 6.5e-2 (A pitch-pitch of cylinder 2: the bottom-edge
# singularity on uniform cells; X 1.8e-2, B 3.6e-2; at grading 8 all within 4.6e-3, 3.4 min).
cfebi_add_example(07-three-cylinders SOURCES main.cpp
                  TEST_ARGS --level 1 --grading 1 --ka 0.5 --check 0.1
                            --reference ${PROJECT_SOURCE_DIR}/tests/data/truncated_cylinder_array_ky.csv)
# the default reference table: the source tree's (--reference FILE reads another)
target_compile_definitions(07-three-cylinders PRIVATE CFEBI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(CFEBI_BUILD_TESTS)
  # ctest example.07-three-cylinders.enclosing: the same with one box around all three (11 s
  # of processor time); ka = 0.5 lies below the box's first irregular frequency (ka = 0.848).
  # Measured 6.7e-2 (A pitch-pitch of cylinder 2; X 1.9e-2, B 4.1e-2), limit 0.1.
  add_test(NAME example.07-three-cylinders.enclosing
           COMMAND 07-three-cylinders --enclosing --level 1 --grading 1 --ka 0.5 --check 0.1
                   --reference ${PROJECT_SOURCE_DIR}/tests/data/truncated_cylinder_array_ky.csv)
  set_tests_properties(example.07-three-cylinders.enclosing PROPERTIES LABELS example)
  # ctest cfebi-run.three_cylinders: the case runner reads examples/cases/three_cylinders.json,
  # checks it and builds the meshes (--check, under a second). A full run takes longer than a
  # default test may: cfebi-run grades the cells toward the bottom edge (h/4), 23103 nodes.
  find_package(nlohmann_json 3.2 QUIET)  # as examples/cfebi-run: the runner exists only with it
  if(nlohmann_json_FOUND)
    add_test(NAME cfebi-run.three_cylinders
             COMMAND cfebi-run ${PROJECT_SOURCE_DIR}/examples/cases/three_cylinders.json --check)
    set_tests_properties(cfebi-run.three_cylinders PROPERTIES LABELS example
                         PASS_REGULAR_EXPRESSION "case is valid: 3 bodies")
  endif()
endif()
