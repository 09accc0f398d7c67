#pragma once
/// \file
/// Deep-water wave-source potential (Havelock form), time factor e^{−iωt}, ν = ω²/g:
///
///   G(R, z, ζ) = 1/r + 1/r1 + 2ν PV∫₀^∞ e^{μ(z+ζ)} J0(μR)/(μ − ν) dμ + 2πiν e^{ν(z+ζ)} J0(νR),
///
/// r = √(R² + (z − ζ)²), r1 = √(R² + (z + ζ)²), z, ζ ≤ 0. It satisfies ∂G/∂z = νG on z = 0 and is
/// outgoing: G → 2πiν e^{ν(z+ζ)} H0⁽¹⁾(νR) as νR → ∞ (docs/theory.md, "Green's functions — deep
/// water", derives the sign and constant of the imaginary part).
///
/// Singular part (what element integrators treat analytically), with ρ + a = ν(r1 + |z + ζ|):
///
///   S = 1/r + 1/r1 − 2ν ln(ν(r1 + |z + ζ|)),
///
/// and smooth() = G − S, which is continuous everywhere (its gradient grows like 2ν² ln at the
/// free-surface image point R = 0, z + ζ = 0: documented in docs/theory.md).
///
/// Method (detail/deep_laplace.hpp): with X = νR, a = −ν(z + ζ),
///   PV∫₀^∞ e^{−ta} J0(tX)/(t − 1) dt = −π e^{−a} Y0(X) − ∫_{−a}^∞ e^{−(a+u)}/√(X² + u²) du,
/// the integral by composite Gauss–Legendre and, for X ≤ 1/4, a moment expansion in which the
/// logarithms are explicit. Accuracy against mpmath (tests/reference/green_deep.py, 2000 points,
/// νR ∈ [0, 1e4], ν(z + ζ) ∈ [−50, 0]) is in docs/accuracy.md and asserted by
/// tests/green/test_infinite_depth.cpp.
///
/// Tabulated (default): for νR ≤ 16 and ν|z + ζ| ≤ 32 the wave part comes from the
/// frequency-independent table of detail/fd_table.hpp (DeepWaveTable, X = νR, Y = ν|z + ζ|,
/// ρ = νr1, Λ = ln(ρ + Y): F = I + e^{−Y}Λ and m = −∂(I + Λ)/∂X − X/(ρ + Y), bounded; each patch
/// fitted on first use, once per process), the logarithms and the imaginary part in closed form:
///   Re(G − S) = 2ν[F + (1 − e^{−Y})Λ],  ∂/∂R: −2ν²[m + R/(r1 + |z + ζ|)],  ∂/∂z = ∂/∂ζ: 2ν²[F − e^{−Y}Λ].
/// Elsewhere, and everywhere with Tabulation::none, the forms above. The table's error is
/// ≤ 1.5e−10 of the bar's scale (against mpmath and the forms: docs/accuracy.md, deep water);
/// ≈ 110 ns instead of ≈ 900 ns per G + ∇G in its range (docs/performance.md). evaluate_many (below) evaluates
/// many points in one call (bie::frequency_operators picks it up by ADL).
///
///   cfebi::green::InfiniteDepthGreen g(nu);
///   cfebi::green::GreenValue<double> v = g.evaluate(R, z, zeta);   // G and ∂G/∂R, ∂G/∂z, ∂G/∂ζ

#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/green/detail/bessel.hpp>
#include <cfebi/green/detail/deep_laplace.hpp>
#include <cfebi/green/detail/fd_table.hpp>
#include <cfebi/green/green_value.hpp>

#include <cmath>
#include <complex>
#include <limits>
#include <span>

namespace cfebi::green {

class InfiniteDepthGreen {
 public:
  using Scalar = double;

  /// Whether νR ≤ tabulated_X, ν|z + ζ| ≤ tabulated_Y is served by the frequency-independent
  /// table (detail/fd_table.hpp, DeepWaveTable) or by the Laplace-integral forms everywhere.
  enum class Tabulation { automatic, none };
  static constexpr double tabulated_X = detail::DeepWaveTable::x_max;
  static constexpr double tabulated_Y = detail::DeepWaveTable::y_max;

