// Symmetry groups (symmetry/group.hpp, reflection.hpp, two_planes.hpp): the group tables, the
// projections of data onto irreps, the action on rigid modes against the generalised normals of
// reflected points, the conditions on the mirror planes and the mirror-twin combinations.
#include <cfebi/element/hex20.hpp>
#include <cfebi/mesh/shapes.hpp>
#include <cfebi/symmetry.hpp>

#include "support/tolerance.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

using namespace cfebi;
using symmetry::Operation;
using symmetry::Point3;

namespace {

Point3 cross(const Point3& a, const Point3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// (n, (x − x_ref) × n): the six generalised normals.
std::array<double, 6> generalised_normal(const Point3& x, const Point3& n, const Point3& x_ref)
{
  const Point3 r{x[0] - x_ref[0], x[1] - x_ref[1], x[2] - x_ref[2]};
  const Point3 m = cross(r, n);
  return {n[0], n[1], n[2], m[0], m[1], m[2]};
}

Point3 random_unit(std::mt19937& rng)
{
  std::normal_distribution<double> d;
  Point3 n{d(rng), d(rng), d(rng)};
  const double s = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  return {n[0] / s, n[1] / s, n[2] / s};
}

// A smooth complex point function with random coefficients and no symmetry.
struct RandomFunction {
  std::array<Point3, 4> k{};
  std::array<std::complex<double>, 4> a{};
  explicit RandomFunction(std::mt19937& rng)
  {
    std::uniform_real_distribution<double> u(-2, 2);
    for (int i = 0; i < 4; ++i) {
      k[i] = {u(rng), u(rng), u(rng)};
      a[i] = {u(rng), u(rng)};
    }
  }
  std::complex<double> operator()(const Point3& x) const
  {
    std::complex<double> s{};
    for (int i = 0; i < 4; ++i)
      s += a[i] * std::exp(std::complex<double>(
                      0.3 * x[2], k[i][0] * x[0] + k[i][1] * x[1] + k[i][2] * x[2] + i));
    return s;
  }
};

// A group table that is not closed (σ_x without σ_y but with σ_xσ_y) and one whose second
// character is not a homomorphism: neither models SymmetryGroup.
struct NotClosed {
  static constexpr int order = 2;
  static constexpr std::array<Operation, 2> elements{symmetry::identity, Operation{-1, -1}};
  static constexpr std::array<std::array<int, 2>, 2> characters{{{1, 1}, {1, -1}}};
  static constexpr std::array<std::string_view, 2> irrep_names{"a", "b"};
};
struct NotClosedTwo {
  static constexpr int order = 2;
  static constexpr std::array<Operation, 2> elements{symmetry::identity, Operation{-1, 1}};
  static constexpr std::array<std::array<int, 2>, 2> characters{{{1, 1}, {-1, 1}}};
  static constexpr std::array<std::string_view, 2> irrep_names{"a", "b"};
};
struct NoTables {};

}  // namespace

static_assert(symmetry::SymmetryGroup<symmetry::Trivial> &&
              symmetry::SymmetryGroup<symmetry::TwoPlanes>);
static_assert(!symmetry::SymmetryGroup<NotClosedTwo>,
              "a character with χ(e) = −1 is no homomorphism");
static_assert(symmetry::SymmetryGroup<NotClosed>,
              "{e, half turn} is closed: a valid group (not one of cfebi's, but legal)");
static_assert(!symmetry::SymmetryGroup<NoTables>, "a type without tables is no group");
static_assert(symmetry::rigid_mode_irrep<symmetry::TwoPlanes>(5) == symmetry::TwoPlanes::oo,
              "yaw is odd in x and y");

TEMPLATE_TEST_CASE(
    "A symmetry group is closed, starts with the identity, and its characters are orthogonal "
    "homomorphisms",
    "[symmetry][property]", symmetry::Trivial, symmetry::ReflectionX, symmetry::ReflectionY,
    symmetry::TwoPlanes)
{
  using G = TestType;
  CHECK(G::elements[0] == symmetry::identity);
  for (int g = 0; g < G::order; ++g) {
    const Operation a = G::elements[g];
    CHECK(symmetry::element_index<G>(a * a) == 0);  // every element its own inverse
    for (int h = 0; h < G::order; ++h) {
      const int gh = symmetry::element_index<G>(a * G::elements[h]);
      REQUIRE(gh >= 0);
      for (int chi = 0; chi < G::order; ++chi)
        CHECK(symmetry::character<G>(chi, gh) ==
              symmetry::character<G>(chi, g) * symmetry::character<G>(chi, h));
    }
  }
  for (int a = 0; a < G::order; ++a) {
    CHECK(symmetry::character<G>(a, 0) == 1);
    for (int b = 0; b < G::order; ++b) {
      int sum = 0;
      for (int g = 0; g < G::order; ++g)
        sum += symmetry::character<G>(a, g) * symmetry::character<G>(b, g);
      CHECK(sum == (a == b ? G::order : 0));
    }
  }
  // Completeness: Σ_χ χ(g) = |G| δ_{g,e}.
  for (int g = 0; g < G::order; ++g) {
    int sum = 0;
    for (int chi = 0; chi < G::order; ++chi) sum += symmetry::character<G>(chi, g);
    CHECK(sum == (g == 0 ? G::order : 0));
  }
}

TEMPLATE_TEST_CASE(
    "Projections onto the irreps are idempotent, of their type, mutually orthogonal and sum to the "
    "identity",
    "[symmetry][property]", symmetry::Trivial, symmetry::ReflectionX, symmetry::ReflectionY,
    symmetry::TwoPlanes)
{
  using G = TestType;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 5; ++trial) {
    const RandomFunction f(rng);
    const Point3 x{u(rng), u(rng), -std::abs(u(rng))};
    std::complex<double> sum{};
    for (int chi = 0; chi < G::order; ++chi) {
      auto p = [&](const Point3& y) { return symmetry::project<G>(chi, f, y); };
      const auto px = p(x);
      sum += px;
      // idempotent: P_χ P_χ f = P_χ f; type χ: (P_χ f)(g x) = χ(g) (P_χ f)(x)
      CFEBI_CHECK_CLOSE(symmetry::project<G>(chi, p, x), px, 1e-14, 1e-14);
      for (int g = 0; g < G::order; ++g)
        CFEBI_CHECK_CLOSE(p(G::elements[g].apply(x)),
                          static_cast<double>(symmetry::character<G>(chi, g)) * px, 1e-14, 1e-14);
      for (int other = 0; other < G::order; ++other)
        if (other != chi)
          CHECK(std::abs(symmetry::project<G>(other, p, x)) <= 1e-14 * std::abs(f(x)));
    }
    CFEBI_CHECK_CLOSE(sum, f(x), 1e-14, 1e-14);
  }
}

