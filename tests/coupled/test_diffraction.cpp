// Diffraction and exciting forces from the coupled FE/BIE system (hydro/diffraction.hpp):
// the incident wave, the consistency identities (symmetry of A and B, B ≥ 0,
// Haskind = direct, energy relation) on an axisymmetric and a non-axisymmetric body, the sign
// of X in the long-wave limit, and the bottom-mounted cylinder against MacCamy & Fuchs (1954)
// (tests/reference/maccamy_fuchs.py → tests/data/maccamy_fuchs.csv). The body pressures
// (body_pressures) integrate to the same F and X, and tend to the hydrostatic ρ g e^{kz} e^{ikx}
// of the incident wave in long waves.
#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/mesh/shapes.hpp>

#include "support/read_table.hpp"
#include "support/tolerance.hpp"
#include "support/unit_hemisphere.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <vector>

using namespace cfebi;
using C = std::complex<double>;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<double> equally_spaced_headings(int n, double first = 0.0)
{
  std::vector<double> h;
  for (int i = 0; i < n; ++i) h.push_back(first + 2 * pi * i / n);
  return h;
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// How far the pressures' integrals are from the result's forces: max |ΔF| / max |F| for the
/// radiation force F_ij = ω² A_ij + iω B_ij, the direct X and its Froude-Krylov part.
struct PressureIntegrals {
  double radiation, excitation, froude_krylov;
};

PressureIntegrals pressure_integrals(const hydro::FrequencyResult& r, const hydro::BodyPressures& p)
{
  const double w = r.omega();
  const Eigen::MatrixXcd f = (w * w) * r.added_mass.cast<C>() + C(0, w) * r.damping.cast<C>();
  // integrate_pressures puts column (mode j) of p in row j: F(j, i) = F_ij
  const Eigen::MatrixXcd fp = hydro::integrate_pressures(p, p.radiation, r.mode_set).transpose();
  const Eigen::MatrixXcd xp = hydro::integrate_pressures(p, p.diffraction, r.mode_set);
  const Eigen::MatrixXcd fk = hydro::integrate_pressures(p, p.incident, r.mode_set);
  return {(fp - f).cwiseAbs().maxCoeff() / f.cwiseAbs().maxCoeff(),
          (xp - r.excitation).cwiseAbs().maxCoeff() / r.excitation.cwiseAbs().maxCoeff(),
          (fk - r.froude_krylov).cwiseAbs().maxCoeff() / r.froude_krylov.cwiseAbs().maxCoeff()};
}

/// The unit hemisphere (Hex20, level 1) in `box`, after checking that ka is ≥ 5 % away from the
/// box's predicted irregular frequencies.
mesh::BodyMesh<element::Hex20> hemisphere_in_box(const bie::Box& box, double ka)
{
  REQUIRE(bie::near_irregular_frequencies(box, ka, 0.05).empty());
  return test::unit_hemisphere(box);
}

}  // namespace

