// The self-checks of a frequency's result (hydro/checks.hpp) on results made by hand, whose
// every check has a known value: a consistent result (B from its own X by the energy relation)
// passes each to round-off, and each defect planted in it is measured as planted.
#include <cfebi/hydro/checks.hpp>

#include <support/tolerance.hpp>

#include <cmath>
#include <complex>
#include <limits>
#include <random>

using namespace cfebi;
using Cx = std::complex<double>;
using Catch::Matchers::Contains;

namespace {

/// One body, 6 modes, 8 headings over 2π in deep water at ν = 1: random X, B = Re B_E(X) (so the
/// energy relation holds exactly), X^H = X, A symmetric.
hydro::FrequencyResult consistent_result()
{
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  hydro::FrequencyResult r;
  r.frequency = hydro::Frequency::from_nu(1.0, {1.0, 1.0, std::numeric_limits<double>::infinity()});
  for (int h = 0; h < 8; ++h) r.headings.push_back(2 * pi * h / 8);
  r.excitation.resize(8, 6);
  for (int h = 0; h < 8; ++h)
    for (int i = 0; i < 6; ++i) r.excitation(h, i) = Cx(n01(rng), n01(rng));
  r.excitation_haskind = r.excitation;
  r.damping = hydro::energy_relation_damping(r.excitation, r.headings, r.frequency).real();
  Eigen::MatrixXd a(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a(i, j) = n01(rng);
  r.added_mass = a + a.transpose();
  return r;
}

}  // namespace

TEST_CASE("A consistent result passes every self-check to round-off", "[hydro][checks][property]")
{
  const hydro::FrequencyResult r = consistent_result();
  const hydro::FrequencyChecks c = hydro::check_frequency(r);
  CHECK(c.added_mass_asymmetry == 0);
  CHECK(c.damping_asymmetry <= 1e-15);
  CHECK(c.haskind == 0);
  REQUIRE(c.energy_relation);
  CHECK(*c.energy_relation <= 1e-15);
  CHECK(c.damping_eigenvalue_ratio >= -1e-15);  // B = Σ X Xᴴ is positive semi-definite
  CHECK(std::isinf(c.irregular_distance));      // no boxes given
  CHECK(hydro::check_warnings(c).empty());
}

TEST_CASE("Each defect planted in a result is measured as planted and warned of", "[hydro][checks][errors]")
{
  hydro::FrequencyResult r = consistent_result();
  const double a_max = r.added_mass.cwiseAbs().maxCoeff();
  r.added_mass(0, 1) += 0.03 * a_max;  // asymmetry 3e-2 of the largest entry (A(0,1) stays below it)
  REQUIRE(r.added_mass.cwiseAbs().maxCoeff() == a_max);
  r.excitation_haskind(2, 3) *= 1.1;  // Haskind 10 % (when |X(2,3)| ≥ 1 % of the largest)
  const double x_max = r.excitation.cwiseAbs().maxCoeff();
  REQUIRE(std::abs(r.excitation(2, 3)) >= 0.01 * x_max);
  const hydro::FrequencyChecks c = hydro::check_frequency(r);
  CFEBI_CHECK_CLOSE(c.added_mass_asymmetry, 0.03, 1e-12, 0);
  CFEBI_CHECK_CLOSE(c.haskind, 0.1, 1e-12, 0);
  const auto w = hydro::check_warnings(c);
  REQUIRE(w.size() == 2);
  CHECK_THAT(w[0], Contains("the asymmetry of A, 0.03, exceeds 0.01"));
  CHECK_THAT(w[1], Contains("the Haskind-vs-direct error 0.1 exceeds 0.05"));

  // a negative eigenvalue of B: B − 2 λ_max e eᵀ along an eigenvector
  hydro::FrequencyResult n = consistent_result();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(n.damping);
  const double l_max = eig.eigenvalues()(5);
  const Eigen::VectorXd e = eig.eigenvectors().col(0);
  n.damping -= (eig.eigenvalues()(0) + 0.5 * l_max) * e * e.transpose();  // λ_min → −λ_max/2
  const hydro::FrequencyChecks cn = hydro::check_frequency(n);
  CFEBI_CHECK_CLOSE(cn.damping_eigenvalue_ratio, -0.5, 1e-10, 0);
  REQUIRE(cn.energy_relation);
  CHECK(*cn.energy_relation > 0.01);  // B no longer follows from X
  CHECK_THAT(hydro::check_warnings(cn).back(), Contains("B has a negative eigenvalue, -0.5 of the largest"));

  // headings that do not cover the circle: no energy relation
  hydro::FrequencyResult half = consistent_result();
  half.headings.resize(4);
  half.excitation.conservativeResize(4, 6);
  half.excitation_haskind.conservativeResize(4, 6);
  CHECK(!hydro::check_frequency(half).energy_relation);
}

TEST_CASE("The distance to the nearest irregular frequency of a box", "[hydro][checks][property]")
{
  // a lifted box 2a × 2b × h = 2 × 2 × 1: ν_11 = K coth K h with K = π √2 / 2
  const bie::Box box{0.0, 0.0, 1.0, 1.0, 1.0, false};
  const double k11 = pi * std::sqrt(2.0) / 2, nu11 = k11 / std::tanh(k11);
  CFEBI_CHECK_CLOSE(hydro::irregular_distance(box, 1.02 * nu11), 0.02, 1e-12, 0);
  CFEBI_CHECK_CLOSE(hydro::irregular_distance(box, 0.5 * nu11), 0.5, 1e-12, 0);  // below the lowest
  // between ν_12 = ν_21 and ν_22 the nearest is the nearer of the two
  const double nu12 = bie::irregular_nu(box, 1, 2), nu22 = bie::irregular_nu(box, 2, 2);
  const double nu = 0.3 * nu12 + 0.7 * nu22;
  CFEBI_CHECK_CLOSE(hydro::irregular_distance(box, nu), std::min((nu - nu12) / nu12, (nu22 - nu) / nu22), 1e-12, 0);
  hydro::FrequencyResult r = consistent_result();
  r.frequency = hydro::Frequency::from_nu(1.03 * nu11, r.frequency.water());
  const hydro::FrequencyChecks c = hydro::check_frequency(r, {box});
  CFEBI_CHECK_CLOSE(c.irregular_distance, 0.03, 1e-12, 0);
  CHECK_THAT(hydro::check_warnings(c).back(), Contains("the frequency is 3 % from an irregular frequency of a box"));
}
