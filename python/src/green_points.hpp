#pragma once
// G, ∂G/∂R, ∂G/∂z, ∂G/∂ζ of the wave Green's functions at n points (R[i], z[i], ζ[i]): out[i],
// out[n + i], out[2n + i], out[3n + i]; and the functions' construction (their series
// coefficients, tables). Compiled once (green_points.cpp) into an object that both the module and
// tests/green_reference.cpp link, so that Python's values are the C++ ones bit for bit: the same
// header code compiled in two translation units may round differently (GCC contracts a·b + c into
// FMAs where it inlines; measured: 1 ulp at 6 % of the points for evaluate() alone, 26 % with the
// constructors in different translation units).

#include <cfebi/green/finite_depth.hpp>
#include <cfebi/green/infinite_depth.hpp>

#include <complex>
#include <cstddef>

namespace cfebi_python {

cfebi::green::FiniteDepthGreen finite_depth_green(double nu, double depth);
cfebi::green::InfiniteDepthGreen infinite_depth_green(double nu);

void evaluate_points(const cfebi::green::FiniteDepthGreen& g, const double* R, const double* z,
                     const double* zeta, std::ptrdiff_t n, std::complex<double>* out);
void evaluate_points(const cfebi::green::InfiniteDepthGreen& g, const double* R, const double* z,
                     const double* zeta, std::ptrdiff_t n, std::complex<double>* out);

}  // namespace cfebi_python
