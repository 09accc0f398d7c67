// The symmetric coupled solve (hydro::SymmetricCoupledSystem) against the unreduced solve of the
// same problem: the mirror-completed fundamental mesh and S_J surface (the same nodes, boxes and
// quadrature choices), so that the two agree to round-off. A, B, X (direct and Haskind) at two
// frequencies and headings 0°, 30°, 90° must agree to 1e-9 of the largest entry of each matrix;
// the potentials, S_J fluxes, the field outside the boxes and the body pressures too. Cases: the hemisphere and the barge with two planes, the truncated cylinder
// in finite depth with one plane, a barge and a cylinder on the x axis (one plane only, y = 0),
// and two mirror-twin cylinders (one plane mapping one body onto the other), plus the sparse-LU
// strategy, the full-mesh guard against tagged meshes and the group check.
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/hydro/field.hpp>
#include <cfebi/hydro/study.hpp>
#include <cfebi/mesh/shapes.hpp>
#include <cfebi/symmetry.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace cfebi;
using element::Hex20;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

template <class M>
double relative_difference(const M& a, const M& b)
{
  const double scale = std::max(a.cwiseAbs().maxCoeff(), b.cwiseAbs().maxCoeff());
  REQUIRE(scale > 0);
  return (a - b).cwiseAbs().maxCoeff() / scale;
}

/// Solves the fundamental mesh with group G and its mirror completion without symmetry at the
/// given ν, and checks every output against each other.
template <class G, class Green>
void check_against_full(const mesh::Mesh<Hex20>& fundamental, const hydro::WaveConditions& water,
                        const std::vector<mesh::Point3>& reference_points, const std::vector<double>& nus,
                        const symmetry::BodyPermutation<G>& bodies = {},
                        hydro::SolveStrategy strategy = hydro::SolveStrategy::frontal)
{
  const auto model = bie::singular_model(hydro::make_green<Green>(hydro::Frequency::from_nu(1.0, water)));
  const hydro::SymmetricCoupledSystem<Hex20, G> reduced(fundamental, model, bodies, strategy);
  const hydro::CoupledSystem<Hex20> full(reduced.mesh(), reduced.surface(), model, strategy);
  const hydro::ModeSet modes(reference_points);
  const std::vector<double> headings{0.0, pi / 6, pi / 2};
  for (double nu : nus) {
    const auto f = hydro::Frequency::from_nu(nu, water);
    const auto g = hydro::make_green<Green>(f);
    const auto r = hydro::solve_frequency(reduced, g, f, headings, modes);
    const auto u = hydro::solve_frequency(full, g, f, headings, modes);
    const double da = relative_difference(r.added_mass, u.added_mass);
    const double db = relative_difference(r.damping, u.damping);
    const double dx = relative_difference(r.excitation, u.excitation);
    const double dh = relative_difference(r.excitation_haskind, u.excitation_haskind);
    const double dp = relative_difference(r.radiation_potential, u.radiation_potential);
    const double dd = relative_difference(r.diffraction_potential, u.diffraction_potential);
    const double dq = relative_difference(r.radiation_flux, u.radiation_flux);
    WARN("reduced - unreduced, relative to the largest entry, nu = " << nu << ": A " << da << ", B " << db << ", X " << dx << ", X_H " << dh << ", phi_j " << dp
                 << ", phi_7 " << dd << ", flux " << dq);
    CHECK(da <= 1e-9);
    CHECK(db <= 1e-9);
    CHECK(dx <= 1e-9);
    CHECK(dh <= 1e-9);
    CHECK(dp <= 1e-9);
    CHECK(dd <= 1e-9);
    CHECK(dq <= 1e-9);
    // The field outside the boxes (representation formula over S_J: the recovered potentials
    // and fluxes on the mirror-completed surface) and the body pressures.
    const std::vector<mesh::Point3> far{{5.0, 4.0, -0.5}, {-4.5, 0.5, 0.0}};
    const auto fr = hydro::FluidField<Hex20>(reduced.mesh(), reduced.surface()).evaluate(r, g, far);
    const auto fu = hydro::FluidField<Hex20>(full.mesh(), full.surface()).evaluate(u, g, far);
    const double df = relative_difference(fr.potential, fu.potential);
    const double dv = relative_difference(fr.velocity[0], fu.velocity[0]);
    const double dpr = relative_difference(hydro::body_pressures(reduced.mesh(), r).diffraction,
                                           hydro::body_pressures(full.mesh(), u).diffraction);
    INFO("field potential " << df << ", velocity_x " << dv << ", pressures " << dpr);
    CHECK(df <= 1e-9);
    CHECK(dv <= 1e-9);
    CHECK(dpr <= 1e-9);
    // Not a vacuous comparison: the problem has real loads and interaction.
    CHECK(u.damping.cwiseAbs().maxCoeff() > 1e-3 * u.added_mass.cwiseAbs().maxCoeff());
    CHECK(u.excitation.cwiseAbs().maxCoeff() > 0.1);
  }
}
}  // namespace

