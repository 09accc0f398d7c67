// The first hydrodynamic result (docs/validation.md §6): heave and surge added mass and damping of a
// floating hemisphere (radius 1, deep water) from the coupled FE/BIE system, against
// Hulme (1982), J. Fluid Mech. 121, Table 1 (heave), as transcribed in
// LHEEA/Hulme_Heaving_Sphere comparison/HulmeResult.dat; surge (Table 2) at Ka = 1 from the
// public transcription that is wrong only at Ka = 0.7 and 2.5.
// A/(ρ(2/3)πa³), B/(ρ(2/3)πa³ω) at Ka = 1: heave 0.4284, 0.2484; surge 0.5740, 0.3535.
#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/radiation.hpp>
#include <cfebi/mesh/shapes.hpp>

#include "support/tolerance.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>

using namespace cfebi;

namespace {

constexpr double hemisphere_mass = 2.0 / 3.0 * pi;  // ρ(2/3)πa³, ρ = a = 1

// The small box (clearance 0.25 a): one cheap solve at level 1; ka = 1 is 45 % from its
// nearest irregular frequency.
const bie::Box box{0.0, 0.0, 1.25, 1.25, 1.25, false};

hydro::RadiationCoefficients hemisphere_radiation(int level, double ka, const bie::Box& box = ::box)
{
  mesh::ShapeOptions options;
  options.level = level;
  options.box = {box.half_x, box.half_y, box.depth};
  const auto body = mesh::hemisphere<element::Hex20>(1.0, options);
  const green::InfiniteDepthGreen g(ka);
  const hydro::CoupledSystem<element::Hex20> system(body.mesh, bie::singular_model(g));
  return hydro::radiation(system, g, ka, {0, 0, 0});
}

struct Heave {
  double a, b;
};

Heave heave_nondimensional(const hydro::RadiationCoefficients& r)
{
  return {r.added_mass(2, 2) / hemisphere_mass, r.damping(2, 2) / (hemisphere_mass * r.omega)};
}

}  // namespace

TEST_CASE("Floating hemisphere, deep water, Ka = 1: heave and surge against Hulme (1982)", "[coupled][hydro]")
{
  const double ka = 1.0;
  REQUIRE(bie::near_irregular_frequencies(box, ka, 0.05).empty());
  const auto r = hemisphere_radiation(1, ka);
  const Heave h = heave_nondimensional(r);
  const double a11 = r.added_mass(0, 0) / hemisphere_mass, b11 = r.damping(0, 0) / (hemisphere_mass * r.omega);
  INFO("level 1: heave A " << h.a << " (Hulme 0.4284), B " << h.b << " (0.2484); surge A " << a11
                           << " (0.5740), B " << b11 << " (0.3535)");
  // Measured at level 1 (1927 nodes, two cells across the cube-sphere shell, mean-preserving
  // surface fit): heave A 4.5e-4, B 3.0e-4; surge A 3.1e-4, B 7.8e-5 (with one shell cell,
  // 1457 nodes: 2.7e-3, 2.0e-3, 1.5e-3, 1.4e-4; docs/mesh.md). The limit 1e-3 covers them plus
  // the table's rounding (5e-5 / 0.25 = 2e-4); a sign error in a load or the force, or a wrong
  // K2, gives O(1).
  CHECK(test::relative_error(h.a, 0.4284) < 1e-3);
  CHECK(test::relative_error(h.b, 0.2484) < 1e-3);
  CHECK(test::relative_error(a11, 0.5740) < 1e-3);
  CHECK(test::relative_error(b11, 0.3535) < 1e-3);

  SECTION("A and B are symmetric, B is positive semi-definite, surge equals sway")
  {
    const double scale_a = r.added_mass.diagonal().cwiseAbs().maxCoeff();
    const double scale_b = r.damping.diagonal().cwiseAbs().maxCoeff();
    const double asym_a = (r.added_mass - r.added_mass.transpose()).cwiseAbs().maxCoeff() / scale_a;
    const double asym_b = (r.damping - r.damping.transpose()).cwiseAbs().maxCoeff() / scale_b;
    INFO("asymmetry A " << asym_a << ", B " << asym_b);
    // The discrete system is symmetric except K2 = −W V⁻¹U, symmetric only up to the
    // discretisation error of the integral equation: measured 2.3e-6 (A), 7.1e-7 (B).
    CHECK(asym_a < 1e-4);
    CHECK(asym_b < 1e-4);
    // Radiated energy ω/2 · ξᴴ B ξ ≥ 0 for every motion: the eigenvalues of the symmetric part
    // are ≥ 0 up to round-off and discretisation (rotations about the centre radiate nothing).
    const Eigen::Matrix<double, 6, 6> bs = 0.5 * (r.damping + r.damping.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(bs);
    INFO("eigenvalues of B: " << eig.eigenvalues().transpose());
    CHECK(eig.eigenvalues().minCoeff() > -1e-6 * scale_b);
    CHECK(r.damping(0, 0) > 0);
    CHECK(r.damping(2, 2) > 0);
    // The geometry is symmetric under x ↔ y but the elements' local axes (hence quadrature
    // points and singular rules) are not mirrored, so surge and sway agree to the
    // discretisation's asymmetry, not to round-off: measured 3.1e-7 (A), 1.4e-7 (B).
    CHECK(test::relative_error(r.added_mass(1, 1), r.added_mass(0, 0)) < 1e-5);
    CHECK(test::relative_error(r.damping(1, 1), r.damping(0, 0)) < 1e-5);
  }
}

TEST_CASE("Floating hemisphere: heave converges to Hulme from level 1 to 2 in the box 1.6 (slow)",
          "[coupled][hydro][slow]")
{
  // Clearance 0.6 a: every region of the mesh refines with the level. (The stall near 2e-3 once
  // seen in the box 1.25 was the cube-sphere shell, one cell thick at its corners; docs/mesh.md.)
  const bie::Box big{0.0, 0.0, 1.6, 1.6, 1.6, false};
  const double ka = 0.5;  // Hulme: 0.5861, 0.3391
  REQUIRE(bie::near_irregular_frequencies(big, ka, 0.05).empty());
  const Heave h1 = heave_nondimensional(hemisphere_radiation(1, ka, big));
  const Heave h2 = heave_nondimensional(hemisphere_radiation(2, ka, big));
  const double ea1 = test::relative_error(h1.a, 0.5861), eb1 = test::relative_error(h1.b, 0.3391);
  const double ea2 = test::relative_error(h2.a, 0.5861), eb2 = test::relative_error(h2.b, 0.3391);
  INFO("A: " << h1.a << " → " << h2.a << " (errors " << ea1 << " → " << ea2 << "); B: " << h1.b << " → " << h2.b
             << " (errors " << eb1 << " → " << eb2 << ")");
  // Measured (examples/05-hemisphere --box 1.6, 1927 → 9393 nodes): A 6.9e-4 → 8.9e-5,
  // B 1.4e-4 → 1.2e-4. A factor 4 for an arc refinement 5/3 is order 2.7 (quadratic elements:
  // 3). B is within the table's rounding (5e-5 / 0.3391 = 1.5e-4) at both levels, so only its
  // size is asserted: 3e-4 is twice that rounding. 1e-3 is the project's target divided by 10.
  CHECK(ea2 < 1e-3);
  CHECK(eb1 < 3e-4);
  CHECK(eb2 < 3e-4);
  CHECK(ea2 < ea1 / 4);
}