TEMPLATE_TEST_CASE(
    "Incident-wave normal derivatives split into irreps of their type that sum back to the data",
    "[symmetry][property]", symmetry::Trivial, symmetry::ReflectionX, symmetry::ReflectionY,
    symmetry::TwoPlanes)
{
  using G = TestType;
  using C = std::complex<double>;
  // ∇φ0 of a deep-water incident wave e^{kz} e^{ik(x cos β + y sin β)} at a heading with no
  // symmetry
  const double k = 1.3, beta = 0.4;
  auto gradient = [&](const Point3& x) {
    const C phase = std::exp(C(k * x[2], k * (x[0] * std::cos(beta) + x[1] * std::sin(beta))));
    return std::array<C, 3>{C(0, k * std::cos(beta)) * phase, C(0, k * std::sin(beta)) * phase,
                            k * phase};
  };
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    const Point3 x{u(rng), u(rng), -std::abs(u(rng))};
    const Point3 n = random_unit(rng);
    const auto d = gradient(x);
    const C data = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
    C sum{};
    for (int chi = 0; chi < G::order; ++chi) {
      const C part = symmetry::project_normal_derivative<G>(chi, gradient, x, n);
      sum += part;
      for (int g = 0; g < G::order; ++g)
        CFEBI_CHECK_CLOSE(symmetry::project_normal_derivative<G>(
                              chi, gradient, G::elements[g].apply(x), G::elements[g].apply(n)),
                          static_cast<double>(symmetry::character<G>(chi, g)) * part, 1e-14, 1e-14);
    }
    CFEBI_CHECK_CLOSE(sum, data, 1e-14, 1e-14);
  }
}

