# ctest example.10-catamaran: level 1 (axial cell ratio 3, the default), one period (3 s), beam seas
# only; fails if any identity exceeds 1e-4: A and B symmetric, the structure's combined-mode A, B
# equal to Tᵀ A T, Tᵀ B T, Haskind against direct, the stiff-coupling heave RAO against the
# combined-mode one, and the mesh's heave restoring against ρ g A_w. Measured at that level over
# periods 2 ... 20 s (docs/examples/10-catamaran.md): at most 4.4e-6 (Haskind) and 9.8e-6 (C33,
# the columns' arcs), so 1e-4 leaves a factor 10. Measured 52 s (wall = CPU, one core), 2.1 GB.
cfebi_add_example(10-catamaran SOURCES main.cpp TEST_ARGS --level 1 --periods 3 --headings 1 --check 1e-4)
