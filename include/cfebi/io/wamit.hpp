#pragma once
/// \file
/// WAMIT-format numeric output of a study (hydro::StudyResult): the files that offshore
/// post-processors (WEC-Sim's BEMIO, BEMRosetta, OpenFAST's HydroDyn, capytaine's readers) read.
///
/// Layout, from the WAMIT User Manual (v7, chapter "Output files", section "Numeric output
/// files", and chapter "Definition of quantities"); one row per line, no header line, the
/// numbers free-format separated by blanks:
///
///   STEM.1    PER  I  J  Abar(I,J)  Bbar(I,J)                       added mass, damping
///   STEM.2    PER  BETA  I  Mod(Xbar)  Pha(Xbar)  Re(Xbar)  Im(Xbar)  exciting force, Haskind
///   STEM.3    PER  BETA  I  Mod(Xbar)  Pha(Xbar)  Re(Xbar)  Im(Xbar)  exciting force, direct
///   STEM.4    PER  BETA  I  Mod(ξbar)  Pha(ξbar)  Re(ξbar)  Im(ξbar)  motions (RAOs)
///   STEM.hst  I  J  Cbar(I,J)                                        hydrostatic restoring
///   STEM.8    PER  BETA1  BETA2  I  Mod  Pha  Re  Im  of Fbar          mean drift, momentum (far field)
///   STEM.9    PER  BETA1  BETA2  I  Mod  Pha  Re  Im  of Fbar          mean drift, pressure (near field)
///
/// PER = 2π/ω is the wave period (s), BETA the heading in degrees (the direction the waves travel,
/// from +x toward +y, as cfebi's), Pha the phase in degrees. Rows run over the frequencies in the
/// order solved, then (.2 … .4) the headings, then the modes I (.1 and .hst: I, then J). WAMIT also
/// writes rows with PER = −1 (zero frequency) and PER = 0 (infinite frequency) when those limits
/// are computed; cfebi does not compute them, so no such rows are written.
///
/// Non-dimensional values, with ρ the density, g gravity, L the length scale (WAMIT's ULEN), A the
/// wave amplitude (results are per unit amplitude) and r_i = 1 if mode i is a rotation, else 0:
///
///   Abar_ij = A_ij / (ρ L^k),  Bbar_ij = B_ij / (ρ ω L^k),  k = 3 + r_i + r_j
///   Xbar_i  = X_i / (ρ g A L^m),                            m = 2 + r_i
///   ξbar_i  = ξ_i / (A / L^n),                              n = r_i
///   Cbar_ij = C_ij / (ρ g L^k),                             k = 2 + r_i + r_j
///
/// Mean drift forces (.8, .9; written only when the study computed them, Study::drift): WAMIT's
/// "mean drift forces by momentum conservation" (.8, modes I = 1, 2, 6 only: surge, sway force
/// and yaw moment) and "by pressure integration" (.9, I = 1 … 6), the manual's section "Mean
/// drift force and moment"; unidirectional waves, so BETA1 = BETA2 = the heading. The force is
/// real and time-independent, so Re = Fbar, Im = 0, Mod = |Fbar| and Pha = 0° or 180° (no
/// conjugation: the mean is the same in either time convention). Per unit amplitude squared:
///
///   Fbar_i  = F_i / (ρ g A² L^k),                           k = 1 + r_i (1 forces, 2 moments)
///
/// Body b's modes are I = 6b + 1 … 6b + 6 as in the other files. The .8 rows of body b come from
/// the momentum flux through its own box (hydro::far_field_per_body: every box must hold one
/// body; WAMIT instead gives one total for all bodies, from a surface around them all). A body
/// moved by a free generalised mode has no near-field drift (NaN): its .9 rows are not written.
///
/// Time factor: WAMIT writes complex amplitudes for e^{+iωt}, cfebi computes them for e^{−iωt}
/// (docs/theory.md). The same real force Re{X e^{−iωt}} = Re{conj(X) e^{+iωt}}, so the complex
/// values written are the conjugates of cfebi's: Re(Xbar) = Re X / (ρ g L^m),
/// Im(Xbar) = −Im X / (ρ g L^m), and Pha = arg(conj X) = −arg X, in (−180°, 180°]: the force is
/// |X| cos(ωt + Pha) when the wave elevation at the origin is A cos(ωt). A and B are real and the
/// same in both conventions (force −A ξ̈ − B ξ̇). Both codes define the incident wave with its
/// crest at the origin at t = 0, so no phase shift is added. The column order, the scaling and the
/// sign of the phase agree with a published WAMIT run of a floating hemisphere (WEC-Sim's
/// examples/BEMIO/WAMIT/Sphere; tests/data/wamit/README.md, ctest cfebi-run.wamit_published).
///
/// Modes: I = 1 … 6 are surge, sway, heave, roll, pitch, yaw of body 0 (rotations about its
/// reference point), 6b + j those of body b; then the generalised modes body by body, then the
/// combined modes, in the order of StudyResult::labels (I = index + 1). For one body this is
/// WAMIT's numbering of generalised modes (j = 7, 8, … after the rigid six). For several bodies
/// with generalised modes it is not WAMIT's, which numbers the modes body by body, each body's
/// generalised modes after its own rigid ones (manual section 9.5; not checked against a
/// multi-body WAMIT file); StudyResult::labels names every index. Generalised modes
/// are scaled as translations (r = 0: their displacement field is dimensionless, the
/// coordinate a length, as WAMIT treats j ≥ 7); a combined mode is a rotation when every one of
/// its terms is a rigid rotation, a translation otherwise.
///
/// The values written carry 11 significant digits (%.10E), so that a reader recovers results to
/// 1e-10 relative (tested to 1e-9 by the cfebi-run.wamit ctest).

