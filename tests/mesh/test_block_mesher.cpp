// Block mesher: curves, surfaces, the transfinite map, grading, node sharing across blocks.
#include <cfebi/element/hex20.hpp>
#include <cfebi/element/hex27.hpp>
#include <cfebi/element/hex8.hpp>
#include <cfebi/core/constants.hpp>
#include <cfebi/mesh/block_mesher.hpp>
#include <cfebi/mesh/quality.hpp>

#include <support/tolerance.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace cfebi::mesh;
using cfebi::element::Hex20;
using cfebi::element::Hex27;
using cfebi::element::Hex8;

namespace {

/// The cube-sphere block over the face z = −1 of the cube [−1, 1]³, between the sphere of radius
/// 1/2 (centre 0) and the cube, its four sphere edges great-circle arcs; oriented.
Block cube_sphere_block()
{
  Block b;
  const Surface sphere = Surface::sphere({0, 0, 0}, 0.5);
  for (int v = 0; v < 8; ++v) {
    const auto bits = Block::bits(v);
    const Point3 cube{bits[1] ? 1.0 : -1.0, bits[2] ? 1.0 : -1.0, -1.0};
    b.vertices[static_cast<std::size_t>(v)] = bits[0] ? cube : sphere.project(cube);
  }
  b.set_arc(detail::corner(0, 0, 0), detail::corner(0, 1, 0), {0, 0, 0});
  b.set_arc(detail::corner(0, 0, 1), detail::corner(0, 1, 1), {0, 0, 0});
  b.set_arc(detail::corner(0, 0, 0), detail::corner(0, 0, 1), {0, 0, 0});
  b.set_arc(detail::corner(0, 1, 0), detail::corner(0, 1, 1), {0, 0, 0});
  b.faces[0] = sphere;
  return b.oriented();
}

// round-off of a handful of operations on O(1) coordinates
constexpr double eps = 1e-14;

Block unit_block(double x0 = 0)
{
  Block b;
  for (int v = 0; v < 8; ++v) {
    const auto bits = Block::bits(v);
    b.vertices[static_cast<std::size_t>(v)] = {x0 + bits[0], 1.0 * bits[1], 1.0 * bits[2]};
  }
  return b;
}

/// A quarter of an annulus 1 ≤ r ≤ 2, 0 ≤ θ ≤ π/2, 0 ≤ z ≤ 1, u radial, v circumferential.
Block annulus_block()
{
  Block b;
  for (int v = 0; v < 8; ++v) {
    const auto bits = Block::bits(v);
    const double r = 1.0 + bits[0];  // θ = 0 for v = −1, π/2 for v = +1
    b.vertices[static_cast<std::size_t>(v)] = {bits[1] ? 0.0 : r, bits[1] ? r : 0.0, 1.0 * bits[2]};
  }
  for (int iu = 0; iu < 2; ++iu)
    for (int iw = 0; iw < 2; ++iw)
      b.set_arc(detail::corner(iu, 0, iw), detail::corner(iu, 1, iw), {0.0, 0.0, 1.0 * iw});
  return b;
}
}  // namespace

TEST_CASE("an arc is parametrised uniformly in angle and stays on its circle", "[mesh][property]")
{
  const Curve c = Curve::arc({2, 0, 1}, {0, 2, 1}, {0, 0, 1});
  for (double s : {-1.0, -0.5, 0.0, 0.3, 1.0}) {
    const Point3 p = c.at(s);
    CFEBI_CHECK_CLOSE(std::hypot(p[0], p[1]), 2.0, eps, 0.0);
    CHECK(p[2] == 1.0);
    CFEBI_CHECK_CLOSE(std::atan2(p[1], p[0]), 0.25 * cfebi::pi * (1 + s), eps, eps);
  }
  const Curve r = c.reversed();
  for (double s : {-0.7, 0.2})
    for (int i = 0; i < 3; ++i) CFEBI_CHECK_CLOSE(r.at(s)[i], c.at(-s)[i], eps, eps);
  CHECK_THROWS_AS(Curve::arc({1, 0, 0}, {0, 2, 0}, {0, 0, 0}), cfebi::invalid_argument);
  CHECK_THROWS_AS(Curve::arc({1, 0, 0}, {-1, 0, 0}, {0, 0, 0}), cfebi::invalid_argument);
}

