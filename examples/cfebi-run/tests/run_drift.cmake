# Mean drift forces ("output": {"drift": true}): runs the fixed bottom-mounted cylinder
# (examples/cases/drift_cylinder.json, a = 1, d = 5), then check_results compares the near-field
# surge drift with the MacCamy-Fuchs closed form (tests/data/maccamy_fuchs_drift.csv, d/a = 5) and
# the near field with the far field, both within 1 %, and drift.csv with results.json.
# -DRUNNER= -DCHECKER= -DCASE= -DOUT= -DDATA=tests/data
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${RUNNER}" "${CASE}" -o "${OUT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cfebi-run ${CASE} exited with ${rc}")
endif()
if(NOT EXISTS "${OUT}/drift.csv")
  message(FATAL_ERROR "cfebi-run wrote no ${OUT}/drift.csv")
endif()
get_filename_component(case_name "${CASE}" NAME_WE)
if(EXISTS "${OUT}/${case_name}.8" OR EXISTS "${OUT}/${case_name}.9")
  message(FATAL_ERROR "cfebi-run wrote WAMIT .8/.9 files without the WAMIT output")
endif()
file(READ "${CASE}" text)
string(JSON n_freq LENGTH "${text}" frequencies wavenumber)
execute_process(COMMAND "${CHECKER}" "${OUT}/results.json" --frequencies ${n_freq} --headings 1 --bodies 1
                        --drift-table "${DATA}/maccamy_fuchs_drift.csv" 5 1.0 0.01 --drift-near-far 0.01
                        --drift-csv "${OUT}/drift.csv"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_results failed on ${OUT}/results.json")
endif()
