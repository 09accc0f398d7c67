// The semisubmersible hull (pontoon + columns) in its box: validity and tags in every domain,
// hydrostatics against the closed forms, symmetry domains, growth with the level, the catamaran
// (two hulls, each in its own box), the box + cylinder pair of van Oortmerssen, errors.
#include <cfebi/element/hex20.hpp>
#include <cfebi/element/hex27.hpp>
#include <cfebi/hydro/hydrostatics.hpp>
#include <cfebi/mesh/quality.hpp>
#include <cfebi/mesh/semisubmersible.hpp>
#include <cfebi/mesh/shapes.hpp>

#include <support/tolerance.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

using namespace cfebi::mesh;
using cfebi::element::Hex20;
using cfebi::element::Hex27;
using cfebi::hydro::hydrostatics;
using cfebi::test::relative_error;

namespace {
constexpr double rho = 1025.0, g = 9.81;

const char* name(Domain d)
{
  switch (d) {
    case Domain::full:
      return "full";
    case Domain::half_x:
      return "half_x";
    case Domain::half_y:
      return "half_y";
    case Domain::quarter:
      return "quarter";
  }
  return "?";
}

/// The documented test hull (docs/mesh.md): pontoon 1.0 × 0.2 × 0.1, draft 0.25, two columns
/// of radius (or half-width) 0.07 at ±0.35.
SemisubmersibleHull test_hull(ColumnShape shape = ColumnShape::circular)
{
  SemisubmersibleHull h;
  h.column_shape = shape;
  return h;
}

/// Closed forms of the file comment of semisubmersible.hpp, about the hull's centre.
struct Exact {
  double volume, area, p_b, z_b, first_p, ipp, iqq;
};
Exact exact(const SemisubmersibleHull& h)
{
  const double n = static_cast<double>(h.column_positions.size()), ac = h.column_area(),
               ic = h.column_second_moment();
  const double hc = h.draft - h.pontoon_height,
               vp = h.pontoon_length * h.pontoon_beam * h.pontoon_height;
  double sum = 0, sum2 = 0;
  for (double c : h.column_positions) {
    sum += c;
    sum2 += c * c;
  }
  const double v = vp + n * ac * hc;
  return {v,
          n * ac,
          ac * hc * sum / v,
          (vp * (0.5 * h.pontoon_height - h.draft) - 0.5 * n * ac * hc * hc) / v,
          ac * sum,
          ac * sum2 + n * ic,
          n * ic};
}

/// Zero on the hull's surface (hull coordinates): the union of the pontoon's and the columns'
/// regions {f ≤ 0}, each f the Chebyshev-type distance max(…) of a box or a cylinder.
double surface_function(const SemisubmersibleHull& h, const Point3& x)
{
  const double top = -(h.draft - h.pontoon_height);
  double f =
      std::max({std::abs(x[0]) - 0.5 * h.pontoon_length, std::abs(x[1]) - 0.5 * h.pontoon_beam,
                std::abs(x[2] - 0.5 * (top - h.draft)) - 0.5 * h.pontoon_height});
  for (double c : h.column_positions) {
    const double radial = h.column_shape == ColumnShape::circular
                              ? std::hypot(x[0] - c, x[1])
                              : std::max(std::abs(x[0] - c), std::abs(x[1]));
    f = std::min(f, std::max({radial - h.column_radius, top - x[2], x[2]}));
  }
  return f;
}

int waterplane_faces(const Mesh<Hex20>& m)
{
  // body faces with an edge on z = 0: one per cell along each column's waterline
  int n = 0;
  for (const auto& f : m.faces_of(BoundaryKind::body)) {
    int on_z0 = 0;
    for (int id : m.face_nodes(f))
      on_z0 += std::abs(m.nodes[static_cast<std::size_t>(id)][2]) <= 1e-14;
    n += on_z0 == 3;
  }
  return n;
}
}  // namespace