TEST_CASE("Symmetric solve: hemisphere, two planes, deep water, equals the mirror-completed solve",
          "[coupled][symmetry]")
{
  mesh::ShapeOptions o;
  o.level = 1;
  o.domain = mesh::Domain::quarter;
  const auto body = mesh::hemisphere<Hex20>(1.0, o);
  check_against_full<symmetry::TwoPlanes, green::InfiniteDepthGreen>(body.mesh, {1.0, 1.0, inf}, {{0, 0, 0}},
                                                                     {0.6, 1.4});
}

TEST_CASE("Symmetric solve: barge, two planes, finite depth; the sparse-LU strategy too", "[coupled][symmetry]")
{
  mesh::ShapeOptions o;
  o.level = 1;
  o.domain = mesh::Domain::quarter;
  o.water_depth = 2.0;
  const auto body = mesh::barge<Hex20>(2.0, 1.0, 0.5, o);
  check_against_full<symmetry::TwoPlanes, green::FiniteDepthGreen>(body.mesh, {1.0, 1.0, 2.0}, {{0, 0, 0}}, {0.8});
  check_against_full<symmetry::TwoPlanes, green::FiniteDepthGreen>(body.mesh, {1.0, 1.0, 2.0}, {{0, 0, 0}}, {1.3}, {},
                                                                   hydro::SolveStrategy::sparse_lu);
}

TEST_CASE("Symmetric solve: truncated cylinder, one plane (x = 0), finite depth", "[coupled][symmetry]")
{
  mesh::ShapeOptions o;
  o.level = 1;
  o.domain = mesh::Domain::half_x;
  o.water_depth = 3.0;
  const auto body = mesh::truncated_cylinder<Hex20>(1.0, 1.0, o);
  check_against_full<symmetry::ReflectionX, green::FiniteDepthGreen>(body.mesh, {1.0, 1.0, 3.0}, {{0, 0, 0}},
                                                                     {0.5, 1.1});
}

TEST_CASE("Symmetric solve: a barge and a cylinder on the x axis, one plane (y = 0) only", "[coupled][symmetry]")
{
  mesh::ShapeOptions o;
  o.level = 1;
  o.domain = mesh::Domain::half_y;
  std::vector<mesh::BodyMesh<Hex20>> parts;
  o.placement = {-1.6, 0.0, 0.0, 0};
  parts.push_back(mesh::barge<Hex20>(1.6, 1.0, 0.5, o));
  o.placement = {1.4, 0.0, 0.0, 1};
  o.box = {1.0, 1.0, 0.0};
  parts.push_back(mesh::truncated_cylinder<Hex20>(0.6, 0.5, o));
  const auto m = mesh::combine(parts);
  check_against_full<symmetry::ReflectionY, green::InfiniteDepthGreen>(m, {1.0, 1.0, inf},
                                                                       {{-1.6, 0, 0}, {1.4, 0, 0}}, {0.9});
}

TEST_CASE("Symmetric solve: two mirror-twin cylinders (y = 0 maps one onto the other)", "[coupled][symmetry]")
{
  mesh::ShapeOptions o;
  o.level = 1;
  o.placement = {0.0, 1.8, 0.0, 0};
  const auto body = mesh::truncated_cylinder<Hex20>(1.0, 1.0, o);
  const auto twins = symmetry::body_permutation<symmetry::ReflectionY>({{0, 1.8, 0}, {0, -1.8, 0}});
  check_against_full<symmetry::ReflectionY, green::InfiniteDepthGreen>(body.mesh, {1.0, 1.0, inf},
                                                                       {{0, 1.8, 0}, {0, -1.8, 0}}, {0.7, 1.5}, twins);
}