TEST_CASE("surfaces project onto themselves", "[mesh][property]")
{
  const Surface cyl = Surface::cylinder({1, 1, 0}, {0, 0, 2}, 0.5);
  const Point3 p = cyl.project({3, 1, 7});
  CFEBI_CHECK_CLOSE(p[0], 1.5, eps, 0);
  CFEBI_CHECK_CLOSE(p[2], 7.0, eps, 0);
  const Surface sph = Surface::sphere({0, 0, 0}, 2.0);
  const Point3 q = sph.project({1, 1, 1});
  CFEBI_CHECK_CLOSE(detail::norm(q), 2.0, eps, 0);
  const Surface pl = Surface::plane({0, 0, -1}, {0, 0, 3});
  CHECK(pl.project({0.3, 0.4, 5})[2] == -1.0);
  CHECK_THROWS_AS(Surface::sphere({0, 0, 0}, -1), cfebi::invalid_argument);
}

TEST_CASE("the transfinite map of a straight block is trilinear", "[mesh][property]")
{
  Block b = unit_block();
  b.vertices[6] = {1.5, 1.2, 1.1};  // a general hexahedron, three faces non-planar
  for (double u : {-1.0, -0.3, 0.5})
    for (double v : {-0.8, 0.0, 1.0})
      for (double w : {-1.0, 0.25}) {
        Point3 tri{0, 0, 0};
        for (int k = 0; k < 8; ++k) {
          const auto bits = Block::bits(k);
          const double phi = 0.125 * (bits[0] ? 1 + u : 1 - u) * (bits[1] ? 1 + v : 1 - v) * (bits[2] ? 1 + w : 1 - w);
          for (int i = 0; i < 3; ++i) tri[i] += phi * b.vertices[static_cast<std::size_t>(k)][i];
        }
        const Point3 x = b.map(u, v, w);
        for (int i = 0; i < 3; ++i) CFEBI_CHECK_CLOSE(x[i], tri[i], eps, eps);
      }
}

TEST_CASE("the transfinite map reproduces curved edges and a cylindrical face", "[mesh][property]")
{
  const Block b = annulus_block();
  for (double v : {-1.0, -0.6, 0.1, 0.9})
    for (double w : {-1.0, 0.4, 1.0}) {
      const Point3 inner = b.map(-1, v, w), outer = b.map(1, v, w), mid = b.map(0, v, w);
      CFEBI_CHECK_CLOSE(std::hypot(inner[0], inner[1]), 1.0, eps, 0);
      CFEBI_CHECK_CLOSE(std::hypot(outer[0], outer[1]), 2.0, eps, 0);
      CFEBI_CHECK_CLOSE(std::hypot(mid[0], mid[1]), 1.5, eps, 0);  // annulus: exact in r too
      CFEBI_CHECK_CLOSE(std::atan2(mid[1], mid[0]), 0.25 * cfebi::pi * (1 + v), eps, eps);
      CFEBI_CHECK_CLOSE(mid[2], 0.5 * (1 + w), eps, eps);
    }
  CHECK(b.jacobian_sign_estimate() > 0);
}

TEST_CASE("a face projected onto a sphere lies on the sphere", "[mesh][property]")
{
  Block b = cube_sphere_block();
  CHECK(b.jacobian_sign_estimate() > 0);
  // after orientation the sphere face is face 0 or 1
  const int side = b.faces[0].kind == Surface::Kind::sphere ? -1 : 1;
  for (double v : {-1.0, -0.2, 0.7})
    for (double w : {-0.9, 0.0, 1.0}) CFEBI_CHECK_CLOSE(detail::norm(b.map(side, v, w)), 0.5, eps, 0);
  b.n_cells = {2, 3, 3};
  const auto m = mesh_blocks<Hex27>({b}, 1e-10);
  check_jacobians(m);
  for (const auto& x : m.nodes) CHECK(detail::norm(x) >= 0.5 - eps);
}

