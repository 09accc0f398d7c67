// The layer above the coupled solve with solves: generalised and combined modes against the
// rigid results of the same solve, the identities of a two-body group (reciprocity across
// bodies, Haskind, the energy relation), and the RAOs of a freely floating truncated cylinder
// through its heave and pitch resonances against the RAOs of the eigenfunction-matching
// coefficients (tests/data/truncated_cylinder_emm.csv, Yeung 1981).
#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/hydro/study.hpp>
#include <cfebi/mesh/shapes.hpp>
#include <cfebi/special/bessel.hpp>

#include "support/read_table.hpp"
#include "support/tolerance.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace cfebi;
using element::Hex20;
using Cx = std::complex<double>;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

std::vector<double> equally_spaced(int n)
{
  std::vector<double> h;
  for (int i = 0; i < n; ++i) h.push_back(2 * pi * i / n);
  return h;
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }
}  // namespace

TEST_CASE("Two hemispheres: bending orders 0 and 1 are heave and -(2/L) pitch, a combined mode is the combination, "
          "and the group satisfies reciprocity, Haskind and the energy relation",
          "[coupled][hydro][property]")
{
  // Two unit hemispheres at (0, ±1.6), each in a box of half-size 1.25, deep water, ρ = g = 1,
  // ν = 1; bending modes of body 0 with L = 2a.
  mesh::ShapeOptions o;
  o.level = 1;
  o.box = {1.25, 1.25, 1.25};
  std::vector<mesh::BodyMesh<Hex20>> parts;
  o.placement = {0.0, -1.6, 0.0, 0};
  parts.push_back(mesh::hemisphere<Hex20>(1.0, o));
  o.placement = {0.0, 1.6, 0.0, 1};
  parts.push_back(mesh::hemisphere<Hex20>(1.0, o));
  const auto m = mesh::combine(parts);
  const hydro::WaveConditions water{1.0, 1.0, inf};
  const auto f = hydro::Frequency::from_nu(1.0, water);
  const auto g = hydro::make_green<green::InfiniteDepthGreen>(f);
  const hydro::CoupledSystem<Hex20> system(m, bie::singular_model(g));
  hydro::ModeSet modes({{0.0, -1.6, 0.0}, {0.0, 1.6, 0.0}});
  modes.add_generalised(0, "bend0", hydro::vertical_bending(0, 2.0, {0.0, -1.6, 0.0}, 0.0));
  modes.add_generalised(0, "bend1", hydro::vertical_bending(1, 2.0, {0.0, -1.6, 0.0}, 0.0));
  modes.add_combined("split", {{"body0:sway", 1.0}, {"body1:sway", -1.0}});
  const auto headings = equally_spaced(36);
  const hydro::FrequencyResult r = hydro::solve_frequency(system, g, f, headings, modes);
  REQUIRE(r.n_modes() == 15);
  REQUIRE(r.modes[12] == "body0:bend0");
  REQUIRE(r.modes[14] == "combined:split");

  const double sa = max_abs(r.added_mass), sb = max_abs(r.damping), sx = r.excitation.cwiseAbs().maxCoeff();
  const double s = -2.0 / 2.0;
  double bend = 0, combined = 0;
  // rows and columns of bend0 = heave of body 0, bend1 = s × pitch of body 0 (same solve, other
  // right-hand sides: equal to the solver's round-off)
  for (int j = 0; j < 15; ++j) {
    const int jj = j == 12 ? 2 : j == 13 ? 4 : j;
    const double sj = j == 13 ? s : 1.0;
    if (j == 14) continue;
    bend = std::max({bend, std::abs(r.added_mass(12, j) - sj * r.added_mass(2, jj)) / sa,
                     std::abs(r.added_mass(13, j) - s * sj * r.added_mass(4, jj)) / sa,
                     std::abs(r.damping(12, j) - sj * r.damping(2, jj)) / sb,
                     std::abs(r.damping(13, j) - s * sj * r.damping(4, jj)) / sb});
  }
  for (int h = 0; h < r.n_headings(); ++h)
    bend = std::max({bend, std::abs(r.excitation(h, 12) - r.excitation(h, 2)) / sx,
                     std::abs(r.excitation(h, 13) - s * r.excitation(h, 4)) / sx,
                     std::abs(r.excitation_haskind(h, 13) - s * r.excitation_haskind(h, 4)) / sx});
  // the combined mode, solved as its own right-hand side, against C^T A C
  const Eigen::MatrixXd c = modes.combination<Eigen::MatrixXd>();
  const Eigen::MatrixXd a14 = r.added_mass.topLeftCorner(14, 14), b14 = r.damping.topLeftCorner(14, 14);
  combined = std::max({max_abs(r.added_mass - c * a14 * c.transpose()) / sa, max_abs(r.damping - c * b14 * c.transpose()) / sb,
                       (r.excitation - r.excitation.leftCols(14) * c.transpose().cast<Cx>()).cwiseAbs().maxCoeff() / sx,
                       (r.excitation_haskind - r.excitation_haskind.leftCols(14) * c.transpose().cast<Cx>()).cwiseAbs().maxCoeff() / sx});
  // the rigid 12 x 12 group
  hydro::FrequencyResult rigid = r;
  rigid.added_mass = r.added_mass.topLeftCorner(12, 12);
  rigid.damping = r.damping.topLeftCorner(12, 12);
  rigid.excitation = r.excitation.leftCols(12);
  rigid.excitation_haskind = r.excitation_haskind.leftCols(12);
  const double asym_a = hydro::asymmetry(rigid.added_mass), asym_b = hydro::asymmetry(rigid.damping);
  const double haskind = hydro::haskind_error(rigid), energy = hydro::energy_relation_error(rigid);
  INFO("bending vs rigid " << bend << "; combined vs combination " << combined << "; asym A " << asym_a << ", B " << asym_b
                           << "; Haskind " << haskind << "; energy " << energy << "; B(2, 8) / B(2, 2) "
                           << r.damping(2, 8) / r.damping(2, 2));
  CHECK(bend < 1e-9);
  CHECK(combined < 1e-9);
  CHECK(asym_a < 1e-3);
  CHECK(asym_b < 1e-3);
  CHECK(haskind < 1e-2);
  CHECK(energy < 1e-2);
  // the bodies interact: body 1's heave damps body 0's heave
  CHECK(std::abs(r.damping(2, 8)) > 1e-2 * r.damping(2, 2));
}