TEST_CASE("The incident wave satisfies Laplace, the free-surface and seabed conditions and has unit elevation",
          "[coupled][hydro][property]")
{
  for (double depth : {inf, 2.0, 0.3}) {
    const hydro::WaveConditions water{1025.0, 9.81, depth};
    const double nu = 0.8;
    const hydro::Frequency f = hydro::Frequency::from_nu(nu, water);
    const hydro::IncidentWave w(f, 0.7);
    const double k = w.wavenumber();
    INFO("depth " << depth << ", k " << k);
    CHECK(test::relative_error(nu, k * (std::isinf(depth) ? 1.0 : std::tanh(k * depth))) < 1e-14);
    // η = (iω/g) φ0 at z = 0: unit amplitude, phase k(x cos β + y sin β)
    const mesh::Point3 s{0.3, -0.4, 0.0};
    const C eta = C(0, f.omega() / water.gravity) * w.evaluate(s).potential;
    CHECK(std::abs(eta - w.elevation(s[0], s[1])) < 1e-14);
    CHECK(std::abs(std::abs(eta) - 1.0) < 1e-14);
    CHECK(std::abs(eta - std::exp(C(0, k * (s[0] * std::cos(0.7) + s[1] * std::sin(0.7))))) < 1e-14);
    // ∂φ0/∂z = ν φ0 on z = 0
    const auto v0 = w.evaluate(s);
    CHECK(std::abs(v0.gradient[2] - nu * v0.potential) < 1e-13 * std::abs(v0.potential) * nu);
    // seabed: ∂φ0/∂z = 0
    if (std::isfinite(depth)) {
      const auto vb = w.evaluate({0.1, 0.2, -depth});
      CHECK(std::abs(vb.gradient[2]) < 1e-13 * std::abs(vb.potential) * k);
    }
    // gradient by central differences, and ∇²φ0 = 0 by the 7-point stencil
    const mesh::Point3 x{0.2, 0.5, -0.25 * std::min(depth, 1.0)};
    const double h = 1e-3;
    const auto v = w.evaluate(x);
    C lap = -6.0 * v.potential;
    for (int d = 0; d < 3; ++d) {
      mesh::Point3 xp = x, xm = x;
      xp[d] += h;
      xm[d] -= h;
      const C fp = w.evaluate(xp).potential, fm = w.evaluate(xm).potential;
      CHECK(std::abs((fp - fm) / (2 * h) - v.gradient[static_cast<std::size_t>(d)]) < 1e-5 * std::abs(v.potential) * k);
      lap += fp + fm;
    }
    CHECK(std::abs(lap / (h * h)) < 1e-5 * std::abs(v.potential) * k * k);
  }
  // deep water: ω = √(νg), C_g = g/(2ω); finite depth C_g → √(g d) in shallow water
  auto cg = [](double nu, double depth) { return hydro::Frequency::from_nu(nu, {1, 9.81, depth}).group_velocity(); };
  CHECK(test::relative_error(cg(0.5, inf), 9.81 / (2 * std::sqrt(0.5 * 9.81))) < 1e-14);
  CHECK(test::relative_error(cg(1e-6, 1.0), std::sqrt(9.81)) < 1e-5);
  CHECK(test::relative_error(cg(40.0, 1.0), 9.81 / (2 * std::sqrt(40 * 9.81))) < 1e-14);
}

