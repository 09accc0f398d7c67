// The C++ side of tests/test_green.py: reads "finite NU DEPTH" or "deep NU" and then points
// "R z zeta" from stdin, and prints G, ∂G/∂R, ∂G/∂z, ∂G/∂ζ of each point (re, im of each) in
// hexadecimal floating point (%a), which Python reads back exactly (float.fromhex).

#include <cfebi/green/finite_depth.hpp>
#include <cfebi/green/infinite_depth.hpp>

#include <cstdio>
#include <iostream>
#include <string>

namespace {

template <class Green>
void print_values(const Green& g)
{
  double R = 0, z = 0, zeta = 0;
  while (std::cin >> R >> z >> zeta) {
    const cfebi::green::GreenValue<double> v = g.evaluate(R, z, zeta);
    for (const auto& c : {v.value, v.d_dR, v.d_dz, v.d_dzeta}) std::printf("%a %a ", c.real(), c.imag());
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
    print_values(cfebi::green::FiniteDepthGreen(nu, depth));
  } else {
    print_values(cfebi::green::InfiniteDepthGreen(nu));
  }
  return 0;
}
