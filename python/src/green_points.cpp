#include "green_points.hpp"

namespace cfebi_python {
namespace {

template <class Green>
void evaluate_all(const Green& g, const double* R, const double* z, const double* zeta,
                  std::ptrdiff_t n, std::complex<double>* out)
{
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const cfebi::green::GreenValue<double> v = g.evaluate(R[i], z[i], zeta[i]);
    out[i] = v.value;
    out[n + i] = v.d_dR;
    out[2 * n + i] = v.d_dz;
    out[3 * n + i] = v.d_dzeta;
  }
}

}  // namespace

cfebi::green::FiniteDepthGreen finite_depth_green(double nu, double depth)
{
  return cfebi::green::FiniteDepthGreen(nu, depth);
}
cfebi::green::InfiniteDepthGreen infinite_depth_green(double nu)
{
  return cfebi::green::InfiniteDepthGreen(nu);
}

void evaluate_points(const cfebi::green::FiniteDepthGreen& g, const double* R, const double* z,
                     const double* zeta, std::ptrdiff_t n, std::complex<double>* out)
{
  evaluate_all(g, R, z, zeta, n, out);
}

void evaluate_points(const cfebi::green::InfiniteDepthGreen& g, const double* R, const double* z,
                     const double* zeta, std::ptrdiff_t n, std::complex<double>* out)
{
  evaluate_all(g, R, z, zeta, n, out);
}

}  // namespace cfebi_python
