#pragma once
/// \file
/// The self-checks of one frequency's result: identities every exact solution satisfies, so
/// that a result carries the evidence of its own accuracy (docs/theory.md "Frequencies, modes
/// and equations of motion"; docs/case-file.md "checks").
///
/// - reciprocity: A and B are symmetric (Newman 1977 §6.17, Green's theorem between two
///   radiation potentials): max |A − Aᵀ| / max |A|, the same for B;
/// - Haskind: the exciting force from the radiation potentials equals the direct one:
///   haskind_error (max over headings and modes of |X − X^H| / max(|X|, 1 % of max |X|));
/// - the energy relation (Newman 1977 §6.18), when the headings are equally spaced over 2π:
///   B = k/(8πρgC_g) ∮ X Xᴴ dβ, max |B − Re B_E| / max |B|;
/// - the damping is the rate of energy radiated to infinity, so B (its symmetric part) is
///   positive semi-definite: the smallest eigenvalue over the largest, ≥ −(round-off) (exactly
///   0 for dependent modes, such as a combined mode beside its parts);
/// - the relative distance in ν of the frequency to the nearest irregular frequency of the
///   boxes (bie/irregular_frequencies.hpp), min |ν − ν_mn| / ν_mn: near 0 the result is not
///   to be trusted (docs/theory.md "Irregular frequencies").
///
/// Thresholds (CheckThresholds) turn them into warnings; the defaults are 10 to 100 times what
/// the default meshes give (docs/validation.md: reciprocity ≤ 1e-4, Haskind and energy ≤ 1e-3).
#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/core/constants.hpp>
#include <cfebi/hydro/diffraction.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace cfebi::hydro {

/// The self-checks of one frequency (see the file comment).
struct FrequencyChecks {
  double added_mass_asymmetry = 0;  ///< max |A − Aᵀ| / max |A|
  double damping_asymmetry = 0;     ///< max |B − Bᵀ| / max |B|
  double haskind = 0;               ///< haskind_error with the 1 % floor
  /// max |B − Re B_E| / max |B|; empty unless the headings are equally spaced over 2π
  std::optional<double> energy_relation;
  double damping_eigenvalue_ratio = 0;  ///< λ_min / λ_max of (B + Bᵀ)/2
  /// min over the boxes of |ν − ν_mn| / ν_mn (infinity without boxes)
  double irregular_distance = std::numeric_limits<double>::infinity();
};

/// When a check becomes a warning.
struct CheckThresholds {
  double asymmetry = 1e-2;        ///< of A and B
  double haskind = 5e-2;
  double energy_relation = 5e-2;
  double eigenvalue_ratio = -1e-6;  ///< warn below
  double irregular_distance = 0.05;  ///< warn below (cfebi-run's box tolerance)
};

namespace detail {

inline double asymmetry(const Eigen::MatrixXd& m)
{
  const double scale = m.cwiseAbs().maxCoeff();
  return scale > 0 ? (m - m.transpose()).cwiseAbs().maxCoeff() / scale : 0.0;
}

/// Headings β_h equally spaced over 2π, each direction once (the energy relation's quadrature).
inline bool headings_cover_circle(const std::vector<double>& headings)
{
  const int n = static_cast<int>(headings.size());
  if (n < 2) return false;
  const double step = 2 * pi / n;
  std::vector<long> slot;
  for (double b : headings) {
    if (!std::isfinite(b)) return false;
    const double t = (b - headings[0]) / step;
    if (std::abs(t - std::round(t)) > 1e-9) return false;
    slot.push_back(((std::lround(t) % n) + n) % n);
  }
  std::sort(slot.begin(), slot.end());
  for (int h = 0; h < n; ++h)
    if (slot[static_cast<std::size_t>(h)] != h) return false;
  return true;
}

}  // namespace detail

/// min |ν − ν_mn| / ν_mn over the irregular frequencies of `box` (the nearest lies below 2ν or
/// is the lowest, ν_11).
inline double irregular_distance(const bie::Box& box, double nu)
{
  double d = std::abs(nu - bie::irregular_nu(box, 1, 1)) / bie::irregular_nu(box, 1, 1);
  for (const auto& f : bie::irregular_frequencies(box, 2 * nu)) d = std::min(d, std::abs(nu - f.nu) / f.nu);
  return d;
}

/// The self-checks of `r`, solved with the given boxes.
inline FrequencyChecks check_frequency(const FrequencyResult& r, const std::vector<bie::Box>& boxes = {})
{
  FrequencyChecks c;
  c.added_mass_asymmetry = detail::asymmetry(r.added_mass);
  c.damping_asymmetry = detail::asymmetry(r.damping);
  if (r.excitation.cwiseAbs().maxCoeff() > 0) c.haskind = haskind_error(r, 1.0);
  const double b_scale = r.damping.cwiseAbs().maxCoeff();
  if (b_scale > 0 && detail::headings_cover_circle(r.headings)) {
    const Eigen::MatrixXd be = energy_relation_damping(r.excitation, r.headings, r.frequency).real();
    c.energy_relation = (r.damping - be).cwiseAbs().maxCoeff() / b_scale;
  }
  if (b_scale > 0) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (r.damping + r.damping.transpose()),
                                                             Eigen::EigenvaluesOnly);
    const Eigen::VectorXd& l = eig.eigenvalues();  // ascending
    c.damping_eigenvalue_ratio = l(0) / std::max(std::abs(l(0)), std::abs(l(l.size() - 1)));
  }
  for (const bie::Box& b : boxes) c.irregular_distance = std::min(c.irregular_distance, irregular_distance(b, r.nu()));
  return c;
}

/// The checks of `c` beyond the thresholds, one sentence each ("the Haskind error 0.083 exceeds
/// 0.05").
inline std::vector<std::string> check_warnings(const FrequencyChecks& c, const CheckThresholds& t = {})
{
  std::vector<std::string> out;
  auto text = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return std::string(buf);
  };
  if (c.added_mass_asymmetry > t.asymmetry)
    out.push_back("the asymmetry of A, " + text(c.added_mass_asymmetry) + ", exceeds " + text(t.asymmetry));
  if (c.damping_asymmetry > t.asymmetry)
    out.push_back("the asymmetry of B, " + text(c.damping_asymmetry) + ", exceeds " + text(t.asymmetry));
  if (c.haskind > t.haskind)
    out.push_back("the Haskind-vs-direct error " + text(c.haskind) + " exceeds " + text(t.haskind));
  if (c.energy_relation && *c.energy_relation > t.energy_relation)
    out.push_back("the energy-relation error " + text(*c.energy_relation) + " exceeds " + text(t.energy_relation));
  if (c.damping_eigenvalue_ratio < t.eigenvalue_ratio)
    out.push_back("B has a negative eigenvalue, " + text(c.damping_eigenvalue_ratio) + " of the largest (below " +
                  text(t.eigenvalue_ratio) + ")");
  if (c.irregular_distance < t.irregular_distance)
    out.push_back("the frequency is " + text(100 * c.irregular_distance) + " % from an irregular frequency of a box (below " +
                  text(100 * t.irregular_distance) + " %)");
  return out;
}

}  // namespace cfebi::hydro
