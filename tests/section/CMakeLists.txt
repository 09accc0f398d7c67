# The two-dimensional coupled method (sections in the (x, z) plane): meshes, FE region, the coupled solve.
file(GLOB section_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
cfebi_add_test(test_section SOURCES ${section_test_sources})