TEMPLATE_TEST_CASE("every semisubmersible hull mesh is valid and tagged in every domain",
                   "[mesh][property]", Hex20, Hex27)
{
  const ColumnShape shape = GENERATE(ColumnShape::circular, ColumnShape::square);
  const Domain domain = GENERATE(Domain::full, Domain::half_x, Domain::half_y, Domain::quarter);
  const int level = GENERATE(1, 2);
  if (TestType::n_nodes == 27 && level == 2 && domain == Domain::full)
    return;  // 0.2 M nodes: the others cover it
  INFO((shape == ColumnShape::circular ? "circular" : "square")
       << " " << name(domain) << " level " << level);
  const auto hull = test_hull(shape);
  ShapeOptions o;
  o.level = level;
  o.domain = domain;
  o.placement.body = 3;
  const auto b = semisubmersible_hull<TestType>(hull, o);
  CHECK_NOTHROW(check_mesh(b.mesh));
  CHECK_NOTHROW(check_jacobians(b.mesh));
  CHECK(min_scaled_jacobian(b.mesh) > 0.5);  // 0.707 measured: the column rings' 45° elements

  const bool cut_x = domain == Domain::half_x || domain == Domain::quarter;
  const bool cut_y = domain == Domain::half_y || domain == Domain::quarter;
  CHECK(b.mesh.faces_of(BoundaryKind::symmetry_x).empty() == !cut_x);
  CHECK(b.mesh.faces_of(BoundaryKind::symmetry_y).empty() == !cut_y);
  for (const auto& f : b.mesh.faces_of(BoundaryKind::symmetry_x))
    for (int id : b.mesh.face_nodes(f)) CHECK(b.mesh.nodes[static_cast<std::size_t>(id)][0] == 0.0);
  for (const auto& f : b.mesh.faces_of(BoundaryKind::symmetry_y))
    for (int id : b.mesh.face_nodes(f)) CHECK(b.mesh.nodes[static_cast<std::size_t>(id)][1] == 0.0);
  CHECK_FALSE(b.mesh.faces_of(BoundaryKind::free_surface).empty());
  CHECK(b.mesh.faces_of(BoundaryKind::seabed).empty());
  std::set<BoxFace> sides;
  for (const auto& f : b.mesh.faces_of(BoundaryKind::box_face)) {
    sides.insert(f.tag.box_face);
    CHECK(f.tag.body == 3);
  }
  std::set<BoxFace> expected{BoxFace::x_max, BoxFace::y_max, BoxFace::bottom};
  if (!cut_x) expected.insert(BoxFace::x_min);
  if (!cut_y) expected.insert(BoxFace::y_min);
  CHECK(sides == expected);
  for (const auto& f : b.mesh.faces_of(BoundaryKind::free_surface)) CHECK(f.tag.body == 3);

  // every node of every body face on the hull's surface (planes, and circles through the
  // mid-angle nodes); and the body faces cover the pontoon's bottom, sides, ends and top and the
  // column walls (the body's area, checked in the hydrostatics case, closes the rest)
  const auto body = b.mesh.faces_of(BoundaryKind::body);
  REQUIRE_FALSE(body.empty());
  double worst = 0;
  for (const auto& f : body) {
    CHECK(f.tag.body == 3);
    for (int id : b.mesh.face_nodes(f))
      worst = std::max(
          worst, std::abs(surface_function(hull, b.mesh.nodes[static_cast<std::size_t>(id)])));
  }
  CHECK(worst < 1e-13);  // a few dozen operations on O(1) coordinates
}

