// The layer above the coupled solve, without solving: one frequency value, modes (rigid,
// generalised, combined), the mass and restoring of generalised modes against closed forms and
// against hydrostatics(), the equations of motion against a hand-assembled system, and the
// study's checks of bad input.
#include <cfebi/element/hex20.hpp>
#include <cfebi/hydro/modes.hpp>
#include <cfebi/hydro/motions.hpp>
#include <cfebi/hydro/study.hpp>
#include <cfebi/hydro/waves.hpp>
#include <cfebi/mesh/shapes.hpp>

#include <support/tolerance.hpp>

#include <cmath>
#include <complex>
#include <limits>
#include <random>

using namespace cfebi;
using element::Hex20;
using Cx = std::complex<double>;
using Catch::Matchers::Contains;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

mesh::BodyMesh<Hex20> barge(double x = 0, double y = 0, int id = 0)
{
  mesh::ShapeOptions o;
  o.level = 1;
  o.placement = {x, y, 0.0, id};
  return mesh::barge<Hex20>(3.0, 1.0, 0.4, o);
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }
}  // namespace

TEST_CASE("A frequency made from omega, nu, the period or the wavenumber is the same frequency", "[hydro][property]")
{
  for (double depth : {inf, 3.0, 0.5}) {
    const hydro::WaveConditions water{1025.0, 9.81, depth};
    const auto f = hydro::Frequency::from_omega(1.3, water);
    INFO("depth " << depth);
    // k tanh kd = ν by bisection, independent of special::wavenumber
    double k = f.nu();
    if (std::isfinite(depth)) {
      double lo = 0, hi = 10 * f.nu() + 10 / depth;
      for (int it = 0; it < 200; ++it) (((0.5 * (lo + hi)) * std::tanh(0.5 * (lo + hi) * depth) < f.nu()) ? lo : hi) = 0.5 * (lo + hi);
      k = 0.5 * (lo + hi);
    }
    CHECK(test::relative_error(f.nu(), 1.3 * 1.3 / 9.81) < 1e-15);
    CHECK(test::relative_error(f.wavenumber(), k) < 1e-13);
    CHECK(test::relative_error(f.period(), 2 * pi / 1.3) < 1e-15);
    for (const auto& g : {hydro::Frequency::from_nu(f.nu(), water), hydro::Frequency::from_period(f.period(), water),
                          hydro::Frequency::from_wavenumber(f.wavenumber(), water)}) {
      CHECK(test::relative_error(g.omega(), f.omega()) < 1e-14);
      CHECK(test::relative_error(g.wavenumber(), f.wavenumber()) < 1e-14);
      CHECK(test::relative_error(g.group_velocity(), f.group_velocity()) < 1e-13);
    }
    // C_g = dω/dk by central differences of ω(k) = √(g k tanh kd)
    const double h = 1e-5 * k;
    auto w = [&](double kk) { return std::sqrt(9.81 * kk * (std::isfinite(depth) ? std::tanh(kk * depth) : 1.0)); };
    CHECK(test::relative_error(f.group_velocity(), (w(k + h) - w(k - h)) / (2 * h)) < 1e-8);
  }
  CHECK_THROWS_WITH(hydro::Frequency::from_omega(-1.0, {}), Contains("omega -1"));
  CHECK_THROWS_WITH(hydro::Frequency::from_period(std::nan(""), {}), Contains("period"));
  CHECK_THROWS_WITH(hydro::Frequency::from_wavenumber(0.0, {}), Contains("wavenumber"));
  CHECK_THROWS_WITH(hydro::Frequency::from_nu(1.0, {1.0, -9.81, inf}), Contains("gravity"));
  CHECK_THROWS_WITH(hydro::make_green<green::FiniteDepthGreen>(hydro::Frequency::from_nu(1.0, {})), Contains("finite depth"));
}