TEST_CASE("Floating hemisphere, deep water, ka = 1: A, B symmetric, B >= 0, Haskind = direct, energy relation",
          "[coupled][hydro][property]")
{
  const double ka = 1.0;
  const bie::Box box{0.0, 0.0, 1.5, 1.5, 1.5, false};  // the default box of examples/05-hemisphere
  const auto body = hemisphere_in_box(box, ka);
  const green::InfiniteDepthGreen g(ka);
  const auto t0 = std::chrono::steady_clock::now();
  const hydro::CoupledSystem<element::Hex20> system(body.mesh, bie::singular_model(g));
  const hydro::WaveConditions water;  // ρ = g = 1, deep
  const auto r = hydro::solve_frequency(system, g, hydro::Frequency::from_nu(ka, water), {0.0, 0.5 * pi, 0.3}, hydro::ModeSet({{0, 0, 0}}));
  const double elapsed = seconds_since(t0);
  REQUIRE(r.added_mass.rows() == 6);
  REQUIRE(r.excitation.rows() == 3);
  REQUIRE(r.excitation.cols() == 6);
  REQUIRE(r.modes[2] == "body0:heave");

  const double asym_a = hydro::asymmetry(r.added_mass), asym_b = hydro::asymmetry(r.damping);
  const double eig = hydro::smallest_eigenvalue_ratio(r.damping);
  const double haskind = hydro::haskind_error(r);
  // one heading suffices: X at other headings by rotation (axisymmetric body)
  const Eigen::MatrixXcd x_rot = hydro::axisymmetric_excitation(r.excitation.row(0), 8);
  const Eigen::MatrixXcd be = hydro::energy_relation_damping(x_rot, equally_spaced_headings(8), hydro::Frequency::from_nu(ka, water));
  const double energy = (r.damping - be.real()).cwiseAbs().maxCoeff() / r.damping.cwiseAbs().maxCoeff();
  const double energy_imag = be.imag().cwiseAbs().maxCoeff() / r.damping.cwiseAbs().maxCoeff();
  const double e33 = std::abs(be(2, 2).real() - r.damping(2, 2)) / r.damping(2, 2);
  const double e11 = std::abs(be(0, 0).real() - r.damping(0, 0)) / r.damping(0, 0);
  // the computed heading π/2 against the rotation of heading 0 (the mesh is not exactly
  // axisymmetric: discretisation level)
  const Eigen::MatrixXcd x_rot4 = hydro::axisymmetric_excitation(r.excitation.row(0), 4);
  const double rot = (r.excitation.row(1) - x_rot4.row(1)).cwiseAbs().maxCoeff() / r.excitation.cwiseAbs().maxCoeff();
  INFO("hemisphere level 1, " << body.mesh.n_nodes() << " nodes, " << elapsed << " s: asym A " << asym_a << ", B "
                              << asym_b << "; min eig B " << eig << "; Haskind " << haskind << "; energy "
                              << energy << " (B33 " << e33 << ", B11 " << e11 << ", imag " << energy_imag
                              << "); rotation " << rot << "; X3 " << r.excitation(0, 2) << ", X1 "
                              << r.excitation(0, 0));
  CHECK(asym_a < 1e-3);
  CHECK(asym_b < 1e-3);
  CHECK(eig > -1e-3);
  CHECK(haskind < 1e-2);
  CHECK(energy < 1e-2);
  CHECK(energy_imag < 1e-2);
  CHECK(rot < 1e-2);
  // the energy relation holds for the total X, not for its incident-wave part alone
  const Eigen::MatrixXcd fk = hydro::axisymmetric_excitation(r.froude_krylov.row(0), 8);
  const Eigen::MatrixXcd be_fk = hydro::energy_relation_damping(fk, equally_spaced_headings(8), hydro::Frequency::from_nu(ka, water));
  CHECK(std::abs(be_fk(2, 2).real() - r.damping(2, 2)) > 0.05 * r.damping(2, 2));

  // body pressures: Σ w p n^B_i over the points reproduces F_ij = ω²A_ij + iωB_ij and X_i.
  // The same integrals as solve_frequency's (same rule, Q^T φ = Σ_q w_q φ(q) n_i(q)) in another
  // order: round-off (measured ≤ 3e-16); a wrong factor, sign or interpolation is O(1).
  const auto p = hydro::body_pressures(body.mesh, r);
  const PressureIntegrals pi_err = pressure_integrals(r, p);
  double area = 0;
  for (double w : p.weights) area += w;
  INFO("pressures at " << p.n_points() << " points: radiation " << pi_err.radiation << ", excitation "
                       << pi_err.excitation << ", Froude-Krylov " << pi_err.froude_krylov << "; wetted area " << area);
  CHECK(p.n_points() > 0);
  CHECK(pi_err.radiation < 1e-12);
  CHECK(pi_err.excitation < 1e-12);
  CHECK(pi_err.froude_krylov < 1e-12);
  // the wetted area 2πa² (the level-1 quadratic faces approximate the sphere)
  CHECK(std::abs(area - 2 * pi) < 1e-3 * 2 * pi);
  // the normals point out of the body into the fluid: radially outward on the sphere
  for (int q = 0; q < p.n_points(); ++q) {
    const auto& x = p.points[static_cast<std::size_t>(q)];
    const auto& n = p.normals[static_cast<std::size_t>(q)];
    CHECK(x[0] * n[0] + x[1] * n[1] + x[2] * n[2] > 0.99);
  }
}