TEST_CASE("circular-column hydrostatics converge at fourth order to the closed forms",
          "[mesh][accuracy]")
{
  // three columns, not symmetric about p = 0, so that the first moments and p_B are not zero
  auto hull = test_hull();
  hull.column_positions = {-0.35, 0.0, 0.3};
  const Exact x = exact(hull);
  struct Errors {
    double volume, area, p_b, z_b, first_p, ipp, iqq;
    double worst() const { return std::max({volume, area, p_b, z_b, first_p, ipp, iqq}); }
  };
  std::vector<Errors> e;
  std::vector<int> arcs;
  for (int level = 1; level <= 3; ++level) {
    ShapeOptions o;
    o.level = level;
    o.domain = Domain::half_y;
    const auto b = semisubmersible_hull<Hex20>(hull, o);
    arcs.push_back(b.cells_per_quarter_arc);
    const auto h =
        hydrostatics(b.mesh, rho, g, {{0, {std::nullopt, std::nullopt, Point3{0, 0, 0}}}});
    REQUIRE(h.size() == 1u);
    CHECK(std::abs(h[0].centre_of_buoyancy[1]) <= 1e-15);
    e.push_back({relative_error(h[0].volume, x.volume),
                 relative_error(h[0].waterplane_area, x.area),
                 relative_error(h[0].centre_of_buoyancy[0], x.p_b),
                 relative_error(h[0].centre_of_buoyancy[2], x.z_b),
                 relative_error(h[0].first_moment_x, x.first_p),
                 relative_error(h[0].second_moment_xx, x.ipp),
                 relative_error(h[0].second_moment_yy, x.iqq)});
    CFEBI_CHECK_CLOSE(b.exact_volume, x.volume, 1e-15, 0);
    CFEBI_CHECK_CLOSE(b.exact_waterplane_area, x.area, 1e-15, 0);
    CFEBI_CHECK_CLOSE(b.exact_centre_of_buoyancy[0], x.p_b, 1e-15, 0);
    CFEBI_CHECK_CLOSE(b.exact_centre_of_buoyancy[2], x.z_b, 1e-15, 0);
  }
  for (std::size_t i = 0; i < e.size(); ++i)
    UNSCOPED_INFO("level " << i + 1 << ": V " << e[i].volume << " A " << e[i].area << " pB "
                           << e[i].p_b << " zB " << e[i].z_b << " Ip " << e[i].first_p << " Ipp "
                           << e[i].ipp << " Iqq " << e[i].iqq);
  REQUIRE(arcs == std::vector<int>{6, 10, 14});
  // the truncated cylinder's targets (test_hydrostatics): 1e-4 at level 1, 1e-6 at level 3.
  // Measured (levels 1, 2, 3): V 2.5e-6, 3.3e-7, 8.5e-8; A 9.8e-6, 1.3e-6, 3.3e-7; p_B 7.3e-6,
  // 9.4e-7, 2.5e-7; ∫q² dA 2.0e-5, 2.5e-6, 6.6e-7 (the columns' sections; the pontoon is exact)
  CHECK(e[0].worst() <= 1e-4);
  CHECK(e[2].worst() <= 1e-6);
  for (auto member : {&Errors::volume, &Errors::area, &Errors::ipp, &Errors::iqq}) {
    const double order =
        std::log(e[0].*member / e[2].*member) / std::log(double(arcs[2]) / arcs[0]);
    INFO("observed order " << order);
    CHECK(order >= 3.5);  // quadratic arcs: O(h^4)
  }
}

