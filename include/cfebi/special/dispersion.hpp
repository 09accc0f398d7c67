#pragma once
/// \file
/// Linear water-wave dispersion relation, ν = ω²/g, water depth d (may be +∞):
///
///   propagating root   ν = k tanh(k d),            one real k > 0 (deep water: k = ν);
///   evanescent roots   ν = −k_m tan(k_m d),        k_m d ∈ ((m − ½)π, mπ), m = 1, 2, …
///
/// Method. Both roots are found by Newton's method safeguarded by bisection inside a bracket
/// that always contains the root (so it cannot fail), on a formulation that is well conditioned
/// over the whole range νd ∈ [1e-300, 1e300]:
///
/// * propagating: x = kd solves x tanh x = a (a = νd); bracket [max(a, √a), (a + √(a² + 4a))/2]
///   from a ≤ x tanh x (tanh x ≤ 1, tanh x ≤ x) and x tanh x ≥ x²/(1 + x). The condition number
///   of x with respect to a is 1/(1 + x/(sinh x cosh x)) ≤ 1, so the root is as accurate as
///   the residual (a few ulp).
/// * evanescent: x = mπ − y, y ∈ (0, π/2) solves (mπ − y) sin y − a cos y = 0 (multiply
///   (mπ − y) tan y = a by cos y: no pole, monotone on the bracket); mπ is carried as a
///   double-double so that x is accurate to about one ulp also when y ≪ mπ.
///
/// Measured against mpmath (tests/reference/special_dispersion.py, tests/data/special_dispersion.csv,
/// νd = 1e-6 … 1e4, m = 1 … 100000, depths 1 and 3): max relative error of k 3.0e-16, of k_m 3.3e-16 (see
/// docs/accuracy.md).

#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>

#include <cmath>
#include <algorithm>
#include <limits>
#include <sstream>
#include <span>
#include <vector>

namespace cfebi::special {

namespace detail {

/// x > 0 with x tanh x = a, a > 0 finite.
inline double propagating_root(double a)
{
  // Bracket: see the file comment.
  if (a > 40.0) {
    // tanh x = 1 − 2e^{−2x} + … and x ≥ 40: x = a to within a·2e^{−80} ≪ ulp(a).
    return a / std::tanh(a);
  }
  double lo = std::max(a, std::sqrt(a));
  double hi = 0.5 * (a + std::sqrt(a * a + 4.0 * a));
  // Starting guess: x ≈ √a (1 + a/6) for small a, x ≈ a for large a; both are clipped to the bracket.
  double x = a < 1.0 ? std::sqrt(a) * (1.0 + a / 6.0) : a / std::tanh(a);
  x = std::clamp(x, lo, hi);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double t = std::tanh(x);
    const double f = x * t - a;
    if (f == 0.0) return x;
    if (f < 0.0) lo = x; else hi = x;
    const double derivative = t + x * (1.0 - t * t);
    const double step = f / derivative;
    // Converged when the Newton step is below half an ulp (quadratic convergence).
    if (std::abs(step) <= 0.5 * std::numeric_limits<double>::epsilon() * x) return x - step;
    double next = x - step;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // safeguard: bisect
    x = next;
    if (hi - lo <= 2.0 * std::numeric_limits<double>::epsilon() * lo) return x;
  }
  CFEBI_NUMERIC_CHECK(false, "no convergence for nu*depth = " << a);
  return x;
}

/// m π as a double-double (hi + lo), exact to about 2⁻¹⁰⁶ relative.
inline void m_pi(int m, double& hi, double& lo)
{
  constexpr double pi_hi = 3.141592653589793116;    // nearest double to π
  constexpr double pi_lo = 1.2246467991473532e-16;  // π − pi_hi
  hi = m * pi_hi;
  lo = std::fma(static_cast<double>(m), pi_hi, -hi) + m * pi_lo;
}

/// x = k_m d for the m-th evanescent root, m ≥ 1, a = νd > 0 finite.
inline double evanescent_root(double a, int m)
{
  double mpi_hi = 0.0, mpi_lo = 0.0;
  m_pi(m, mpi_hi, mpi_lo);
  const double c = mpi_hi;  // mπ to double precision, enough inside the residual
  constexpr double half_pi = 0.5 * pi;
  // g(y) = (mπ − y) sin y − a cos y, g(0) = −a < 0, g(π/2) = mπ − π/2 > 0, g' > 0.
  double lo = 0.0, hi = half_pi;
  // Starting guess: small a: y ≈ a/(mπ + a) (from tan y ≈ y and y ≪ mπ);
  // large a: y ≈ π/2 − (mπ − π/2)/a (from cot w ≈ 1/w).
  double y = a < c ? a / (c + a) : half_pi - (c - half_pi) / (a + 1.0);
  y = std::clamp(y, 0.0, half_pi);
  if (!(y > lo && y < hi)) y = 0.5 * (lo + hi);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double s = std::sin(y);
    const double co = std::cos(y);
    const double f = (c - y) * s - a * co;
    if (f == 0.0) break;
    if (f < 0.0) lo = y; else hi = y;
    const double derivative = (c - y) * co + (a - 1.0) * s;
    const double step = f / derivative;
    if (std::abs(step) <= 0.5 * std::numeric_limits<double>::epsilon() * y) {
      y -= step;
      break;
    }
    double next = y - step;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // safeguard: bisect
    y = next;
    if (hi - lo <= 2.0 * std::numeric_limits<double>::epsilon() * hi) break;
    CFEBI_NUMERIC_CHECK(iteration < 199, "no convergence for nu*depth = " << a << ", m = " << m);
  }
  return (mpi_hi - y) + mpi_lo;
}