TEST_CASE("Floating hemisphere in long waves: heave X -> rho g A_wp (real, positive), surge X -> -i omega^2 (rho V + A11)",
          "[coupled][hydro][accuracy]")
{
  // ω → 0: the body sits in a slowly rising and falling water surface. Heave: the hydrostatic
  // force ρ g A_wp η minus the inertia of the displaced water and added mass,
  // X3 = C33 − ω²(ρV + A33) + O(k³ a³ ρ g a²); surge: the Froude-Krylov force ρ V u̇ plus the
  // added-mass force A11 u̇, u̇ = ∂²φ0/∂t∂x = −iω²·η at the body, X1 = −iω²(ρV + A11) + O(...).
  // A sign error in φ0, the load P7, the factor −iωρ or the normal gives the opposite sign.
  const double ka = 0.1;
  const bie::Box box{0.0, 0.0, 1.25, 1.25, 1.25, false};
  const auto body = hemisphere_in_box(box, ka);
  const green::InfiniteDepthGreen g(ka);
  const hydro::CoupledSystem<element::Hex20> system(body.mesh, bie::singular_model(g));
  const hydro::WaveConditions water;
  const auto r = hydro::solve_frequency(system, g, hydro::Frequency::from_nu(ka, water), {0.0}, hydro::ModeSet({{0, 0, 0}}));
  const double c33 = pi, volume = 2.0 / 3.0 * pi, w2 = r.omega() * r.omega();
  const C x3 = r.excitation(0, 2), x1 = r.excitation(0, 0);
  const C x3_long = c33 - w2 * (volume + r.added_mass(2, 2));
  const C x1_long = C(0, -w2) * (volume + r.added_mass(0, 0));
  INFO("X3 " << x3 << " (long-wave " << x3_long << ", rho g A_wp " << c33 << "), X1 " << x1 << " (long-wave "
             << x1_long << ")");
  // Heave: measured X3 = 2.758 − 0.038i against 2.752 (0.2 % of ρ g A_wp); 2 % allows the
  // O((ka)^{3/2}..(ka)²) terms the long-wave form drops, a sign error gives −2 ρ g A_wp.
  CHECK(x3.real() > 0.8 * c33);
  CHECK(std::abs(x3 - x3_long) < 0.02 * c33);
  // Surge: the long-wave form is first order; the next term, the decay e^{kz} of the fluid
  // acceleration over the body (mean over the hemisphere 1 − 3ka/8 = 0.9625), is the measured
  // −5.0 % (X1 = −0.3025i against −0.3185i), so 10 %; the phase is −π/2 to 1e-3 (measured 7e-4).
  CHECK(x1.imag() < 0);
  CHECK(std::abs(x1 - x1_long) < 0.1 * std::abs(x1_long));
  CHECK(std::abs(std::arg(x1) + 0.5 * pi) < 1e-2);

  // Pressures in long waves: the incident pressure iωρφ0 is the hydrostatic pressure of the
  // wave, ρ g e^{kz} e^{ik x} (positive under a crest; p = −iωρφ0 would give −ρ g), and the
  // scattered part is O(ka) of it, so the total pressure tends to the same (measured: within
  // 7.9 % at every point at ka = 0.1). The scattered part lowers the mean: on the bottom
  // ∫ p7 (−n3) dS = X3 − X3^FK ≈ −ω² A33 < 0, a deficit of about ω² A33/(ρ g A_wp) = 0.059 here
  // (measured area mean 0.946 − 0.013i); a sign error in φ7 would raise it to ≈ 1.05.
  const auto p = hydro::body_pressures(body.mesh, r);
  double incident = 0, total = 0;
  C mean = 0;
  for (int q = 0; q < p.n_points(); ++q) {
    const auto& x = p.points[static_cast<std::size_t>(q)];
    const C hydrostatic = water.density * water.gravity * std::exp(r.wavenumber() * x[2]) * std::exp(C(0, r.wavenumber() * x[0]));
    incident = std::max(incident, std::abs(p.incident(q, 0) - hydrostatic));
    total = std::max(total, std::abs(p.diffraction(q, 0) / hydrostatic - 1.0));
    mean += p.weights[static_cast<std::size_t>(q)] * p.diffraction(q, 0) / hydrostatic;
  }
  mean /= 2 * pi;
  INFO("long waves ka = 0.1: |p0 - rho g e^kz e^ikx| <= " << incident << ", |p/(rho g e^kz e^ikx) - 1| <= " << total
                                                          << ", area mean " << mean);
  CHECK(incident < 1e-14);
  CHECK(total < 0.1);
  CHECK(mean.real() > 0.9);
  CHECK(mean.real() < 0.98);
  CHECK(std::abs(mean.imag()) < 0.05);
  const PressureIntegrals pi_err = pressure_integrals(r, p);
  CHECK(pi_err.radiation < 1e-12);
  CHECK(pi_err.excitation < 1e-12);
}