TEST_CASE("ModeSet: labels, rigid normals, combinations, bad labels", "[hydro][property]")
{
  hydro::ModeSet modes({{0.0, 0.0, 0.0}, {4.0, 1.0, -0.5}});
  const int bend = modes.add_generalised(1, "bend2", hydro::vertical_bending(2, 3.0, {4.0, 1.0, 0.0}, 0.3));
  const int split = modes.add_combined("split", {{"body0:sway", 1.0}, {"body1:sway", -1.0}});
  CHECK(modes.n_modes() == 14);
  CHECK(modes.n_rigid() == 12);
  CHECK(modes.n_independent() == 13);
  CHECK(bend == 12);
  CHECK(split == 13);
  CHECK(modes.labels()[8] == "body1:heave");
  CHECK(modes.labels()[12] == "body1:bend2");
  CHECK(modes.labels()[13] == "combined:split");
  CHECK(modes.body(12) == 1);
  CHECK(modes.body(13) == -1);
  const Eigen::MatrixXd c = modes.combination<Eigen::MatrixXd>();
  CHECK(c.rows() == 14);
  CHECK(c.cols() == 13);
  CHECK(c(13, 1) == 1.0);
  CHECK(c(13, 7) == -1.0);
  CHECK(c.topRows(13) == Eigen::MatrixXd::Identity(13, 13));

  // the rigid normals are u_j · n with u_j the rigid displacement, and (x − x_ref) × n
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 20; ++t) {
    const mesh::Point3 x{4 + u(rng), 1 + u(rng), -std::abs(u(rng))};
    mesh::Point3 n{u(rng), u(rng), u(rng)};
    const double len = std::hypot(n[0], n[1], n[2]);
    for (auto& v : n) v /= len;
    Eigen::VectorXd ni(14);
    modes.normals(1, x, n, ni);
    const auto gn = hydro::generalised_normal(x, n, {4.0, 1.0, -0.5});
    for (int j = 0; j < 6; ++j) {
      const auto d = modes.displacement(6 + j, 1, x);
      CHECK(std::abs(ni(6 + j) - gn[static_cast<std::size_t>(j)]) < 1e-15);
      CHECK(std::abs(ni(6 + j) - (d[0] * n[0] + d[1] * n[1] + d[2] * n[2])) < 1e-14);
      CHECK(ni(j) == 0.0);  // body 0's modes do not move body 1
    }
    CHECK(std::abs(ni(13) - -ni(7)) < 1e-15);  // split on body 1 is −sway
  }
  CHECK_THROWS_WITH(modes.add_combined("x", {{"body2:sway", 1.0}}), Contains("no mode \"body2:sway\""));
  CHECK_THROWS_WITH(modes.add_combined("split", {{"body0:sway", 1.0}}), Contains("defined twice"));
  CHECK_THROWS_WITH(modes.add_combined("y", {{"combined:split", 1.0}}), Contains("is itself a combined mode"));
  CHECK_THROWS_WITH(modes.add_generalised(0, "late", hydro::vertical_bending(0, 1.0, {}, 0.0)), Contains("after a combined mode"));
  CHECK_THROWS_WITH(modes.add_generalised(5, "b", hydro::vertical_bending(0, 1.0, {}, 0.0)), Contains("body 5 does not exist"));
}

TEST_CASE("Vertical bending: order 0 is heave, order 1 is -(2/L) pitch, divergence by differences", "[hydro][property]")
{
  const double length = 3.0;
  const mesh::Point3 centre{0.5, -0.2, 0.0};
  const auto b0 = hydro::vertical_bending(0, length, centre, 0.0);
  const auto b1 = hydro::vertical_bending(1, length, centre, 0.0);
  const auto b3 = hydro::vertical_bending(3, length, centre, 0.7);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 20; ++t) {
    const mesh::Point3 x{centre[0] + 1.5 * u(rng), centre[1] + 0.5 * u(rng), -0.4 * std::abs(u(rng))};
    const auto h = hydro::rigid_displacement(2, x, centre), p = hydro::rigid_displacement(4, x, centre);
    const auto d0 = b0.displacement(x), d1 = b1.displacement(x);
    for (int k = 0; k < 3; ++k) {
      CHECK(std::abs(d0[static_cast<std::size_t>(k)] - h[static_cast<std::size_t>(k)]) < 1e-15);
      CHECK(std::abs(d1[static_cast<std::size_t>(k)] + 2 / length * p[static_cast<std::size_t>(k)]) < 1e-15);
    }
    CHECK(b0.divergence(x) == 0.0);
    CHECK(std::abs(b1.divergence(x)) < 1e-15);
    // ∇·u by central differences of the field (order 3 along a yawed axis)
    double div = 0;
    const double e = 1e-5;
    for (int k = 0; k < 3; ++k) {
      mesh::Point3 xp = x, xm = x;
      xp[static_cast<std::size_t>(k)] += e;
      xm[static_cast<std::size_t>(k)] -= e;
      div += (b3.displacement(xp)[static_cast<std::size_t>(k)] - b3.displacement(xm)[static_cast<std::size_t>(k)]) / (2 * e);
    }
    CHECK(std::abs(b3.divergence(x) - div) < 1e-8);
  }
  // P_3(t) = (5t³ − 3t)/2 at the body's end x′ = L/2: w = 1
  CHECK(std::abs(b3.displacement({centre[0] + 1.5 * std::cos(0.7), centre[1] + 1.5 * std::sin(0.7), 0.0})[2] - 1.0) < 1e-14);
}

