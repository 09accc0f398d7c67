#pragma once
/// \file
/// Irregular frequencies of the exterior boundary integral on a rectangular box (docs/theory.md "Irregular frequencies of a box",
/// docs/theory.md "Irregular frequencies of a box"): prediction per symmetry class, proximity
/// warnings, and a box proposal that keeps them away from requested frequencies.
///
/// All frequencies are given as ν = ω²/g [1/m]; helpers convert from ω.

#include <cfebi/core/error.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

namespace cfebi::bie {

/// An axis-aligned box around a body: |x − center_x| ≤ half_x, |y − center_y| ≤ half_y, from
/// the free surface down to z = −depth. `to_seabed` means the box bottom lies on the seabed
/// (then depth must equal the water depth and the bottom is not part of S_J).
struct Box {
  double center_x = 0.0;
  double center_y = 0.0;
  double half_x = 1.0;
  double half_y = 1.0;
  double depth = 1.0;
  bool to_seabed = false;
};

enum class Parity { even, odd };

/// Parity of a potential about the box's planes x = center_x and y = center_y.
struct SymmetryClass {
  Parity x = Parity::even;
  Parity y = Parity::even;
  friend bool operator==(const SymmetryClass&, const SymmetryClass&) = default;
};

inline std::string to_string(SymmetryClass c)
{
  return std::string(c.x == Parity::even ? "even" : "odd") + "-x/" +
         (c.y == Parity::even ? "even" : "odd") + "-y";
}

/// The symmetry class of the eigenfunction (m, n): odd m is even in x, even m is odd in x.
constexpr SymmetryClass symmetry_class_of(int m, int n)
{
  return {m % 2 == 1 ? Parity::even : Parity::odd, n % 2 == 1 ? Parity::even : Parity::odd};
}

struct IrregularFrequency {
  int m = 1;                 ///< half-wave count along x
  int n = 1;                 ///< half-wave count along y
  double horizontal_wavenumber = 0.0;  ///< K_mn = π √((m/2a)² + (n/2b)²)
  double nu = 0.0;           ///< ν_mn = ω²/g at which the box's interior problem is singular
  SymmetryClass symmetry;    ///< class of the potentials it affects
};

namespace detail {
inline void check_box(const Box& box, const char* where)
{
  CFEBI_REQUIRE(std::isfinite(box.half_x) && box.half_x > 0 && std::isfinite(box.half_y) &&
                    box.half_y > 0 && std::isfinite(box.depth) && box.depth > 0,
                "box half widths " << box.half_x << ", " << box.half_y << " and depth "
                                   << box.depth << " must be positive and finite (" << where
                                   << ")");
}
}  // namespace detail

/// ν_mn of a single eigenfunction of the box (lifted: K coth Kh; on the seabed: K tanh Kd).
inline double irregular_nu(const Box& box, int m, int n)
{
  detail::check_box(box, "irregular_nu");
  CFEBI_REQUIRE(m >= 1 && n >= 1, "mode numbers m = " << m << ", n = " << n << " must be >= 1");
  const double K = std::numbers::pi * std::hypot(m / (2.0 * box.half_x), n / (2.0 * box.half_y));
  const double Kh = K * box.depth;
  return box.to_seabed ? K * std::tanh(Kh) : K / std::tanh(Kh);
}

/// Every irregular frequency of the box with ν_mn ≤ nu_max, sorted by ν.
inline std::vector<IrregularFrequency> irregular_frequencies(const Box& box, double nu_max)
{
  detail::check_box(box, "irregular_frequencies");
  CFEBI_REQUIRE(std::isfinite(nu_max) && nu_max > 0, "nu_max = " << nu_max << " must be positive");
  // ν_mn ≥ K_mn tanh(K_mn h) grows with m and n, and ν_mn ≥ K_mn for a lifted box; for a box on
  // the seabed K tanh(K d) is monotone in K, so the enumeration can stop once it exceeds nu_max.
  std::vector<IrregularFrequency> out;
  for (int m = 1;; ++m) {
    if (irregular_nu(box, m, 1) > nu_max) break;
    for (int n = 1;; ++n) {
      const double nu = irregular_nu(box, m, n);
      if (nu > nu_max) break;
      const double K =
          std::numbers::pi * std::hypot(m / (2.0 * box.half_x), n / (2.0 * box.half_y));
      out.push_back({m, n, K, nu, symmetry_class_of(m, n)});
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.nu < b.nu; });
  return out;
}

/// Irregular frequencies within relative distance `tolerance` of ν (|ν − ν_mn| ≤ tol · ν_mn),
/// optionally only those of the given classes (an empty list means every class).
inline std::vector<IrregularFrequency> near_irregular_frequencies(
    const Box& box, double nu, double tolerance, const std::vector<SymmetryClass>& classes = {})
{
  CFEBI_REQUIRE(std::isfinite(nu) && nu > 0, "frequency nu = " << nu << " must be positive");
  CFEBI_REQUIRE(tolerance >= 0 && tolerance < 1, "tolerance " << tolerance << " not in [0, 1)");
  std::vector<IrregularFrequency> out;
  for (const auto& f : irregular_frequencies(box, nu / (1.0 - tolerance))) {
    const bool class_matters =
        classes.empty() || std::find(classes.begin(), classes.end(), f.symmetry) != classes.end();
    if (class_matters && std::abs(nu - f.nu) <= tolerance * f.nu) out.push_back(f);
  }
  return out;
}

/// The body a box must contain: |x − center_x| ≤ half_x, |y − center_y| ≤ half_y, down to
/// z = −draft (the body's plan bounding box after yaw).
struct BodyExtent {
  double center_x = 0.0;
  double center_y = 0.0;
  double half_x = 1.0;
  double half_y = 1.0;
  double draft = 1.0;
};

struct BoxProposalOptions {
  double min_gap = 0.1;      ///< smallest clearance box − body, relative to the body's size
  double max_gap = 1.5;      ///< largest clearance tried, relative to the body's size
  int steps = 28;            ///< candidate clearances per direction
  double tolerance = 0.05;   ///< requested ν must stay this far (relative) from every ν_mn
  bool to_seabed = false;    ///< box reaching the seabed (then water_depth is its depth)
  double water_depth = std::numeric_limits<double>::infinity();
};

struct BoxProposal {
  Box box;
  bool clear = false;  ///< true if every requested ν keeps `tolerance` away from every ν_mn
  std::vector<IrregularFrequency> conflicts;  ///< the ν_mn too close to a requested ν (if !clear)
};

/// Proposes the box with the least volume, among candidate clearances, whose irregular
/// frequencies stay `tolerance` away from every requested ν (all symmetry classes). If no
/// candidate clears all of them, returns the one with the fewest conflicts and clear = false.
inline BoxProposal propose_box(const BodyExtent& body, const std::vector<double>& nus,
                               const BoxProposalOptions& options = {})
{
  CFEBI_REQUIRE(body.half_x > 0 && body.half_y > 0 && body.draft > 0,
                "body extent " << body.half_x << " x " << body.half_y << " x " << body.draft
                               << " must be positive");
  CFEBI_REQUIRE(!nus.empty(), "no frequency requested");
  CFEBI_REQUIRE(options.steps >= 1 && options.min_gap > 0 && options.max_gap >= options.min_gap,
                "gap range [" << options.min_gap << ", " << options.max_gap << "] with "
                              << options.steps << " steps is empty");
  if (options.to_seabed)
    CFEBI_REQUIRE(std::isfinite(options.water_depth) && options.water_depth > body.draft,
                  "a box on the seabed needs a finite water depth below the body's draft "
                      << body.draft << " (got " << options.water_depth << ")");
  for (double nu : nus) CFEBI_REQUIRE(std::isfinite(nu) && nu > 0, "frequency nu = " << nu << " must be positive");

  const double size = std::max({body.half_x, body.half_y, body.draft});
  auto gap = [&](int i) {
    return options.steps == 1 ? options.min_gap
                              : options.min_gap + (options.max_gap - options.min_gap) * i /
                                                      (options.steps - 1);
  };
  BoxProposal best;
  std::size_t best_conflicts = std::numeric_limits<std::size_t>::max();
  double best_volume = std::numeric_limits<double>::infinity();
  const int nz = options.to_seabed ? 1 : options.steps;
  for (int ix = 0; ix < options.steps; ++ix)
    for (int iy = 0; iy < options.steps; ++iy)
      for (int iz = 0; iz < nz; ++iz) {
        Box box{body.center_x, body.center_y, body.half_x + gap(ix) * size,
                body.half_y + gap(iy) * size,
                options.to_seabed ? options.water_depth : body.draft + gap(iz) * size,
                options.to_seabed};
        if (!options.to_seabed && std::isfinite(options.water_depth) &&
            box.depth >= options.water_depth)
          continue;
        std::vector<IrregularFrequency> conflicts;
        for (double nu : nus)
          for (const auto& f : near_irregular_frequencies(box, nu, options.tolerance))
            conflicts.push_back(f);
        const double volume = box.half_x * box.half_y * box.depth;
        if (conflicts.size() < best_conflicts ||
            (conflicts.size() == best_conflicts && volume < best_volume)) {
          best_conflicts = conflicts.size();
          best_volume = volume;
          best = {box, conflicts.empty(), std::move(conflicts)};
        }
      }
  return best;
}

}  // namespace cfebi::bie