TEST_CASE("the mean-preserving fit keeps the Quad8 faces' mean radius on the sphere", "[mesh][property]")
{
  // the cube-sphere block, 3 × 3 faces on the sphere
  Block b = cube_sphere_block();
  b.n_cells = {2, 3, 3};
  const int f = b.faces[0].kind == Surface::Kind::sphere ? 0 : 1;
  auto on_sphere = [](const std::vector<Point3>& x) {
    const bool all = std::all_of(x.begin(), x.end(), [](const Point3& p) { return std::abs(detail::norm(p) - 0.5) < 1e-12; });
    return BoundaryTag{all ? BoundaryKind::body : BoundaryKind::other, 0, BoxFace::none};
  };
  // the sum over the sphere's faces of the reference-face mean of |x(ξ, η)| − 1/2, by 8 × 8
  // Gauss–Legendre points: the fit restores the sum of the faces' means exactly to leading
  // order (each face's own mean only where c_f varies slowly; here the cells span 30°)
  auto mean_radius_error = [&](const auto& m) {
    using E = typename std::decay_t<decltype(m)>::Element;
    double total = 0;
    for (const auto& face : m.faces_of(BoundaryKind::body)) {
      REQUIRE(face.local_face == f);
      const auto x = m.element_nodes(face.element);
      const double g[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
      const double w[4] = {0.3626837833783620, 0.3137066478872805, 0.2223810344533745, 0.1012285362903763};
      double sum = 0;
      for (int a = 0; a < 8; ++a)
        for (int c = 0; c < 8; ++c) {
          const double s = (a < 4 ? -1 : 1) * g[a % 4], t = (c < 4 ? -1 : 1) * g[c % 4];
          const auto n = E::shape({f == 0 ? -1.0 : 1.0, s, t});
          Point3 p{0, 0, 0};
          for (int k = 0; k < E::n_nodes; ++k) p = detail::add(p, detail::scale(n[static_cast<std::size_t>(k)], x[static_cast<std::size_t>(k)]));
          sum += w[a % 4] * w[c % 4] * (detail::norm(p) - 0.5);
        }
      total += sum / 4.0;
    }
    return total;
  };
  auto m20 = mesh_blocks<Hex20>({b}, 1e-10);
  tag_boundary(m20, on_sphere);
  REQUIRE(m20.faces_of(BoundaryKind::body).size() == 9u);
  const double interpolating = mean_radius_error(m20);
  const double largest = fit_mean_preserving(m20, {b});
  const double fitted = mean_radius_error(m20);
  auto m27 = mesh_blocks<Hex27>({b}, 1e-10);
  tag_boundary(m27, on_sphere);
  CHECK(fit_mean_preserving(m27, {b}) == 0.0);  // Hex27 faces interpolate: nothing moves
  const double quad9 = mean_radius_error(m27);
  INFO("sum of the faces' mean |x| - R: Quad8 " << interpolating << ", fitted " << fitted << ", Quad9 " << quad9
                                                       << "; largest shift " << largest);
  CHECK(std::abs(interpolating) > 5 * std::abs(quad9));  // Quad8 misses the x²y² term
  CHECK(largest > 0);
  CHECK(std::abs(fitted - quad9) < 0.05 * std::abs(interpolating - quad9));  // the mean is Quad9's: measured 0.012
  check_jacobians(m20);
  // corners stay on the sphere
  for (const auto& face : m20.faces_of(BoundaryKind::body)) {
    const auto ids = m20.face_nodes(face);
    for (std::size_t a = 0; a < 4; ++a) CFEBI_CHECK_CLOSE(detail::norm(m20.nodes[static_cast<std::size_t>(ids[a])]), 0.5, eps, 0);
  }
}

TEST_CASE("the mean-preserving fit leaves a swept cylindrical face alone", "[mesh][property]")
{
  Block b = annulus_block();
  b.faces[0] = Surface::cylinder({0, 0, 0}, {0, 0, 1}, 1.0);  // the inner face r = 1
  b.n_cells = {2, 3, 2};
  auto m = mesh_blocks<Hex20>({b}, 1e-10);
  tag_boundary(m, [](const std::vector<Point3>& x) {
    const bool all = std::all_of(x.begin(), x.end(), [](const Point3& p) { return std::abs(std::hypot(p[0], p[1]) - 1) < 1e-12; });
    return BoundaryTag{all ? BoundaryKind::body : BoundaryKind::other, 0, BoxFace::none};
  });
  REQUIRE(m.faces_of(BoundaryKind::body).size() == 6u);
  const auto before = m.nodes;
  CHECK(fit_mean_preserving(m, {b}) <= eps);  // arcs swept along z: c_f = 0 to round-off
  for (std::size_t i = 0; i < m.nodes.size(); ++i) CHECK(detail::distance(m.nodes[i], before[i]) <= eps);
}

TEST_CASE("geometric grading gives the requested ratio of last to first cell", "[mesh][property]")
{
  const auto t = detail::cell_boundaries(5, 3.0);
  REQUIRE(t.size() == 6);
  CHECK(t.front() == -1.0);
  CHECK(t.back() == 1.0);
  CFEBI_CHECK_CLOSE((t[5] - t[4]) / (t[1] - t[0]), 3.0, 1e-13, 0);
  for (std::size_t i = 1; i + 1 < t.size(); ++i)
    CFEBI_CHECK_CLOSE((t[i + 1] - t[i]) / (t[i] - t[i - 1]), std::pow(3.0, 0.25), 1e-13, 0);
  const auto p = detail::lattice_parameters(2, 1.0);
  CHECK(p == std::vector<double>{-1.0, -0.5, 0.0, 0.5, 1.0});
  CHECK_THROWS_AS(detail::cell_boundaries(0, 1.0), cfebi::invalid_argument);
  CHECK_THROWS_AS(detail::cell_boundaries(3, -1.0), cfebi::invalid_argument);
}

TEST_CASE("blocks sharing a face share their nodes", "[mesh][property]")
{
  Block a = unit_block(0), b = unit_block(1);
  a.n_cells = b.n_cells = {2, 3, 2};
  const auto m27 = mesh_blocks<Hex27>({a, b}, 1e-10);
  // a lattice of (2·4 + 1) × (2·3 + 1) × (2·2 + 1) points, all used by Hex27
  CHECK(m27.n_nodes() == 9 * 7 * 5);
  CHECK(m27.n_elements() == 24);
  // Hex20 uses the lattice points with at most one odd index
  const auto m20 = mesh_blocks<Hex20>({a, b}, 1e-10);
  int expected = 0;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 7; ++j)
      for (int k = 0; k < 5; ++k) expected += (i % 2) + (j % 2) + (k % 2) <= 1;
  CHECK(m20.n_nodes() == expected);
  const auto m8 = mesh_blocks<Hex8>({a, b}, 1e-10);
  CHECK(m8.n_nodes() == 5 * 4 * 3);
  // exposed faces: the outer surface of a 4 × 3 × 2 brick of elements
  CHECK(exposed_faces(m27).size() == 2u * (4 * 3 + 3 * 2 + 4 * 2));
  check_jacobians(m27);
  check_jacobians(m20);
}

