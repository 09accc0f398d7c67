// Canonical body-in-box generators: validity, tags, symmetry domains, placement, errors.
#include <cfebi/element/hex20.hpp>
#include <cfebi/element/hex27.hpp>
#include <cfebi/mesh/quality.hpp>
#include <cfebi/mesh/shapes.hpp>

#include <support/tolerance.hpp>

#include <cmath>
#include <set>
#include <string>

using namespace cfebi::mesh;
using cfebi::element::Hex20;
using cfebi::element::Hex27;

namespace {
// nodes are computed by a few dozen operations on O(1) coordinates
constexpr double on_surface = 1e-13;

const char* name(Domain d)
{
  switch (d) {
    case Domain::full: return "full";
    case Domain::half_x: return "half_x";
    case Domain::half_y: return "half_y";
    case Domain::quarter: return "quarter";
  }
  return "?";
}

template <class E>
BodyMesh<E> make(const std::string& shape, const ShapeOptions& o)
{
  if (shape == "truncated_cylinder") return truncated_cylinder<E>(1.0, 0.6, o);
  if (shape == "bottom_mounted_cylinder") {
    ShapeOptions p = o;
    p.water_depth = 2.0;
    return bottom_mounted_cylinder<E>(1.0, p);
  }
  if (shape == "hemisphere") return hemisphere<E>(1.0, o);
  if (shape == "barge") return barge<E>(3.0, 1.0, 0.4, o);
  return horizontal_cylinder<E>(1.0, 2.5, o);
}

/// Distance of a body node from the analytic surface (0 for the barge, checked by planes).
double surface_error(const std::string& shape, const Point3& x, const Point3& c)
{
  const double dx = x[0] - c[0], dy = x[1] - c[1];
  if (shape == "hemisphere") return std::abs(std::sqrt(dx * dx + dy * dy + x[2] * x[2]) - 1.0);
  if (shape == "horizontal_cylinder") {
    const double r = std::hypot(dx, x[2]);
    return std::abs(dy) >= 1.25 - 1e-12 ? 0.0 : std::abs(r - 1.0);  // ends are planes
  }
  if (shape == "barge") return 0.0;
  if (x[2] <= -0.6 + 1e-12) return 0.0;  // the bottom disc of the truncated cylinder
  return std::abs(std::hypot(dx, dy) - 1.0);
}
}  // namespace

TEMPLATE_TEST_CASE("every canonical mesh is valid in every domain", "[mesh][property]", Hex20, Hex27)
{
  const std::string shape =
      GENERATE(as<std::string>{}, "truncated_cylinder", "bottom_mounted_cylinder", "hemisphere", "barge", "horizontal_cylinder");
  const Domain domain = GENERATE(Domain::full, Domain::half_x, Domain::half_y, Domain::quarter);
  const int level = GENERATE(1, 2);
  INFO(shape << " " << name(domain) << " level " << level);
  ShapeOptions o;
  o.level = level;
  o.domain = domain;
  const auto b = make<TestType>(shape, o);
  CHECK_NOTHROW(check_mesh(b.mesh));
  CHECK(min_scaled_jacobian(b.mesh) > 0.3);

  const bool cut_x = domain == Domain::half_x || domain == Domain::quarter;
  const bool cut_y = domain == Domain::half_y || domain == Domain::quarter;
  CHECK(b.mesh.faces_of(BoundaryKind::symmetry_x).empty() == !cut_x);
  CHECK(b.mesh.faces_of(BoundaryKind::symmetry_y).empty() == !cut_y);
  CHECK_FALSE(b.mesh.faces_of(BoundaryKind::body).empty());
  CHECK_FALSE(b.mesh.faces_of(BoundaryKind::free_surface).empty());
  CHECK(b.mesh.faces_of(BoundaryKind::seabed).empty() == !b.box.on_seabed);
  std::set<BoxFace> sides;
  for (const auto& f : b.mesh.faces_of(BoundaryKind::box_face)) sides.insert(f.tag.box_face);
  std::set<BoxFace> expected{BoxFace::x_max, BoxFace::y_max};
  if (!cut_x) expected.insert(BoxFace::x_min);
  if (!cut_y) expected.insert(BoxFace::y_min);
  if (!b.box.on_seabed) expected.insert(BoxFace::bottom);
  CHECK(sides == expected);

  // corner nodes (the first 4 of a face) on the surface; the other nodes too, except the
  // mid-edge nodes of Hex20 faces on the sphere, which the mean-preserving fit moves off it
  double worst_corner = 0, worst_other = 0;
  for (const auto& f : b.mesh.faces_of(BoundaryKind::body)) {
    const auto ids = b.mesh.face_nodes(f);
    for (std::size_t a = 0; a < ids.size(); ++a) {
      const double err = surface_error(shape, b.mesh.nodes[static_cast<std::size_t>(ids[a])], b.reference_point);
      (a < 4 ? worst_corner : worst_other) = std::max(a < 4 ? worst_corner : worst_other, err);
    }
  }
  CHECK(worst_corner < on_surface);
  if (shape == "hemisphere" && TestType::n_nodes == 20) {
    // δ ≈ 0.013 R θ⁴, θ the cell angle (docs/validation.md: 0.0130–0.0131 at levels 1–4)
    const double theta = 0.5 * cfebi::pi / b.cells_per_quarter_arc;
    INFO("largest mid-edge offset " << worst_other << " = " << worst_other / std::pow(theta, 4) << " theta^4");
    CHECK(worst_other <= 0.015 * std::pow(theta, 4));
    CHECK(worst_other >= 0.010 * std::pow(theta, 4));
  } else {
    CHECK(worst_other < on_surface);
  }
}