  /// ν = ω²/g > 0 (the deep-water wavenumber).
  explicit InfiniteDepthGreen(double nu, Tabulation tabulation = Tabulation::automatic)
      : nu_(nu), tabulated_(tabulation == Tabulation::automatic)
  {
    CFEBI_REQUIRE(std::isfinite(nu) && nu > 0.0, "wave number nu = " << nu << " must be positive and finite");
    if (tabulated_) table_ = &detail::DeepWaveTable::instance();
  }

  double nu() const noexcept { return nu_; }
  bool tabulated() const noexcept { return tabulated_; }

  /// G with its gradient (∂/∂R, ∂/∂z of the field point, ∂/∂ζ of the source point).
  GreenValue<double> evaluate(double R, double z, double zeta) const
  {
    check(R, z, zeta);
    return evaluate_unchecked(R, z, zeta);
  }

  /// evaluate without the argument checks (the caller has checked; evaluate_many).
  GreenValue<double> evaluate_unchecked(double R, double z, double zeta) const
  {
    return singular_unchecked(R, z, zeta) + smooth_unchecked(R, z, zeta);
  }

  /// Whether (R, z, ζ) is a valid argument of evaluate (no exception; NaN is not).
  static bool valid(double R, double z, double zeta) noexcept
  {
    return (R >= 0.0) & (R <= std::numeric_limits<double>::max()) & (z <= 0.0) & (z >= -std::numeric_limits<double>::max()) &
           (zeta <= 0.0) & (zeta >= -std::numeric_limits<double>::max()) & !((R == 0.0) & (z == zeta));
  }

  /// The argument checks of evaluate (throws naming the argument).
  static void check_arguments(double R, double z, double zeta) { check(R, z, zeta); }

  /// S = 1/r + 1/r1 − 2ν ln(ν(r1 + |z + ζ|)) with its gradient (real).
  GreenValue<double> singular(double R, double z, double zeta) const
  {
    check(R, z, zeta);
    return singular_unchecked(R, z, zeta);
  }

  /// G − S with its gradient. Finite also at the source point itself (R = 0, z = ζ < 0), which
  /// self-element integrations need; only R = 0, z = ζ = 0 (where the free-surface image meets
  /// the source and the direction-dependent limit of ∇(G − S) has no value) is rejected.
  GreenValue<double> smooth(double R, double z, double zeta) const
  {
    check_domain(R, z, zeta);
    CFEBI_REQUIRE(!(R == 0.0 && z == 0.0 && zeta == 0.0),
                  "the field point and the source point coincide on the free surface (R = 0, z = zeta = 0)");
    return smooth_unchecked(R, z, zeta);
  }

 private:
  static void check(double R, double z, double zeta)
  {
    check_domain(R, z, zeta);
    CFEBI_REQUIRE(!(R == 0.0 && z == zeta), "the field point coincides with the source point (R = 0, z = zeta = "
                                                << z << "): G is infinite there");
  }

  static void check_domain(double R, double z, double zeta)
  {
    CFEBI_REQUIRE(std::isfinite(R) && R >= 0.0, "horizontal distance R = " << R << " must be finite and >= 0");
    CFEBI_REQUIRE(std::isfinite(z) && z <= 0.0, "field point z = " << z << " must be finite and <= 0 (below the free surface)");
    CFEBI_REQUIRE(std::isfinite(zeta) && zeta <= 0.0,
                  "source point zeta = " << zeta << " must be finite and <= 0 (below the free surface)");
  }

