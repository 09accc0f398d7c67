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
#include <cfebi/green/detail/fd_series_batch.hpp>
#include <cfebi/green/green_value.hpp>
#include <cfebi/simd/batch.hpp>
#include <cfebi/special/bessel_batch.hpp>

#include <array>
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

namespace detail {

/// G and its gradient at simd::width<Arch> points, all in the table's range (InfiniteDepthGreen's
/// file comment), written to out at offset 0: F and m summed on all lanes at once when they share
/// a patch of the table (else point by point), the closed forms
/// (S, the logarithm, the exponentials, J0 and J1) on batches. Same values as evaluate to round-off.
template <class Arch>
void deep_table_lanes(double nu, const DeepWaveTable& table, const double* R_in, const double* z_in,
                      const double* zeta_in, const GreenArrays& out)
{
  using B = simd::Batch<Arch>;
  constexpr std::size_t W = simd::width<Arch>;
  const B R = simd::load<Arch>(R_in), z = simd::load<Arch>(z_in), zeta = simd::load<Arch>(zeta_in);
  const B a = -(z + zeta), Z = z - zeta;
  const B r1 = sqrt(R * R + a * a), r = sqrt(R * R + Z * Z);
  const B X = nu * R, Y = nu * a, rho = nu * r1;
  alignas(64) double xs[W], ys[W], rs[W], Fs[W], ms[W];
  X.store_aligned(xs), Y.store_aligned(ys), rho.store_aligned(rs);
  // all lanes in one patch of the table (neighbouring Gauss points, usually): summed on all lanes
  // at once; else point by point
  const int id = DeepWaveTable::patch_id(xs[0], ys[0], rs[0]);
  bool one_patch = id >= 0;
  for (std::size_t i = 1; i < W; ++i) one_patch = one_patch && DeepWaveTable::patch_id(xs[i], ys[i], rs[i]) == id;
  B F, m;
  if (one_patch) {
    B fm[2];
    table.template lanes<Arch>(id, X, Y, rho, fm);
    F = fm[0], m = fm[1];
  } else {
    for (std::size_t i = 0; i < W; ++i) table.evaluate(xs[i], ys[i], rs[i], Fs[i], ms[i]);
    F = B::load_aligned(Fs), m = B::load_aligned(ms);
  }
  m = simd::select(R == B(0.0), B(0.0), m);  // odd in X: 0 on the axis
  const B s = r1 + a;  // r1 + |z + ζ| > 0 (R = 0 with z = ζ = 0 is excluded)
  const B Lam = log(nu * s);
  const B e = exp(-Y);
  const B wave = (2.0 * pi) * e;
  const B J0 = special::bessel_j0<Arch>(X), J1 = special::bessel_j1<Arch>(X);
  const double nu2 = nu * nu;
  const B i0 = B(1.0) / r, i1 = B(1.0) / r1;
  const B i03 = i0 * i0 * i0, i13 = i1 * i1 * i1;
  const B dz_wave = (2.0 * nu2) * (F - e * Lam);
  const B dz_common = dz_wave + a * i13 + (2.0 * nu) * i1;  // ∂/∂z of 1/r1 and −2νΛ, and the wave part
  simd::store(out.value_re, i0 + i1 - (2.0 * nu) * Lam + (2.0 * nu) * (F - expm1(-Y) * Lam));
  simd::store(out.value_im, nu * wave * J0);
  simd::store(out.dR_re, -R * (i03 + i13) - (2.0 * nu) * R / (r1 * s) - (2.0 * nu2) * (m + R / s));
  simd::store(out.dR_im, -nu2 * wave * J1);
  simd::store(out.dz_re, dz_common - Z * i03);
  simd::store(out.dzeta_re, dz_common + Z * i03);
  simd::store(out.dz_im, nu2 * wave * J0);
  simd::store(out.dzeta_im, nu2 * wave * J0);
}

}  // namespace detail

/// G and its gradient at many points (spans of equal length): the arguments checked in one
/// branch-free pass (point by point, naming the bad argument, only if it finds one); the points
/// in the table's range simd::width<Arch> at a time (detail::deep_table_lanes), the others by
/// evaluate without per-point checks. Same values as g.evaluate point by point to round-off
/// (tests/green/test_infinite_depth_table.cpp).
template <class Arch = simd::DefaultArch>
void evaluate_many(const InfiniteDepthGreen& g, std::span<const double> R, std::span<const double> z,
                   std::span<const double> zeta, std::span<GreenValue<double>> out)
{
  CFEBI_REQUIRE(R.size() == z.size() && R.size() == zeta.size() && R.size() == out.size(),
                "R, z, zeta and out must have the same length (" << R.size() << ", " << z.size() << ", "
                                                                 << zeta.size() << ", " << out.size() << ")");
  bool ok = true;
  for (std::size_t p = 0; p < R.size(); ++p) ok &= InfiniteDepthGreen::valid(R[p], z[p], zeta[p]);
  if (!ok)
    for (std::size_t p = 0; p < R.size(); ++p) InfiniteDepthGreen::check_arguments(R[p], z[p], zeta[p]);
  if (!g.tabulated()) {
    for (std::size_t p = 0; p < R.size(); ++p) out[p] = g.evaluate_unchecked(R[p], z[p], zeta[p]);
    return;
  }
  constexpr std::size_t W = simd::width<Arch>;
  const detail::DeepWaveTable& table = detail::DeepWaveTable::instance();
  std::array<std::array<double, W>, 8> res{};
  const detail::GreenArrays arrays{res[0].data(), res[1].data(), res[2].data(), res[3].data(),
                                   res[4].data(), res[5].data(), res[6].data(), res[7].data()};
  alignas(64) std::array<double, W> lr{}, lz{}, lzeta{};
  std::array<std::size_t, W> index{};
  std::size_t n = 0;
  auto flush = [&] {
    for (std::size_t i = n; i < W; ++i) lr[i] = lr[n - 1], lz[i] = lz[n - 1], lzeta[i] = lzeta[n - 1];
    detail::deep_table_lanes<Arch>(g.nu(), table, lr.data(), lz.data(), lzeta.data(), arrays);
    for (std::size_t i = 0; i < n; ++i) {
      GreenValue<double>& o = out[index[i]];
      o.value = {res[0][i], res[1][i]};
      o.d_dR = {res[2][i], res[3][i]};
      o.d_dz = {res[4][i], res[5][i]};
      o.d_dzeta = {res[6][i], res[7][i]};
    }
    n = 0;
  };
  const double nu = g.nu();
  for (std::size_t p = 0; p < R.size(); ++p) {
    if (nu * R[p] <= InfiniteDepthGreen::tabulated_X && -nu * (z[p] + zeta[p]) <= InfiniteDepthGreen::tabulated_Y) {
      lr[n] = R[p], lz[n] = z[p], lzeta[n] = zeta[p], index[n] = p;
      if (++n == W) flush();
    } else {
      out[p] = g.evaluate_unchecked(R[p], z[p], zeta[p]);
    }
  }
  if (n > 0) flush();
}

}  // namespace cfebi::green