TEST_CASE("solve_frequency rejects bad input and names it", "[coupled][hydro][errors]")
{
  mesh::ShapeOptions options;
  options.level = 1;
  const auto body = mesh::hemisphere<element::Hex20>(1.0, options);
  const green::InfiniteDepthGreen g(1.0);
  const hydro::CoupledSystem<element::Hex20> system(body.mesh, bie::singular_model(g));
  const hydro::WaveConditions water;
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(hydro::solve_frequency(system, g, hydro::Frequency::from_nu(-1.0, water), {0.0}, hydro::ModeSet({{0, 0, 0}})), Contains("nu"));
  CHECK_THROWS_WITH(hydro::solve_frequency(system, g, hydro::Frequency::from_nu(0.0, water), {0.0}, hydro::ModeSet({{0, 0, 0}})), Contains("nu"));
  CHECK_THROWS_WITH(hydro::solve_frequency(system, g, hydro::Frequency::from_nu(1.0, water), {std::nan("")}, hydro::ModeSet({{0, 0, 0}})), Contains("heading"));
  CHECK_THROWS_WITH(hydro::solve_frequency(system, g, hydro::Frequency::from_nu(1.0, water), {0.0}, hydro::ModeSet({{0, 0, 0}, {1, 0, 0}})),
                    Contains("the modes are of 2 bodies, the mesh has 1"));
  CHECK_THROWS_WITH(hydro::solve_frequency(system, g, hydro::Frequency::from_nu(2.0, water), {0.0}, hydro::ModeSet({{0, 0, 0}})), Contains("Green"));
  CHECK_THROWS_WITH(hydro::solve_frequency(system, g, hydro::Frequency::from_nu(1.0, hydro::WaveConditions{1, 1, 3.0}), {0.0}, hydro::ModeSet({{0, 0, 0}})),
                    Contains("depth"));
  CHECK_THROWS_WITH(hydro::solve_frequency(system, g, hydro::Frequency::from_nu(1.0, hydro::WaveConditions{-1, 1, inf}), {0.0}, hydro::ModeSet({{0, 0, 0}})),
                    Contains("density"));
  CHECK_THROWS_WITH(hydro::IncidentWave(hydro::Frequency::from_nu(1.0, water), std::nan("")), Contains("heading"));
  CHECK_THROWS_WITH(hydro::energy_relation_damping(Eigen::MatrixXcd::Ones(2, 6), {0.0, 1.0}, hydro::Frequency::from_nu(1.0, water)),
                    Contains("equally spaced"));
  auto no_body = body.mesh;
  std::erase_if(no_body.boundary_faces, [](const auto& f) { return f.tag.kind == mesh::BoundaryKind::body; });
  CHECK_THROWS_WITH(hydro::body_ids(no_body), Contains("no body faces"));
}

