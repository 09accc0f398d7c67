#pragma once
/// \file
/// Exact exterior solutions and the DtN error measure used to verify the integral equation on
/// S_J (validation ladder rung 3, docs/validation.md): impose φ on S_J, compute q = V⁻¹ U φ,
/// compare with the exact ∂φ/∂n in the continuous relative L2 norm on S_J. dtn_errors checks
/// several exact solutions with one assembly and one LU of V (the cost of a finer level: the
/// Green's function at n_flux × n_gauss pairs and a dense LU of n_flux², no U, W or V⁻¹ U).
///
/// - CylindricalWave: Z(z) B_n(κR) e^{inθ} about a vertical axis, with Z = cosh k(z+d)/cosh kd
///   and B = H_n⁽¹⁾ (propagating; e^{kz} in deep water) or Z = cos k_m(z+d) and B = K_n
///   (evanescent). Singular on the whole vertical line: an exterior solution only for a box on
///   the seabed (the line then lies inside the box).
/// - PointSourceField: G(x; x_s) with x_s inside the box, for any box and depth.
/// The closed forms use the C++ standard library's Bessel functions, independent of
/// cfebi::special.

#include <cfebi/bie/green_models.hpp>
#include <cfebi/bie/operators.hpp>
#include <cfebi/core/error.hpp>

#include <cmath>
#include <complex>
#include <limits>
#include <vector>

namespace cfebi::bie {

/// Z(z) B_n(κR) e^{inθ} about the axis (x0, y0); depth = +∞ gives e^{κz} H_n⁽¹⁾.
struct CylindricalWave {
  bool propagating = true;
  double kappa = 1.0;  ///< k (propagating) or k_m (evanescent)
  double depth = std::numeric_limits<double>::infinity();
  int n = 0;
  double x0 = 0.0, y0 = 0.0;

  std::complex<double> value(const Point3& p) const
  {
    const double dx = p[0] - x0, dy = p[1] - y0;
    return vertical(p[2]) * radial(std::hypot(dx, dy)) * std::polar(1.0, n * std::atan2(dy, dx));
  }
  std::array<std::complex<double>, 3> gradient(const Point3& p) const
  {
    const double dx = p[0] - x0, dy = p[1] - y0, R = std::hypot(dx, dy);
    const std::complex<double> angular = std::polar(1.0, n * std::atan2(dy, dx));
    const std::complex<double> dR = vertical(p[2]) * radial_derivative(R) * angular;
    const std::complex<double> dtheta_over_R = std::complex<double>(0, n) * vertical(p[2]) * radial(R) * angular / R;
    return {dR * (dx / R) - dtheta_over_R * (dy / R), dR * (dy / R) + dtheta_over_R * (dx / R),
            vertical_derivative(p[2]) * radial(R) * angular};
  }

