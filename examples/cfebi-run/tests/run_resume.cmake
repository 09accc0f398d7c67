# An interrupted sweep resumed: the case run whole; the same case stopped (as if killed: no
# cleanup, CFEBI_RUN_ABORT_AFTER) once two frequencies are saved, then continued with --resume;
# the resumed results.json equals the whole run's bit for bit (--same-as 0: with the pressures and
# the drift forces, which the partial files carry) and so do its CSV tables. A --resume of
# another case (another mesh level) is refused, naming the file, before
# the output folder is touched.
# -DRUNNER= -DCHECKER= -DCASE= -DOUT= -DCHECK_ARGS=the checker's counts
file(REMOVE_RECURSE "${OUT}")
set(common "${CASE}" --threads 1 --pressures --drift)
execute_process(COMMAND "${RUNNER}" ${common} -o "${OUT}/whole" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the whole run exited with ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env CFEBI_RUN_ABORT_AFTER=2 "${RUNNER}" ${common} -o "${OUT}/resumed"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 3 OR EXISTS "${OUT}/resumed/results.json")
  message(FATAL_ERROR "the interrupted run exited with ${rc} (expected 3) or left a results.json:\n${err}")
endif()
foreach(i 0 1)
  if(NOT EXISTS "${OUT}/resumed/partial/frequency-${i}.json")
    message(FATAL_ERROR "frequency ${i} was not saved before the stop")
  endif()
endforeach()
if(EXISTS "${OUT}/resumed/partial/frequency-2.json" OR NOT err MATCHES "\\[2/3\\]" OR err MATCHES "\\[3/3\\]")
  message(FATAL_ERROR "the run stopped at the wrong place:\n${err}")
endif()
execute_process(COMMAND "${RUNNER}" ${common} -o "${OUT}/resumed" --resume RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "--resume: 2 of 3 frequencies saved" OR NOT err MATCHES "\\[3/3\\]")
  message(FATAL_ERROR "the resumed run exited with ${rc}:\n${err}")
endif()
execute_process(COMMAND "${CHECKER}" "${OUT}/resumed/results.json" ${CHECK_ARGS}
                        --same-as "${OUT}/whole/results.json" 0 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the resumed run's results.json differs from the whole run's")
endif()
foreach(table IN ITEMS radiation.csv excitation.csv motions.csv pressures.csv drift.csv)
  file(SHA256 "${OUT}/whole/${table}" a)
  file(SHA256 "${OUT}/resumed/${table}" b)
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "the resumed run's ${table} differs from the whole run's")
  endif()
endforeach()
execute_process(COMMAND "${RUNNER}" ${common} -o "${OUT}/resumed" --resume --mesh-level 2 RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--resume: .*frequency-0\\.json: belongs to another case")
  message(FATAL_ERROR "a resume of another case was not refused (exit ${rc}):\n${err}")
endif()
if(NOT EXISTS "${OUT}/resumed/results.json")
  message(FATAL_ERROR "the refused resume touched the output folder (results.json is gone)")
endif()