TEST_CASE("The restoring and mass of modes from Newman's formulas reproduce hydrostatics() and the closed forms",
          "[hydro][accuracy]")
{
  // A barge 3 x 1 x 0.4 (flat faces: every integral exact), rigid modes about an off-centre
  // reference point, G = B = the centroid of the homogeneous solid.
  const auto b = barge();
  const hydro::WaveConditions water{1025.0, 9.81, inf};
  const mesh::Point3 ref{0.3, -0.2, 0.1};
  hydro::MassProperties mp;
  mp.reference_point = ref;
  const auto h = hydro::hydrostatics(b.mesh, water.density, water.gravity, {{0, mp}}).at(0);
  const hydro::ModeSet modes({ref});
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(6, 6), c = Eigen::MatrixXd::Zero(6, 6);
  hydro::add_generalised_mass_and_restoring(b.mesh, 0, 0, modes, h.mass, water, m, c, true);
  Eigen::MatrixXd c_ref(6, 6);
  for (int r = 0; r < 6; ++r)
    for (int s = 0; s < 6; ++s) c_ref(r, s) = h.restoring[static_cast<std::size_t>(r)][static_cast<std::size_t>(s)];
  INFO("C (Newman) - C (hydrostatics) = " << max_abs(c - c_ref) << " of " << max_abs(c_ref));
  CHECK(max_abs(c - c_ref) < 1e-10 * max_abs(c_ref));
  // the mass matrix: closed form of a homogeneous box about its centroid, moved to ref
  const double mass = water.density * 1.2;
  CHECK(test::relative_error(h.mass, mass) < 1e-12);
  Eigen::Matrix3d ig = Eigen::Matrix3d::Zero();
  ig(0, 0) = mass * (1.0 + 0.16) / 12;
  ig(1, 1) = mass * (9.0 + 0.16) / 12;
  ig(2, 2) = mass * (9.0 + 1.0) / 12;
  const Eigen::MatrixXd m_ref = hydro::rigid_body_mass(mass, {0, 0, -0.2}, ig, ref);
  INFO("M (volume integrals) - M (closed form) = " << max_abs(m - m_ref) << " of " << max_abs(m_ref));
  CHECK(max_abs(m - m_ref) < 1e-10 * max_abs(m_ref));
  const Eigen::Matrix3d iv = hydro::submerged_volume_inertia(b.mesh, 0, mass, {0, 0, -0.2});
  CHECK(max_abs(iv - ig) < 1e-10 * max_abs(ig));

  // generalised modes: bending of order 0 and 1 give the heave and (scaled) pitch rows
  hydro::ModeSet with_bending({ref});
  with_bending.add_generalised(0, "b0", hydro::vertical_bending(0, 3.0, ref, 0.0));
  with_bending.add_generalised(0, "b1", hydro::vertical_bending(1, 3.0, ref, 0.0));
  Eigen::MatrixXd mg = Eigen::MatrixXd::Zero(8, 8), cg = Eigen::MatrixXd::Zero(8, 8);
  hydro::add_generalised_mass_and_restoring(b.mesh, 0, 0, with_bending, h.mass, water, mg, cg, true);
  const double s = -2.0 / 3.0;
  for (int j = 0; j < 8; ++j) {
    const int jj = j == 6 ? 2 : j == 7 ? 4 : j;
    const double sj = j == 7 ? s : 1.0;
    CHECK(std::abs(mg(6, j) - sj * mg(2, jj)) < 1e-10 * max_abs(mg));
    CHECK(std::abs(mg(7, j) - s * sj * mg(4, jj)) < 1e-10 * max_abs(mg));
    CHECK(std::abs(cg(6, j) - sj * cg(2, jj)) < 1e-9 * max_abs(cg));
    CHECK(std::abs(cg(7, j) - s * sj * cg(4, jj)) < 1e-9 * max_abs(cg));
  }
  // bending of order 2 and 3: the generalised mass is symmetric and equals its closed form
  hydro::ModeSet two({ref});
  two.add_generalised(0, "b2", hydro::vertical_bending(2, 3.0, {0, 0, 0}, 0.0));
  two.add_generalised(0, "b3", hydro::vertical_bending(3, 3.0, {0, 0, 0}, 0.0));
  Eigen::MatrixXd m2 = Eigen::MatrixXd::Zero(8, 8), c2 = Eigen::MatrixXd::Zero(8, 8);
  hydro::add_generalised_mass_and_restoring(b.mesh, 0, 0, two, h.mass, water, m2, c2);
  CHECK(std::abs(m2(6, 7) - m2(7, 6)) < 1e-12 * max_abs(m2));
  CHECK(m2(6, 6) > 0);
  // the mass of a Legendre deflection: ρ_m ∫ (w² + z² w′²) dV in closed form for the box
  // (x′ ∈ [−1.5, 1.5], y ∈ [−0.5, 0.5], z ∈ [−0.4, 0]; w = P2(2x′/3) = (3t² − 1)/2)
  const double rho_m = mass / 1.2;
  // ∫_{-1}^{1} P2² dt = 2/5, ∫ P2′² dt = ∫ 9t² dt = 6; dx′ = 1.5 dt, w′ = (2/3) P2′
  const double closed = rho_m * (1.5 * 0.4 * 0.4 + (0.4 * 0.4 * 0.4 / 3) * 1.5 * (4.0 / 9.0) * 6);
  CHECK(test::relative_error(m2(6, 6), closed) < 1e-10);
}

