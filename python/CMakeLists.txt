# The Python module cfebi (docs/python.md): pybind11 (Debian: pybind11-dev) for the interpreter
# CFEBI_PYTHON (default /usr/bin/python3 when it exists: Debian's, with numpy and xarray). Built
# into <build>/python/cfebi/, so that PYTHONPATH=<build>/python python3 -c "import cfebi" works;
# `cmake --install` puts the package into the interpreter's site directory (CFEBI_PYTHON_INSTALL_DIR).
# Without pybind11 or nlohmann-json (the case parser of cfebi-run) the module is skipped.
find_package(nlohmann_json 3.2 QUIET)
if(EXISTS /usr/bin/python3)
  set(default_python /usr/bin/python3)
else()
  set(default_python python3)
endif()
set(CFEBI_PYTHON ${default_python} CACHE FILEPATH "The Python interpreter the module is built for")
set(Python_EXECUTABLE ${CFEBI_PYTHON} CACHE FILEPATH "" FORCE)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT nlohmann_json_FOUND)
  message(STATUS "the Python module cfebi is NOT built: pybind11 (pybind11-dev) or nlohmann-json "
                 "(nlohmann-json3-dev) was not found (scripts/install-deps.sh)")
  return()
endif()

set(package_dir ${PROJECT_BINARY_DIR}/python/cfebi)
# The Green's functions over arrays, one object linked by the module and by the C++ reference of
# its test (src/green_points.hpp says why).
add_library(cfebi_green_points OBJECT src/green_points.cpp)
set_target_properties(cfebi_green_points PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                                    VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(cfebi_green_points PRIVATE cfebi_dev)
target_include_directories(cfebi_green_points INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The module: one translation unit over the case runner's case → study translation and the study,
# linked after that object: of the inline functions both objects hold (the Green's functions'
# constructors, tables and evaluate()), the linker keeps the first copy, green_points', the one
# the C++ reference links too. NO_EXTRAS: no link-time optimisation (it lengthens the build,
# measured 119 s against 104 s of CPU, and would merge the two objects' copies anew).
add_library(cfebi_python_objects OBJECT src/module.cpp)
set_target_properties(cfebi_python_objects PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                                      VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(cfebi_python_objects PRIVATE ${PROJECT_SOURCE_DIR}/examples/cfebi-run ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(cfebi_python_objects PRIVATE pybind11::module cfebi_dev nlohmann_json::nlohmann_json)
pybind11_add_module(cfebi_python MODULE NO_EXTRAS $<TARGET_OBJECTS:cfebi_green_points>
                    $<TARGET_OBJECTS:cfebi_python_objects>)
set_target_properties(cfebi_python PROPERTIES OUTPUT_NAME _cfebi LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python part, copied beside the extension at build time.
set(python_files __init__.py green.py netcdf.py)
set(copied)
foreach(f IN LISTS python_files)
  add_custom_command(OUTPUT ${package_dir}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/cfebi/${f} ${package_dir}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cfebi/${f})
  list(APPEND copied ${package_dir}/${f})
endforeach()
add_custom_target(cfebi_python_files ALL DEPENDS ${copied})
add_dependencies(cfebi_python cfebi_python_files)

execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE site_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
set(CFEBI_PYTHON_INSTALL_DIR ${site_dir} CACHE PATH "Where cmake --install puts the package cfebi")
install(TARGETS cfebi_python LIBRARY DESTINATION ${CFEBI_PYTHON_INSTALL_DIR}/cfebi)
foreach(f IN LISTS python_files)
  install(FILES cfebi/${f} DESTINATION ${CFEBI_PYTHON_INSTALL_DIR}/cfebi)
endforeach()

# Tests (python3-pytest, python3-xarray, python3-netcdf4): python.pytest runs tests/ with pytest.
if(CFEBI_BUILD_TESTS)
  add_executable(cfebi-green-reference tests/green_reference.cpp)
  target_sources(cfebi-green-reference PRIVATE $<TARGET_OBJECTS:cfebi_green_points>)
  target_include_directories(cfebi-green-reference PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(cfebi-green-reference PRIVATE cfebi_dev)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, xarray, netCDF4, numpy"
                  RESULT_VARIABLE have_test_packages OUTPUT_QUIET ERROR_QUIET)
  if(have_test_packages EQUAL 0)
    set(env "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
            "CFEBI_GREEN_REFERENCE=$<TARGET_FILE:cfebi-green-reference>"
            "CFEBI_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
    if(TARGET cfebi-run)
      list(APPEND env "CFEBI_RUN=$<TARGET_FILE:cfebi-run>")
    endif()
    add_test(NAME python.pytest
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "${env}" LABELS python TIMEOUT 300)
  else()
    message(STATUS "python.pytest is NOT registered: ${Python_EXECUTABLE} lacks pytest, xarray, netCDF4 or "
                   "numpy (Debian: python3-pytest python3-xarray python3-netcdf4)")
  endif()
endif()

# The notebook-style example examples/python/hemisphere_hulme.py (matplotlib): heave A33, B33 of
# the hemisphere against Hulme within 1 % (measured ≤ 0.12 % at mesh level 1), the PNG written.
if(CFEBI_BUILD_TESTS)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import matplotlib, xarray"
                  RESULT_VARIABLE have_matplotlib OUTPUT_QUIET ERROR_QUIET)
  if(have_matplotlib EQUAL 0)
    add_test(NAME example.python.hemisphere_hulme
             COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/hemisphere_hulme.py
                     -o ${CMAKE_CURRENT_BINARY_DIR}/hemisphere_hulme.png
                     --netcdf ${CMAKE_CURRENT_BINARY_DIR}/hemisphere_hulme.nc --check 0.01)
    set_tests_properties(example.python.hemisphere_hulme PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python" LABELS "example;python" TIMEOUT 120)
  endif()
endif()
