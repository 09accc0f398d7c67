# Flags and helpers for cfebi's own tests, benchmarks and examples (never for consumers).

add_library(cfebi_dev INTERFACE)
target_link_libraries(cfebi_dev INTERFACE cfebi::cfebi)
target_compile_options(cfebi_dev INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports its own AVX-512 intrinsics as (maybe-)uninitialised once Eigen's complex
# kernels inline them (GCC bug 105593, fixed in GCC 13): read <immintrin.h> first, under a
# diagnostic pragma (cmake/cfebi_gcc12_intrinsics.hpp), so our code keeps both warnings.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(cfebi_dev INTERFACE
    "SHELL:-include ${PROJECT_SOURCE_DIR}/cmake/cfebi_gcc12_intrinsics.hpp")
endif()
if(CFEBI_NATIVE)
  target_compile_options(cfebi_dev INTERFACE -march=native)
endif()
# Sanitizer build: every UBSan check stops the test, except alignment, which is recoverable so that
# cmake/cfebi_ubsan.supp can suppress it inside Eigen's packet headers (see that file); the
# tests' UBSAN_OPTIONS make unsuppressed alignment errors fatal too.
# -O1 -g1 (line tables only) after the build type's flags: the instrumented template-heavy tests
# compile in half the time of -O2 -g (measured: 126 s against 266 s for a tests/coupled file) and
# still report file:line. -fexpensive-optimizations brings back GCC's a·b + c → FMA contraction,
# which plain -O1 leaves out: without it the rounding differs from the Release build's enough to
# move the accuracy tests (a float LDLᵀ backward error of 1.37e-6 against the project's 1e-6).
if(CFEBI_SANITIZE)
  target_compile_options(cfebi_dev INTERFACE -O1 -fexpensive-optimizations -g1
                                             -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all -fsanitize-recover=alignment)
  target_link_options(cfebi_dev INTERFACE -fsanitize=address,undefined)
endif()
set(CFEBI_UBSAN_OPTIONS
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=${PROJECT_SOURCE_DIR}/cmake/cfebi_ubsan.supp")
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every sub-folder of tests/, bench/ and examples/ that has a CMakeLists.txt is added, so that
# the parts of the library can grow without editing a shared list. CFEBI_ONLY (a list of folder
# names, e.g. -DCFEBI_ONLY="bie;core") restricts a developer build to those folders.
set(CFEBI_ONLY "" CACHE STRING "Only these test/example folders (empty: all)")
function(cfebi_add_subdirectories)
  file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
       ${CMAKE_CURRENT_SOURCE_DIR}/*)
  list(SORT children)
  foreach(child IN LISTS children)
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child}
       AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
      if(CFEBI_ONLY AND NOT child IN_LIST CFEBI_ONLY)
        continue()
      endif()
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()

# cfebi_add_test(<name> SOURCES a.cpp b.cpp [LIBS x y]) — one Catch2 executable per folder,
# its cases registered one by one with catch_discover_tests so that ctest lists them and their
# tags become ctest labels ([slow] → label slow, excluded from the default run).
function(cfebi_add_test name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE cfebi_dev cfebi_test_main ${arg_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    CFEBI_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data" CFEBI_ENABLE_ASSERT=1)
  catch_discover_tests(${name} PROPERTIES ENVIRONMENT "${CFEBI_UBSAN_OPTIONS}")
  # Debian's Catch2 2.13.10 has no ADD_TAGS_AS_LABELS: label the discovered cases at ctest time,
  # every case with the test folder's name and the cases tagged [slow] with `slow`, so that the
  # default run `ctest -LE slow` leaves the convergence studies out.
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake CONTENT "
file(GLOB lists \"${CMAKE_CURRENT_BINARY_DIR}/${name}_tests-*.cmake\")
foreach(list_file IN LISTS lists)
  file(STRINGS \"\${list_file}\" lines REGEX \"^add_test\\\\( \\\\[==\\\\[\")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE \"^add_test\\\\( \\\\[==\\\\[([^]]*)\\\\]==\\\\].*\" \"\\\\1\" case_name \"\${line}\")
    set_tests_properties(\"\${case_name}\" PROPERTIES LABELS ${folder})
  endforeach()
endforeach()
execute_process(COMMAND \"$<TARGET_FILE:${name}>\" [slow] --list-test-names-only
                OUTPUT_VARIABLE slow_names RESULT_VARIABLE rc)
string(REPLACE \"\\n\" \";\" slow_names \"\${slow_names}\")
foreach(case_name IN LISTS slow_names)
  if(case_name)
    set_tests_properties(\"\${case_name}\" PROPERTIES LABELS \"${folder};slow\")
  endif()
endforeach()
")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
endfunction()

# cfebi_add_bench(<name> SOURCES a.cpp [LIBS x]) — Google Benchmark binary.
function(cfebi_add_bench name)
  cmake_parse_arguments(arg "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE cfebi_dev benchmark::benchmark ${arg_LIBS})
endfunction()

# cfebi_add_example(<name> SOURCES main.cpp [LIBS x] [TEST_ARGS ...] [PASS_REGEX re])
# builds an example and registers a ctest that runs it (label example).
function(cfebi_add_example name)
  cmake_parse_arguments(arg "" "PASS_REGEX" "SOURCES;LIBS;TEST_ARGS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE cfebi_dev ${arg_LIBS})
  if(CFEBI_BUILD_TESTS)
    add_test(NAME example.${name} COMMAND ${name} ${arg_TEST_ARGS})
    set_tests_properties(example.${name} PROPERTIES LABELS example
                                                    ENVIRONMENT "${CFEBI_UBSAN_OPTIONS}")
    if(arg_PASS_REGEX)
      set_tests_properties(example.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${arg_PASS_REGEX}")
    endif()
  endif()
endfunction()
