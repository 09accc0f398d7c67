# Runs cfebi-run on a case with --threads 1 and --threads 3 and checks that every matrix and
# vector of the two results.json are the same bits (--same-as with tolerance 0): each frequency is
# solved by the same operations whichever thread takes it (hydro::Study::threads).
# -DRUNNER= -DCHECKER= -DCASE= -DOUT= -DCHECK_ARGS=the checker's counts
file(REMOVE_RECURSE "${OUT}")
foreach(threads IN ITEMS 1 3)
  execute_process(COMMAND "${RUNNER}" "${CASE}" -o "${OUT}/threads-${threads}" --threads ${threads} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cfebi-run ${CASE} --threads ${threads} exited with ${rc}")
  endif()
endforeach()
execute_process(COMMAND "${CHECKER}" "${OUT}/threads-3/results.json" ${CHECK_ARGS}
                        --same-as "${OUT}/threads-1/results.json" 0 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the run on 3 threads differs from the run on 1")
endif()
