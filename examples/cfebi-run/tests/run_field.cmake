# Runs cfebi-run on tests/cases/field_points.json ("output": {"field_points": ...}) and checks
# field.csv with check_results --field: every frequency, problem and point, and the heave damping
# from the far-field elevation against results.json's B33 (docs/field-output.md, "Energy check").
# -DRUNNER= -DCHECKER= -DCASE= -DOUT=
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${RUNNER}" "${CASE}" -o "${OUT}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cfebi-run ${CASE} exited with ${rc}")
endif()
execute_process(COMMAND "${CHECKER}" "${OUT}/results.json" --frequencies 1 --headings 1 --bodies 1
                        --field "${OUT}/field.csv" 2e-3 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_results failed on ${OUT}/field.csv")
endif()