TEMPLATE_TEST_CASE("square-column hydrostatics are exact", "[mesh][accuracy]", Hex20, Hex27)
{
  auto hull = test_hull(ColumnShape::square);
  hull.column_positions = {-0.35, 0.0, 0.3};
  const double half_width = GENERATE(0.07, 0.1);  // 0.1: as wide as the pontoon (no ring)
  hull.column_radius = half_width;
  const Exact x = exact(hull);
  ShapeOptions o;
  o.level = GENERATE(1, 2);
  const auto b = semisubmersible_hull<TestType>(hull, o);
  CHECK_NOTHROW(check_mesh(b.mesh));
  CHECK(b.cells_per_quarter_arc == 0);
  const auto h =
      hydrostatics(b.mesh, rho, g, {{0, {std::nullopt, std::nullopt, Point3{0, 0, 0}}}})[0];
  // polynomials integrated exactly on planar faces: round-off of ~10⁴ terms
  constexpr double tol = 1e-12;
  CFEBI_CHECK_CLOSE(h.volume, x.volume, tol, 0);
  CFEBI_CHECK_CLOSE(h.waterplane_area, x.area, tol, 0);
  CFEBI_CHECK_CLOSE(h.centre_of_buoyancy[0], x.p_b, tol, 0);
  CFEBI_CHECK_CLOSE(h.centre_of_buoyancy[2], x.z_b, tol, 0);
  CFEBI_CHECK_CLOSE(h.first_moment_x, x.first_p, tol, 0);
  CFEBI_CHECK_CLOSE(h.second_moment_xx, x.ipp, tol, 0);
  CFEBI_CHECK_CLOSE(h.second_moment_yy, x.iqq, tol, 0);
  CHECK(std::abs(h.second_moment_xy) <= tol * x.ipp);
  // the divergence theorem's volume is the box minus the fluid elements' volume
  const double box = (b.box.x_max - b.box.x_min) * (b.box.y_max - b.box.y_min) * (-b.box.bottom);
  CFEBI_CHECK_CLOSE(box - h.volume, cfebi::hydro::element_volume(b.mesh), tol, 0);
}

TEMPLATE_TEST_CASE("half and quarter hulls are the full hull cut by its symmetry planes",
                   "[mesh][property]", Hex20, Hex27)
{
  const ColumnShape shape = GENERATE(ColumnShape::circular, ColumnShape::square);
  auto hull = test_hull(shape);
  // two columns, or three with one on the plane x = 0 (its ring is cut there)
  hull.column_positions =
      GENERATE(std::vector<double>{-0.35, 0.35}, std::vector<double>{-0.3, 0.0, 0.3});
  INFO((shape == ColumnShape::circular ? "circular" : "square")
       << ", " << hull.column_positions.size() << " columns");
  ShapeOptions o;
  const auto full = semisubmersible_hull<TestType>(hull, o);
  o.domain = Domain::half_x;
  const auto hx = semisubmersible_hull<TestType>(hull, o);
  o.domain = Domain::half_y;
  const auto hy = semisubmersible_hull<TestType>(hull, o);
  o.domain = Domain::quarter;
  const auto q = semisubmersible_hull<TestType>(hull, o);
  CHECK(hx.mesh.n_elements() * 2 == full.mesh.n_elements());
  CHECK(hy.mesh.n_elements() * 2 == full.mesh.n_elements());
  CHECK(q.mesh.n_elements() * 4 == full.mesh.n_elements());
  for (auto kind : {BoundaryKind::body, BoundaryKind::free_surface, BoundaryKind::box_face}) {
    INFO(to_string(kind));
    CHECK(full.mesh.faces_of(kind).size() == 2 * hx.mesh.faces_of(kind).size());
    CHECK(full.mesh.faces_of(kind).size() == 2 * hy.mesh.faces_of(kind).size());
    CHECK(full.mesh.faces_of(kind).size() == 4 * q.mesh.faces_of(kind).size());
  }
  // the symmetry planes of the quarter are those of the halves, box faces cut in two
  CHECK(q.mesh.faces_of(BoundaryKind::symmetry_x).size() * 2 ==
        hx.mesh.faces_of(BoundaryKind::symmetry_x).size());
  CHECK(q.mesh.faces_of(BoundaryKind::symmetry_y).size() * 2 ==
        hy.mesh.faces_of(BoundaryKind::symmetry_y).size());
  // the same elements summed in another order
  const auto hf = hydrostatics(full.mesh, rho, g)[0];
  constexpr double tol = 1e-12;
  for (const auto* m : {&hx, &hy, &q}) {
    const auto h = hydrostatics(m->mesh, rho, g)[0];
    CFEBI_CHECK_CLOSE(h.volume, hf.volume, tol, 0);
    CFEBI_CHECK_CLOSE(h.waterplane_area, hf.waterplane_area, tol, 0);
    CFEBI_CHECK_CLOSE(h.centre_of_buoyancy[2], hf.centre_of_buoyancy[2], tol, 0);
    CFEBI_CHECK_CLOSE(h.second_moment_xx, hf.second_moment_xx, tol, 0);
    CFEBI_CHECK_CLOSE(h.second_moment_yy, hf.second_moment_yy, tol, 0);
    CHECK(std::abs(h.centre_of_buoyancy[0]) <= 1e-14);
    CHECK(std::abs(h.centre_of_buoyancy[1]) <= 1e-14);
  }
}

