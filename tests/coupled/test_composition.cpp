// Compile-time composition (docs/solver.md "Composition at compile time"): the FE
// volume rule is a type slot of CoupledSystem (default fem::DefaultRule<E>, results unchanged);
// a second rule compiles and agrees within the discretisation error; CoupledSolver fixes
// element, rule and Green's function in one type and gives solve_frequency's results; wrong
// types are rejected by the concepts the static_asserts use (tests/coupled/failtest builds them).
#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/mesh/shapes.hpp>

#include "support/tolerance.hpp"
#include "support/unit_hemisphere.hpp"

#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <type_traits>

using namespace cfebi;
using C = std::complex<double>;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
using Gauss3 = quadrature::TensorRule<quadrature::GaussLegendre<3>, 3>;
using Gauss4 = quadrature::TensorRule<quadrature::GaussLegendre<4>, 3>;
using FaceGauss3 = quadrature::TensorRule<quadrature::GaussLegendre<3>, 2>;

// What the slots accept, at compile time.
static_assert(std::is_same_v<hydro::CoupledSystem<element::Hex20>, hydro::CoupledSystem<element::Hex20, Gauss3, FaceGauss3>>,
              "the default rules of CoupledSystem<Hex20> are 3 x 3 x 3 and 3 x 3 Gauss points");
static_assert(hydro::CompileTimeRule<Gauss4, 3>);
static_assert(!hydro::CompileTimeRule<FaceGauss3, 3>, "a 2-D rule is not a volume rule");
static_assert(!hydro::CompileTimeRule<quadrature::Rule<3>, 3>, "a run-time rule has no static points");
static_assert(!hydro::CompileTimeRule<int, 3>);
static_assert(hydro::WaveGreenFunction<green::InfiniteDepthGreen>);
static_assert(hydro::WaveGreenFunction<green::FiniteDepthGreen>);
static_assert(!hydro::WaveGreenFunction<double>);
static_assert(std::is_same_v<hydro::CoupledSolver<element::Hex20>::System, hydro::CoupledSystem<element::Hex20>>);

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE("The FE rule is a type slot: 4-point Gauss agrees with the default 3-point rule within the discretisation error",
          "[coupled][hydro][property]")
{
  // The unit hemisphere, level 1, in the box of examples/05-hemisphere (1.5 a, deep water),
  // ka = 1 (≥ 5 % from the box's irregular frequencies).
  const double ka = 1.0;
  const bie::Box box{0.0, 0.0, 1.5, 1.5, 1.5, false};
  REQUIRE(bie::near_irregular_frequencies(box, ka, 0.05).empty());
  const auto body = test::unit_hemisphere(box);
  const hydro::WaveConditions water;  // ρ = g = 1, deep
  const green::InfiniteDepthGreen g(ka);

  const auto t0 = std::chrono::steady_clock::now();
  const hydro::CoupledSystem<element::Hex20> system3(body.mesh, bie::singular_model(g));
  const auto r3 = hydro::solve_frequency(system3, g, hydro::Frequency::from_nu(ka, water), {0.0}, hydro::ModeSet({{0, 0, 0}}));
  const hydro::CoupledSystem<element::Hex20, Gauss4> system4(body.mesh, bie::singular_model(g));
  const auto r4 = hydro::solve_frequency(system4, g, hydro::Frequency::from_nu(ka, water), {0.0}, hydro::ModeSet({{0, 0, 0}}));
  const double elapsed = seconds_since(t0);

  // K_s differs: the 20-node brick's stiffness on a curved (non-affine) element is not a
  // polynomial, 3 points do not integrate it exactly
  const double dk = (system4.stiffness() - system3.stiffness()).cwiseAbs().sum() / system3.stiffness().cwiseAbs().sum();
  const double da33 = std::abs(r4.added_mass(2, 2) - r3.added_mass(2, 2)) / r3.added_mass(2, 2);
  const double db33 = std::abs(r4.damping(2, 2) - r3.damping(2, 2)) / r3.damping(2, 2);
  const double da11 = std::abs(r4.added_mass(0, 0) - r3.added_mass(0, 0)) / r3.added_mass(0, 0);
  const double dx3 = std::abs(r4.excitation(0, 2) - r3.excitation(0, 2)) / std::abs(r3.excitation(0, 2));
  INFO("hemisphere level 1, ka = 1, " << body.mesh.n_nodes() << " nodes, two setups and solves " << elapsed
                                      << " s: |dK_s|/|K_s| " << dk << "; A33 " << r3.added_mass(2, 2) << " vs "
                                      << r4.added_mass(2, 2) << " (" << da33 << "), B33 " << r3.damping(2, 2) << " vs "
                                      << r4.damping(2, 2) << " (" << db33 << "), A11 rel " << da11 << ", X3 rel " << dx3);
  // the rule is really used: the matrices and the results differ beyond round-off
  CHECK(dk > 1e-10);
  CHECK(da33 > 1e-10);
  // ... and agree within the discretisation error of level 1 (A33, B33 are within 1 % of
  // Hulme's values at this level, docs/validation.md), so far less than 1 %
  CHECK(da33 < 1e-3);
  CHECK(db33 < 1e-3);
  CHECK(da11 < 1e-3);
  CHECK(dx3 < 1e-3);
}