namespace {

// ---------------------------------------------------------------------------------------------
// Bottom-mounted vertical cylinder against MacCamy & Fuchs (1954).
struct CylinderForces {
  double ka, nu;
  C force, moment, force_ref, moment_ref;
  double seconds;
  int n_nodes;
  double energy;  ///< energy relation, finite depth: B against k/(8πρgC_g)∫XX* (axisymmetric)
};

// The box of the default mesh (half-lengths 1.5 a, to the seabed): the surge force and the
// pitch moment of heading 0 are odd in x and even in y, affected only by the box's
// eigenfunctions (m even, n odd); below ka = 2.5 that is (2, 1): K a = π√5/3 = 2.342.
const std::vector<bie::SymmetryClass> surge_class{{bie::Parity::odd, bie::Parity::even}};

std::vector<CylinderForces> maccamy_fuchs_sweep(double depth, const std::vector<double>& kas, int level = 1)
{
  const auto table = test::read_table("maccamy_fuchs.csv");
  mesh::ShapeOptions options;
  options.level = level;
  options.water_depth = depth;
  const auto body = mesh::bottom_mounted_cylinder<element::Hex20>(1.0, options);
  const bie::Box box{0.0, 0.0, 0.5 * (body.box.x_max - body.box.x_min), 0.5 * (body.box.y_max - body.box.y_min), depth,
                     true};
  const hydro::WaveConditions water{1.0, 1.0, depth};
  std::unique_ptr<hydro::CoupledSystem<element::Hex20>> system;
  std::vector<CylinderForces> out;
  for (const auto& row : table.rows) {
    const double ka = row[table.column("ka")];
    if (row[table.column("d_over_a")] != depth) continue;
    if (std::find(kas.begin(), kas.end(), ka) == kas.end()) continue;
    const double nu = row[table.column("nu_a")];
    if (!bie::near_irregular_frequencies(box, nu, 0.05, surge_class).empty()) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const green::FiniteDepthGreen g(nu, depth);
    if (!system) system = std::make_unique<hydro::CoupledSystem<element::Hex20>>(body.mesh, bie::singular_model(g));
    const auto r = hydro::solve_frequency(*system, g, hydro::Frequency::from_nu(nu, water), {0.0}, hydro::ModeSet({{0, 0, -depth}}));
    const Eigen::MatrixXcd x_all = hydro::axisymmetric_excitation(r.excitation.row(0), 8);
    const Eigen::MatrixXd be = hydro::energy_relation_damping(x_all, equally_spaced_headings(8), hydro::Frequency::from_nu(nu, water)).real();
    const double energy = (r.damping - be).cwiseAbs().maxCoeff() / r.damping.cwiseAbs().maxCoeff();
    out.push_back({ka, nu, r.excitation(0, 0), r.excitation(0, 4),
                   C(row[table.column("force_re")], row[table.column("force_im")]),
                   C(row[table.column("moment_re")], row[table.column("moment_im")]), seconds_since(t0),
                   body.mesh.n_nodes(), energy});
  }
  return out;
}

}  // namespace

namespace {

// Relative errors of force and moment against max(|ref|, 1 % of the largest |ref| of the sweep
// at that depth; the project's rule), the largest |ref| from the whole table (all ka) so that a
// partial sweep uses the same floor as the full one.
struct SweepErrors {
  double force = 0, moment = 0;
};

SweepErrors check_sweep(double depth, const std::vector<CylinderForces>& rows)
{
  const auto table = test::read_table("maccamy_fuchs.csv");
  double f_max = 0, m_max = 0;
  for (const auto& row : table.rows)
    if (row[table.column("d_over_a")] == depth) {
      f_max = std::max(f_max, std::abs(C(row[table.column("force_re")], row[table.column("force_im")])));
      m_max = std::max(m_max, std::abs(C(row[table.column("moment_re")], row[table.column("moment_im")])));
    }
  SweepErrors worst;
  for (const auto& r : rows) {
    const double ef = std::abs(r.force - r.force_ref) / std::max(std::abs(r.force_ref), 0.01 * f_max);
    const double em = std::abs(r.moment - r.moment_ref) / std::max(std::abs(r.moment_ref), 0.01 * m_max);
    worst.force = std::max(worst.force, ef);
    worst.moment = std::max(worst.moment, em);
    INFO("d/a " << depth << " | ka " << r.ka << " | nu a " << r.nu << " | F/(rho g a^2) " << r.force << " | ref "
                << r.force_ref << " | err " << ef << " | M/(rho g a^3) " << r.moment << " | ref " << r.moment_ref
                << " | err " << em << " | energy " << r.energy << " | " << r.n_nodes << " nodes | " << r.seconds
                << " s");
    // Limit 0.5 %: the project's target at the default mesh level (measured ≤ 7e-5 at ka = 1).
    CHECK(ef < 5e-3);
    CHECK(em < 5e-3);
    // the energy relation in finite depth (C_g = (ω/2k)(1 + 2kd/sinh 2kd)): the surge/pitch
    // damping of the cylinder standing on the seabed against its exciting forces; a wrong
    // group velocity is off by up to the factor 2 of the shallow-water limit
    CHECK(r.energy < 1e-2);
  }
  return worst;
}

}  // namespace

