# cfebi-run, the case runner (docs/case-file.md). It alone needs nlohmann-json (Debian:
# nlohmann-json3-dev, scripts/install-deps.sh); without it the runner is skipped.
find_package(nlohmann_json 3.2 QUIET)
if(NOT nlohmann_json_FOUND)
  message(WARNING "cfebi-run is NOT built: nlohmann-json was not found (install nlohmann-json3-dev, "
                  "see scripts/install-deps.sh, or set nlohmann_json_DIR)")
  return()
endif()

# The example's own ctest reads and checks both sample cases and builds their meshes (--check).
cfebi_add_example(cfebi-run SOURCES main.cpp LIBS nlohmann_json::nlohmann_json
                  TEST_ARGS ${PROJECT_SOURCE_DIR}/examples/cases/hemisphere.json --check
                  PASS_REGEX "case is valid")

if(CFEBI_BUILD_TESTS)
  add_executable(cfebi-run-check tests/check_results.cpp)
  target_link_libraries(cfebi-run-check PRIVATE cfebi_dev nlohmann_json::nlohmann_json)
  # Sample cases: run, then check results.json (keys, shapes; hemisphere: A33, B33 vs Hulme;
  # modes: generalised, combined modes and a coupling between two hemispheres; catamaran: the
  # rigid catamaran of two hulls, examples/10-catamaran, one period).
  foreach(sample IN ITEMS hemisphere truncated_cylinder modes catamaran)
    if(sample STREQUAL "modes")
      set(case_file ${CMAKE_CURRENT_SOURCE_DIR}/tests/cases/two_bodies_modes.json)
    else()
      set(case_file ${PROJECT_SOURCE_DIR}/examples/cases/${sample}.json)
    endif()
    add_test(NAME cfebi-run.${sample}
             COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:cfebi-run>
                     -DCHECKER=$<TARGET_FILE:cfebi-run-check>
                     -DCASE=${case_file}
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${sample} -DSAMPLE=${sample}
                     -DDATA=${PROJECT_SOURCE_DIR}/tests/data
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_sample.cmake)
    set_tests_properties(cfebi-run.${sample} PROPERTIES LABELS example TIMEOUT 300)
  endforeach()
  # Mean drift forces: the fixed bottom-mounted cylinder (a = 1, d = 5, mesh level 1, ka = 0.4 …
  # 2): near-field surge against the MacCamy-Fuchs closed form and near against far field, each
  # within 1 % (measured ≤ 0.05 % and ≤ 0.05 %), drift.csv against results.json.
  add_test(NAME cfebi-run.drift
           COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:cfebi-run> -DCHECKER=$<TARGET_FILE:cfebi-run-check>
                   -DCASE=${PROJECT_SOURCE_DIR}/examples/cases/drift_cylinder.json
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/drift -DDATA=${PROJECT_SOURCE_DIR}/tests/data
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_drift.cmake)
  set_tests_properties(cfebi-run.drift PROPERTIES LABELS example TIMEOUT 120)
  # Symmetry: the two-hemisphere case (planes x = 0 and y = 0, the hemispheres mirror twins in
  # y = 0; a bending mode of one body, a coupling, a combined mode) solved with "auto" equals the
  # same case with "symmetry": "none" to 1e-9 (measured ≤ 2e-14 by tests/coupled/test_symmetric_system).
  add_test(NAME cfebi-run.symmetry
           COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:cfebi-run> -DCHECKER=$<TARGET_FILE:cfebi-run-check>
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/tests/cases/two_bodies_modes.json
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/symmetry
                   "-DCHECK_ARGS=--frequencies;1;--headings;2;--bodies;2;--modes;14"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_symmetry.cmake)
  set_tests_properties(cfebi-run.symmetry PROPERTIES LABELS example TIMEOUT 300)
  # Threads: the hemisphere sample (3 frequencies) on 1 and 3 threads; the frontal factors out of
  # core (--memory-limit-gb) against in memory: the same bits.
  foreach(variant IN ITEMS threads memory_limit)
    if(variant STREQUAL "threads")
      set(args_a "--threads;1")
      set(args_b "--threads;3")
    else()
      set(args_a "--threads;1")
      set(args_b "--threads;1;--memory-limit-gb;0.05")
    endif()
    add_test(NAME cfebi-run.${variant}
             COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:cfebi-run> -DCHECKER=$<TARGET_FILE:cfebi-run-check>
                     -DCASE=${PROJECT_SOURCE_DIR}/examples/cases/hemisphere.json
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${variant} "-DARGS_A=${args_a}" "-DARGS_B=${args_b}"
                     "-DCHECK_ARGS=--frequencies;3;--headings;2;--bodies;1"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_same_bits.cmake)
    set_tests_properties(cfebi-run.${variant} PROPERTIES LABELS example TIMEOUT 300)
  endforeach()
  # An interrupted sweep (stopped after two of three frequencies) resumed with --resume: the
  # same bits as the uninterrupted run; another case's --resume refused.
  add_test(NAME cfebi-run.resume
           COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:cfebi-run> -DCHECKER=$<TARGET_FILE:cfebi-run-check>
                   -DCASE=${PROJECT_SOURCE_DIR}/examples/cases/hemisphere.json
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/resume
                   "-DCHECK_ARGS=--frequencies;3;--headings;2;--bodies;1"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_resume.cmake)
  set_tests_properties(cfebi-run.resume PROPERTIES LABELS example TIMEOUT 300)
  add_test(NAME cfebi-run.mesh_file
           COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:cfebi-run> -DCHECKER=$<TARGET_FILE:cfebi-run-check>
                   -DCASE=${PROJECT_SOURCE_DIR}/examples/cases/hemisphere.json
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/mesh_file
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_mesh_file.cmake)
  set_tests_properties(cfebi-run.mesh_file PROPERTIES LABELS example TIMEOUT 300)
  # Field output ("output": {"field_points": ...} → field.csv): rows, and B33 from the far field.
  add_test(NAME cfebi-run.field_points
           COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:cfebi-run> -DCHECKER=$<TARGET_FILE:cfebi-run-check>
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/tests/cases/field_points.json
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/field_points
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_field.cmake)
  set_tests_properties(cfebi-run.field_points PROPERTIES LABELS example TIMEOUT 300)
  # WAMIT-format output: the files read back to results.json to 1e-9 (two bodies, a bending and a
  # combined mode, ULEN 2.5, two frequencies and headings; and the progress lines); the hemisphere
  # of WEC-Sim's published WAMIT run (tests/data/wamit/README.md) with --wamit: |X| of surge,
  # heave, pitch, A and B of those modes and C33, C44, C55 within 1 %, phases within 0.25 deg
  # (measured ≤ 0.17 %, 0.38 %, 0.13 %, 0.03 deg: two discretisations, each within ~0.2 %).
  add_executable(cfebi-run-wamit-reader tests/wamit_reader.cpp)
  target_link_libraries(cfebi-run-wamit-reader PRIVATE cfebi_dev nlohmann_json::nlohmann_json)
  add_test(NAME cfebi-run.wamit
           COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:cfebi-run> -DREADER=$<TARGET_FILE:cfebi-run-wamit-reader>
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/tests/cases/wamit.json
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/wamit
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_wamit.cmake)
  set_tests_properties(cfebi-run.wamit PROPERTIES LABELS example TIMEOUT 60)
  add_test(NAME cfebi-run.wamit_published
           COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:cfebi-run> -DREADER=$<TARGET_FILE:cfebi-run-wamit-reader>
                   -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/tests/cases/wamit_sphere.json
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/wamit_published
                   -DPUBLISHED=${PROJECT_SOURCE_DIR}/tests/data/wamit/wec_sim_sphere -DMODES=1,3,5
                   -DTOL_MOD=0.01 -DTOL_PHASE=0.25
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_wamit.cmake)
  set_tests_properties(cfebi-run.wamit_published PROPERTIES LABELS example TIMEOUT 60)
  # Irregular frequencies (--check only): the given box 1.5 has ν_11 = 1.5162 (m = n = 1, the
  # even-x/even-y class), within 5 % of k = 1.52, and is reported; the automatic box avoids it.
  add_test(NAME cfebi-run.irregular_given_box
           COMMAND cfebi-run ${CMAKE_CURRENT_SOURCE_DIR}/tests/cases/irregular_given_box.json --check)
  set_tests_properties(cfebi-run.irregular_given_box PROPERTIES LABELS example
    PASS_REGULAR_EXPRESSION "frequency 1\\) is within 5 % of the irregular frequency 3\\.8[0-9]* rad/s \\(m = 1, n = 1, even-x/even-y\\)")
  add_test(NAME cfebi-run.irregular_automatic_box
           COMMAND cfebi-run ${CMAKE_CURRENT_SOURCE_DIR}/tests/cases/irregular_automatic_box.json --check)
  set_tests_properties(cfebi-run.irregular_automatic_box PROPERTIES LABELS example
    PASS_REGULAR_EXPRESSION "case is valid: .* 0 irregular-frequency warnings")
  # Bad input: exit code 2, a message matching the regular expression in tests/bad/<name>.expect
  # (it names the key and the problem), and the output directory untouched (run_bad.cmake).
  file(GLOB bad_cases RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/tests/bad ${CMAKE_CURRENT_SOURCE_DIR}/tests/bad/*.json)
  foreach(bad IN LISTS bad_cases)
    get_filename_component(name ${bad} NAME_WE)
    add_test(NAME cfebi-run.bad.${name}
             COMMAND ${CMAKE_COMMAND} -DRUNNER=$<TARGET_FILE:cfebi-run>
                     -DCASE=${CMAKE_CURRENT_SOURCE_DIR}/tests/bad/${bad}
                     -DEXPECT_FILE=${CMAKE_CURRENT_SOURCE_DIR}/tests/bad/${name}.expect
                     -DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/bad-${name}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_bad.cmake)
    set_tests_properties(cfebi-run.bad.${name} PROPERTIES LABELS example TIMEOUT 60)
  endforeach()
endif()
