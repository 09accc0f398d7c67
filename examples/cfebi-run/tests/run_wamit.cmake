# WAMIT-format output (docs/case-file.md, "WAMIT-format output").
# -DRUNNER= -DREADER= -DCASE= -DOUT= [-DPUBLISHED=stem -DMODES=1,3,5 -DTOL_MOD= -DTOL_PHASE=]
# Runs cfebi-run on CASE, then wamit_reader reads DIR/<case>.1 .2 .3 .4 .hst (and .8 .9 when the
# case asks for the drift forces, as tests/cases/wamit.json does) back, undoes the
# scaling and the conjugation and compares with results.json and hydrostatics.csv to 1e-9.
# Without PUBLISHED the case asks for the files itself ("output": {"wamit": {"ulen": L}}, L read
# from the case file), and the progress lines on stderr are checked; with PUBLISHED the files are
# asked for by --wamit (ULEN 1) and STEM.3, STEM.hst are compared with the published WAMIT files.
file(REMOVE_RECURSE "${OUT}")
get_filename_component(name "${CASE}" NAME_WE)
if(PUBLISHED)
  set(extra --wamit)
  set(ulen 1)
else()
  set(extra)
  file(READ "${CASE}" text)
  string(JSON ulen GET "${text}" output wamit ulen)
endif()
execute_process(COMMAND "${RUNNER}" "${CASE}" -o "${OUT}" ${extra} RESULT_VARIABLE rc ERROR_VARIABLE err)
message(STATUS "${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cfebi-run ${CASE} exited with ${rc}")
endif()
set(extensions 1 2 3 4 hst)
if(NOT PUBLISHED)
  list(APPEND extensions 8 9)  # the case asks for the drift forces too
endif()
foreach(ext IN ITEMS ${extensions})
  if(NOT EXISTS "${OUT}/${name}.${ext}")
    message(FATAL_ERROR "cfebi-run wrote no ${OUT}/${name}.${ext}")
  endif()
endforeach()
execute_process(COMMAND "${READER}" round-trip "${OUT}/results.json" "${OUT}/hydrostatics.csv" "${OUT}/${name}" ${ulen} 1e-9
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the WAMIT files of ${CASE} do not read back to results.json")
endif()
if(PUBLISHED)
  execute_process(COMMAND "${READER}" compare "${PUBLISHED}" "${OUT}/${name}" ${MODES} ${TOL_MOD} ${TOL_PHASE} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${OUT}/${name}.3 or .hst differs from the published ${PUBLISHED}")
  endif()
else()
  # progress: one line per frequency (stderr is not a terminal here), [i/n] first; i counts the
  # solved frequencies, which finish in either order on several threads (omega 1.5 and 2)
  foreach(line IN ITEMS "cfebi-run: \\[1/2\\] omega = (1\\.5|2) rad/s, k = [0-9.]+ 1/m: [0-9.]+ s; 50 % done, elapsed [0-9.]+ s, about [0-9.]+ s left\n"
                        "cfebi-run: \\[2/2\\] omega = (1\\.5|2) rad/s, k = [0-9.]+ 1/m: [0-9.]+ s; 100 % done, elapsed [0-9.]+ s, about 0\\.0 s left\n")
    if(NOT err MATCHES "${line}")
      message(FATAL_ERROR "no progress line matching '${line}' on stderr")
    endif()
  endforeach()
  if(err MATCHES "\r")
    message(FATAL_ERROR "a carriage return on stderr, which is not a terminal")
  endif()
endif()