TEST_CASE("the interpolating surface fit puts every Hex20 body node on the sphere", "[mesh][property]")
{
  ShapeOptions o;
  o.surface_fit = SurfaceFit::interpolate;
  o.domain = GENERATE(Domain::full, Domain::quarter);
  const auto b = hemisphere<Hex20>(1.0, o);
  double worst = 0;
  for (const auto& f : b.mesh.faces_of(BoundaryKind::body))
    for (int id : b.mesh.face_nodes(f))
      worst = std::max(worst, surface_error("hemisphere", b.mesh.nodes[static_cast<std::size_t>(id)], b.reference_point));
  CHECK(worst < on_surface);
  // the default fit moves only body mid-edge nodes that are off the waterline: every other node
  // is where the interpolating fit puts it
  o.surface_fit = SurfaceFit::mean_preserving;
  const auto m = hemisphere<Hex20>(1.0, o);
  REQUIRE(m.mesh.n_nodes() == b.mesh.n_nodes());
  std::set<int> movable;
  for (const auto& f : b.mesh.faces_of(BoundaryKind::body)) {
    const auto ids = b.mesh.face_nodes(f);
    for (std::size_t a = 4; a < ids.size(); ++a)
      if (std::abs(b.mesh.nodes[static_cast<std::size_t>(ids[a])][2]) > 1e-14) movable.insert(ids[a]);
  }
  int moved = 0, moved_wrongly = 0;
  for (int i = 0; i < b.mesh.n_nodes(); ++i) {
    const double d = detail::distance(b.mesh.nodes[static_cast<std::size_t>(i)], m.mesh.nodes[static_cast<std::size_t>(i)]);
    moved += d > 0;
    moved_wrongly += d > 0 && !movable.count(i);
  }
  CHECK(moved_wrongly == 0);
  CHECK(moved == static_cast<int>(movable.size()));
  CHECK(m.mesh.elements == b.mesh.elements);
}

TEST_CASE("half and quarter meshes are the full mesh cut by the symmetry planes", "[mesh][property]")
{
  const std::string shape = GENERATE(as<std::string>{}, "truncated_cylinder", "hemisphere", "barge", "horizontal_cylinder");
  INFO(shape);
  ShapeOptions o;
  const auto full = make<Hex20>(shape, o);
  o.domain = Domain::half_x;
  const auto hx = make<Hex20>(shape, o);
  o.domain = Domain::quarter;
  const auto q = make<Hex20>(shape, o);
  CHECK(hx.mesh.n_elements() * 2 == full.mesh.n_elements());
  CHECK(q.mesh.n_elements() * 4 == full.mesh.n_elements());
  CHECK(full.mesh.faces_of(BoundaryKind::body).size() == 4 * q.mesh.faces_of(BoundaryKind::body).size());
}

TEST_CASE("the level sets the cells per quarter arc", "[mesh][property]")
{
  for (int level = 1; level <= 3; ++level) {
    ShapeOptions o;
    o.level = level;
    CHECK(truncated_cylinder<Hex20>(1.0, 0.5, o).cells_per_quarter_arc == 4 * level + 2);
    CHECK(horizontal_cylinder<Hex20>(1.0, 2.0, o).cells_per_quarter_arc == 4 * level + 2);
    CHECK(hemisphere<Hex20>(1.0, o).cells_per_quarter_arc == 4 * level + 2);
    // body faces on the waterline of a quarter cylinder: one per cell along the arc
    o.domain = Domain::quarter;
    const auto m = truncated_cylinder<Hex20>(1.0, 0.5, o).mesh;
    int waterline = 0;
    for (const auto& f : m.faces_of(BoundaryKind::body)) {
      int on_z0 = 0;
      for (int id : m.face_nodes(f)) on_z0 += std::abs(m.nodes[static_cast<std::size_t>(id)][2]) <= 1e-14;
      waterline += on_z0 == 3;
    }
    CHECK(waterline == 4 * level + 2);
  }
}