#include <cfebi/core/error.hpp>
#include <cfebi/hydro/drift_per_body.hpp>
#include <cfebi/hydro/study.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace cfebi::io {

/// The scales of the non-dimensional values: ρ, g and L (WAMIT's ULEN).
struct WamitScale {
  double density = 1025.0;
  double gravity = 9.81;
  double length = 1.0;
};

namespace detail {

inline void check_scale(const WamitScale& s)
{
  CFEBI_REQUIRE(std::isfinite(s.density) && s.density > 0,
                "density " << s.density << " must be positive");
  CFEBI_REQUIRE(std::isfinite(s.gravity) && s.gravity > 0,
                "gravity " << s.gravity << " must be positive");
  CFEBI_REQUIRE(std::isfinite(s.length) && s.length > 0,
                "length scale (ULEN) " << s.length << " must be positive");
}

inline void append(std::string& out, const char* format, double x)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, x);
  out += buffer;
}

inline void append_index(std::string& out, int i)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, " %5d", i);
  out += buffer;
}

inline void append_value(std::string& out, double x)
{
  append(out, " %17.10E", x);
}

/// One row's Mod, Pha (degrees), Re, Im of the e^{+iωt} amplitude conj(x) / scale.
inline void append_complex(std::string& out, std::complex<double> x, double scale)
{
  const std::complex<double> w = std::conj(x) / scale;
  append_value(out, std::abs(w));
  append_value(out, std::arg(w) * 180 / std::numbers::pi);
  append_value(out, w.real());
  append_value(out, w.imag());
}

inline double period(const hydro::FrequencyResult& r)
{
  return 2 * std::numbers::pi / r.omega();
}

}  // namespace detail

/// 1 if mode i of the set is a rotation (roll, pitch, yaw, or a combination of rotations only),
/// 0 otherwise: the r_i of the file comment.
inline int wamit_rotational(const hydro::ModeSet& modes, int i)
{
  for (const auto& t : modes.mode(i).terms)
    if (t.rigid < 3) return 0;  // a translation (0 … 2) or a displacement field (−1)
  return 1;
}