TEST_CASE("hull meshes grow with the level as the cell size shrinks", "[mesh][property]")
{
  // Cell size h = (B_p/2)/(2ℓ + 1): the element count grows as h⁻³ up to the rounding of the
  // counts; the waterline has 8(2ℓ + 1) cells per circular column (half of one in the quarter).
  // Measured (quarter, Hex20): 6047, 23931, 61189 nodes; 1140, 5010, 13440 elements.
  std::vector<int> nodes, elements;
  for (int level = 1; level <= 3; ++level) {
    ShapeOptions o;
    o.level = level;
    o.domain = Domain::quarter;
    const auto b = semisubmersible_hull<Hex20>(test_hull(), o);
    nodes.push_back(b.mesh.n_nodes());
    elements.push_back(b.mesh.n_elements());
    CHECK(waterplane_faces(b.mesh) == 4 * (2 * level + 1));
    const double ratio = double(elements.back()) / elements.front();
    const double cube = std::pow((2.0 * level + 1) / 3.0, 3);
    INFO("level " << level << ": " << nodes.back() << " nodes, " << elements.back()
                  << " elements, ratio " << ratio << " vs h^-3 " << cube);
    CHECK(ratio >= 0.85 * cube);
    CHECK(ratio <= 1.0 * cube + 1e-12);
  }
  CHECK(std::is_sorted(nodes.begin(), nodes.end()));
  ShapeOptions o;
  const auto full = semisubmersible_hull<Hex20>(test_hull(), o);
  CHECK(waterplane_faces(full.mesh) == 2 * 8 * 3);
}

TEST_CASE("two hulls, each in its own box, make the catamaran", "[mesh][property]")
{
  // the documented catamaran: the test hulls 0.6 apart (centre to centre), each box 0.2 across
  const auto hull = test_hull();
  ShapeOptions o;
  o.water_depth = 3.0;
  o.placement = {0.0, -0.3, 0.0, 0};
  const auto port = semisubmersible_hull<Hex20>(hull, o);
  o.placement = {0.0, 0.3, 0.0, 1};
  const auto starboard = semisubmersible_hull<Hex20>(hull, o);
  const auto m = combine<Hex20>({port, starboard});
  CHECK_NOTHROW(check_mesh(m));
  CHECK(box_ids(m) == std::vector<int>{0, 1});
  const auto h = hydrostatics(m, rho, g);
  REQUIRE(h.size() == 2u);
  const auto lone = hydrostatics(semisubmersible_hull<Hex20>(hull, {}).mesh, rho, g)[0];
  for (int i = 0; i < 2; ++i) {
    CFEBI_CHECK_CLOSE(h[static_cast<std::size_t>(i)].volume, lone.volume, 1e-13, 0);
    CFEBI_CHECK_CLOSE(h[static_cast<std::size_t>(i)].centre_of_buoyancy[1], i == 0 ? -0.3 : 0.3,
                      1e-13, 0);
    CHECK(std::abs(h[static_cast<std::size_t>(i)].centre_of_buoyancy[0]) <= 1e-13);
  }
  CFEBI_CHECK_CLOSE(port.exact_centre_of_buoyancy[1], -0.3, 1e-15, 0);
  // boxes that overlap are refused by the check
  o.placement = {0.0, 0.0, 0.0, 1};
  CHECK_THROWS(check_boxes_disjoint(combine<Hex20>({port, semisubmersible_hull<Hex20>(hull, o)})));
}

