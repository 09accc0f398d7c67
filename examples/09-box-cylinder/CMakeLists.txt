# ctest example.09-box-cylinder: see docs/examples/09-box-cylinder.md for the measured values.
cfebi_add_example(09-box-cylinder SOURCES main.cpp
                  TEST_ARGS --level 1 --omegas 2 --headings 8 --response-omegas 3.5,4.5 --refine 0 --check 1e-3)
