// WAMIT-format writer (io/wamit.hpp): the columns, the scaling exponents, the conjugation of the
// complex values (WAMIT's e^{+iωt}) and the sign of the phase, on a result made by hand.
#include <cfebi/io/wamit.hpp>

#include <support/tolerance.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace {

using cfebi::hydro::FrequencyResult;
using cfebi::hydro::ModeSet;
using cfebi::hydro::StudyResult;
using Complex = std::complex<double>;
constexpr double pi = std::numbers::pi;

std::vector<std::vector<double>> rows(const std::string& text)
{
  std::vector<std::vector<double>> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> r;
    double x = 0;
    while (s >> x) r.push_back(x);
    out.push_back(r);
  }
  return out;
}

/// One body at the origin, its six rigid modes, "tilt" = roll + pitch (a rotation) and
/// "mixed" = surge + roll (not a rotation); ω = 2 rad/s, one heading of 30°.
StudyResult made_by_hand()
{
  ModeSet modes(std::vector<cfebi::mesh::Point3>{{0, 0, 0}});
  modes.add_combined("tilt", {{"body0:roll", 1.0}, {"body0:pitch", 1.0}});
  modes.add_combined("mixed", {{"body0:surge", 1.0}, {"body0:roll", 1.0}});
  const int n = modes.n_modes();
  FrequencyResult f;
  f.frequency = cfebi::hydro::Frequency::from_omega(
      2.0, {1000.0, 10.0, std::numeric_limits<double>::infinity()});
  f.headings = {pi / 6};
  f.mode_set = modes;
  f.modes = modes.labels();
  f.added_mass = Eigen::MatrixXd::Constant(n, n, 1.0);
  f.damping = Eigen::MatrixXd::Constant(n, n, 4.0);
  f.excitation = Eigen::MatrixXcd::Zero(1, n);
  f.excitation(0, 0) = Complex(2, 3);  // surge
  f.excitation(0, 3) = Complex(0, 1);  // roll
  f.excitation_haskind = 2.0 * f.excitation;
  StudyResult r;
  r.modes = modes;
  r.labels = modes.labels();
  r.results = {f};
  Eigen::MatrixXcd xi = Eigen::MatrixXcd::Zero(1, n);
  xi(0, 2) = Complex(1, -0.5);  // heave
  xi(0, 4) = Complex(0, 0.1);   // pitch
  r.motions = {xi};
  return r;
}

const cfebi::io::WamitScale scale{1000.0, 10.0, 2.0};

}  // namespace

TEST_CASE("the .3 file holds the conjugate of cfebi's X over rho g L^m, its phase of e^{+iwt}",
          "[io][property]")
{
  const auto t =
      rows(cfebi::io::wamit_excitation(made_by_hand(), scale, cfebi::io::WamitExcitation::direct));
  REQUIRE(t.size() == 8);  // one frequency, one heading, 8 modes
  for (std::size_t i = 0; i < t.size(); ++i) {
    REQUIRE(t[i].size() == 7);
    CHECK(t[i][0] == Approx(pi).epsilon(1e-10));  // PER = 2π/ω
    CHECK(t[i][1] == Approx(30.0).epsilon(1e-10));
    CHECK(t[i][2] == static_cast<double>(i + 1));
  }
  // surge: X = 2 + 3i → conj / (ρ g L²) = (2 − 3i)/40000; phase atan2(−3, 2)
  CHECK(t[0][5] == Approx(2.0 / 40000).epsilon(1e-10));
  CHECK(t[0][6] == Approx(-3.0 / 40000).epsilon(1e-10));
  CHECK(t[0][3] == Approx(std::sqrt(13.0) / 40000).epsilon(1e-10));
  CHECK(t[0][4] == Approx(std::atan2(-3.0, 2.0) * 180 / pi).epsilon(1e-10));
  // roll: X = i → −i / (ρ g L³): the force lags the wave crest at the origin by 90°
  CHECK(t[3][5] == 0.0);
  CHECK(t[3][6] == Approx(-1.0 / 80000).epsilon(1e-10));
  CHECK(t[3][4] == Approx(-90.0).epsilon(1e-10));
  // the .2 file is the Haskind X (here twice the direct one)
  const auto h =
      rows(cfebi::io::wamit_excitation(made_by_hand(), scale, cfebi::io::WamitExcitation::haskind));
  CHECK(h[0][5] == Approx(4.0 / 40000).epsilon(1e-10));
}