 private:
  static std::complex<double> hankel1(int m, double x)
  {
    if (m < 0) return (m % 2 ? -1.0 : 1.0) * hankel1(-m, x);  // H_{−m} = (−1)^m H_m
    return {std::cyl_bessel_j(m, x), std::cyl_neumann(m, x)};
  }
  std::complex<double> radial(double R) const
  {
    return propagating ? hankel1(n, kappa * R) : std::complex<double>(std::cyl_bessel_k(n, kappa * R));
  }
  std::complex<double> radial_derivative(double R) const
  {
    const double x = kappa * R;
    if (propagating) return kappa * 0.5 * (hankel1(n - 1, x) - hankel1(n + 1, x));
    return -kappa * 0.5 * (std::cyl_bessel_k(std::abs(n - 1), x) + std::cyl_bessel_k(n + 1, x));
  }
  double vertical(double z) const
  {
    if (!std::isfinite(depth)) return std::exp(kappa * z);
    return propagating ? std::cosh(kappa * (z + depth)) / std::cosh(kappa * depth) : std::cos(kappa * (z + depth));
  }
  double vertical_derivative(double z) const
  {
    if (!std::isfinite(depth)) return kappa * std::exp(kappa * z);
    return propagating ? kappa * std::sinh(kappa * (z + depth)) / std::cosh(kappa * depth)
                       : -kappa * std::sin(kappa * (z + depth));
  }
};

/// G(x; x_s): the field of a wave source at x_s.
template <class Green>
struct PointSourceField {
  const Green& g;
  Point3 source;
  std::complex<double> value(const Point3& p) const { return g.evaluate(R(p), p[2], source[2]).value; }
  std::array<std::complex<double>, 3> gradient(const Point3& p) const
  {
    const auto v = g.evaluate(R(p), p[2], source[2]);
    const double r = R(p);
    return {v.d_dR * (p[0] - source[0]) / r, v.d_dR * (p[1] - source[1]) / r, v.d_dz};
  }
  double R(const Point3& p) const { return std::hypot(p[0] - source[0], p[1] - source[1]); }
};

/// ‖q_h − ∂φ/∂n‖ / ‖∂φ/∂n‖ in L2(S_J), integrated with the operators' regular Gauss points.
template <class F, class Exact>
double flux_relative_error(const BoundarySurface<F>& s, const StaticOperators<F>& op,
                           const Eigen::VectorXcd& q, const Exact& exact)
{
  double err = 0, ref = 0;
  for (int e = 0; e < s.n_elements(); ++e)
    for (const auto& g : op.gauss_points[e]) {
      std::complex<double> qh = 0;
      for (int a = 0; a < F::n_nodes; ++a) qh += g.shape[a] * q(s.element_flux[e][a]);
      const auto grad = exact.gradient(g.x);
      const std::complex<double> qe =
          grad[0] * g.unit_normal[0] + grad[1] * g.unit_normal[1] + grad[2] * g.unit_normal[2];
      err += g.weight * std::norm(qh - qe);
      ref += g.weight * std::norm(qe);
    }
  return std::sqrt(err / ref);
}

struct DtnError {
  double h = 0;       ///< element size requested
  int n_potential = 0;
  int n_flux = 0;
  double relative_error = 0;
};

/// Meshes the box with elements of size ≤ h once, applies the DtN map to the exact φ of every
/// solution in `exacts` at the nodes (one assembly of V, one LU, all solutions as right-hand
/// sides: apply_dirichlet_to_neumann, which never forms U, W or V⁻¹ U) and measures each flux
/// error. Result i belongs to exacts[i].
template <class F, class Green, class Exact>
std::vector<DtnError> dtn_errors(const Box& box, double h, const Green& g, double nu, const std::vector<Exact>& exacts)
{
  CFEBI_REQUIRE(!exacts.empty(), "dtn_errors: no exact solutions given");
  const auto s = box_surface<F>(box, h);
  const int np = s.n_potential();
  const auto m = static_cast<Eigen::Index>(exacts.size());
  Eigen::MatrixXcd phi(np, m);
  for (Eigen::Index c = 0; c < m; ++c)
    for (int j = 0; j < np; ++j) phi(j, c) = exacts[static_cast<std::size_t>(c)].value(s.nodes[j]);
  const Eigen::MatrixXcd q = apply_dirichlet_to_neumann(s, singular_model(g), g, nu, phi);
  StaticOperators<F> quadrature;  // the regular Gauss points for the error integral only
  detail::smooth_quadrature<4>(s, quadrature);
  std::vector<DtnError> result;
  for (Eigen::Index c = 0; c < m; ++c)
    result.push_back({h, np, s.n_flux(),
                      flux_relative_error(s, quadrature, Eigen::VectorXcd(q.col(c)), exacts[static_cast<std::size_t>(c)])});
  return result;
}

/// The same for one exact solution.
template <class F, class Green, class Exact>
DtnError dtn_error(const Box& box, double h, const Green& g, double nu, const Exact& exact)
{
  return dtn_errors<F>(box, h, g, nu, std::vector<Exact>{exact}).front();
}

}  // namespace cfebi::bie