namespace {

// Rows of tests/data/truncated_cylinder_emm.csv for a = T = 1, d = 3, by ka.
std::map<double, std::map<std::string, double>> emm_table()
{
  std::map<double, std::map<std::string, double>> out;
  for (auto& v : test::read_commented_rows("truncated_cylinder_emm.csv"))
    if (v.at("a") == 1 && v.at("T") == 1 && v.at("d") == 3) out[v.at("ka")] = v;
  return out;
}

// The RAOs (surge, heave, pitch about (0, 0, 0), heading 0) of the freely floating homogeneous
// cylinder a = T = 1 (ρ = g = 1: m = π, G = B = (0, 0, −1/2), I_yy(G) = m (3a² + T²)/12) from the
// reference A, B, X: [−ω²(M + A) − iωB + C] ξ = X with C33 = π a², C55 = ρg(π a⁴/4 + V z_B) − m g z_G.
std::array<Cx, 3> reference_rao(const std::map<std::string, double>& v)
{
  const double w = std::sqrt(v.at("nua")), m = pi, zg = -0.5;
  const double m55 = pi / 3 + m * zg * zg, c55 = pi / 4;
  auto z = [&](double mass, double a, double b, double c) { return Cx(-w * w * (mass + a) + c, -w * w * b); };  // B = table ω
  const Cx z11 = z(m, v.at("A11"), v.at("B11"), 0), z15 = z(m * zg, v.at("A15"), v.at("B15"), 0);
  const Cx z55 = z(m55, v.at("A55"), v.at("B55"), c55), z33 = z(m, v.at("A33"), v.at("B33"), pi);
  const Cx x1(v.at("X1_re"), v.at("X1_im")), x3(v.at("X3_re"), v.at("X3_im")), x5(v.at("X5_re"), v.at("X5_im"));
  const Cx det = z11 * z55 - z15 * z15;
  return {(x1 * z55 - z15 * x5) / det, x3 / z33, (z11 * x5 - z15 * x1) / det};
}

}  // namespace

