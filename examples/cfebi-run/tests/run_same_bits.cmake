# Runs cfebi-run on a case twice, with the command-line options ARGS_A and ARGS_B (lists), and
# checks that every matrix and vector of the two results.json are the same bits (--same-as with
# tolerance 0): options that change how, not what, is computed (--threads: each frequency is
# solved by the same operations whichever thread takes it; --memory-limit-gb: the frontal factors
# read back from a file).
# -DRUNNER= -DCHECKER= -DCASE= -DOUT= -DARGS_A= -DARGS_B= -DCHECK_ARGS=the checker's counts
file(REMOVE_RECURSE "${OUT}")
foreach(run IN ITEMS a b)
  if(run STREQUAL "a")
    set(args ${ARGS_A})
  else()
    set(args ${ARGS_B})
  endif()
  execute_process(COMMAND "${RUNNER}" "${CASE}" -o "${OUT}/${run}" ${args} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cfebi-run ${CASE} ${args} exited with ${rc}")
  endif()
endforeach()
execute_process(COMMAND "${CHECKER}" "${OUT}/b/results.json" ${CHECK_ARGS} --same-as "${OUT}/a/results.json" 0 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the run with ${ARGS_B} differs from the run with ${ARGS_A}")
endif()