TEST_CASE("the .1 file scales A by rho L^k and B by rho omega L^k, k = 3 + rotations",
          "[io][property]")
{
  const auto t = rows(cfebi::io::wamit_added_mass_damping(made_by_hand(), scale));
  REQUIRE(t.size() == 64);
  auto at = [&](int i, int j) { return t[static_cast<std::size_t>(8 * (i - 1) + (j - 1))]; };
  CHECK(at(2, 5)[1] == 2.0);
  CHECK(at(2, 5)[2] == 5.0);
  // modes 1-3 and 8 ("mixed") translations, 4-6 and 7 ("tilt") rotations; ρ = 1000, ω = 2, L = 2
  for (const auto& [i, j, k] : {std::tuple{1, 1, 3},
                                {1, 4, 4},
                                {4, 1, 4},
                                {4, 6, 5},
                                {7, 7, 5},
                                {7, 1, 4},
                                {8, 8, 3},
                                {8, 5, 4}}) {
    CHECK(at(i, j)[3] == Approx(1.0 / (1000 * std::pow(2.0, k))).epsilon(1e-10));
    CHECK(at(i, j)[4] == Approx(4.0 / (1000 * 2.0 * std::pow(2.0, k))).epsilon(1e-10));
  }
}

TEST_CASE("the .4 file holds the conjugate of the motions times L^n, n = 1 for rotations",
          "[io][property]")
{
  const auto t = rows(cfebi::io::wamit_motions(made_by_hand(), scale));
  REQUIRE(t.size() == 8);
  CHECK(t[2][5] == Approx(1.0).epsilon(1e-10));  // heave, per unit amplitude: ξ/A
  CHECK(t[2][6] == Approx(0.5).epsilon(1e-10));
  CHECK(t[4][5] == 0.0);  // pitch: conj(0.1i) · L = −0.2i
  CHECK(t[4][6] == Approx(-0.2).epsilon(1e-10));
  CHECK(t[4][4] == Approx(-90.0).epsilon(1e-10));
}

TEST_CASE(
    "the .hst file scales C by rho g L^k, k = 2 + rotations, and combines it for combined modes",
    "[io][property]")
{
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(6, 6);
  c(2, 2) = 3.0e4;
  c(3, 3) = 2.0e4;
  c(4, 4) = 5.0e4;
  c(2, 4) = c(4, 2) = 1.0e3;
  const auto t = rows(cfebi::io::wamit_hydrostatics(made_by_hand(), c, scale));
  REQUIRE(t.size() == 64);
  auto at = [&](int i, int j) { return t[static_cast<std::size_t>(8 * (i - 1) + (j - 1))][2]; };
  CHECK(at(3, 3) == Approx(3.0e4 / (1.0e4 * 4)).epsilon(1e-10));
  CHECK(at(3, 5) == Approx(1.0e3 / (1.0e4 * 8)).epsilon(1e-10));
  CHECK(at(4, 4) == Approx(2.0e4 / (1.0e4 * 16)).epsilon(1e-10));
  // tilt = roll + pitch: C_tilt,tilt = C44 + C55 (L^4), C_tilt,heave = C53
  CHECK(at(7, 7) == Approx(7.0e4 / (1.0e4 * 16)).epsilon(1e-10));
  CHECK(at(7, 3) == Approx(1.0e3 / (1.0e4 * 8)).epsilon(1e-10));
  CHECK(at(1, 1) == 0.0);
}

