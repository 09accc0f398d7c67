// The C++ side of tests/test_green.py: reads "finite NU DEPTH" or "deep NU" and then points
// "R z zeta" from stdin, and prints G, ∂G/∂R, ∂G/∂z, ∂G/∂ζ of each point (re, im of each) in
// hexadecimal floating point (%a), which Python reads back exactly (float.fromhex). It evaluates
// through the object the module links (src/green_points.hpp).

#include "green_points.hpp"

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

namespace {

template <class Green>
void print_values(const Green& g)
{
  std::vector<double> R, z, zeta;
  for (double a = 0, b = 0, c = 0; std::cin >> a >> b >> c;) {
    R.push_back(a);
    z.push_back(b);
    zeta.push_back(c);
  }
  const auto n = static_cast<std::ptrdiff_t>(R.size());
  std::vector<std::complex<double>> out(static_cast<std::size_t>(4 * n));
  cfebi_python::evaluate_points(g, R.data(), z.data(), zeta.data(), n, out.data());
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) {
      const std::complex<double> v = out[static_cast<std::size_t>(k * n + i)];
      std::printf("%a %a ", v.real(), v.imag());
    }
    std::printf("\n");
  }
}

}  // namespace

int main()
{
  std::string kind;
  double nu = 0, depth = 0;
  std::cin >> kind >> nu;
  if (kind == "finite") {
    std::cin >> depth;
    print_values(cfebi_python::finite_depth_green(nu, depth));
  } else {
    print_values(cfebi_python::infinite_depth_green(nu));
  }
  return 0;
}