TEST_CASE("A freely floating truncated cylinder: heave and pitch RAOs through resonance against the reference "
          "coefficients' RAOs (slow)",
          "[coupled][hydro][accuracy][slow]")
{
  // Measured (12635 nodes; ka 0.5, 0.6, 0.7, 0.8): heave within 0.29 %, pitch 0.72 % (at its
  // resonance ka = 0.6, |ξ5| = 7.2 rad per unit amplitude), surge 0.97 % (ka = 0.6), relative to
  // max(|ref|, 1 % of the largest |ξ| of the mode over the sweep).
  // a = T = 1, d = 3, ρ = g = 1; level 1 with the bottom-edge cell h/16 (the 0.1 % mesh of
  // test_truncated_cylinder.cpp); ka = 0.5 … 0.8 spans the pitch (ka ≈ 0.6) and heave (≈ 0.7)
  // resonances.
  const auto table = emm_table();
  hydro::Study<Hex20> s;
  s.water = {1.0, 1.0, 3.0};
  mesh::ShapeOptions o;
  o.level = 1;
  o.water_depth = 3.0;
  o.edge_grading = 16.0;
  s.bodies.push_back({});
  s.bodies[0].mesh = mesh::truncated_cylinder<Hex20>(1.0, 1.0, o);
  const std::vector<double> kas{0.5, 0.6, 0.7, 0.8};
  for (double ka : kas) s.frequencies.push_back(hydro::Frequency::from_wavenumber(ka, s.water));
  s.headings = {0.0};
  const auto& bx = s.bodies[0].mesh.box;
  const bie::Box box{0.0, 0.0, 0.5 * (bx.x_max - bx.x_min), 0.5 * (bx.y_max - bx.y_min), -bx.bottom, bx.on_seabed};
  for (const auto& f : s.frequencies) REQUIRE(bie::near_irregular_frequencies(box, f.nu(), 0.05).empty());
  const hydro::StudyResult r = hydro::solve_study(s);
  REQUIRE(r.motions.size() == kas.size());
  std::map<int, double> peak;  // per mode: max |ξ| of the reference over the sweep (the 1 % floor)
  std::vector<std::array<Cx, 3>> ref;
  for (double ka : kas) ref.push_back(reference_rao(table.at(ka)));
  for (const auto& x : ref)
    for (int k = 0; k < 3; ++k) peak[k] = std::max(peak[k], std::abs(x[static_cast<std::size_t>(k)]));
  const int index[3] = {0, 2, 4};
  const char* name[3] = {"surge", "heave", "pitch"};
  double worst[3] = {0, 0, 0};
  std::ostringstream report;
  for (std::size_t i = 0; i < kas.size(); ++i) {
    report << "ka " << kas[i] << ":";
    for (int k = 0; k < 3; ++k) {
      const Cx got = r.motions[i](0, index[k]), want = ref[i][static_cast<std::size_t>(k)];
      const double e = test::relative_error(got, want, 0.01 * peak[k]);
      worst[k] = std::max(worst[k], e);
      report << " " << name[k] << " " << std::abs(got) << " (" << std::abs(want) << ", " << e << ")";
    }
    report << "\n";
  }
  INFO(report.str() << "setup " << r.timing.setup_s << " s, per frequency " << r.timing.sweep_s / kas.size() << " s");
  CHECK(worst[1] < 0.01);
  CHECK(worst[2] < 0.01);
  CHECK(worst[0] < 0.01);
  WARN(report.str());
}

