# ctest example.09-box-cylinder: level 1, omega = 2 rad/s, 8 headings, the enclosing box, the
# responses at omega = 3.5 and 4.5 rad/s (no refinement). Fails if an identity exceeds 1e-2 (A, B
# symmetric over all 12 modes, Haskind against direct, the energy relation, the mesh's C33; measured
# largest 1.6e-3, the enclosing box's B symmetry, 3.2e-5 for the separate boxes) or if the enclosing
# box differs from the separate boxes by more than 0.2 (measured 0.149: B box surge-box heave,
# 1 % of the largest B; 4.4e-2 at level 2, 1.8e-2 at level 3). Measured 11.1 s of processor time
# (32 s wall on the loaded 2-core machine), 236 MB.
cfebi_add_example(09-box-cylinder SOURCES main.cpp
                  TEST_ARGS --level 1 --omegas 2 --headings 8 --response-omegas 3.5,4.5 --refine 0
                            --check 1e-2 --agreement 0.2)
if(CFEBI_BUILD_TESTS)
  # ctest cfebi-run.box_cylinder: the case runner solves examples/cases/box_cylinder.json (the
  # example's separate boxes, mesh_level 1: generator level 1 with the runner's bottom-edge
  # grading, 9430 nodes; omega = 2 and 4 rad/s, heading 0) and check_results reads results.json:
  # its keys and shapes, A and B symmetric and Haskind against direct within 1e-4 (measured 3.9e-6
  # and 3.2e-6). Measured 13.6 s of processor time (65 s wall on the loaded 2-core machine).
  find_package(nlohmann_json 3.2 QUIET)  # as examples/cfebi-run: the runner exists only with it
  # (and only in a build that has examples/cfebi-run: it is added after this folder)
  if(nlohmann_json_FOUND AND (NOT CFEBI_ONLY OR "cfebi-run" IN_LIST CFEBI_ONLY))
    add_test(NAME cfebi-run.box_cylinder
             COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:cfebi-run>
                     -DCHECKER=$<TARGET_FILE:cfebi-run-check>
                     -DCASE=${PROJECT_SOURCE_DIR}/examples/cases/box_cylinder.json
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/box_cylinder -DSAMPLE=box_cylinder
                     -DDATA=${PROJECT_SOURCE_DIR}/tests/data
                     -P ${PROJECT_SOURCE_DIR}/examples/cfebi-run/tests/run_sample.cmake)
    set_tests_properties(cfebi-run.box_cylinder PROPERTIES LABELS example TIMEOUT 300)
  endif()
endif()