TEST_CASE("solve_motions solves [-w^2 (M + A) - i w (B + B_ext) + C + C_ext] xi = X over the free modes",
          "[hydro][property]")
{
  // a synthetic result: two bodies, 12 rigid modes, a combined mode, two headings
  hydro::FrequencyResult r;
  r.frequency = hydro::Frequency::from_omega(0.8, {1025, 9.81, inf});
  r.headings = {0.0, 1.0};
  r.mode_set = hydro::ModeSet({{0, 0, 0}, {5, 0, 0}});
  r.mode_set.add_combined("split", {{"body0:sway", 1.0}, {"body1:sway", -1.0}});
  r.modes = r.mode_set.labels();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.1, 1);
  const int n = 13;
  Eigen::MatrixXd a(n, n), b(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      a(i, j) = a(j, i) = (i == j ? 10.0 : 0.0) + u(rng);
      b(i, j) = b(j, i) = (i == j ? 5.0 : 0.0) + u(rng);
    }
  r.added_mass = a;
  r.damping = b;
  r.excitation = Eigen::MatrixXcd::Random(2, n);
  hydro::MotionModel model(12);
  for (int i = 0; i < 12; ++i) {
    model.mass(i, i) = 100 + i;
    model.restoring(i, i) = 50 + 2 * i;
  }
  model.external_stiffness(1, 7) = model.external_stiffness(7, 1) = -20;
  model.external_stiffness(1, 1) = model.external_stiffness(7, 7) = 20;
  model.external_damping(2, 2) = 3;

  SECTION("both bodies free")
  {
    for (auto& f : model.free) f = 1;
    const Eigen::MatrixXcd xi = hydro::solve_motions(model, r);
    REQUIRE(xi.rows() == 2);
    REQUIRE(xi.cols() == 13);
    const double w = 0.8;
    const Eigen::MatrixXcd z = (-w * w * (model.mass + a.topLeftCorner(12, 12)) + model.restoring + model.external_stiffness)
                                   .cast<Cx>() -
                               Cx(0, w) * (b.topLeftCorner(12, 12) + model.external_damping).cast<Cx>();
    const Eigen::MatrixXcd residual = z * xi.leftCols(12).transpose() - r.excitation.leftCols(12).transpose();
    CHECK(residual.cwiseAbs().maxCoeff() < 1e-12 * r.excitation.cwiseAbs().maxCoeff());
    for (int h = 0; h < 2; ++h) CHECK(std::abs(xi(h, 12) - (xi(h, 1) - xi(h, 7))) < 1e-15);
  }
  SECTION("body 1 fixed: its modes are zero and body 0 moves alone")
  {
    for (int i = 0; i < 6; ++i) model.free[static_cast<std::size_t>(i)] = 1;
    const Eigen::MatrixXcd xi = hydro::solve_motions(model, r);
    CHECK(xi.middleCols(6, 6).cwiseAbs().maxCoeff() == 0.0);
    const double w = 0.8;
    const Eigen::MatrixXcd z = (-w * w * (model.mass + a.topLeftCorner(12, 12)) + model.restoring + model.external_stiffness)
                                   .topLeftCorner(6, 6)
                                   .cast<Cx>() -
                               Cx(0, w) * (b + Eigen::MatrixXd::Zero(n, n)).topLeftCorner(6, 6).cast<Cx>() -
                               Cx(0, w) * model.external_damping.topLeftCorner(6, 6).cast<Cx>();
    const Eigen::MatrixXcd residual = z * xi.leftCols(6).transpose() - r.excitation.leftCols(6).transpose();
    CHECK(residual.cwiseAbs().maxCoeff() < 1e-12 * r.excitation.cwiseAbs().maxCoeff());
  }
  SECTION("a free mode without inertia or restoring is a numerical error")
  {
    for (auto& f : model.free) f = 1;
    model.mass.setZero();
    model.restoring.setZero();
    model.external_stiffness.setZero();
    model.external_damping.setZero();
    r.added_mass.setZero();
    r.damping.setZero();
    CHECK_THROWS_AS(hydro::solve_motions(model, r), cfebi::numerical_error);
  }
}