TEST_CASE("a catamaran read from Eatock Taylor & Zietsman's Fig 19 meshes and floats",
          "[mesh][property]")
{
  // docs/mesh.md: four columns 0.62 apart on a 2.26 pontoon, hulls 0.95 apart, depth 3 (read
  // from the OCR); pontoon section 0.30 × 0.15, column diameter 0.16 and draft 0.30 proposed
  SemisubmersibleHull hull;
  hull.pontoon_length = 2.26;
  hull.pontoon_beam = 0.30;
  hull.pontoon_height = 0.15;
  hull.draft = 0.30;
  hull.column_radius = 0.08;
  hull.column_positions = {-0.93, -0.31, 0.31, 0.93};
  ShapeOptions o;
  o.water_depth = 3.0;
  o.placement = {0.0, -0.475, 0.0, 0};
  const auto port = semisubmersible_hull<Hex20>(hull, o);
  o.placement = {0.0, 0.475, 0.0, 1};
  const auto starboard = semisubmersible_hull<Hex20>(hull, o);
  const auto m = combine<Hex20>({port, starboard});
  CHECK_NOTHROW(check_mesh(m));
  CHECK(min_scaled_jacobian(m) > 0.5);
  const auto h = hydrostatics(m, rho, g);
  REQUIRE(h.size() == 2u);
  const Exact x = exact(hull);
  for (const auto& hb : h) {
    CFEBI_CHECK_CLOSE(hb.volume, x.volume, 1e-5, 0);  // the columns' arcs: 6 per quarter arc
    CFEBI_CHECK_CLOSE(hb.waterplane_area, x.area, 1e-4, 0);
    CFEBI_CHECK_CLOSE(hb.second_moment_xx, x.ipp, 1e-4, 0);
  }
}

TEST_CASE("radial grading and a box on the seabed keep the hull valid and its volume",
          "[mesh][property]")
{
  const auto hull = test_hull();
  ShapeOptions o;
  o.domain = Domain::quarter;
  const double v = hydrostatics(semisubmersible_hull<Hex20>(hull, o).mesh, rho, g)[0].volume;
  o.radial_grading = 2.5;
  o.box = {1.0, 0.5, 0.0};
  const auto graded = semisubmersible_hull<Hex20>(hull, o);
  CHECK_NOTHROW(check_mesh(graded.mesh));
  // grading moves no body node: the same hull
  CFEBI_CHECK_CLOSE(hydrostatics(graded.mesh, rho, g)[0].volume, v, 1e-13, 0);
  o = {};
  o.domain = Domain::half_y;
  o.water_depth = 0.3;  // the automatic depth T + B_p/2 = 0.35 is clipped to the seabed
  const auto s = semisubmersible_hull<Hex20>(hull, o);
  CHECK(s.box.on_seabed);
  CHECK_NOTHROW(check_mesh(s.mesh));
  CHECK_FALSE(s.mesh.faces_of(BoundaryKind::seabed).empty());
  for (const auto& f : s.mesh.faces_of(BoundaryKind::box_face))
    CHECK(f.tag.box_face != BoxFace::bottom);
  CFEBI_CHECK_CLOSE(hydrostatics(s.mesh, rho, g)[0].volume, v, 1e-13, 0);
}

TEST_CASE("longer cells along the pontoon save nodes and change no hydrostatics",
          "[mesh][property]")
{
  auto hull = test_hull();
  ShapeOptions o;
  o.domain = Domain::quarter;
  const auto cubes = semisubmersible_hull<Hex20>(hull, o);
  hull.axial_cell_ratio = 3.0;
  const auto longer = semisubmersible_hull<Hex20>(hull, o);
  CHECK_NOTHROW(check_mesh(longer.mesh));
  CHECK(min_scaled_jacobian(longer.mesh) > 0.5);
  // measured: 6047 → 4307 nodes (quarter, level 1); S_J 1240 → 922
  CHECK(longer.mesh.n_nodes() < 0.75 * cubes.mesh.n_nodes());
  const auto a = hydrostatics(cubes.mesh, rho, g)[0], b = hydrostatics(longer.mesh, rho, g)[0];
  // the columns' cells are the same and the pontoon's faces are planes: round-off
  CFEBI_CHECK_CLOSE(b.volume, a.volume, 1e-13, 0);
  CFEBI_CHECK_CLOSE(b.waterplane_area, a.waterplane_area, 1e-13, 0);
  CFEBI_CHECK_CLOSE(b.second_moment_xx, a.second_moment_xx, 1e-13, 0);
  CHECK(waterplane_faces(longer.mesh) == waterplane_faces(cubes.mesh));
}