  GreenValue<double> singular_unchecked(double R, double z, double zeta) const
  {
    const double dz = z - zeta, sz = z + zeta;
    const double r = std::hypot(R, dz), r1 = std::hypot(R, sz);
    const double r3 = r * r * r, r13 = r1 * r1 * r1;
    const double s = r1 - sz;  // r1 + |z + ζ|
    GreenValue<double> v;
    v.value = 1.0 / r + 1.0 / r1 - 2.0 * nu_ * std::log(nu_ * s);
    v.d_dR = -R / r3 - R / r13 - 2.0 * nu_ * R / (r1 * s);
    v.d_dz = -dz / r3 - sz / r13 + 2.0 * nu_ / r1;
    v.d_dzeta = dz / r3 - sz / r13 + 2.0 * nu_ / r1;
    return v;
  }

  GreenValue<double> smooth_unchecked(double R, double z, double zeta) const
  {
    const double x = nu_ * R, a = -nu_ * (z + zeta);
    if (tabulated_ && x <= tabulated_X && a <= tabulated_Y) return smooth_tabulated(R, z, zeta);
    const detail::Deep3D w = detail::deep3d_wave(x, a);
    const double wave = 2.0 * pi * std::exp(-a);  // 2π e^{ν(z+ζ)}
    const double nu2 = nu_ * nu_;
    GreenValue<double> v;
    v.value = {nu_ * 2.0 * w.t, nu_ * wave * w.j0};
    v.d_dR = {nu2 * 2.0 * w.t_X, -nu2 * wave * w.j1};
    v.d_dz = {nu2 * 2.0 * w.i, nu2 * wave * w.j0};
    v.d_dzeta = v.d_dz;
    return v;
  }

  // G − S from the table (file comment); νR ≤ tabulated_X, ν|z + ζ| ≤ tabulated_Y, not R = z = ζ = 0
  GreenValue<double> smooth_tabulated(double R, double z, double zeta) const
  {
    const double nu = nu_, a = -(z + zeta);
    const double X = nu * R, Y = nu * a;
    const double r1 = std::hypot(R, a);
    double F = 0.0, m = 0.0;
    table_->evaluate(X, Y, nu * r1, F, m);
    if (R == 0.0) m = 0.0;  // m is odd in X: exactly 0 on the axis (the cell fits leave ~1e−13)
    const double Lam = std::log(nu * (r1 + a));
    const double e = std::exp(-Y);
    const double wave = 2.0 * pi * e;
    const double J0 = detail::bessel_j0(X), J1 = detail::bessel_j1(X);
    const double nu2 = nu * nu;
    GreenValue<double> v;
    v.value = {2.0 * nu * (F - std::expm1(-Y) * Lam), nu * wave * J0};
    v.d_dR = {-2.0 * nu2 * (m + R / (r1 + a)), -nu2 * wave * J1};
    v.d_dz = {2.0 * nu2 * (F - e * Lam), nu2 * wave * J0};
    v.d_dzeta = v.d_dz;
    return v;
  }

  double nu_;
  bool tabulated_ = true;
  const detail::DeepWaveTable* table_ = nullptr;
};

static_assert(GreenFunction<InfiniteDepthGreen>);

/// G and its gradient at many points (spans of equal length): the arguments checked in one
/// branch-free pass (point by point, naming the bad argument, only if it finds one), then
/// evaluate without per-point checks. Same values as g.evaluate point by point (bit-identical).
inline void evaluate_many(const InfiniteDepthGreen& g, std::span<const double> R, std::span<const double> z,
                          std::span<const double> zeta, std::span<GreenValue<double>> out)
{
  CFEBI_REQUIRE(R.size() == z.size() && R.size() == zeta.size() && R.size() == out.size(),
                "R, z, zeta and out must have the same length (" << R.size() << ", " << z.size() << ", "
                                                                 << zeta.size() << ", " << out.size() << ")");
  bool ok = true;
  for (std::size_t p = 0; p < R.size(); ++p) ok &= InfiniteDepthGreen::valid(R[p], z[p], zeta[p]);
  if (!ok)
    for (std::size_t p = 0; p < R.size(); ++p) InfiniteDepthGreen::check_arguments(R[p], z[p], zeta[p]);
  for (std::size_t p = 0; p < R.size(); ++p) out[p] = g.evaluate_unchecked(R[p], z[p], zeta[p]);
}

}  // namespace cfebi::green
