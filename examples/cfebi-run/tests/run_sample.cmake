# Runs cfebi-run on a sample case and checks its results.json with check_results.
# -DRUNNER= -DCHECKER= -DCASE= -DOUT= -DDATA=tests/data -DSAMPLE=hemisphere|truncated_cylinder|modes|box_cylinder
# The hemisphere is run with --pressures (pressures.csv is checked to integrate to X and
# ω²A + iωB); the truncated cylinder without it (no pressures.csv must be written).
file(REMOVE_RECURSE "${OUT}")
if(SAMPLE STREQUAL "hemisphere")
  set(extra --pressures)
else()
  set(extra)
endif()
execute_process(COMMAND "${RUNNER}" "${CASE}" -o "${OUT}" ${extra} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cfebi-run ${CASE} exited with ${rc}")
endif()
foreach(f IN ITEMS results.json radiation.csv excitation.csv boxes.csv motions.csv hydrostatics.csv)
  if(NOT EXISTS "${OUT}/${f}")
    message(FATAL_ERROR "cfebi-run wrote no ${OUT}/${f}")
  endif()
endforeach()
# WAMIT-format files only when asked for ("output": {"wamit": ...} or --wamit)
get_filename_component(case_name "${CASE}" NAME_WE)
file(GLOB wamit_files "${OUT}/${case_name}.*")
if(wamit_files)
  message(FATAL_ERROR "cfebi-run wrote WAMIT-format files without being asked: ${wamit_files}")
endif()
if(SAMPLE STREQUAL "hemisphere")
  # Hulme (1982) Tables 1, 2 as in tests/coupled/test_hemisphere.cpp and examples/05-hemisphere:
  # A/(ρ(2/3)πa³), B/(ρ(2/3)πa³ω) for heave, heave, surge, surge at Ka = 0.5 and 1; at
  # Ka = 0.05 the freely floating hemisphere follows the long wave.
  set(args --frequencies 3 --headings 2 --bodies 1 --long-wave ${OUT}/motions.csv 1.0 0.01
           --hemisphere 1.0 0.01 0.5 0.5861 0.3391 0.6439 0.0987
           --hemisphere 1.0 0.01 1.0 0.4284 0.2484 0.5740 0.3535
           --symmetric 1e-3 --haskind 0.01 --axisymmetric 1e-3 --energy 0.01
           --pressures ${OUT}/pressures.csv 1e-10)
elseif(SAMPLE STREQUAL "catamaran")
  # the catamaran of examples/10-catamaran (its level 1, T = 3 s, beam seas: A33 = 427.64 kg,
  # |ξ3| = 0.7215 there): the combined heave (mode 14) is the hulls' heaves; the hulls joined by
  # the stiff coupling move as the rigid structure (its heave q = half the combined mode's
  # motion, heave0 + heave1), whose heave is decoupled: mass 2ρV and
  # C33 = 2ρgA_w of the closed forms (V = 0.113764 m³ per hull: pontoon 0.1017, columns
  # 4π(0.08)²·0.15; A_w = 4π(0.08)² m², mesh errors 1e-6)
  set(args --frequencies 1 --headings 1 --bodies 2 --modes 18 --symmetric 1e-6 --haskind 0.01
           --combination 14 2 8 1 1 --rigid-heave 14 2 227.5274 1577.934 1e-4)
elseif(SAMPLE STREQUAL "modes")
  # two hemispheres, a bending mode (order 2) of body 0, the split mode body0:sway - body1:sway
  # (mode 13), a spring between the bodies' sways
  set(args --frequencies 1 --headings 2 --bodies 2 --modes 14 --symmetric 1e-3 --haskind 0.01
           --combination 13 1 7 1 -1)
elseif(SAMPLE STREQUAL "box_cylinder")
  # van Oortmerssen's box and cylinder (examples/09-box-cylinder): two free bodies, 12 modes;
  # reciprocity across the bodies and Haskind against direct (measured 3.9e-6 and 3.2e-6)
  set(args --frequencies 2 --headings 1 --bodies 2 --symmetric 1e-4 --haskind 1e-4)
else()
  if(EXISTS "${OUT}/pressures.csv")
    message(FATAL_ERROR "cfebi-run wrote ${OUT}/pressures.csv without --pressures")
  endif()
  if(EXISTS "${OUT}/drift.csv")
    message(FATAL_ERROR "cfebi-run wrote ${OUT}/drift.csv without being asked for the drift forces")
  endif()
  # eigenfunction matching (tests/reference/truncated_cylinder_emm.py, case "deep": a = T = 1,
  # d = 3) at ka = 0.5 and 1
  set(args --frequencies 2 --headings 1 --bodies 1 --symmetric 1e-3 --haskind 0.01 --energy 0.01
           --table ${DATA}/truncated_cylinder_emm.csv deep 1.0 0.01)
endif()
execute_process(COMMAND "${CHECKER}" "${OUT}/results.json" ${args} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_results failed on ${OUT}/results.json")
endif()