TEST_CASE("the WAMIT writer refuses a length scale that is not positive and finite", "[io][errors]")
{
  const StudyResult r = made_by_hand();
  for (double l : {0.0, -1.0, std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN()})
    CHECK_THROWS_AS(cfebi::io::wamit_added_mass_damping(r, {1000.0, 10.0, l}),
                    cfebi::invalid_argument);
  CHECK_THROWS_AS(cfebi::io::wamit_hydrostatics(r, Eigen::MatrixXd::Zero(5, 5), scale),
                  cfebi::invalid_argument);
}

TEST_CASE(
    "the .8 and .9 files hold the mean drift over rho g L^k, k = 1 forces, 2 moments, each "
    "body's momentum drift from its own box",
    "[io][property]")
{
  // two bodies; box 0 holds body 1 and box 1 body 0 (the far field's columns are per box)
  StudyResult r = made_by_hand();
  cfebi::hydro::DriftForces d;
  d.near_field = Eigen::MatrixXd::Zero(1, 12);
  d.near_field(0, 0) = -4.0e4;  // body 0 surge, negative: Pha 180°
  d.near_field(0, 5) = 8.0e4;   // body 0 yaw moment
  d.near_field.block(0, 6, 1, 6).setConstant(std::numeric_limits<double>::quiet_NaN());  // body 1
  d.far_field = Eigen::MatrixXd::Zero(1, 6);
  d.far_field(0, 0) = 1.0e4;   // box 0 = body 1: surge
  d.far_field(0, 3) = -2.0e4;  // box 1 = body 0: surge
  d.far_field(0, 5) = 1.6e5;   // box 1 = body 0: yaw
  d.box_ids = {3, 4};
  d.box_bodies = {{1}, {0}};
  r.drift = {d};
  // ρ g = 1e4, L = 2
  const auto near = rows(cfebi::io::wamit_drift(r, scale, cfebi::io::WamitDrift::pressure));
  REQUIRE(near.size() == 6);  // body 1's NaN rows are left out
  for (std::size_t i = 0; i < near.size(); ++i) {
    REQUIRE(near[i].size() == 8);
    CHECK(near[i][0] == Approx(pi).epsilon(1e-10));
    CHECK(near[i][1] == Approx(30.0).epsilon(1e-10));
    CHECK(near[i][2] == Approx(30.0).epsilon(1e-10));
    CHECK(near[i][3] == static_cast<double>(i + 1));
    CHECK(near[i][7] == 0.0);
  }
  CHECK(near[0][6] == Approx(-4.0e4 / (1.0e4 * 2)).epsilon(1e-10));
  CHECK(near[0][4] == Approx(2.0).epsilon(1e-10));
  CHECK(near[0][5] == 180.0);
  CHECK(near[5][6] == Approx(8.0e4 / (1.0e4 * 4)).epsilon(1e-10));
  CHECK(near[5][5] == 0.0);
  const auto far = rows(cfebi::io::wamit_drift(r, scale, cfebi::io::WamitDrift::momentum));
  REQUIRE(far.size() == 6);
  const double mode[6] = {1, 2, 6, 7, 8, 12};
  for (std::size_t i = 0; i < far.size(); ++i) CHECK(far[i][3] == mode[i]);
  CHECK(far[0][6] == Approx(-2.0e4 / (1.0e4 * 2)).epsilon(1e-10));  // body 0 from box 1
  CHECK(far[2][6] == Approx(1.6e5 / (1.0e4 * 4)).epsilon(1e-10));
  CHECK(far[3][6] == Approx(1.0e4 / (1.0e4 * 2)).epsilon(1e-10));  // body 1 from box 0
  // a box around both bodies gives their sum only: refused
  r.drift[0].box_bodies = {{0, 1}, {}};
  CHECK_THROWS_AS(cfebi::io::wamit_drift(r, scale, cfebi::io::WamitDrift::momentum),
                  cfebi::invalid_argument);
}