TEST_CASE("a box reaching the seabed has seabed faces, a lifted one a bottom face", "[mesh][property]")
{
  ShapeOptions o;
  o.water_depth = 1.5;
  o.box = {0, 0, 1.5};
  const auto s = truncated_cylinder<Hex20>(1.0, 0.5, o);
  CHECK(s.box.on_seabed);
  CHECK_FALSE(s.mesh.faces_of(BoundaryKind::seabed).empty());
  o.box = {0, 0, 1.0};
  const auto l = truncated_cylinder<Hex20>(1.0, 0.5, o);
  CHECK_FALSE(l.box.on_seabed);
  CHECK(l.mesh.faces_of(BoundaryKind::seabed).empty());
  CHECK(l.box.bottom == -1.0);
  // automatic box depth is clipped to the seabed
  o.box = {};
  o.water_depth = 0.8;
  CHECK(truncated_cylinder<Hex20>(1.0, 0.5, o).box.on_seabed);
}

TEST_CASE("placed and yawed bodies sit in their own boxes", "[mesh][property]")
{
  std::vector<BodyMesh<Hex20>> parts;
  ShapeOptions o;
  o.placement = {-4.0, 0.5, 0.3, 0};
  parts.push_back(truncated_cylinder<Hex20>(1.0, 0.5, o));
  o.placement = {2.0, -1.0, 0.4, 1};
  o.box = {3.0, 2.5, 1.0};
  parts.push_back(barge<Hex20>(3.0, 1.5, 0.5, o));
  o.placement = {0.0, 6.0, 0.0, 2};
  o.box = {};
  parts.push_back(hemisphere<Hex20>(1.0, o));
  o.placement = {-5.0, 7.0, 0.5 * cfebi::pi, 3};
  parts.push_back(horizontal_cylinder<Hex20>(0.8, 3.0, o));
  const auto m = combine(parts);
  CHECK_NOTHROW(check_mesh(m));
  CHECK(box_ids(m) == std::vector<int>{0, 1, 2, 3});
  // the yawed horizontal cylinder has its axis along x: its box is long in x
  const auto b3 = box_extents(m, 3);
  CHECK(b3.x_max - b3.x_min > b3.y_max - b3.y_min);
  // the yawed barge's corner (body frame (1.5, 0.75)) is a body node
  const double c = std::cos(0.4), s = std::sin(0.4);
  const Point3 corner{2.0 + c * 1.5 - s * 0.75, -1.0 + s * 1.5 + c * 0.75, 0.0};
  bool found = false;
  for (const auto& x : m.nodes) found = found || detail::distance(x, corner) < 1e-12;
  CHECK(found);
}

TEST_CASE("generators refuse bad input with a message", "[mesh][errors]")
{
  ShapeOptions o;
  CHECK_THROWS_WITH(truncated_cylinder<Hex20>(-1.0, 0.5, o), Catch::Contains("radius -1 must be positive"));
  o.water_depth = 0.4;
  CHECK_THROWS_WITH(truncated_cylinder<Hex20>(1.0, 0.5, o), Catch::Contains("draft 0.5 must be in (0, water depth 0.4)"));
  o = {};
  o.box = {0.9, 0, 0};
  CHECK_THROWS_WITH(truncated_cylinder<Hex20>(1.0, 0.5, o), Catch::Contains("must exceed the cylinder radius"));
  o = {};
  o.box = {0, 0, 0.4};
  CHECK_THROWS_WITH(barge<Hex20>(2.0, 1.0, 0.5, o), Catch::Contains("box depth 0.4 must exceed the draft 0.5"));
  o = {};
  o.domain = Domain::half_y;
  o.placement.yaw = 0.1;
  CHECK_THROWS_WITH(hemisphere<Hex20>(1.0, o), Catch::Contains("needs yaw 0"));
  o = {};
  o.domain = Domain::quarter;
  o.placement.x = 1.0;
  CHECK_THROWS_WITH(hemisphere<Hex20>(1.0, o), Catch::Contains("centred on x = 0"));
  o = {};
  o.placement.yaw = 0.3;
  CHECK_THROWS_WITH(horizontal_cylinder<Hex20>(1.0, 2.0, o), Catch::Contains("multiple of pi/2"));
  o = {};
  CHECK_THROWS_WITH(bottom_mounted_cylinder<Hex20>(1.0, o), Catch::Contains("finite water depth"));
  o.level = 0;
  CHECK_THROWS_WITH(barge<Hex20>(2.0, 1.0, 0.5, o), Catch::Contains("level 0 must be at least 1"));
  o = {};
  o.box = {1.05, 1.05, 0};
  o.placement.yaw = 0.7;  // corner (1, −0.5) turns to x = 1.087
  CHECK_THROWS_WITH(barge<Hex20>(2.0, 1.0, 0.5, o), Catch::Contains("is outside its box"));
}