TEST_CASE("CoupledSolver<Hex20, rule, Green> gives solve_frequency's results and builds its Green's function per frequency",
          "[coupled][hydro][property]")
{
  const double nu = 1.0;
  const auto body = test::unit_hemisphere({0.0, 0.0, 1.5, 1.5, 1.5, false});
  const hydro::WaveConditions water;
  using Solver = hydro::CoupledSolver<element::Hex20, Gauss3, green::InfiniteDepthGreen>;
  const Solver solver(body.mesh, water);
  const hydro::ModeSet modes({{0, 0, 0}});
  const auto r = solver.solve(solver.frequency_from_nu(nu), {0.0, 0.5 * pi}, modes);
  const green::InfiniteDepthGreen g(nu);
  const auto ref = hydro::solve_frequency(solver.system(), g, hydro::Frequency::from_nu(nu, water), {0.0, 0.5 * pi}, hydro::ModeSet({{0, 0, 0}}));
  CHECK((r.added_mass - ref.added_mass).cwiseAbs().maxCoeff() == 0.0);
  CHECK((r.damping - ref.damping).cwiseAbs().maxCoeff() == 0.0);
  CHECK((r.excitation - ref.excitation).cwiseAbs().maxCoeff() == 0.0);
  CHECK(solver.green(solver.frequency_from_nu(nu)).nu() == nu);
  const auto p = solver.pressures(r);
  CHECK(p.diffraction.cols() == 2);
  CHECK(p.radiation.cols() == 6);

  // a finite-depth Green's function type needs finite water, and the reverse
  using Finite = hydro::CoupledSolver<element::Hex20, Gauss3, green::FiniteDepthGreen>;
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(Finite(body.mesh, water), Contains("finite depth"));
  CHECK_THROWS_WITH(Solver(body.mesh, hydro::WaveConditions{1, 1, 3.0}), Contains("deep water"));
  CHECK_THROWS_WITH(solver.solve(solver.frequency_from_nu(-1.0), {0.0}, modes), Contains("nu"));
  CHECK_THROWS_WITH(solver.solve(hydro::Frequency::from_nu(1.0, {1025, 9.81, inf}), {0.0}, modes), Contains("not the solver's"));
}

TEST_CASE("The body rule (degree + 2 Gauss points) integrates N_a n^B_i dS exactly on curved quadratic faces",
          "[coupled][hydro][property]")
{
  // n^B dS is a polynomial of degree 3 per face variable on a quadratic (Quad8) face, (x − x_ref)
  // × n^B dS of degree 5, times N_a at most 7: 4 points per direction are exact, 3 only for the
  // translations. The rule of solve_frequency and body_pressures therefore agrees with 5 points
  // to round-off; the default face rule (3 points) differs in the rotation columns only.
  const auto body = test::unit_hemisphere({0.0, 0.0, 1.5, 1.5, 1.5, false});
  const hydro::ModeSet ref({{0.2, -0.1, -0.3}});  // off-centre: every moment is non-zero
  using Face3 = quadrature::TensorRule<quadrature::GaussLegendre<3>, 2>;
  using Face5 = quadrature::TensorRule<quadrature::GaussLegendre<5>, 2>;
  const Eigen::MatrixXd q4 = hydro::body_normal_loads(body.mesh, ref);
  const Eigen::MatrixXd q5 = hydro::body_normal_loads<element::Hex20, Face5>(body.mesh, ref);
  const Eigen::MatrixXd q3 = hydro::body_normal_loads<element::Hex20, Face3>(body.mesh, ref);
  const double scale = q4.cwiseAbs().maxCoeff();
  const double d45 = (q4 - q5).cwiseAbs().maxCoeff() / scale;
  const double d34_translation = (q3.leftCols(3) - q4.leftCols(3)).cwiseAbs().maxCoeff() / scale;
  const double d34_rotation = (q3.rightCols(3) - q4.rightCols(3)).cwiseAbs().maxCoeff() / scale;
  INFO("Q: 4 vs 5 points " << d45 << "; 3 vs 4 points: translations " << d34_translation << ", rotations "
                           << d34_rotation);
  CHECK(d45 < 1e-13);
  CHECK(d34_translation < 1e-13);
  CHECK(d34_rotation > 1e-10);  // the 3-point rule is not exact there (the test has teeth)
}
