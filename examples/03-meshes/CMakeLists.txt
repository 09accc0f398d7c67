# The check: the truncated cylinder's relative volume error at level 3 (14 quadratic elements per
# quarter arc) is below 1e-6, i.e. printed with an exponent of -07 or smaller.
cfebi_add_example(03-meshes SOURCES main.cpp
  TEST_ARGS --csv --no-vtu
  PASS_REGEX "check: truncated_cylinder level 3 relative volume error [0-9]\\.[0-9]+e-(0[7-9]|1[0-9])")

# The .vtu files read back by VTK's own XML reader (the one ParaView uses) and integrated with
# VTK's quadratic shape functions (tests/reference/check_vtu_with_vtk.py): only where a Python
# with VTK is installed (Debian: python3-vtk9), for Hex20 and Hex27.
if(CFEBI_BUILD_TESTS)
  find_program(CFEBI_VTK_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(CFEBI_VTK_PYTHON)
    execute_process(COMMAND ${CFEBI_VTK_PYTHON} -c "import vtk" RESULT_VARIABLE no_vtk OUTPUT_QUIET ERROR_QUIET)
  endif()
  if(CFEBI_VTK_PYTHON AND NOT no_vtk)
    foreach(variant IN ITEMS hex20 hex27)
      set(dir ${CMAKE_CURRENT_BINARY_DIR}/vtk-check-${variant})
      set(flag "")
      if(variant STREQUAL "hex27")
        set(flag "--hex27")
      endif()
      add_test(NAME example.03-meshes.vtk-${variant}
        COMMAND sh -c "mkdir -p '${dir}' && '$<TARGET_FILE:03-meshes>' --csv --levels 1 ${flag} --output '${dir}' > '${dir}/meshes.csv' && '${CFEBI_VTK_PYTHON}' '${PROJECT_SOURCE_DIR}/tests/reference/check_vtu_with_vtk.py' '${dir}/meshes.csv' '${dir}'/*.vtu")
      set_tests_properties(example.03-meshes.vtk-${variant} PROPERTIES LABELS "example;vtk")
    endforeach()
  else()
    message(STATUS "cfebi: no Python with VTK (python3-vtk9): the .vtu read-back test is skipped")
  endif()
endif()
