# Runs cfebi-run on a case with two mirror planes twice — "symmetry" left at "auto" and set to
# "none" (the mirror completion of the same fundamental mesh, solved whole) — and checks that the
# reduced run used both planes and that every matrix and vector of its results.json equals the
# unreduced run's to 1e-9 of the largest entry.
# -DRUNNER= -DCHECKER= -DCASE= -DOUT= -DCHECK_ARGS=the checker's counts
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
file(READ "${CASE}" text)
string(REPLACE "\"mesh_level\"" "\"symmetry\": \"none\", \"mesh_level\"" none "${text}")
if(none STREQUAL text)
  message(FATAL_ERROR "${CASE} has no \"mesh_level\" key to put \"symmetry\" beside")
endif()
file(WRITE "${OUT}/none.json" "${none}")
foreach(run IN ITEMS auto none)
  if(run STREQUAL "auto")
    set(case_file "${CASE}")
  else()
    set(case_file "${OUT}/none.json")
  endif()
  execute_process(COMMAND "${RUNNER}" "${case_file}" -o "${OUT}/${run}" RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cfebi-run ${case_file} exited with ${rc}")
  endif()
endforeach()
execute_process(COMMAND "${CHECKER}" "${OUT}/none/results.json" ${CHECK_ARGS} --symmetry none RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the unreduced run's results.json fails its checks")
endif()
execute_process(COMMAND "${CHECKER}" "${OUT}/auto/results.json" ${CHECK_ARGS} --symmetry xy
                        --same-as "${OUT}/none/results.json" 1e-9 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the reduced run differs from the unreduced one")
endif()