TEMPLATE_TEST_CASE(
    "Rigid modes: the generalised normal of a reflected point with its reflected normal is the "
    "original times the mode's character",
    "[symmetry][property]", symmetry::Trivial, symmetry::ReflectionX, symmetry::ReflectionY,
    symmetry::TwoPlanes)
{
  using G = TestType;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2, 2);
  const Point3 x_ref{0.0, 0.0, u(rng)};  // on the mirrors (any height)
  for (int trial = 0; trial < 10; ++trial) {
    const Point3 x{u(rng), u(rng), u(rng)};
    const Point3 n = random_unit(rng);
    const auto N = generalised_normal(x, n, x_ref);
    for (int g = 0; g < G::order; ++g) {
      const Operation op = G::elements[g];
      const auto Ng = generalised_normal(op.apply(x), op.apply(n), x_ref);
      for (int j = 0; j < 6; ++j) {
        CHECK(Ng[j] == Approx(symmetry::rigid_mode_sign(op, j) * N[j]).margin(1e-14));
        CHECK(symmetry::character<G>(symmetry::rigid_mode_irrep<G>(j), g) ==
              symmetry::rigid_mode_sign(op, j));
      }
      // The rigid displacement field u(x) = t + θ × (x − x_ref) maps as a polar vector field:
      // the displacement g·ξ = (g t, det(g) g θ) gives g u at g x.
      std::array<double, 6> xi{};
      for (double& v : xi) v = u(rng);
      const auto gxi = symmetry::apply_rigid(op, xi);
      auto field = [&](const std::array<double, 6>& d, const Point3& y) {
        const Point3 r{y[0] - x_ref[0], y[1] - x_ref[1], y[2] - x_ref[2]};
        const Point3 w = cross({d[3], d[4], d[5]}, r);
        return Point3{d[0] + w[0], d[1] + w[1], d[2] + w[2]};
      };
      const Point3 lhs = field(gxi, op.apply(x)), rhs = op.apply(field(xi, x));
      for (int i = 0; i < 3; ++i) CHECK(lhs[i] == Approx(rhs[i]).margin(1e-13));
    }
  }
}

TEST_CASE(
    "Rigid modes of a doubly symmetric body: heave ee, surge and pitch oe, sway and roll eo, yaw "
    "oo",
    "[symmetry][property]")
{
  using symmetry::TwoPlanes;
  constexpr std::array<int, 6> expected{TwoPlanes::oe, TwoPlanes::eo, TwoPlanes::ee,
                                        TwoPlanes::eo, TwoPlanes::oe, TwoPlanes::oo};
  for (int j = 0; j < 6; ++j) CHECK(symmetry::rigid_mode_irrep<TwoPlanes>(j) == expected[j]);
  using symmetry::ReflectionX;
  constexpr std::array<int, 6> in_x{ReflectionX::odd,  ReflectionX::even, ReflectionX::even,
                                    ReflectionX::even, ReflectionX::odd,  ReflectionX::odd};
  for (int j = 0; j < 6; ++j) CHECK(symmetry::rigid_mode_irrep<ReflectionX>(j) == in_x[j]);
  using symmetry::ReflectionY;
  constexpr std::array<int, 6> in_y{ReflectionY::even, ReflectionY::odd,  ReflectionY::even,
                                    ReflectionY::odd,  ReflectionY::even, ReflectionY::odd};
  for (int j = 0; j < 6; ++j) CHECK(symmetry::rigid_mode_irrep<ReflectionY>(j) == in_y[j]);
  for (int j = 0; j < 6; ++j) CHECK(symmetry::rigid_mode_irrep<symmetry::Trivial>(j) == 0);
}

TEST_CASE("Conditions on the mirror planes: even character natural, odd character phi = 0",
          "[symmetry][property]")
{
  using mesh::BoundaryKind;
  using symmetry::PlaneCondition;
  using symmetry::TwoPlanes;
  const auto natural = PlaneCondition::natural, dirichlet = PlaneCondition::dirichlet;
  CHECK(symmetry::plane_condition<TwoPlanes>(TwoPlanes::ee, BoundaryKind::symmetry_x) == natural);
  CHECK(symmetry::plane_condition<TwoPlanes>(TwoPlanes::ee, BoundaryKind::symmetry_y) == natural);
  CHECK(symmetry::plane_condition<TwoPlanes>(TwoPlanes::oe, BoundaryKind::symmetry_x) == dirichlet);
  CHECK(symmetry::plane_condition<TwoPlanes>(TwoPlanes::oe, BoundaryKind::symmetry_y) == natural);
  CHECK(symmetry::plane_condition<TwoPlanes>(TwoPlanes::eo, BoundaryKind::symmetry_x) == natural);
  CHECK(symmetry::plane_condition<TwoPlanes>(TwoPlanes::eo, BoundaryKind::symmetry_y) == dirichlet);
  CHECK(symmetry::plane_condition<TwoPlanes>(TwoPlanes::oo, BoundaryKind::symmetry_x) == dirichlet);
  CHECK(symmetry::plane_condition<TwoPlanes>(TwoPlanes::oo, BoundaryKind::symmetry_y) == dirichlet);
  CHECK(symmetry::plane_condition<symmetry::ReflectionX>(symmetry::ReflectionX::even, 0) ==
        natural);
  CHECK(symmetry::plane_condition<symmetry::ReflectionX>(symmetry::ReflectionX::odd, 0) ==
        dirichlet);
  CHECK(symmetry::plane_condition<symmetry::ReflectionY>(symmetry::ReflectionY::odd,
                                                         BoundaryKind::symmetry_y) == dirichlet);
  CHECK(symmetry::has_mirror<TwoPlanes>(0));
  CHECK(symmetry::has_mirror<TwoPlanes>(1));
  CHECK(symmetry::has_mirror<symmetry::ReflectionX>(0));
  CHECK_FALSE(symmetry::has_mirror<symmetry::ReflectionX>(1));
  CHECK_FALSE(symmetry::has_mirror<symmetry::Trivial>(0));
}