/// The .1 file: PER I J Abar Bbar for every frequency and pair of modes.
inline std::string wamit_added_mass_damping(const hydro::StudyResult& r, const WamitScale& s)
{
  detail::check_scale(s);
  std::string out;
  const int n = r.modes.n_modes();
  for (const auto& f : r.results)
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const double lk =
            std::pow(s.length, 3 + wamit_rotational(r.modes, i) + wamit_rotational(r.modes, j));
        detail::append_value(out, detail::period(f));
        detail::append_index(out, i + 1);
        detail::append_index(out, j + 1);
        detail::append_value(out, f.added_mass(i, j) / (s.density * lk));
        detail::append_value(out, f.damping(i, j) / (s.density * f.omega() * lk));
        out += '\n';
      }
  return out;
}

/// Which exciting force a .2 or .3 file holds.
enum class WamitExcitation { haskind, direct };

/// The .2 (Haskind) or .3 (direct) file: PER BETA I Mod Pha Re Im of Xbar.
inline std::string wamit_excitation(const hydro::StudyResult& r, const WamitScale& s,
                                    WamitExcitation which)
{
  detail::check_scale(s);
  std::string out;
  const int n = r.modes.n_modes();
  for (const auto& f : r.results) {
    const Eigen::MatrixXcd& x =
        which == WamitExcitation::direct ? f.excitation : f.excitation_haskind;
    for (int h = 0; h < f.n_headings(); ++h)
      for (int i = 0; i < n; ++i) {
        detail::append_value(out, detail::period(f));
        detail::append_value(out, f.headings[static_cast<std::size_t>(h)] * 180 / std::numbers::pi);
        detail::append_index(out, i + 1);
        detail::append_complex(
            out, x(h, i),
            s.density * s.gravity * std::pow(s.length, 2 + wamit_rotational(r.modes, i)));
        out += '\n';
      }
  }
  return out;
}

/// The .4 file: PER BETA I Mod Pha Re Im of ξbar (0 for the modes of fixed bodies).
inline std::string wamit_motions(const hydro::StudyResult& r, const WamitScale& s)
{
  detail::check_scale(s);
  CFEBI_REQUIRE(r.motions.size() == r.results.size(),
                "the result has " << r.motions.size() << " motion tables for " << r.results.size()
                                  << " frequencies");
  std::string out;
  const int n = r.modes.n_modes();
  for (std::size_t k = 0; k < r.results.size(); ++k) {
    const auto& f = r.results[k];
    for (int h = 0; h < f.n_headings(); ++h)
      for (int i = 0; i < n; ++i) {
        detail::append_value(out, detail::period(f));
        detail::append_value(out, f.headings[static_cast<std::size_t>(h)] * 180 / std::numbers::pi);
        detail::append_index(out, i + 1);
        detail::append_complex(out, r.motions[k](h, i),
                               1 / std::pow(s.length, wamit_rotational(r.modes, i)));
        out += '\n';
      }
  }
  return out;
}

/// The .hst file: I J Cbar for every pair of modes. `restoring` is the hydrostatic restoring
/// matrix over the independent modes (rigid and generalised: StudyModel::motion_model.restoring)
/// or over all modes; combined modes c = P m get P C Pᵀ (P = ModeSet::combination).
inline std::string wamit_hydrostatics(const hydro::StudyResult& r, const Eigen::MatrixXd& restoring,
                                      const WamitScale& s)
{
  detail::check_scale(s);
  const int n = r.modes.n_modes(), ni = r.modes.n_independent();
  CFEBI_REQUIRE(
      restoring.rows() == restoring.cols() && (restoring.rows() == n || restoring.rows() == ni),
      "the restoring matrix is " << restoring.rows() << " x " << restoring.cols() << ", must be "
                                 << ni << " x " << ni << " or " << n << " x " << n);
  Eigen::MatrixXd c = restoring;
  if (restoring.rows() != n) {
    const Eigen::MatrixXd p = r.modes.combination<Eigen::MatrixXd>();
    c = p * restoring * p.transpose();
  }
  std::string out;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      detail::append_index(out, i + 1);
      detail::append_index(out, j + 1);
      detail::append_value(out, c(i, j) / (s.density * s.gravity *
                                           std::pow(s.length, 2 + wamit_rotational(r.modes, i) +
                                                                  wamit_rotational(r.modes, j))));
      out += '\n';
    }
  return out;
}

