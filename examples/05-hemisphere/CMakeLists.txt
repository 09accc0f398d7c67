# The ctest runs one frequency (ka = 1) at level 1 in the small box 1.25 (one solve, about a
# second) and fails if the heave or surge added mass or damping is more than 0.2 % from Hulme
# (1982): measured ≤ 4.5e-4 there (README.md), plus the table's last-digit rounding (≤ 2e-4).
cfebi_add_example(05-hemisphere SOURCES main.cpp TEST_ARGS --level 1 --ka 1.0 --box 1.25 --check 0.002)
