#pragma once
/// \file
/// The water, one wave frequency made and checked once, and the incident wave
/// (docs/theory.md "Frequencies, modes and equations of motion", "Diffraction and exciting forces").
///
/// Time dependence e^{−iωt}; ν = ω²/g; k the real root of ν = k tanh kd (deep water k = ν).
/// A Frequency holds ω, ν, k, the period and the group velocity with the water they belong to;
/// every Green's function (make_green), incident wave and result of that frequency is built from
/// it, so that ν travels once:
///
///   const hydro::WaveConditions water{1025, 9.81, 30.0};
///   const hydro::Frequency f = hydro::Frequency::from_period(8.0, water);
///   const auto g = hydro::make_green<green::FiniteDepthGreen>(f);
///   const hydro::IncidentWave wave(f, 0.0);      // heading 0: propagating along +x

#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/mesh/mesh.hpp>
#include <cfebi/special/dispersion.hpp>

#include <array>
#include <cmath>
#include <complex>
#include <concepts>
#include <limits>

namespace cfebi::hydro {

/// Water properties. Any consistent units: SI (ρ = 1025 kg/m³, g = 9.81 m/s²) or
/// non-dimensional (ρ = g = 1, lengths in body radii). depth = ∞ is deep water.
struct WaveConditions {
  double density = 1.0;
  double gravity = 1.0;
  double depth = std::numeric_limits<double>::infinity();
};

namespace detail {
inline void check_water(const WaveConditions& w)
{
  CFEBI_REQUIRE(std::isfinite(w.density) && w.density > 0, "density " << w.density << " must be positive and finite");
  CFEBI_REQUIRE(std::isfinite(w.gravity) && w.gravity > 0, "gravity " << w.gravity << " must be positive and finite");
  CFEBI_REQUIRE(!std::isnan(w.depth) && w.depth > 0, "water depth " << w.depth << " must be positive (inf: deep water)");
}
}  // namespace detail

/// One wave frequency in given water: ω, ν = ω²/g, k, T = 2π/ω, C_g, made by one of the
/// from_* functions, which check the value and the water.
class Frequency {
 public:
  /// ω in rad/s (or the water's units).
  static Frequency from_omega(double omega, const WaveConditions& water)
  {
    detail::check_water(water);
    CFEBI_REQUIRE(std::isfinite(omega) && omega > 0, "omega " << omega << " must be positive and finite");
    const double nu = omega * omega / water.gravity;
    return Frequency(omega, nu, special::wavenumber(nu, water.depth), water);
  }
  /// ν = ω²/g, the deep-water wavenumber.
  static Frequency from_nu(double nu, const WaveConditions& water)
  {
    detail::check_water(water);
    CFEBI_REQUIRE(std::isfinite(nu) && nu > 0, "frequency nu = " << nu << " must be positive and finite");
    return Frequency(std::sqrt(nu * water.gravity), nu, special::wavenumber(nu, water.depth), water);
  }
  /// The wave period T = 2π/ω.
  static Frequency from_period(double period, const WaveConditions& water)
  {
    CFEBI_REQUIRE(std::isfinite(period) && period > 0, "period " << period << " must be positive and finite");
    return from_omega(2 * pi / period, water);
  }
  /// The wavenumber k: ω² = g k tanh kd (deep water ω² = g k); k is kept as given.
  static Frequency from_wavenumber(double k, const WaveConditions& water)
  {
    detail::check_water(water);
    CFEBI_REQUIRE(std::isfinite(k) && k > 0, "wavenumber " << k << " must be positive and finite");
    const double nu = std::isfinite(water.depth) ? k * std::tanh(k * water.depth) : k;
    return Frequency(std::sqrt(nu * water.gravity), nu, k, water);
  }

  double omega() const { return omega_; }
  double nu() const { return nu_; }
  double wavenumber() const { return k_; }
  double period() const { return 2 * pi / omega_; }
  double depth() const { return water_.depth; }
  bool deep_water() const { return std::isinf(water_.depth); }
  const WaveConditions& water() const { return water_; }

  /// C_g = dω/dk = (ω/2k)(1 + 2kd/sinh 2kd); deep water g/(2ω).
  double group_velocity() const
  {
    if (deep_water()) return 0.5 * omega_ / k_;
    const double two_kd = 2 * k_ * water_.depth;
    const double ratio = two_kd > 700 ? 0.0 : two_kd / std::sinh(two_kd);
    return 0.5 * omega_ / k_ * (1 + ratio);
  }