/// Which mean drift force a .8 or .9 file holds.
enum class WamitDrift { momentum, pressure };

/// The .8 (momentum: far field, I = 6b + 1, 6b + 2, 6b + 6) or .9 (pressure: near field, I = 6b + 1
/// … 6b + 6) file: PER BETA1 BETA2 I Mod Pha Re Im of Fbar, for every frequency, heading, body and
/// component; rows of NaN values (a body with a free generalised mode, near field) are left out.
inline std::string wamit_drift(const hydro::StudyResult& r, const WamitScale& s, WamitDrift which)
{
  detail::check_scale(s);
  CFEBI_REQUIRE(r.drift.size() == r.results.size(),
                "the result has " << r.drift.size() << " drift tables for " << r.results.size()
                                  << " frequencies (Study::drift)");
  std::string out;
  for (std::size_t k = 0; k < r.results.size(); ++k) {
    const auto& f = r.results[k];
    const hydro::DriftForces& d = r.drift[k];
    const auto n_bodies = static_cast<int>(d.near_field.cols() / 6);
    const Eigen::MatrixXd values =
        which == WamitDrift::pressure ? d.near_field : hydro::far_field_per_body(d, n_bodies);
    const int per_body = which == WamitDrift::pressure ? 6 : 3;
    for (int h = 0; h < f.n_headings(); ++h)
      for (int b = 0; b < n_bodies; ++b)
        for (int c = 0; c < per_body; ++c) {
          const int j = which == WamitDrift::pressure ? c : (c == 2 ? 5 : c);  // rigid mode 0 … 5
          const double v = values(h, per_body * b + c);
          if (std::isnan(v)) continue;
          const double beta = f.headings[static_cast<std::size_t>(h)] * 180 / std::numbers::pi;
          const double w = v / (s.density * s.gravity * std::pow(s.length, j < 3 ? 1 : 2));
          detail::append_value(out, detail::period(f));
          detail::append_value(out, beta);
          detail::append_value(out, beta);
          detail::append_index(out, 6 * b + j + 1);
          detail::append_value(out, std::abs(w));
          detail::append_value(out, w < 0 ? 180.0 : 0.0);
          detail::append_value(out, w);
          detail::append_value(out, 0.0);
          out += '\n';
        }
  }
  return out;
}

/// Writes STEM.1, STEM.2, STEM.3, STEM.4 and STEM.hst (STEM a path without extension, e.g.
/// "out/hemisphere"), and STEM.8, STEM.9 when the result holds the mean drift forces; throws
/// std::runtime_error naming a file that cannot be written.
inline void write_wamit(const std::filesystem::path& stem, const hydro::StudyResult& r,
                        const Eigen::MatrixXd& restoring, const WamitScale& s)
{
  std::vector<std::pair<const char*, std::string>> files = {
      {".1", wamit_added_mass_damping(r, s)},
      {".2", wamit_excitation(r, s, WamitExcitation::haskind)},
      {".3", wamit_excitation(r, s, WamitExcitation::direct)},
      {".4", wamit_motions(r, s)},
      {".hst", wamit_hydrostatics(r, restoring, s)},
  };
  if (!r.drift.empty()) {
    files.emplace_back(".8", wamit_drift(r, s, WamitDrift::momentum));
    files.emplace_back(".9", wamit_drift(r, s, WamitDrift::pressure));
  }
  for (const auto& [extension, text] : files) {
    const std::filesystem::path p = stem.string() + extension;
    std::ofstream o(p);
    o << text;
    o.close();
    if (!o) throw std::runtime_error("cfebi::io::write_wamit: cannot write " + p.string());
  }
}

}  // namespace cfebi::io