TEST_CASE("a hull turned by quarter turns lies along x or y", "[mesh][property]")
{
  auto hull = test_hull(ColumnShape::square);
  hull.column_positions = {-0.35, 0.0, 0.3};
  const int turns = GENERATE(1, 2, -1);
  INFO(turns << " quarter turns");
  ShapeOptions o;
  o.placement = {1.0, 2.0, 0.5 * cfebi::pi * turns, 5};
  const auto b = semisubmersible_hull<Hex20>(hull, o);
  CHECK_NOTHROW(check_mesh(b.mesh));
  const bool along_y = turns % 2 != 0;
  CHECK((b.box.y_max - b.box.y_min > b.box.x_max - b.box.x_min) == along_y);
  const double c = turns == 2 ? -1.0 : 0.0, sn = turns == 1 ? 1.0 : turns == -1 ? -1.0 : 0.0;
  const Exact x = exact(hull);
  const auto h =
      hydrostatics(b.mesh, rho, g, {{5, {std::nullopt, std::nullopt, Point3{1.0, 2.0, 0.0}}}})[0];
  // square columns: exact, but the moments about (1, 2) are differences of moments about the
  // origin of size ~A (4.6e-2 here): round-off relative to those
  constexpr double tol = 1e-12;
  CFEBI_CHECK_CLOSE(along_y ? h.second_moment_yy : h.second_moment_xx, x.ipp, tol, tol * x.area);
  CFEBI_CHECK_CLOSE(along_y ? h.second_moment_xx : h.second_moment_yy, x.iqq, tol, tol * x.area);
  CFEBI_CHECK_CLOSE(h.first_moment_x, c * x.first_p, tol, tol * x.area);
  CFEBI_CHECK_CLOSE(h.first_moment_y, sn * x.first_p, tol, tol * x.area);
  CFEBI_CHECK_CLOSE(h.centre_of_buoyancy[0], 1.0 + c * x.p_b, tol, 0);
  CFEBI_CHECK_CLOSE(h.centre_of_buoyancy[1], 2.0 + sn * x.p_b, tol, 0);
  CFEBI_CHECK_CLOSE(b.exact_centre_of_buoyancy[0], 1.0 + c * x.p_b, 1e-15, 0);
  CFEBI_CHECK_CLOSE(b.exact_centre_of_buoyancy[1], 2.0 + sn * x.p_b, 1e-15, 0);
}