TEST_CASE("blocks that share a face with different cell counts are refused", "[mesh][errors]")
{
  Block a = unit_block(0), b = unit_block(1);
  a.n_cells = {2, 2, 2};
  b.n_cells = {2, 3, 2};  // 3 cells along y on the shared face x = 1: hanging nodes
  CHECK_THROWS_WITH(mesh_blocks<Hex20>({a, b}, 1e-10), Catch::Contains("blocks 0 and 1 share a face but not its nodes"));
  b.n_cells = {5, 2, 2};  // the count across the face does not matter
  CHECK_NOTHROW(mesh_blocks<Hex20>({a, b}, 1e-10));
  b.n_cells = {2, 2, 2};
  b.grading = {1.0, 2.0, 1.0};  // grading along the face does
  CHECK_THROWS_WITH(mesh_blocks<Hex27>({a, b}, 1e-10), Catch::Contains("share a face but not its nodes"));
}

TEST_CASE("a left-handed block is refused and oriented() repairs it", "[mesh][errors]")
{
  Block b = unit_block();
  std::swap(b.vertices[0], b.vertices[1]);
  std::swap(b.vertices[3], b.vertices[2]);
  std::swap(b.vertices[4], b.vertices[5]);
  std::swap(b.vertices[7], b.vertices[6]);
  CHECK(b.jacobian_sign_estimate() < 0);
  CHECK_THROWS_WITH(mesh_blocks<Hex20>({b}, 1e-10), Catch::Contains("block 0 is left-handed"));
  const Block o = b.oriented();
  CHECK(o.jacobian_sign_estimate() > 0);
  const auto m = mesh_blocks<Hex20>({o}, 1e-10);
  check_jacobians(m);
  // the flipped block covers the same points
  const Point3 x = b.map(0.3, -0.2, 0.1), y = o.map(-0.3, -0.2, 0.1);
  for (int i = 0; i < 3; ++i) CFEBI_CHECK_CLOSE(x[i], y[i], eps, eps);
}

TEST_CASE("set_edge refuses vertices that are not joined by an edge", "[mesh][errors]")
{
  Block b = unit_block();
  CHECK_THROWS_WITH(b.set_edge(0, 6, Curve::line({0, 0, 0}, {1, 1, 1})), Catch::Contains("not joined by a block edge"));
  CHECK_THROWS_AS(b.set_edge(0, 9, Curve::line({0, 0, 0}, {1, 1, 1})), cfebi::invalid_argument);
}

TEST_CASE("tag_boundary tags every exposed face with the classifier", "[mesh][property]")
{
  Block a = unit_block(0);
  for (auto& v : a.vertices) v[2] -= 1.0;  // the box [0, 1]² × [−1, 0]
  a.n_cells = {2, 2, 2};
  auto m = mesh_blocks<Hex20>({a}, 1e-10);
  BoxClassifier c;
  c.box = {0, 1, 0, 1, -1, false};
  c.box_id = 3;
  tag_boundary(m, c);
  CHECK(m.boundary_faces.size() == 24u);
  CHECK(m.faces_of(BoundaryKind::free_surface).size() == 4u);
  CHECK(m.faces_of(BoundaryKind::box_face).size() == 20u);
  CHECK(m.faces_of(BoundaryKind::body).empty());
  for (const auto& f : m.boundary_faces) CHECK(f.tag.body == 3);
  check_conforming(m);
  check_box_faces(m);
}