TEST_CASE("Bottom-mounted cylinder, d/a = 1: force and overturning moment against MacCamy & Fuchs (1954)",
          "[coupled][hydro][reference]")
{
  // Four frequencies of the sweep, the first solve includes the setup. ka = 2.5 is 7 % from the
  // surge class's (2, 1) irregular frequency (nu a = 2.299).
  const auto rows = maccamy_fuchs_sweep(1.0, {0.1, 1.0, 2.0, 2.5});
  REQUIRE(rows.size() == 4);
  check_sweep(1.0, rows);
  // the sign of the force: long waves, X1 -> -2 pi i rho g a^2 tanh(kd) (inertia coefficient 2)
  CHECK(rows[0].force.imag() < 0);
}

TEST_CASE("Bottom-mounted cylinder, d/a = 1 and 5, ka = 0.1 ... 2.5: MacCamy & Fuchs sweep (slow)",
          "[coupled][hydro][reference][slow]")
{
  std::vector<double> kas;
  for (int j = 1; j <= 25; ++j) kas.push_back(j / 10.0);
  for (double depth : {1.0, 5.0}) {
    const auto rows = maccamy_fuchs_sweep(depth, kas);
    // ka = 2.3 and 2.4 fall in the ±5 % band of the surge class's (2, 1) frequency
    CHECK(rows.size() == 23);
    const auto worst = check_sweep(depth, rows);
    INFO("d/a " << depth << ": largest error force " << worst.force << ", moment " << worst.moment);
    CHECK(worst.force < 5e-3);
  }
}

namespace {

// The consistency identities on one frequency's result, non-dimensional with length L.
struct Identities {
  double asym_a, asym_b, min_eig_b, haskind, energy;
};

Identities identities(const hydro::FrequencyResult& r, double length)
{
  return {hydro::asymmetry(r.added_mass, length), hydro::asymmetry(r.damping, length),
          hydro::smallest_eigenvalue_ratio(r.damping, length), hydro::haskind_error(r, length),
          hydro::energy_relation_error(r, length)};
}

}  // namespace

TEST_CASE("Yawed barge, deep water, 36 headings: A, B symmetric, B >= 0, Haskind = direct, energy relation",
          "[coupled][hydro][property]")
{
  // Length 2, beam 1, draft 0.5, yawed by 0.2 rad in the box 1.4 x 1.0 x 0.8 (clearance ≥ 0.3):
  // no plane of symmetry is shared with the box, every mode couples to every other and X
  // depends on the heading. (The automatic box of the yawed barge has 9857 nodes at level 1.)
  mesh::ShapeOptions options;
  options.level = 1;
  options.placement.yaw = 0.2;
  options.box = {1.4, 1.0, 0.8};
  const auto body = mesh::barge<element::Hex20>(2.0, 1.0, 0.5, options);
  const bie::Box box{0.0, 0.0, 0.5 * (body.box.x_max - body.box.x_min), 0.5 * (body.box.y_max - body.box.y_min),
                     -body.box.bottom, false};
  const double nu = 1.0;  // per unit length (L = half the barge length = 1)
  const auto near = bie::near_irregular_frequencies(box, nu, 0.05);
  INFO("box " << box.half_x << " x " << box.half_y << " x " << box.depth << ", first irregular nu "
              << bie::irregular_frequencies(box, 10.0).front().nu);
  REQUIRE(near.empty());
  const green::InfiniteDepthGreen g(nu);
  const hydro::WaveConditions water{1025.0, 9.81, inf};  // SI: the identities are unit-free
  const auto t0 = std::chrono::steady_clock::now();
  const hydro::CoupledSystem<element::Hex20> system(body.mesh, bie::singular_model(g));
  const auto r = hydro::solve_frequency(system, g, hydro::Frequency::from_nu(nu, water), equally_spaced_headings(36, 0.1), hydro::ModeSet({{0.0, 0.0, -0.1}}));
  const double elapsed = seconds_since(t0);
  const Identities id = identities(r, 1.0);
  INFO("barge level 1, " << body.mesh.n_nodes() << " nodes, 42 right-hand sides, " << elapsed << " s: asym A "
                         << id.asym_a << ", B " << id.asym_b << "; min eig B " << id.min_eig_b << "; Haskind "
                         << id.haskind << "; energy " << id.energy);
  CHECK(id.asym_a < 1e-3);
  CHECK(id.asym_b < 1e-3);
  CHECK(id.min_eig_b > -1e-3);
  CHECK(id.haskind < 1e-2);
  CHECK(id.energy < 1e-2);
  // the yaw couples surge and sway: A12 is not small (a check that the test has teeth)
  CHECK(std::abs(r.added_mass(0, 1)) > 0.05 * std::abs(r.added_mass(0, 0)));
  // body pressures (36 headings, rotations about (0, 0, −0.1) with every moment non-zero)
  // integrate to F and X to round-off
  const auto p = hydro::body_pressures(body.mesh, r);
  const PressureIntegrals pi_err = pressure_integrals(r, p);
  INFO("barge pressures at " << p.n_points() << " points: radiation " << pi_err.radiation << ", excitation "
                             << pi_err.excitation << ", Froude-Krylov " << pi_err.froude_krylov);
  CHECK(pi_err.radiation < 1e-12);
  CHECK(pi_err.excitation < 1e-12);
  CHECK(pi_err.froude_krylov < 1e-12);
  // too few headings break the energy relation (the integrand has harmonics up to ~2kL)
  const std::vector<double> three{0.1, 0.1 + 2 * pi / 3, 0.1 + 4 * pi / 3};
  Eigen::MatrixXcd x3(3, 6);
  for (int h = 0; h < 3; ++h) x3.row(h) = r.excitation.row(12 * h);
  const Eigen::MatrixXd b3 = hydro::energy_relation_damping(x3, three, hydro::Frequency::from_nu(nu, water)).real();
  CHECK((b3 - r.damping).cwiseAbs().maxCoeff() > 0.02 * r.damping.cwiseAbs().maxCoeff());
}