TEST_CASE("Dirichlet nodes of a quarter mesh: the nodes of the odd planes, nothing for ee",
          "[symmetry][property]")
{
  using symmetry::TwoPlanes;
  mesh::ShapeOptions o;
  o.domain = mesh::Domain::quarter;
  const auto m = mesh::barge<element::Hex20>(1.0, 0.6, 0.2, o).mesh;
  CHECK(symmetry::dirichlet_nodes<TwoPlanes>(m, TwoPlanes::ee).empty());
  const auto oe = symmetry::dirichlet_nodes<TwoPlanes>(m, TwoPlanes::oe);
  const auto eo = symmetry::dirichlet_nodes<TwoPlanes>(m, TwoPlanes::eo);
  const auto oo = symmetry::dirichlet_nodes<TwoPlanes>(m, TwoPlanes::oo);
  REQUIRE(!oe.empty());
  REQUIRE(!eo.empty());
  int on_x = 0, on_y = 0, on_axis = 0;
  for (int n = 0; n < m.n_nodes(); ++n) {
    on_x += m.nodes[n][0] == 0.0;
    on_y += m.nodes[n][1] == 0.0;
    on_axis += m.nodes[n][0] == 0.0 && m.nodes[n][1] == 0.0;
  }
  for (int n : oe) CHECK(m.nodes[n][0] == 0.0);
  for (int n : eo) CHECK(m.nodes[n][1] == 0.0);
  CHECK(static_cast<int>(oe.size()) == on_x);
  CHECK(static_cast<int>(eo.size()) == on_y);
  CHECK(static_cast<int>(oo.size()) == on_x + on_y - on_axis);
}

namespace {

// Bodies made as the orbit of random seed points of body 0 (with their normals): the point g s
// belongs to body π_g(0), with normal g n_s. u(b, j, point) is the normal velocity of rigid mode
// j of body b there (0 on the other bodies). Checks P_χ u_{0,j} = Σ_b c_b u_{b,j} at every point.
template <class G>
void check_twin_combinations(const std::vector<Point3>& reference_points, const Point3& seed_offset)
{
  const auto perm = symmetry::body_permutation<G>(reference_points);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  struct SurfacePoint {
    Point3 x, n;
    int body;
  };
  std::vector<SurfacePoint> points;
  for (int s = 0; s < 6; ++s) {
    const Point3 x{seed_offset[0] + u(rng), seed_offset[1] + u(rng), -0.5 + u(rng)};
    const Point3 n = random_unit(rng);
    for (int g = 0; g < G::order; ++g)
      points.push_back({G::elements[g].apply(x), G::elements[g].apply(n), perm.image[g][0]});
  }
  // Normal velocity of mode (b, j) at a point (looked up among the stored points; every g x of a
  // stored point is stored).
  auto velocity = [&](int b, int j, const Point3& y) {
    for (const auto& p : points)
      if (std::abs(p.x[0] - y[0]) + std::abs(p.x[1] - y[1]) + std::abs(p.x[2] - y[2]) < 1e-13)
        return p.body == b ? generalised_normal(p.x, p.n, reference_points[b])[j] : 0.0;
    FAIL("point not found");
    return 0.0;
  };
  for (int chi = 0; chi < G::order; ++chi)
    for (int j = 0; j < 6; ++j) {
      const auto c = symmetry::twin_combination(perm, chi, 0, j);
      for (const auto& p : points) {
        const double projected = symmetry::project<G>(
            chi, [&](const Point3& y) { return velocity(0, j, y); }, p.x);
        double combined = 0;
        for (int b = 0; b < perm.n_bodies(); ++b) combined += c[b] * velocity(b, j, p.x);
        INFO("irrep " << G::irrep_names[chi] << ", mode " << j << ", point (" << p.x[0] << ", "
                      << p.x[1] << ", " << p.x[2] << ")");
        CHECK(combined == Approx(projected).margin(1e-14));
      }
    }
}

}  // namespace