 private:
  Frequency(double omega, double nu, double k, const WaveConditions& water) : omega_(omega), nu_(nu), k_(k), water_(water) {}

  double omega_, nu_, k_;
  WaveConditions water_;
};

/// A wave Green's function type made from ν (deep water, e.g. green::InfiniteDepthGreen) or
/// from (ν, depth) (finite depth, e.g. green::FiniteDepthGreen).
template <class G>
concept FrequencyGreenFunction = std::constructible_from<G, double> || std::constructible_from<G, double, double>;

/// The Green's function of type G at frequency f, for f's depth.
template <FrequencyGreenFunction G>
G make_green(const Frequency& f)
{
  if constexpr (std::constructible_from<G, double, double>) {
    CFEBI_REQUIRE(!f.deep_water(), "the Green's function type is for finite depth, the water is deep");
    return G(f.nu(), f.depth());
  } else {
    CFEBI_REQUIRE(f.deep_water(), "the Green's function type is for deep water, the depth is " << f.depth());
    return G(f.nu());
  }
}

namespace detail {
/// g must be the Green's function of f: the same ν and depth.
template <class Green>
void check_green(const Green& g, const Frequency& f)
{
  if constexpr (requires { g.nu(); })
    CFEBI_REQUIRE(std::abs(g.nu() - f.nu()) <= 1e-12 * f.nu(),
                  "the Green's function is for nu = " << g.nu() << ", the frequency's nu is " << f.nu());
  if constexpr (requires { g.depth(); })
    CFEBI_REQUIRE(g.depth() == f.depth(),
                  "the Green's function is for depth " << g.depth() << ", the water depth is " << f.depth());
  else
    CFEBI_REQUIRE(f.deep_water(), "a Green's function without depth() is deep water; the water depth is " << f.depth());
}
}  // namespace detail

/// The incident wave of unit amplitude: value and gradient of φ0 at a point (z ≤ 0).
class IncidentWave {
 public:
  using Complex = std::complex<double>;
  struct Value {
    Complex potential;
    std::array<Complex, 3> gradient;
  };

  /// Heading β in radians (direction of propagation from +x toward +y).
  IncidentWave(const Frequency& f, double heading)
      : heading_(heading), depth_(f.depth()), k_(f.wavenumber()), amplitude_(f.water().gravity / f.omega())
  {
    CFEBI_REQUIRE(std::isfinite(heading), "heading " << heading << " must be finite");
    c_ = std::cos(heading);
    s_ = std::sin(heading);
  }

  double wavenumber() const { return k_; }
  double heading() const { return heading_; }

  /// φ0 and ∇φ0 at x. The depth factors are written with decaying exponentials,
  /// cosh k(z+d)/cosh kd = (e^{kz} + e^{−k(z+2d)})/(1 + e^{−2kd}), so no kd overflows.
  Value evaluate(const mesh::Point3& x) const
  {
    CFEBI_REQUIRE(x[2] <= 1e-12 * (1 + std::abs(x[0]) + std::abs(x[1])) && (std::isinf(depth_) || x[2] >= -depth_ * (1 + 1e-12)),
                  "point z = " << x[2] << " is outside the water (depth " << depth_ << ")");
    double ch = std::exp(k_ * x[2]), sh = ch;
    if (std::isfinite(depth_)) {
      const double image = std::exp(-k_ * (x[2] + 2 * depth_));
      const double scale = 1 + std::exp(-2 * k_ * depth_);
      ch = (ch + image) / scale;
      sh = (sh - image) / scale;
    }
    const Complex e = std::exp(Complex(0, k_ * (x[0] * c_ + x[1] * s_)));
    const Complex a = Complex(0, -amplitude_) * e;  // −(ig/ω) e^{ik·x}
    const Complex ik(0, k_);
    Value v;
    v.potential = a * ch;
    v.gradient = {ik * c_ * a * ch, ik * s_ * a * ch, k_ * a * sh};
    return v;
  }

  /// Free-surface elevation η = (iω/g) φ0(x, y, 0) = e^{ik(x cos β + y sin β)}.
  Complex elevation(double x, double y) const { return std::exp(Complex(0, k_ * (x * c_ + y * s_))); }

 private:
  double heading_, depth_, k_, amplitude_, c_ = 1, s_ = 0;
};

}  // namespace cfebi::hydro
