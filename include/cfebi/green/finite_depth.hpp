#pragma once
/// \file
/// The finite-depth wave Green's function (John 1950), normalised to 1/r + …, for the time
/// factor e^{−iωt} (outgoing waves ∝ H0⁽¹⁾(kR)); docs/theory.md, "Green's functions — finite
/// depth", derives every sign and defines the singular part
///
///   S = 1/r + 1/r1 + 1/r2 − 2ν ln((r1 + a)/d),   a = −(z + ζ),
///
/// that `singular` returns and `smooth` = G − S excludes. G satisfies ∇²G = −4πδ, ∂G/∂z = νG on
/// z = 0, ∂G/∂z = 0 on z = −d, and radiates outwards.
///
/// Forms (an internal choice; all meet the accuracy bar, docs/accuracy.md):
///  * νd ≤ 16 and R ≤ d (default): per-frequency Chebyshev tables (detail/fd_table.hpp), built
///    on first use, within 2.6e−10 of the bar's scale (their cost, point by point and by
///    evaluate_many of finite_depth_batch.hpp: docs/performance.md);
///  * otherwise R ≥ R_s = min(d/4, 24/ν): the eigenfunction series (detail/fd_series.hpp);
///  * otherwise R < R_s: the integral form with the deep-water term split off (detail/fd_integral.hpp).
/// FiniteDepthGreen(ν, d, Tabulation::none) uses only the last two.
/// Measured against mpmath (2100 points, νd ∈ [1e−3, 1e3], R/d ∈ [0, 1e3], z, ζ on and between
/// the boundaries): max |ΔG| = 2.0e−14·max(|G − S|, ν, 1/d), max |Δ∇G| = 2.3e−13·max(|∇(G − S)|, ν², 1/d²)
/// (untabulated; docs/accuracy.md). Cost: series ≈ 1.7 µs, integral form ≈ 7 µs; many points at once
/// (finite_depth_batch.hpp, SIMD): ≈ 190 ns and ≈ 2.9 µs (docs/performance.md).
///
///   cfebi::green::FiniteDepthGreen g(nu, depth);
///   GreenValue<double> v = g.evaluate(R, z, zeta);   // G, ∂G/∂R, ∂G/∂z, ∂G/∂ζ
///
/// Errors: ν ≤ 0, d ≤ 0 or NaN/inf in the constructor; R < 0, a point above z = 0 or below
/// z = −d, NaN, or R = 0 with z = ζ (the source point itself) in evaluate/singular (smooth
/// accepts the source point except at z = ζ = 0): cfebi::invalid_argument naming the argument.

#include <cfebi/core/error.hpp>
#include <cfebi/green/detail/fd_integral.hpp>
#include <cfebi/green/detail/fd_series.hpp>
#include <cfebi/green/detail/fd_table.hpp>
#include <cfebi/green/green_value.hpp>
#include <cfebi/green/rankine.hpp>
#include <cfebi/special/dispersion.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

namespace cfebi::green {

class FiniteDepthGreen {
 public:
  using Scalar = double;

  /// Whether R ≤ d is served by the per-frequency tables (detail/fd_table.hpp; built on first
  /// use, ≈ 20 ms, for νd ≤ 16) or by the integral form and the series as without them.
  enum class Tabulation { automatic, none };

  /// ν = ω²/g [1/m] and water depth d [m].
  explicit FiniteDepthGreen(double nu, double depth, Tabulation tabulation = Tabulation::automatic)
  {
    CFEBI_REQUIRE(std::isfinite(nu) && nu > 0.0, "nu = " << nu << " must be positive and finite");
    CFEBI_REQUIRE(std::isfinite(depth) && depth > 0.0, "depth = " << depth << " must be positive and finite");
    nu_ = nu;
    depth_ = depth;
    k_ = special::wavenumber(nu, depth);
    switch_R_ = std::min(0.25 * depth, 24.0 / nu);
    const int n_terms =
        static_cast<int>(std::ceil(detail::FiniteDepthSeries::cutoff * depth / (pi * switch_R_))) + 2;
    series_ = detail::FiniteDepthSeries(nu, depth, k_, special::evanescent_wavenumbers(nu, depth, n_terms));
    integral_ = detail::FiniteDepthIntegral(nu, depth, k_);
    if (tabulation == Tabulation::automatic && nu * depth <= detail::FiniteDepthTable::max_nu_depth) {
      table_ = std::make_shared<TableHolder>();
      table_R_ = depth;
    }
  }

  /// From the angular frequency ω [rad/s] and gravity g [m/s²]: ν = ω²/g.
  static FiniteDepthGreen from_omega(double omega, double depth, double gravity)
  {
    CFEBI_REQUIRE(std::isfinite(omega) && omega > 0.0, "omega = " << omega << " must be positive and finite");
    CFEBI_REQUIRE(std::isfinite(gravity) && gravity > 0.0, "gravity = " << gravity << " must be positive and finite");
    return FiniteDepthGreen(omega * omega / gravity, depth);
  }