TEST_CASE("prepare_study names the body or key of each bad value", "[hydro][errors]")
{
  hydro::Study<Hex20> s;
  s.water = {1025, 9.81, inf};
  s.frequencies = {hydro::Frequency::from_omega(1.0, s.water)};
  s.bodies.resize(2);
  s.bodies[0].name = "port";
  s.bodies[0].mesh = barge(0, -2, 0);
  s.bodies[1].name = "starboard";
  s.bodies[1].mesh = barge(0, 2, 1);
  const auto model = hydro::prepare_study(s);
  CHECK(model.labels.size() == 12u);
  CHECK(model.floating == std::vector<char>{1, 1});
  CHECK(test::relative_error(model.motion_model.mass(0, 0), 1025 * 1.2) < 1e-12);
  CHECK(test::relative_error(model.motion_model.restoring(8, 8), 1025 * 9.81 * 3.0) < 1e-12);

  auto bad = s;
  bad.bodies[1].external_stiffness = Eigen::MatrixXd::Identity(7, 7);
  CHECK_THROWS_WITH(hydro::prepare_study(bad), Contains("starboard: external_stiffness is 7 x 7, must be 6 x 6"));
  bad = s;
  bad.bodies[0].external_damping = Eigen::MatrixXd::Identity(6, 6);
  bad.bodies[0].external_damping(0, 1) = 1;
  CHECK_THROWS_WITH(hydro::prepare_study(bad), Contains("port: external_damping must be symmetric"));
  bad = s;
  bad.couplings.push_back({1, 1, Eigen::MatrixXd::Identity(12, 12), {}});
  CHECK_THROWS_WITH(hydro::prepare_study(bad), Contains("coupling 0: bodies 1 and 1 must be two different bodies"));
  bad = s;
  bad.couplings.push_back({0, 1, Eigen::MatrixXd::Identity(6, 6), {}});
  CHECK_THROWS_WITH(hydro::prepare_study(bad), Contains("coupling 0: stiffness is 6 x 6, must be 12 x 12"));
  bad = s;
  bad.bodies[1].fixed = true;
  bad.combined_modes.push_back({"split", {{"body0:sway", 1.0}, {"body1:sway", -1.0}}});
  CHECK_THROWS_WITH(hydro::prepare_study(bad), Contains("combined mode \"combined:split\" moves starboard, which is fixed"));
  bad = s;
  bad.combined_modes.push_back({"split", {{"body0:sway", 1.0}, {"body3:sway", -1.0}}});
  CHECK_THROWS_WITH(hydro::prepare_study(bad), Contains("no mode \"body3:sway\""));
  bad = s;
  bad.bodies[1].mesh = barge(0, 2, 0);
  CHECK_THROWS(hydro::prepare_study(bad));  // two bodies with one id
  bad = s;
  bad.frequencies.push_back(hydro::Frequency::from_omega(1.0, {1000, 9.81, inf}));
  CHECK_THROWS_WITH(hydro::prepare_study(bad), Contains("frequency 1 is not in the study's water"));
}