TEST_CASE("Symmetric solve: CoupledSolver's Symmetry slot, the mesh guard and the fundamental-domain check",
          "[coupled][symmetry][errors]")
{
  mesh::ShapeOptions o;
  o.level = 1;
  o.domain = mesh::Domain::half_x;
  const auto half = mesh::truncated_cylinder<Hex20>(1.0, 1.0, o);
  const hydro::WaveConditions water{1.0, 1.0, inf};

  // A half mesh given to a solver without that mirror is refused, naming the tag.
  const auto model = bie::singular_model(green::InfiniteDepthGreen(1.0));
  CHECK_THROWS_WITH((hydro::CoupledSystem<Hex20>(half.mesh, model)), Catch::Contains("tagged symmetry_x"));
  CHECK_THROWS_WITH((hydro::SymmetricCoupledSystem<Hex20, symmetry::ReflectionY>(half.mesh, model)),
                    Catch::Contains("has no mirror x = 0"));
  // A full mesh is not a fundamental one.
  o.domain = mesh::Domain::full;
  const auto whole = mesh::truncated_cylinder<Hex20>(1.0, 1.0, o);
  CHECK_THROWS_WITH((hydro::SymmetricCoupledSystem<Hex20, symmetry::ReflectionX>(whole.mesh, model)),
                    Catch::Contains("must be the part x >= 0"));

  // The slot: results on the mirror-completed mesh, equal to the unreduced solver's.
  using Half = hydro::CoupledSolver<Hex20, fem::DefaultRule<Hex20>, green::InfiniteDepthGreen, symmetry::ReflectionX>;
  using Full = hydro::CoupledSolver<Hex20>;
  const Half solver(half.mesh, water);
  CHECK(solver.mesh().n_nodes() > half.mesh.n_nodes());
  const Full unreduced(solver.mesh(), water);  // extracts its own S_J surface from the full mesh
  const auto f = solver.frequency_from_nu(1.0);
  const auto r = solver.solve(f, {0.0}, hydro::ModeSet({{0, 0, 0}}));
  const auto u = unreduced.solve(f, {0.0}, hydro::ModeSet({{0, 0, 0}}));
  // extract_surface on the full mesh places the collocation points of the waterline and box-edge
  // nodes on the plane x = 0 in one of their two adjacent elements, not on the plane as the mirror
  // completion does: the same discretisation up to those points, agreeing far below the
  // discretisation error (measured 9.5e-7 in A, 1.4e-7 in X) but not to round-off.
  CHECK(relative_difference(r.added_mass, u.added_mass) <= 1e-5);
  CHECK(relative_difference(r.excitation, u.excitation) <= 1e-5);
  const auto p = solver.pressures(r);
  CHECK(p.n_points() > 0);
}

TEST_CASE("Symmetric solve through hydro::Study: automatic planes equal symmetry none to round-off, motions "
          "included; a plane the arrangement lacks is refused naming the body",
          "[coupled][symmetry][study]")
{
  // A truncated cylinder (two planes) beside a barge on the x axis: the arrangement has y = 0 only.
  const hydro::WaveConditions water{1.0, 1.0, inf};
  mesh::ShapeOptions o;
  o.level = 1;
  hydro::Study<Hex20> s;
  s.water = water;
  o.placement = {-1.6, 0.0, 0.0, 0};
  s.bodies.emplace_back();
  s.bodies.back().name = "barge";
  s.bodies.back().mesh = mesh::barge<Hex20>(1.6, 1.0, 0.5, o);
  o.placement = {1.4, 0.0, 0.0, 1};
  o.box = {1.0, 1.0, 0.0};
  o.domain = mesh::Domain::half_y;  // a half mesh is mirror-completed by the study
  s.bodies.emplace_back();
  s.bodies.back().name = "cylinder";
  s.bodies.back().mesh = mesh::truncated_cylinder<Hex20>(0.6, 0.5, o);
  s.frequencies = {hydro::Frequency::from_nu(0.9, water)};
  s.headings = {0.0, pi / 6};

  const hydro::StudyResult automatic = hydro::solve_study(s);
  CHECK(automatic.symmetry == hydro::SymmetryChoice::y);
  CHECK(automatic.n_solved_nodes < 0.6 * automatic.n_nodes);  // the plane y = 0 is shared
  s.symmetry = hydro::SymmetryChoice::none;
  const hydro::StudyResult none = hydro::solve_study(s);
  CHECK(none.symmetry == hydro::SymmetryChoice::none);
  CHECK(none.n_nodes == automatic.n_nodes);
  const auto& ra = automatic.results[0];
  const auto& rn = none.results[0];
  CHECK(relative_difference(ra.added_mass, rn.added_mass) <= 1e-9);
  CHECK(relative_difference(ra.damping, rn.damping) <= 1e-9);
  CHECK(relative_difference(ra.excitation, rn.excitation) <= 1e-9);
  CHECK(relative_difference(automatic.motions[0], none.motions[0]) <= 1e-9);

  s.symmetry = hydro::SymmetryChoice::x;
  CHECK_THROWS_WITH(hydro::prepare_study(s), Catch::Contains("not symmetric about x = 0: barge breaks it"));
}
