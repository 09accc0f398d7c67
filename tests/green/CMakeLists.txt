# Wave Green's functions: one executable; each kernel's tests are their own test_*.cpp here
# (finite depth, deep water, 2D), picked up by the glob so that nobody edits a shared list.
file(GLOB green_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
cfebi_add_test(test_green SOURCES ${green_test_sources})

# The SIMD finite-depth series and the deep-water evaluate_many once more for AVX2+FMA without
# AVX-512 (-mno-avx512f wins over -march=native in GCC; 4 lanes), as tests/special does for the
# batch special functions.
# Not in the sanitizer build (the native-width build of the same source is instrumented there).
if(NOT CFEBI_SANITIZE)
  cfebi_add_test(test_green_simd_avx2 SOURCES test_finite_depth_batch.cpp test_infinite_depth_table.cpp)
  target_compile_options(test_green_simd_avx2 PRIVATE -mno-avx512f -mavx2 -mfma)
  target_compile_definitions(test_green_simd_avx2 PRIVATE CFEBI_SIMD_LABEL="avx2" CFEBI_SIMD_TAG="[avx2]")
endif()