TEST_CASE("Two hemispheres, each in its own box: identities of the 12 x 12 matrices (slow)",
          "[coupled][hydro][property][slow]")
{
  mesh::ShapeOptions options;
  options.level = 1;
  options.box = {1.25, 1.25, 1.25};
  std::vector<mesh::BodyMesh<element::Hex20>> parts;
  options.placement = {-1.5, 0.0, 0.0, 0};
  parts.push_back(mesh::hemisphere<element::Hex20>(1.0, options));
  options.placement = {1.5, 0.5, 0.0, 1};
  parts.push_back(mesh::hemisphere<element::Hex20>(1.0, options));
  const auto m = mesh::combine(parts);
  const double nu = 1.0;
  const green::InfiniteDepthGreen g(nu);
  const hydro::WaveConditions water;
  const auto t0 = std::chrono::steady_clock::now();
  const hydro::CoupledSystem<element::Hex20> system(m, bie::singular_model(g));
  const auto r = hydro::solve_frequency(system, g, hydro::Frequency::from_nu(nu, water), equally_spaced_headings(36), hydro::ModeSet({{-1.5, 0, 0}, {1.5, 0.5, 0}}));
  const double elapsed = seconds_since(t0);
  REQUIRE(r.n_bodies() == 2);
  REQUIRE(r.modes[8] == "body1:heave");
  const Identities id = identities(r, 1.0);
  INFO("two hemispheres, " << m.n_nodes() << " nodes, " << elapsed << " s: asym A " << id.asym_a << ", B "
                           << id.asym_b << "; min eig B " << id.min_eig_b << "; Haskind " << id.haskind
                           << "; energy " << id.energy << "; A(2,8) " << r.added_mass(2, 8));
  CHECK(id.asym_a < 1e-3);
  CHECK(id.asym_b < 1e-3);
  CHECK(id.min_eig_b > -1e-3);
  CHECK(id.haskind < 1e-2);
  CHECK(id.energy < 1e-2);
  // the bodies interact: the heave-heave coupling is not negligible
  CHECK(std::abs(r.damping(2, 8)) > 1e-2 * r.damping(2, 2));
}
