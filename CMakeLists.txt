cmake_minimum_required(VERSION 3.25)
project(cfebi VERSION 0.1.0
  DESCRIPTION "Coupled finite-element / boundary-integral method for water-wave loads"
  LANGUAGES CXX)

set(CFEBI_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(CFEBI_TOP_LEVEL ON)
endif()

option(CFEBI_BUILD_TESTS    "Build the Catch2 test suite"        ${CFEBI_TOP_LEVEL})
option(CFEBI_BUILD_BENCH    "Build the Google Benchmark kernels" ${CFEBI_TOP_LEVEL})
option(CFEBI_BUILD_EXAMPLES "Build the examples and cfebi-run"   ${CFEBI_TOP_LEVEL})
option(CFEBI_NATIVE         "Compile tests/bench/examples with -march=native" ON)
option(CFEBI_SANITIZE       "Compile tests/examples with ASan+UBSan" OFF)
option(CFEBI_FUZZ           "Build the libFuzzer harnesses of tests/fuzz (clang++ only)" OFF)
# The Python module (docs/python.md) reads the case through examples/cfebi-run's headers; not in
# sanitizer or fuzzing builds (an instrumented extension cannot load into an uninstrumented python).
set(cfebi_python_default ${CFEBI_TOP_LEVEL})
if(CFEBI_SANITIZE OR CFEBI_FUZZ OR NOT CFEBI_BUILD_EXAMPLES)
  set(cfebi_python_default OFF)
endif()
option(CFEBI_BUILD_PYTHON   "Build the Python module (pybind11, docs/python.md)" ${cfebi_python_default})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(xsimd 8 REQUIRED)
include(cmake/cfebiXsimdShim.cmake)

# ---------------------------------------------------------------------------------------------
# The library: header only.
include(GNUInstallDirs)
add_library(cfebi INTERFACE)
add_library(cfebi::cfebi ALIAS cfebi)
target_include_directories(cfebi INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(cfebi INTERFACE cxx_std_20)
target_link_libraries(cfebi INTERFACE Eigen3::Eigen xsimd)

# ---------------------------------------------------------------------------------------------
# Install + export: find_package(cfebi CONFIG REQUIRED) from an install prefix.
include(CMakePackageConfigHelpers)
set(CFEBI_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/cfebi)
install(DIRECTORY include/cfebi DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS cfebi EXPORT cfebiTargets)
install(EXPORT cfebiTargets NAMESPACE cfebi:: DESTINATION ${CFEBI_CMAKE_DIR})
configure_package_config_file(cmake/cfebiConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cfebiConfig.cmake INSTALL_DESTINATION ${CFEBI_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cfebiConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/cfebiConfig.cmake ${PROJECT_BINARY_DIR}/cfebiConfigVersion.cmake
  cmake/cfebiXsimdShim.cmake DESTINATION ${CFEBI_CMAKE_DIR})

# ---------------------------------------------------------------------------------------------
# Developer targets: warnings, -march, sanitizers live here, never on the library target.
if(CFEBI_BUILD_TESTS OR CFEBI_BUILD_BENCH OR CFEBI_BUILD_EXAMPLES OR CFEBI_BUILD_PYTHON)
  include(cmake/cfebiDevelopment.cmake)
endif()
if(CFEBI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CFEBI_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(CFEBI_BUILD_EXAMPLES)
  if(CFEBI_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(examples)
endif()
if(CFEBI_BUILD_PYTHON)
  if(CFEBI_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(python)   # docs/python.md; skipped without pybind11
endif()
