#pragma once
// The manufactured problem (also examples/01-laplace): on [0,1]×[0,1]×[−1,0]
// φ = cosh k(z+1) cos(k_x x) cos(k_y y), k_x = 1.1, k_y = 0.6, k² = k_x² + k_y², harmonic, with
// ∂φ/∂z = ν φ on z = 0 for ν = k tanh k, ∂φ/∂z = 0 on z = −1, the exact flux on the sides.
#include <cfebi/mesh/mesh.hpp>

#include <array>
#include <cmath>

namespace cfebi::test {

struct Manufactured {
  static constexpr double kx = 1.1, ky = 0.6;
  static double k() { return std::sqrt(kx * kx + ky * ky); }
  static double nu() { return k() * std::tanh(k()); }
  static double value(const mesh::Point3& x)
  {
    return std::cosh(k() * (x[2] + 1)) * std::cos(kx * x[0]) * std::cos(ky * x[1]);
  }
  static std::array<double, 3> gradient(const mesh::Point3& x)
  {
    const double c = std::cosh(k() * (x[2] + 1)), s = std::sinh(k() * (x[2] + 1));
    const double cx = std::cos(kx * x[0]), sx = std::sin(kx * x[0]);
    const double cy = std::cos(ky * x[1]), sy = std::sin(ky * x[1]);
    return {-kx * c * sx * cy, -ky * c * cx * sy, k() * s * cx * cy};
  }
  // ∂φ/∂n with n the outward normal
  static double flux(const mesh::Point3& x, const mesh::Point3& n)
  {
    const auto g = gradient(x);
    return g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
  }
};

// A smooth map of the box onto itself (each face into itself): curved elements that become
// affine as h → 0.
struct SmoothMap {
  mesh::Point3 operator()(const mesh::Point3& p) const
  {
    const double pi = 3.14159265358979323846;
    const double x = p[0], y = p[1], z = p[2];
    return {x + 0.1 * std::sin(pi * x) * std::cos(0.5 * pi * y) * std::cos(0.5 * pi * z),
            y + 0.1 * std::sin(pi * y) * std::cos(0.5 * pi * x),
            z + 0.1 * std::sin(pi * z) * std::cos(0.5 * pi * x) * std::cos(0.5 * pi * y)};
  }
};

}  // namespace cfebi::test