TEST_CASE("van Oortmerssen's floating box and vertical cylinder combine, each in its own box",
          "[mesh][property]")
{
  // Illustrative dimensions (Fig 14 of Eatock Taylor & Zietsman is not legible in the OCR; the
  // depth/draft ratios 7.33 and 3.33 with the 1 m tank give draft 0.3): a box 1.0 × 0.8 × 0.3
  // and a cylinder of radius 0.4 and draft 0.3, centres 1.5 apart along x, water depth 2.2
  ShapeOptions o;
  o.water_depth = 2.2;
  o.level = GENERATE(1, 2);
  o.placement = {-0.75, 0.0, 0.0, 0};
  const auto box = barge<Hex20>(1.0, 0.8, 0.3, o);
  o.placement = {0.75, 0.0, 0.0, 1};
  const auto cylinder = truncated_cylinder<Hex20>(0.4, 0.3, o);
  const auto m = combine<Hex20>({box, cylinder});
  CHECK_NOTHROW(check_mesh(m));
  CHECK(box_ids(m) == std::vector<int>{0, 1});
  const auto h = hydrostatics(m, rho, g);
  REQUIRE(h.size() == 2u);
  CFEBI_CHECK_CLOSE(h[0].volume, 0.24, 1e-12, 0);  // the box: exact
  CFEBI_CHECK_CLOSE(h[0].waterplane_area, 0.8, 1e-12, 0);
  CFEBI_CHECK_CLOSE(h[0].centre_of_buoyancy[0], -0.75, 1e-12, 0);
  CFEBI_CHECK_CLOSE(h[0].centre_of_buoyancy[2], -0.15, 1e-12, 0);
  CFEBI_CHECK_CLOSE(h[1].volume, cylinder.exact_volume, 1e-4,
                    0);  // the cylinder's target (1e-5 measured)
  CFEBI_CHECK_CLOSE(h[1].waterplane_area, cylinder.exact_waterplane_area, 1e-4, 0);
  CFEBI_CHECK_CLOSE(h[1].centre_of_buoyancy[0], 0.75, 1e-12, 0);
  // one plane of symmetry (y = 0) for the pair: each body's half mesh combines too
  o.domain = Domain::half_y;
  o.placement = {-0.75, 0.0, 0.0, 0};
  const auto box_half = barge<Hex20>(1.0, 0.8, 0.3, o);
  o.placement = {0.75, 0.0, 0.0, 1};
  const auto half = combine<Hex20>({box_half, truncated_cylinder<Hex20>(0.4, 0.3, o)});
  CHECK_NOTHROW(check_mesh(half));
  CHECK(half.n_elements() * 2 == m.n_elements());
}

TEST_CASE("the hull generator refuses what it cannot mesh, with a message", "[mesh][errors]")
{
  ShapeOptions o;
  auto h = test_hull();
  h.column_radius = 0.1;
  CHECK_THROWS_WITH(semisubmersible_hull<Hex20>(h, o),
                    Catch::Contains("column radius 0.1 must be in (0, pontoon beam/2 = 0.1)"));
  h.column_shape = ColumnShape::square;
  CHECK_NOTHROW(
      semisubmersible_hull<Hex20>(h, o));  // a square column may be as wide as the pontoon
  h = test_hull();
  h.column_positions = {-0.1, 0.05};
  CHECK_THROWS_WITH(semisubmersible_hull<Hex20>(h, o),
                    Catch::Contains("closer than the pontoon beam"));
  h.column_positions = {0.45};
  CHECK_THROWS_WITH(semisubmersible_hull<Hex20>(h, o), Catch::Contains("must lie on the pontoon"));
  h.column_positions = {};
  CHECK_THROWS_WITH(semisubmersible_hull<Hex20>(h, o), Catch::Contains("at least one column"));
  h = test_hull();
  h.draft = 0.1;
  CHECK_THROWS_WITH(semisubmersible_hull<Hex20>(h, o),
                    Catch::Contains("draft 0.1 must be in (pontoon height 0.1"));
  h = test_hull();
  h.column_positions = {-0.35, 0.3};
  o.domain = Domain::half_x;
  CHECK_THROWS_WITH(semisubmersible_hull<Hex20>(h, o), Catch::Contains("symmetric about 0"));
  h = test_hull();
  h.axial_cell_ratio = 0.5;
  o = {};
  CHECK_THROWS_WITH(semisubmersible_hull<Hex20>(h, o),
                    Catch::Contains("axial cell ratio 0.5 must be at least 1"));
  o.placement.yaw = 0.2;
  CHECK_THROWS_WITH(semisubmersible_hull<Hex20>(test_hull(), o),
                    Catch::Contains("multiple of pi/2"));
  o = {};
  o.box = {0.4, 0, 0};
  CHECK_THROWS_WITH(semisubmersible_hull<Hex20>(test_hull(), o),
                    Catch::Contains("must contain the hull"));
}