TEST_CASE("Two hemispheres far apart: a body's own added mass and damping approach the lone body's like "
          "(ks)^(-1), the wave that goes to the other body and back",
          "[coupled][hydro][property]")
{
  // Unit hemispheres at (0, ±s/2), deep water, ν = ω = k = 1 (ka = 1), each in its box of
  // half-size 1.25 (the pair solved on its quarter: two planes, the hemispheres mirror twins).
  // Body 0's radiated wave reaches body 1 with amplitude ∝ (ks)^(-1/2), is scattered, and comes
  // back with another (ks)^(-1/2): its own radiation impedance Z00 = ω²A00 + iωB00 differs from
  // the lone body's by C e^{2iks} / (ks) + O((ks)^(-3/2)), so (ks)·|Z00 − Z| tends to the constant |C|.
  const hydro::WaveConditions water{1.0, 1.0, inf};
  mesh::ShapeOptions o;
  o.level = 1;
  o.box = {1.25, 1.25, 1.25};
  auto study = [&](const std::vector<double>& ys) {
    hydro::Study<Hex20> s;
    s.water = water;
    s.frequencies = {hydro::Frequency::from_nu(1.0, water)};
    int id = 0;
    for (double y : ys) {
      o.placement = {0.0, y, 0.0, id++};
      s.bodies.emplace_back();
      s.bodies.back().mesh = mesh::hemisphere<Hex20>(1.0, o);
    }
    return hydro::solve_study(s);
  };
  const auto alone = study({0.0}).results[0];
  const double omega = alone.omega();
  auto impedance = [&](const hydro::FrequencyResult& r, int i) {
    return std::complex<double>(omega * omega * r.added_mass(i, i), omega * r.damping(i, i));
  };
  std::vector<double> scaled, plain;
  for (double sp : {4.0, 8.0, 16.0}) {
    const auto r = study({-sp / 2, sp / 2});
    CHECK(r.symmetry == hydro::SymmetryChoice::xy);
    const auto& p = r.results[0];
    const double ks = p.wavenumber() * sp;
    const double d = std::abs(impedance(p, 2) - impedance(alone, 2)) / std::abs(impedance(alone, 2));
    plain.push_back(d);
    scaled.push_back(d * ks);
    WARN("s = " << sp << ": |Z33 - Z33 alone| / |Z33 alone| = " << d << ", times ks: " << scaled.back());
  }
  // Measured 0.0554, 0.0286, 0.0147 (times ks: 0.222, 0.229, 0.235): halving with each doubling.
  CHECK(plain[2] < 0.3 * plain[0]);
  for (double v : scaled) CHECK(std::abs(v - scaled[0]) < 0.15 * scaled[0]);
}

TEST_CASE("The sweep over frequencies gives the same bits on 1, 2 and 3 threads, and a failing frequency is "
          "reported from any thread",
          "[coupled][hydro][threads]")
{
  // A coarse floating hemisphere in finite depth (the frontal condensation shared by the
  // threads, the finite-depth tables built per frequency), three frequencies, two headings,
  // pressures and two field points: every number must be identical, not merely close.
  hydro::Study<Hex20> s;
  s.water = {1.0, 1.0, 3.0};
  mesh::ShapeOptions o;
  o.level = 1;
  o.water_depth = 3.0;
  s.bodies.push_back({});
  s.bodies[0].mesh = mesh::hemisphere<Hex20>(1.0, o);
  for (double k : {0.4, 0.8, 1.2}) s.frequencies.push_back(hydro::Frequency::from_wavenumber(k, s.water));
  s.headings = {0.0, 0.5};
  s.pressures = true;
  s.field_points = {{4.0, 0.5, 0.0}, {-3.0, 2.0, -0.5}};
  const hydro::StudyModel<Hex20> model = hydro::prepare_study(s);
  auto solve = [&](int threads) {
    s.threads = threads;
    return hydro::solve_study(s, model);
  };
  const hydro::StudyResult one = solve(1);
  for (int threads : {2, 3}) {
    const hydro::StudyResult many = solve(threads);
    INFO(threads << " threads");
    REQUIRE(many.results.size() == one.results.size());
    for (std::size_t f = 0; f < one.results.size(); ++f) {
      CHECK(many.results[f].added_mass == one.results[f].added_mass);
      CHECK(many.results[f].damping == one.results[f].damping);
      CHECK(many.results[f].excitation == one.results[f].excitation);
      CHECK(many.results[f].excitation_haskind == one.results[f].excitation_haskind);
      CHECK(many.motions[f] == one.motions[f]);
      CHECK(many.pressures[f].radiation == one.pressures[f].radiation);
      CHECK(many.pressures[f].diffraction == one.pressures[f].diffraction);
      CHECK(many.field[f].potential == one.field[f].potential);
    }
  }
  // a frequency that cannot be solved (a field point above the free surface) fails the sweep with its
  // message, whichever thread meets it
  s.field_points = {{4.0, 0.5, 0.5}};
  s.threads = 2;
  CHECK_THROWS(hydro::solve_study(s, model));
  s.threads = -1;
  s.field_points.clear();
  CHECK_THROWS_WITH(hydro::solve_study(s, model), Catch::Contains("threads = -1 must be 0 (one per core) or positive"));
}