TEST_CASE(
    "Mirror twins: the combinations b0 +- b1 are the projections of the modes, pseudo-vectors "
    "included",
    "[symmetry][property]")
{
  using symmetry::ReflectionX;
  // A catamaran: hulls at x = ∓1 mapped onto each other by σ_x.
  const std::vector<Point3> hulls{{-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}};
  const auto perm = symmetry::body_permutation<ReflectionX>(hulls);
  CHECK(perm.image[1] == std::vector<int>{1, 0});
  // even irrep: surge, pitch, yaw as ½(b0 − b1); sway, heave, roll as ½(b0 + b1)
  const std::array<double, 6> even_sign{-1, 1, 1, 1, -1, -1};
  for (int j = 0; j < 6; ++j) {
    const auto even = symmetry::twin_combination(perm, ReflectionX::even, 0, j);
    const auto odd = symmetry::twin_combination(perm, ReflectionX::odd, 0, j);
    CHECK(even == std::vector<double>{0.5, 0.5 * even_sign[j]});
    CHECK(odd == std::vector<double>{0.5, -0.5 * even_sign[j]});
  }
  check_twin_combinations<ReflectionX>(hulls, {-1.0, 0.0, 0.0});
  // The same catamaran, each hull symmetric about y = 0 (TwoPlanes: σ_y fixes each hull).
  check_twin_combinations<symmetry::TwoPlanes>(hulls, {-1.0, 0.0, 0.0});
  const auto perm2 = symmetry::body_permutation<symmetry::TwoPlanes>(hulls);
  const auto sway_ee = symmetry::twin_combination(perm2, symmetry::TwoPlanes::ee, 0, 1);
  CHECK(sway_ee == std::vector<double>{0.0, 0.0});  // sway is odd in y: no part in ee
  // Four bodies, one per quadrant, all exchanged by TwoPlanes; one symmetric body alone.
  check_twin_combinations<symmetry::TwoPlanes>(
      {{1.0, 2.0, 0.0}, {-1.0, 2.0, 0.0}, {1.0, -2.0, 0.0}, {-1.0, -2.0, 0.0}}, {1.0, 2.0, 0.0});
  check_twin_combinations<symmetry::TwoPlanes>({{0.0, 0.0, 0.0}}, {0.0, 0.0, 0.0});
  check_twin_combinations<symmetry::ReflectionY>({{0.5, 0.0, 0.0}}, {0.5, 0.0, 0.0});
}

TEST_CASE("Symmetry errors name the irrep, the plane or the body", "[symmetry][errors]")
{
  using symmetry::ReflectionX;
  CHECK_THROWS_WITH(symmetry::plane_condition<ReflectionX>(0, 1), Catch::Contains("not a mirror"));
  CHECK_THROWS_WITH(symmetry::plane_condition<ReflectionX>(2, 0), Catch::Contains("irrep 2"));
  CHECK_THROWS_WITH(symmetry::plane_condition<ReflectionX>(0, mesh::BoundaryKind::body),
                    Catch::Contains("body"));
  CHECK_THROWS_WITH(symmetry::body_permutation<ReflectionX>({{-1.0, 0.0, 0.0}, {1.2, 0.0, 0.0}}),
                    Catch::Contains("reference point of body 0"));
  symmetry::BodyPermutation<ReflectionX> bad;
  bad.image = {std::vector<int>{0, 1}, std::vector<int>{0, 0}};
  CHECK_THROWS_WITH(symmetry::check(bad), Catch::Contains("two bodies onto body 0"));
  const auto perm = symmetry::body_permutation<ReflectionX>({{0.0, 0.0, 0.0}});
  CHECK_THROWS_WITH(symmetry::twin_combination(perm, 0, 0, 6), Catch::Contains("rigid mode 6"));
}