  double nu() const noexcept { return nu_; }
  double depth() const noexcept { return depth_; }
  double wavenumber() const noexcept { return k_; }
  /// Below this R the integral form is used, at and above it the series.
  double switch_distance() const noexcept { return switch_R_; }

  /// Below this R the per-frequency tables are used (−1 without tables).
  double tabulated_distance() const noexcept { return table_R_; }
  /// The tables (built on the first call), nullptr without tabulation.
  const detail::FiniteDepthTable* table() const
  {
    if (!table_) return nullptr;
    const detail::FiniteDepthTable* t = table_->ready.load(std::memory_order_acquire);
    if (t) return t;
    const std::lock_guard<std::mutex> lock(table_->mutex);
    if (!table_->table) {
      table_->table = std::make_unique<detail::FiniteDepthTable>(integral_, nu_, depth_, k_);
      table_->ready.store(table_->table.get(), std::memory_order_release);
    }
    return table_->table.get();
  }

  /// G and its gradient.
  GreenValue<double> evaluate(double R, double z, double zeta) const
  {
    check(R, z, zeta);
    if (R <= table_R_) return table()->evaluate(R, z, zeta);
    if (R >= switch_R_) return series_.evaluate(R, z, zeta);
    return integral_.smooth(R, z, zeta) + finite_depth_singular(nu_, depth_, R, z, zeta);
  }

  /// S (docs/theory.md) and its gradient.
  GreenValue<double> singular(double R, double z, double zeta) const
  {
    check(R, z, zeta);
    return finite_depth_singular(nu_, depth_, R, z, zeta);
  }

  /// G − S and its gradient: finite everywhere except that ∂/∂z, ∂/∂ζ grow like 2ν² ln r1 near
  /// the source's free-surface image. Also defined at the source point itself (R = 0, z = ζ < 0),
  /// which self-element integrations need; only R = 0, z = ζ = 0 is rejected (r1 = 0 there).
  GreenValue<double> smooth(double R, double z, double zeta) const
  {
    check_domain(R, z, zeta);
    CFEBI_REQUIRE(!(R == 0.0 && z == 0.0 && zeta == 0.0),
                  "R = 0 and z = zeta = 0: the source and its free-surface image coincide with the field point");
    if (R <= table_R_) return table()->smooth(R, z, zeta);
    if (R >= switch_R_) return series_.evaluate(R, z, zeta) - finite_depth_singular(nu_, depth_, R, z, zeta);
    return integral_.smooth(R, z, zeta);
  }

  /// The form-specific entry points (tests, benchmarks): no argument checks.
  GreenValue<double> series_form(double R, double z, double zeta) const { return series_.evaluate(R, z, zeta); }
  GreenValue<double> integral_form(double R, double z, double zeta) const
  {
    return integral_.smooth(R, z, zeta) + finite_depth_singular(nu_, depth_, R, z, zeta);
  }
  const detail::FiniteDepthSeries& series() const noexcept { return series_; }
  const detail::FiniteDepthIntegral& integral() const noexcept { return integral_; }

  /// The argument checks of evaluate/singular (throws cfebi::invalid_argument naming the argument).
  void check(double R, double z, double zeta) const
  {
    check_domain(R, z, zeta);
    CFEBI_REQUIRE(!(R == 0.0 && z == zeta),
                  "R = 0 and z = zeta = " << z << ": the field point is the source point, where G is singular");
  }

 private:
  void check_domain(double R, double z, double zeta) const
  {
    CFEBI_REQUIRE(std::isfinite(R) && R >= 0.0, "R = " << R << " must be finite and non-negative");
    CFEBI_REQUIRE(std::isfinite(z) && z <= 0.0 && z >= -depth_,
                  "z = " << z << " must lie in the fluid, -depth = " << -depth_ << " <= z <= 0");
    CFEBI_REQUIRE(std::isfinite(zeta) && zeta <= 0.0 && zeta >= -depth_,
                  "zeta = " << zeta << " must lie in the fluid, -depth = " << -depth_ << " <= zeta <= 0");
  }

  struct TableHolder {
    std::mutex mutex;
    std::unique_ptr<const detail::FiniteDepthTable> table;
    std::atomic<const detail::FiniteDepthTable*> ready{nullptr};
  };

  double nu_ = 0.0, depth_ = 0.0, k_ = 0.0, switch_R_ = 0.0;
  double table_R_ = -1.0;                ///< R ≤ table_R_ by the tables (−1: none)
  std::shared_ptr<TableHolder> table_;   ///< shared by copies
  detail::FiniteDepthSeries series_;
  detail::FiniteDepthIntegral integral_;
};

static_assert(GreenFunction<FiniteDepthGreen>, "FiniteDepthGreen must model GreenFunction");

}  // namespace cfebi::green
