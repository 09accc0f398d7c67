# libFuzzer harnesses (clang++ only; -DCFEBI_FUZZ=ON): the case-file parser and the gmsh reader.
# Each is built with ASan+UBSan. The ctests fuzz.*.regressions replay the seed corpus and every
# input that once failed (tests/fuzz/regressions/) with -runs=0: each must be refused cleanly.
# A fuzzing run (CI: 60 s each) is
#   build-fuzz/tests/fuzz/fuzz_case_file -max_total_time=60 -dict=tests/fuzz/case_file.dict <corpus dir>
# (docs/case-file.md, "Fuzzing").
if(NOT CFEBI_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CFEBI_FUZZ needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(nlohmann_json 3.2 REQUIRED)
foreach(harness IN ITEMS fuzz_case_file fuzz_gmsh)
  add_executable(${harness} ${harness}.cpp)
  target_link_libraries(${harness} PRIVATE cfebi::cfebi)
  target_compile_options(${harness} PRIVATE -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                                            -fno-omit-frame-pointer)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_link_libraries(fuzz_case_file PRIVATE nlohmann_json::nlohmann_json)

foreach(name IN ITEMS case_file gmsh)
  add_test(NAME fuzz.${name}.regressions
           COMMAND fuzz_${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz.${name}.regressions PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