inline void check_nu_depth(const char* function, double nu, double depth)
{
  if (!(std::isfinite(nu) && nu > 0.0)) {
    std::ostringstream message;
    message << "nu (= omega^2/g) = " << nu << " must be positive and finite";
    ::cfebi::detail::raise<::cfebi::invalid_argument>(function, message.str());
  }
  if (!(depth > 0.0)) {  // also rejects NaN; +infinity is deep water
    std::ostringstream message;
    message << "water depth " << depth << " must be positive (or +infinity)";
    ::cfebi::detail::raise<::cfebi::invalid_argument>(function, message.str());
  }
}

}  // namespace detail

/// Propagating wavenumber k > 0 of ν = k tanh(k d); depth = +∞ gives k = ν.
/// Throws cfebi::invalid_argument for ν ≤ 0, d ≤ 0, NaN or ν = ∞.
inline double wavenumber(double nu, double depth)
{
  detail::check_nu_depth(CFEBI_FUNCTION, nu, depth);
  if (std::isinf(depth)) return nu;
  const double a = nu * depth;
  CFEBI_REQUIRE(std::isfinite(a), "nu*depth = " << nu << "*" << depth << " overflows");
  if (a == 0.0) return std::sqrt(nu / depth);  // underflow of νd: k d = √(νd) exactly in the limit
  return detail::propagating_root(a) / depth;
}

/// The m-th evanescent wavenumber k_m (m ≥ 1): ν = −k_m tan(k_m d), k_m d ∈ ((m − ½)π, mπ).
/// Finite depth only (deep water has no discrete evanescent modes).
inline double evanescent_wavenumber(double nu, double depth, int m)
{
  detail::check_nu_depth(CFEBI_FUNCTION, nu, depth);
  CFEBI_REQUIRE(std::isfinite(depth), "deep water (depth = inf) has no evanescent wavenumbers");
  CFEBI_REQUIRE(m >= 1, "mode index m = " << m << " must be at least 1");
  const double a = nu * depth;
  CFEBI_REQUIRE(std::isfinite(a), "nu*depth = " << nu << "*" << depth << " overflows");
  return detail::evanescent_root(a, m) / depth;
}

/// k_1 … k_n written to out (n = out.size()).
inline void evanescent_wavenumbers(double nu, double depth, std::span<double> out)
{
  detail::check_nu_depth(CFEBI_FUNCTION, nu, depth);
  if (out.empty()) return;
  CFEBI_REQUIRE(std::isfinite(depth), "deep water (depth = inf) has no evanescent wavenumbers");
  const double a = nu * depth;
  CFEBI_REQUIRE(std::isfinite(a), "nu*depth = " << nu << "*" << depth << " overflows");
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = detail::evanescent_root(a, static_cast<int>(i) + 1) / depth;
}

/// The first count evanescent wavenumbers k_1 … k_count.
inline std::vector<double> evanescent_wavenumbers(double nu, double depth, int count)
{
  CFEBI_REQUIRE(count >= 0, "count = " << count << " must be non-negative");
  std::vector<double> k(static_cast<std::size_t>(count));
  evanescent_wavenumbers(nu, depth, std::span<double>(k));
  return k;
}

/// C_g / C_p = ½ (1 + 2kd / sinh 2kd) for wavenumber k and depth d (deep water: ½).
inline double group_velocity_ratio(double k, double depth)
{
  CFEBI_REQUIRE(std::isfinite(k) && k > 0.0, "wavenumber k = " << k << " must be positive");
  CFEBI_REQUIRE(depth > 0.0, "water depth " << depth << " must be positive (or +infinity)");
  if (std::isinf(depth)) return 0.5;
  const double x = 2.0 * k * depth;
  if (x > 700.0) return 0.5;  // 2kd/sinh 2kd < 1e-300
  return 0.5 * (1.0 + (x == 0.0 ? 1.0 : x / std::sinh(x)));
}

/// Group velocity C_g = ½ (ω/k)(1 + 2kd / sinh 2kd) [m/s] for angular frequency ω [rad/s],
/// depth d [m] (+∞: deep water) and gravity g [m/s²].
inline double group_velocity(double omega, double depth, double gravity = default_gravity)
{
  CFEBI_REQUIRE(std::isfinite(omega) && omega > 0.0, "omega = " << omega << " must be positive");
  CFEBI_REQUIRE(std::isfinite(gravity) && gravity > 0.0,
                "gravity = " << gravity << " must be positive");
  const double k = wavenumber(omega * omega / gravity, depth);
  return group_velocity_ratio(k, depth) * omega / k;
}

/// Phase velocity C_p = ω/k [m/s].
inline double phase_velocity(double omega, double depth, double gravity = default_gravity)
{
  CFEBI_REQUIRE(std::isfinite(omega) && omega > 0.0, "omega = " << omega << " must be positive");
  CFEBI_REQUIRE(std::isfinite(gravity) && gravity > 0.0,
                "gravity = " << gravity << " must be positive");
  return omega / wavenumber(omega * omega / gravity, depth);
}

}  // namespace cfebi::special
