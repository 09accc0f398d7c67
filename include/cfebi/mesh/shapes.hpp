#pragma once
/// \file
/// Canonical bodies in their boxes, meshed with quadratic hexahedra by the block mesher:
///
///   truncated_cylinder      floating vertical circular cylinder (radius, draft)
///   bottom_mounted_cylinder surface-piercing vertical cylinder standing on the seabed
///   hemisphere              floating hemisphere (radius), centre on z = 0
///   barge                   rectangular barge (length along x, beam along y, draft)
///   horizontal_cylinder     half-submerged horizontal circular cylinder (radius, length along y)
///
/// Each takes ShapeOptions: a refinement level, the box (automatic, or half-lengths and depth
/// given), the water depth, the domain (full, or the half / quarter on the x ≥ 0 and/or y ≥ 0
/// side of the symmetry planes x = 0, y = 0) and a Placement (centre (x, y), yaw, body id).
/// Several placed bodies, each in its own box, are joined with combine().
///
/// Topology (docs/mesh.md has pictures): in plan, the fluid around a vertical-axis body is an
/// O-grid ring of 8 blocks, one per 45° sector, between the body's waterline (circle or
/// rectangle, split at 0°, 45°, …) and the box (split at its corners and side midpoints). Under a
/// floating body the body's footprint is filled by 4 quadrant blocks, for a circle inside a
/// second ring (a square core of half-width radius/2 plus 8 blocks out to the circle), so no
/// element is degenerate at the axis. The hemisphere sits in a half cube-sphere: 8 side blocks and
/// 4 bottom blocks between the sphere and a cube of half-width c (their sphere edges are great
/// circles), the region between the cube and the box meshed like the barge's. The horizontal
/// cylinder is the vertical one's plan turned into the (x, z) cross-section and extruded along its
/// axis. The level sets the number of elements per 45° of arc, m = 2·level + 1 (level 1: 6 per
/// quarter arc, level 2: 10, level 3: 14), and every other count follows from that cell size.
/// (With 4 per quarter arc the waterplane's second moments miss 1e-4; docs/validation.md.)

#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/mesh/block_mesher.hpp>
#include <cfebi/mesh/mesh.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace cfebi::mesh {

/// Which part of a mirror-symmetric problem is meshed.
enum class Domain : std::uint8_t {
  full,     ///< everything
  half_x,   ///< x ≥ 0; the plane x = 0 is tagged symmetry_x
  half_y,   ///< y ≥ 0; the plane y = 0 is tagged symmetry_y
  quarter   ///< x ≥ 0 and y ≥ 0
};

/// Box size relative to the body centre; 0 = choose automatically. The box is
/// [x − half_length_x, x + half_length_x] × [y − half_length_y, y + half_length_y] × [−depth, 0].
struct BoxSize {
  double half_length_x = 0, half_length_y = 0, depth = 0;
};

/// Where a body sits: plan position of its centre, yaw (radians, about +z) and its body id.
struct Placement {
  double x = 0, y = 0, yaw = 0;
  int body = 0;
};

struct ShapeOptions {
  int level = 1;                                                 ///< ≥ 1; elements per 45° of arc = 2·level + 1
  Domain domain = Domain::full;
  BoxSize box{};
  double water_depth = std::numeric_limits<double>::infinity();  ///< seabed at z = −water_depth
  Placement placement{};
  double radial_grading = 1.0;  ///< (outer cell)/(inner cell) across the ring around the body
  /// truncated_cylinder only: refinement toward the sharp bottom edge (r = radius, z = −draft),
  /// where the potential's gradient is singular (∝ ρ^{−1/3}, ρ the distance to the edge). Along
  /// the four directions that leave the edge — up the side wall, in along the bottom, down
  /// below it and out across the ring — the cell at the edge is h/edge_grading (h the level's
  /// cell size) and the cells grow geometrically away from it, with as many cells as it takes
  /// for the largest to be at most h (detail::edge_graded_cells); the ring's radial_grading
  /// multiplies in. 1 = uniform (the level's counts); ≥ 1.
  double edge_grading = 1.0;
  /// Serendipity elements (Hex20) only: how body faces on a doubly curved surface (the
  /// hemisphere's sphere) meet it. mean_preserving (default) moves their mid-edge nodes off the
  /// sphere by O(h⁴) so that each face keeps the surface's mean (hemisphere volume error 8× to
  /// 30× smaller, docs/validation.md); interpolate puts every node on the sphere. Hex27 and the
  /// other shapes (planes and swept arcs) are the same either way.
  SurfaceFit surface_fit = SurfaceFit::mean_preserving;
};

/// A meshed body in its box, with the exact values of the body it approximates (full body,
/// whatever the domain).
template <class E>
struct BodyMesh {
  Mesh<E> mesh;
  BoxExtents box;                 ///< the full box (a half / quarter mesh covers part of it)
  Domain domain = Domain::full;
  int body = 0;
  Point3 reference_point{};       ///< (x, y, 0) of the placement
  double exact_volume = 0;        ///< submerged volume
  double exact_waterplane_area = 0;
  Point3 exact_centre_of_buoyancy{};
  int cells_per_quarter_arc = 0;  ///< 0 for the barge
};

namespace detail {

using Point2 = std::array<double, 2>;

/// Unit-square points at 0°, 45°, …, 315°: (1,0), (1,1), (0,1), (−1,1), … (index mod 8).
inline Point2 square_point(int k)
{
  constexpr Point2 u[8] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
  return u[((k % 8) + 8) % 8];
}
inline Point2 circle_point(int k, double radius)
{
  const double phi = 0.25 * pi * k;
  // exact zeros at multiples of 90° keep nodes on the symmetry planes
  const int kk = ((k % 8) + 8) % 8;
  const double c = kk == 2 || kk == 6 ? 0.0 : std::cos(phi), s = kk == 0 || kk == 4 ? 0.0 : std::sin(phi);
  return {radius * c, radius * s};
}

/// A quadrilateral of the plan: corners (u−,v−), (u+,v−), (u+,v+), (u−,v+); sides
/// 0: v = −1 (corner 0 → 1), 1: u = +1 (1 → 2), 2: v = +1 (3 → 2), 3: u = −1 (0 → 3), each a
/// line or an arc about arc_centre[side].
struct PlanQuad {
  std::array<Point2, 4> corners{};
  std::array<std::optional<Point2>, 4> arc_centre{};
  int n_u = 1, n_v = 1;
  double grading_u = 1.0;
};

/// An affine frame taking plan coordinates (p, q) and extrusion coordinate t to space.
struct Frame {
  Point3 origin{}, e_p{1, 0, 0}, e_q{0, 1, 0}, e_t{0, 0, 1};
  Point3 operator()(double p, double q, double t) const
  {
    return add(origin, add(scale(p, e_p), add(scale(q, e_q), scale(t, e_t))));
  }
};

/// The block swept by a plan quad between t0 and t1 (n_t cells, grading_t = (cell at t1)/(cell
/// at t0)), oriented right-handed.
inline Block extrude(const PlanQuad& quad, double t0, double t1, int n_t, const Frame& frame, double grading_t = 1.0)
{
  Block b;
  constexpr int plan_corner[2][2] = {{0, 3}, {1, 2}};  // [iu][iv]
  for (int iu = 0; iu < 2; ++iu)
    for (int iv = 0; iv < 2; ++iv)
      for (int iw = 0; iw < 2; ++iw) {
        const Point2& c = quad.corners[static_cast<std::size_t>(plan_corner[iu][iv])];
        b.vertices[static_cast<std::size_t>(corner(iu, iv, iw))] = frame(c[0], c[1], iw ? t1 : t0);
      }
  // side → (vertex pair at w = −1, vertex pair at w = +1) in block numbering
  constexpr int side_vertices[4][2] = {{0, 1}, {1, 2}, {3, 2}, {0, 3}};
  for (int side = 0; side < 4; ++side) {
    if (!quad.arc_centre[static_cast<std::size_t>(side)]) continue;
    const Point2& c = *quad.arc_centre[static_cast<std::size_t>(side)];
    for (int iw = 0; iw < 2; ++iw) {
      const int i = side_vertices[side][0] + 4 * iw, j = side_vertices[side][1] + 4 * iw;
      b.set_arc(i, j, frame(c[0], c[1], iw ? t1 : t0));
    }
  }
  b.n_cells = {quad.n_u, quad.n_v, n_t};
  b.grading = {quad.grading_u, 1.0, grading_t};
  return b.oriented();
}

/// The plan of a vertical-axis body in its box, sector by sector (see the file comment).
struct RingPlan {
  std::array<Point2, 9> body{};   ///< waterline points P_k (k = 0 … 8, P_8 = P_0)
  std::array<Point2, 9> box{};    ///< box points Q_k
  std::array<Point2, 9> core{};   ///< core-square points S_k (circles) or P_k (rectangles)
  Point2 centre{};
  std::optional<Point2> arc_centre;  ///< set when the waterline is a circle
  int m_a = 1, m_b = 1;           ///< cells along sectors {0, 3, 4, 7} and {1, 2, 5, 6}
  int n_radial = 1, n_inner = 1;  ///< ring and inner-ring radial cells
  double radial_grading = 1.0;
  double inner_grading = 1.0;     ///< inner ring: (cell at the waterline circle)/(cell at the core)

  int m(int k) const
  {
    const int kk = ((k % 8) + 8) % 8;
    return kk == 0 || kk == 3 || kk == 4 || kk == 7 ? m_a : m_b;
  }
  PlanQuad ring(int k) const
  {
    PlanQuad q;
    const auto i = static_cast<std::size_t>(k % 8);
    q.corners = {body[i], box[i], box[i + 1], body[i + 1]};
    if (arc_centre) q.arc_centre[3] = arc_centre;
    q.n_u = n_radial;
    q.n_v = m(k);
    q.grading_u = radial_grading;
    return q;
  }
  PlanQuad inner_ring(int k) const
  {
    PlanQuad q;
    const auto i = static_cast<std::size_t>(k % 8);
    q.corners = {core[i], body[i], body[i + 1], core[i + 1]};
    q.arc_centre[1] = arc_centre;
    q.n_u = n_inner;
    q.n_v = m(k);
    q.grading_u = inner_grading;
    return q;
  }
  PlanQuad core_quadrant(int quadrant) const
  {
    PlanQuad q;
    const auto k = static_cast<std::size_t>(2 * quadrant);
    q.corners = {centre, core[k], core[k + 1], core[k + 2]};
    q.n_u = m(2 * quadrant + 1);
    q.n_v = m(2 * quadrant);
    return q;
  }
};

inline int cells(double length, double h) { return std::max(1, static_cast<int>(std::ceil(length / h - 0.2))); }

/// Cells of a geometric progression over `length` whose first cell is h/grading: the fewest
/// cells (at least cells(length, h)) for which the last is at most h, and the total ratio
/// (last cell)/(first cell) to pass to the block mesher. grading 1: (cells(length, h), 1).
struct GradedCells {
  int n = 1;
  double ratio = 1.0;
};
inline GradedCells edge_graded_cells(double length, double h, double grading)
{
  const int n0 = cells(length, h);
  if (grading <= 1.0) return {n0, 1.0};
  const double first = h / grading;
  for (int n = n0;; ++n) {
    if (n * first >= length) return {n, 1.0};  // uniform cells already this small
    // q > 1 with first·(qⁿ − 1)/(q − 1) = length, by bisection on [1, length/first]
    double lo = 1.0, hi = length / first;
    for (int it = 0; it < 200; ++it) {
      const double q = 0.5 * (lo + hi);
      (first * (std::pow(q, n) - 1) / (q - 1) > length ? hi : lo) = q;
    }
    const double q = 0.5 * (lo + hi);
    const double last = first * std::pow(q, n - 1);
    if (last <= h * (1 + 1e-12) || n >= 8 * n0 + 8) return {n, std::pow(q, n - 1)};
  }
}

inline void check_options(const ShapeOptions& o)
{
  CFEBI_REQUIRE(o.level >= 1, "refinement level " << o.level << " must be at least 1");
  CFEBI_REQUIRE(o.water_depth > 0, "water depth " << o.water_depth << " must be positive");
  CFEBI_REQUIRE(o.box.half_length_x >= 0 && o.box.half_length_y >= 0 && o.box.depth >= 0,
                "box sizes must be non-negative (0 = automatic)");
  CFEBI_REQUIRE(o.radial_grading > 0 && std::isfinite(o.radial_grading),
                "radial grading " << o.radial_grading << " must be positive");
  CFEBI_REQUIRE(o.edge_grading >= 1 && std::isfinite(o.edge_grading),
                "edge grading " << o.edge_grading << " must be at least 1");
  CFEBI_REQUIRE(std::isfinite(o.placement.x) && std::isfinite(o.placement.y) && std::isfinite(o.placement.yaw),
                "placement must be finite");
  const bool cut_x = o.domain == Domain::half_x || o.domain == Domain::quarter;
  const bool cut_y = o.domain == Domain::half_y || o.domain == Domain::quarter;
  CFEBI_REQUIRE(!cut_x || o.placement.x == 0, "a domain cut at x = 0 needs the body centred on x = 0 (placement x = "
                                                  << o.placement.x << ")");
  CFEBI_REQUIRE(!cut_y || o.placement.y == 0, "a domain cut at y = 0 needs the body centred on y = 0 (placement y = "
                                                  << o.placement.y << ")");
  CFEBI_REQUIRE(o.domain == Domain::full || o.placement.yaw == 0,
                "a symmetric (half or quarter) domain needs yaw 0 (yaw = " << o.placement.yaw << ")");
}

/// Box depth: given, or `automatic` clipped to the seabed.
inline double box_depth(const ShapeOptions& o, double automatic)
{
  const double h = o.box.depth > 0 ? o.box.depth : std::min(automatic, o.water_depth);
  CFEBI_REQUIRE(h <= o.water_depth * (1 + 1e-12), "box depth " << h << " exceeds the water depth " << o.water_depth);
  return h;
}

/// The 45° sectors and the quadrants of a vertical-axis plan that the domain covers.
inline std::vector<int> sectors(Domain d)
{
  switch (d) {
    case Domain::full: return {0, 1, 2, 3, 4, 5, 6, 7};
    case Domain::half_x: return {6, 7, 0, 1};
    case Domain::half_y: return {0, 1, 2, 3};
    case Domain::quarter: return {0, 1};
  }
  return {};
}
inline std::vector<int> quadrants(Domain d)
{
  switch (d) {
    case Domain::full: return {0, 1, 2, 3};
    case Domain::half_x: return {3, 0};
    case Domain::half_y: return {0, 1};
    case Domain::quarter: return {0};
  }
  return {};
}

/// Mesh and tag the blocks of one body in its box.
template <class E>
BodyMesh<E> finish(const std::vector<Block>& blocks, const ShapeOptions& o, const BoxExtents& box)
{
  BodyMesh<E> r;
  const double scale_length = std::max({box.x_max - box.x_min, box.y_max - box.y_min, -box.bottom});
  r.mesh = mesh_blocks<E>(blocks, 1e-9 * scale_length);
  BoxClassifier classify;
  classify.box = box;
  classify.body = o.placement.body;
  classify.box_id = o.placement.body;
  classify.symmetry_x = o.domain == Domain::half_x || o.domain == Domain::quarter;
  classify.symmetry_y = o.domain == Domain::half_y || o.domain == Domain::quarter;
  classify.tolerance = 1e-9 * scale_length;
  tag_boundary(r.mesh, classify);
  if (o.surface_fit == SurfaceFit::mean_preserving) fit_mean_preserving(r.mesh, blocks);
  r.box = box;
  r.domain = o.domain;
  r.body = o.placement.body;
  r.reference_point = {o.placement.x, o.placement.y, 0.0};
  return r;
}

inline BoxExtents box_extents(const ShapeOptions& o, double lx, double ly, double depth)
{
  BoxExtents b;
  b.x_min = o.placement.x - lx;
  b.x_max = o.placement.x + lx;
  b.y_min = o.placement.y - ly;
  b.y_max = o.placement.y + ly;
  b.bottom = -depth;
  b.on_seabed = std::isfinite(o.water_depth) && std::abs(depth - o.water_depth) <= 1e-12 * o.water_depth;
  return b;
}

/// Plan points of the box and of a body waterline, rotated by the yaw and placed.
struct PlanPlacement {
  double x, y, c, s;
  Point2 body(const Point2& p) const { return {x + c * p[0] - s * p[1], y + s * p[0] + c * p[1]}; }
  Point2 box(const Point2& p) const { return {x + p[0], y + p[1]}; }
};

/// Blocks of the layers of a vertical-axis plan: layers[i] = (z0, z1, n_z, with footprint,
/// grading_z = (cell at z1)/(cell at z0)).
struct Layer {
  double z0, z1;
  int n_z;
  bool ring, inner, core;
  double grading_z = 1.0;
};
inline void add_layers(std::vector<Block>& blocks, const RingPlan& plan, const std::vector<Layer>& layers, Domain d)
{
  const Frame frame;  // identity: plan (x, y), t = z
  for (const Layer& l : layers) {
    if (l.ring)
      for (int k : sectors(d)) blocks.push_back(extrude(plan.ring(k), l.z0, l.z1, l.n_z, frame, l.grading_z));
    if (l.inner)
      for (int k : sectors(d)) blocks.push_back(extrude(plan.inner_ring(k), l.z0, l.z1, l.n_z, frame, l.grading_z));
    if (l.core)
      for (int q : quadrants(d)) blocks.push_back(extrude(plan.core_quadrant(q), l.z0, l.z1, l.n_z, frame, l.grading_z));
  }
}

inline RingPlan box_plan(const PlanPlacement& at, double lx, double ly)
{
  RingPlan plan;
  for (int k = 0; k <= 8; ++k) {
    const Point2 u = square_point(k);
    plan.box[static_cast<std::size_t>(k)] = at.box({lx * u[0], ly * u[1]});
  }
  return plan;
}

/// Slides the box's side-midpoint vertices Q_0, Q_2, Q_4, Q_6 along their sides to where the
/// ray from the body centre through P_k meets the side: with yaw the ring blocks then stay
/// radial (without yaw nothing moves). The corners stay block vertices.
inline void align_box_midpoints(RingPlan& plan, const PlanPlacement& at, double lx, double ly)
{
  for (int k = 0; k < 8; k += 2) {
    const auto i = static_cast<std::size_t>(k);
    const double dx = plan.body[i][0] - at.x, dy = plan.body[i][1] - at.y;
    Point2 q = plan.box[i];
    if (k == 0 || k == 4) {
      const double side = k == 0 ? lx : -lx;
      if (std::abs(dx) > 0) q[1] = at.y + dy * side / dx;
    } else {
      const double side = k == 2 ? ly : -ly;
      if (std::abs(dy) > 0) q[0] = at.x + dx * side / dy;
    }
    // stay strictly between the side's corners (a large yaw keeps the midpoint instead)
    if (std::abs(q[0] - at.x) < 0.9 * lx + (k == 0 || k == 4) * lx && std::abs(q[1] - at.y) < 0.9 * ly + (k == 2 || k == 6) * ly)
      plan.box[i] = q;
  }
  plan.box[8] = plan.box[0];
}

}  // namespace detail

/// A floating vertical circular cylinder of radius `radius` and draft `draft` (bottom at
/// z = −draft). Automatic box: half-lengths 1.5·radius, depth draft + radius/2 (or the seabed).
/// ShapeOptions::edge_grading grades the cells toward the bottom edge.
template <class E>
BodyMesh<E> truncated_cylinder(double radius, double draft, const ShapeOptions& o = {})
{
  using namespace detail;
  check_options(o);
  CFEBI_REQUIRE(radius > 0, "cylinder radius " << radius << " must be positive");
  CFEBI_REQUIRE(draft > 0 && draft < o.water_depth,
                "cylinder draft " << draft << " must be in (0, water depth " << o.water_depth << ")");
  const double lx = o.box.half_length_x > 0 ? o.box.half_length_x : 1.5 * radius;
  const double ly = o.box.half_length_y > 0 ? o.box.half_length_y : 1.5 * radius;
  const double depth = box_depth(o, draft + 0.5 * radius);
  CFEBI_REQUIRE(lx > radius && ly > radius, "box half-lengths (" << lx << ", " << ly
                                                                 << ") must exceed the cylinder radius " << radius);
  CFEBI_REQUIRE(depth > draft, "box depth " << depth << " must exceed the draft " << draft);

  const int m = 2 * o.level + 1;
  const double h = 0.25 * pi * radius / m;
  const PlanPlacement at{o.placement.x, o.placement.y, std::cos(o.placement.yaw), std::sin(o.placement.yaw)};
  RingPlan plan = box_plan(at, lx, ly);
  for (int k = 0; k <= 8; ++k) {
    plan.body[static_cast<std::size_t>(k)] = at.body(circle_point(k, radius));
    const Point2 u = square_point(k);
    plan.core[static_cast<std::size_t>(k)] = at.body({0.5 * radius * u[0], 0.5 * radius * u[1]});
  }
  align_box_midpoints(plan, at, lx, ly);
  plan.centre = at.body({0, 0});
  plan.arc_centre = plan.centre;
  plan.m_a = plan.m_b = m;
  plan.n_radial = cells(std::min(lx, ly) - radius, h);
  plan.n_inner = cells(0.5 * radius, h);
  // toward the bottom edge: ring outward, inner ring inward, side wall upward, below the bottom downward
  const GradedCells ring = edge_graded_cells(std::min(lx, ly) - radius, h, o.edge_grading);
  const GradedCells inner = edge_graded_cells(0.5 * radius, h, o.edge_grading);
  const GradedCells wall = edge_graded_cells(draft, h, o.edge_grading);
  const GradedCells below = edge_graded_cells(depth - draft, h, o.edge_grading);
  plan.n_radial = ring.n;
  plan.radial_grading = o.radial_grading * ring.ratio;
  plan.n_inner = inner.n;
  plan.inner_grading = 1.0 / inner.ratio;  // small cells at the circle

  std::vector<Block> blocks;
  add_layers(blocks, plan,
             {{-draft, 0.0, wall.n, true, false, false, wall.ratio},                  // small at z = −draft
              {-depth, -draft, below.n, true, true, true, 1.0 / below.ratio}},         // small at z = −draft
             o.domain);
  auto r = finish<E>(blocks, o, box_extents(o, lx, ly, depth));
  r.exact_volume = pi * radius * radius * draft;
  r.exact_waterplane_area = pi * radius * radius;
  r.exact_centre_of_buoyancy = {o.placement.x, o.placement.y, -0.5 * draft};
  r.cells_per_quarter_arc = 2 * m;
  return r;
}

/// A bottom-mounted surface-piercing vertical cylinder in water of finite depth o.water_depth;
/// the box reaches the seabed. Automatic box half-lengths: 1.5·radius.
template <class E>
BodyMesh<E> bottom_mounted_cylinder(double radius, const ShapeOptions& o)
{
  using namespace detail;
  check_options(o);
  CFEBI_REQUIRE(std::isfinite(o.water_depth), "a bottom-mounted cylinder needs a finite water depth");
  CFEBI_REQUIRE(radius > 0, "cylinder radius " << radius << " must be positive");
  CFEBI_REQUIRE(o.box.depth == 0 || o.box.depth == o.water_depth,
                "the box of a bottom-mounted cylinder reaches the seabed (box depth " << o.box.depth
                                                                                      << ", water depth " << o.water_depth << ")");
  const double lx = o.box.half_length_x > 0 ? o.box.half_length_x : 1.5 * radius;
  const double ly = o.box.half_length_y > 0 ? o.box.half_length_y : 1.5 * radius;
  CFEBI_REQUIRE(lx > radius && ly > radius, "box half-lengths (" << lx << ", " << ly
                                                                 << ") must exceed the cylinder radius " << radius);
  const double depth = o.water_depth;
  const int m = 2 * o.level + 1;
  const double h = 0.25 * pi * radius / m;
  const PlanPlacement at{o.placement.x, o.placement.y, std::cos(o.placement.yaw), std::sin(o.placement.yaw)};
  RingPlan plan = box_plan(at, lx, ly);
  for (int k = 0; k <= 8; ++k) plan.body[static_cast<std::size_t>(k)] = at.body(circle_point(k, radius));
  align_box_midpoints(plan, at, lx, ly);
  plan.centre = at.body({0, 0});
  plan.arc_centre = plan.centre;
  plan.m_a = plan.m_b = m;
  plan.n_radial = cells(std::min(lx, ly) - radius, h);
  plan.radial_grading = o.radial_grading;
  std::vector<Block> blocks;
  add_layers(blocks, plan, {{-depth, 0.0, cells(depth, h), true, false, false}}, o.domain);
  auto r = finish<E>(blocks, o, box_extents(o, lx, ly, depth));
  r.exact_volume = pi * radius * radius * depth;
  r.exact_waterplane_area = pi * radius * radius;
  r.exact_centre_of_buoyancy = {o.placement.x, o.placement.y, -0.5 * depth};
  r.cells_per_quarter_arc = 2 * m;
  return r;
}

/// A rectangular barge: `length` along x, `beam` along y (before yaw), `draft`. Automatic box:
/// the half-extents of the (yawed) barge plus a margin min(length, beam)/4 + |sin 2ψ|·max/2,
/// depth draft + margin (ψ the yaw reduced to [−π/4, π/4]). The ring joins the barge's corners to
/// the box's corners, so a yaw far from a multiple of π/2 (|ψ| ≳ 0.4) skews or inverts ring
/// elements unless the box is large: check_jacobians names the element.
template <class E>
BodyMesh<E> barge(double length, double beam, double draft, const ShapeOptions& o = {})
{
  using namespace detail;
  check_options(o);
  CFEBI_REQUIRE(length > 0 && beam > 0, "barge length " << length << " and beam " << beam << " must be positive");
  CFEBI_REQUIRE(draft > 0 && draft < o.water_depth,
                "barge draft " << draft << " must be in (0, water depth " << o.water_depth << ")");
  // a quarter turn swaps length and beam: reduce the yaw to [−π/4, π/4] so that the barge's
  // corners stay near the box's corners
  const long turns = std::lround(o.placement.yaw / (0.5 * pi));
  const double yaw = o.placement.yaw - 0.5 * pi * static_cast<double>(turns);
  const bool swapped = turns % 2 != 0;
  const double bx = 0.5 * (swapped ? beam : length), by = 0.5 * (swapped ? length : beam);
  // automatic box around the yawed barge's plan extents, wider when yawed
  const double ca = std::abs(std::cos(yaw)), sa = std::abs(std::sin(yaw));
  const double margin = 0.25 * std::min(length, beam) + std::abs(std::sin(2 * yaw)) * std::max(bx, by);
  const double lx = o.box.half_length_x > 0 ? o.box.half_length_x : ca * bx + sa * by + margin;
  const double ly = o.box.half_length_y > 0 ? o.box.half_length_y : sa * bx + ca * by + margin;
  const double depth = box_depth(o, draft + margin);
  CFEBI_REQUIRE(depth > draft, "box depth " << depth << " must exceed the draft " << draft);
  const PlanPlacement at{o.placement.x, o.placement.y, std::cos(yaw), std::sin(yaw)};
  RingPlan plan = box_plan(at, lx, ly);
  for (int k = 0; k <= 8; ++k) {
    const Point2 u = square_point(k);
    plan.body[static_cast<std::size_t>(k)] = plan.core[static_cast<std::size_t>(k)] = at.body({bx * u[0], by * u[1]});
  }
  // the barge must lie inside the box: its rotated corners
  for (int k = 1; k < 8; k += 2) {
    const Point2& p = plan.body[static_cast<std::size_t>(k)];
    CFEBI_REQUIRE(std::abs(p[0] - o.placement.x) < lx && std::abs(p[1] - o.placement.y) < ly,
                  "barge corner (" << p[0] << ", " << p[1] << ") is outside its box");
  }
  align_box_midpoints(plan, at, lx, ly);
  plan.centre = at.body({0, 0});
  const double h = std::min(bx, by) / (2 * o.level + 1);
  plan.m_a = cells(by, h);
  plan.m_b = cells(bx, h);
  plan.n_radial = cells(std::min(lx - bx, ly - by), h);
  plan.radial_grading = o.radial_grading;
  std::vector<Block> blocks;
  add_layers(blocks, plan,
             {{-draft, 0.0, cells(draft, h), true, false, false},
              {-depth, -draft, cells(depth - draft, h), true, false, true}},
             o.domain);
  auto r = finish<E>(blocks, o, box_extents(o, lx, ly, depth));
  r.exact_volume = length * beam * draft;
  r.exact_waterplane_area = length * beam;
  r.exact_centre_of_buoyancy = {o.placement.x, o.placement.y, -0.5 * draft};
  return r;
}

/// A floating hemisphere of radius `radius`, centre on z = 0. Automatic box: half-lengths and
/// depth 2·radius (or the seabed). The half cube-sphere has half-width c = (radius + s)/2, s the
/// smallest of the box half-lengths and depth; the shell between it and the sphere has
/// cells(((c − radius) + (c√2 − radius))/2, h) cells across (docs/mesh.md).
template <class E>
BodyMesh<E> hemisphere(double radius, const ShapeOptions& o = {})
{
  using namespace detail;
  check_options(o);
  CFEBI_REQUIRE(radius > 0, "hemisphere radius " << radius << " must be positive");
  CFEBI_REQUIRE(radius < o.water_depth, "hemisphere radius " << radius << " must be less than the water depth "
                                                             << o.water_depth);
  const double lx = o.box.half_length_x > 0 ? o.box.half_length_x : 2.0 * radius;
  const double ly = o.box.half_length_y > 0 ? o.box.half_length_y : 2.0 * radius;
  const double depth = box_depth(o, 2.0 * radius);
  CFEBI_REQUIRE(lx > radius && ly > radius && depth > radius,
                "box (" << lx << ", " << ly << ", depth " << depth << ") must contain the hemisphere of radius " << radius);
  const double c = 0.5 * (radius + std::min({lx, ly, depth}));
  const int m = 2 * o.level + 1;
  const double h = 0.25 * pi * radius / m;
  const PlanPlacement at{o.placement.x, o.placement.y, std::cos(o.placement.yaw), std::sin(o.placement.yaw)};
  RingPlan plan = box_plan(at, lx, ly);
  for (int k = 0; k <= 8; ++k) {
    const Point2 u = square_point(k);
    plan.body[static_cast<std::size_t>(k)] = plan.core[static_cast<std::size_t>(k)] = at.body({c * u[0], c * u[1]});
  }
  align_box_midpoints(plan, at, lx, ly);
  plan.centre = at.body({0, 0});
  plan.m_a = plan.m_b = m;
  plan.n_radial = cells(std::min(lx, ly) - c, h);
  plan.radial_grading = o.radial_grading;
  std::vector<Block> blocks;
  add_layers(blocks, plan,
             {{-c, 0.0, m, true, false, false}, {-depth, -c, cells(depth - c, h), true, false, true}}, o.domain);

  // the shell between the sphere and the cube
  const Point3 centre{o.placement.x, o.placement.y, 0.0};
  const Surface sphere = Surface::sphere(centre, radius);
  // Cells across the shell from the mean of its face-centre gap c − radius and its edge gap
  // c√2 − radius: the face-centre gap alone left one cell that is 3.6–6.0 h long radially at the
  // cube's corners (gap c√3 − radius), where the nodal error then stalled (docs/mesh.md).
  const int n_shell = cells(0.5 * ((c - radius) + (std::sqrt(2.0) * c - radius)), h);
  auto shell_block = [&](const std::array<Point3, 4>& cube) {
    // cube[(iv, iw)] in the order (−,−), (+,−), (+,+), (−,+); u runs from the sphere to the cube
    Block b;
    constexpr int face_corner[2][2] = {{0, 3}, {1, 2}};  // [iv][iw]
    for (int iu = 0; iu < 2; ++iu)
      for (int iv = 0; iv < 2; ++iv)
        for (int iw = 0; iw < 2; ++iw) {
          const Point3& q = cube[static_cast<std::size_t>(face_corner[iv][iw])];
          b.vertices[static_cast<std::size_t>(corner(iu, iv, iw))] = iu ? q : sphere.project(q);
        }
    b.set_arc(corner(0, 0, 0), corner(0, 1, 0), centre);
    b.set_arc(corner(0, 0, 1), corner(0, 1, 1), centre);
    b.set_arc(corner(0, 0, 0), corner(0, 0, 1), centre);
    b.set_arc(corner(0, 1, 0), corner(0, 1, 1), centre);
    b.faces[0] = sphere;
    b.n_cells = {n_shell, m, m};
    return b.oriented();
  };
  auto lift = [&](const Point2& p, double z) { return Point3{p[0], p[1], z}; };
  for (int k : sectors(o.domain)) {
    const Point2 a = plan.body[static_cast<std::size_t>(k)], b = plan.body[static_cast<std::size_t>(k + 1)];
    blocks.push_back(shell_block({lift(a, -c), lift(b, -c), lift(b, 0.0), lift(a, 0.0)}));
  }
  for (int q : quadrants(o.domain)) {
    const auto k = static_cast<std::size_t>(2 * q);
    const Point2 s0 = plan.centre, s1 = plan.body[k], s2 = plan.body[k + 1], s3 = plan.body[k + 2];
    blocks.push_back(shell_block({lift(s0, -c), lift(s1, -c), lift(s2, -c), lift(s3, -c)}));
  }
  auto r = finish<E>(blocks, o, box_extents(o, lx, ly, depth));
  r.exact_volume = 2.0 / 3.0 * pi * radius * radius * radius;
  r.exact_waterplane_area = pi * radius * radius;
  r.exact_centre_of_buoyancy = {o.placement.x, o.placement.y, -0.375 * radius};
  r.cells_per_quarter_arc = 2 * m;
  return r;
}

/// A half-submerged horizontal circular cylinder (axis on z = 0) of radius `radius` and
/// `length`, axis along y before yaw (yaw must be a multiple of 90°: the box is axis-aligned).
/// Automatic box: half-length 1.5·radius across the axis, length/2 + radius/2 along it, depth
/// 1.5·radius (or the seabed).
template <class E>
BodyMesh<E> horizontal_cylinder(double radius, double length, const ShapeOptions& o = {})
{
  using namespace detail;
  check_options(o);
  CFEBI_REQUIRE(radius > 0 && length > 0, "cylinder radius " << radius << " and length " << length
                                                              << " must be positive");
  CFEBI_REQUIRE(radius < o.water_depth, "cylinder radius " << radius << " must be less than the water depth "
                                                           << o.water_depth);
  const double quarter_turns = o.placement.yaw / (0.5 * pi);
  const long turns = std::lround(quarter_turns);
  CFEBI_REQUIRE(std::abs(quarter_turns - static_cast<double>(turns)) < 1e-12,
                "a horizontal cylinder's yaw must be a multiple of pi/2 (got " << o.placement.yaw << ")");
  const bool across_x = turns % 2 == 0;  // the cross-section (p) runs along x
  const double half = 0.5 * length;
  const double auto_across = 1.5 * radius, auto_along = half + 0.5 * radius;
  const double lx = o.box.half_length_x > 0 ? o.box.half_length_x : (across_x ? auto_across : auto_along);
  const double ly = o.box.half_length_y > 0 ? o.box.half_length_y : (across_x ? auto_along : auto_across);
  const double l_across = across_x ? lx : ly, l_along = across_x ? ly : lx;
  const double depth = box_depth(o, 1.5 * radius);
  CFEBI_REQUIRE(l_across > radius && l_along > half && depth > radius,
                "box (" << lx << ", " << ly << ", depth " << depth << ") must contain the cylinder");
  const int m = 2 * o.level + 1;
  const double h = 0.25 * pi * radius / m;
  RingPlan plan;  // in the (p, q = z) cross-section, centred on the axis
  for (int k = 0; k <= 8; ++k) {
    const Point2 u = square_point(k);
    plan.box[static_cast<std::size_t>(k)] = {l_across * u[0], depth * u[1]};
    plan.body[static_cast<std::size_t>(k)] = circle_point(k, radius);
    plan.core[static_cast<std::size_t>(k)] = {0.5 * radius * u[0], 0.5 * radius * u[1]};
  }
  plan.centre = {0, 0};
  plan.arc_centre = plan.centre;
  plan.m_a = plan.m_b = m;
  plan.n_radial = cells(std::min(l_across, depth) - radius, h);
  plan.n_inner = cells(0.5 * radius, h);
  plan.radial_grading = o.radial_grading;

  Frame frame;
  frame.origin = {o.placement.x, o.placement.y, 0.0};
  const double cs = std::cos(0.5 * pi * static_cast<double>(turns)), sn = std::sin(0.5 * pi * static_cast<double>(turns));
  const double cr = std::round(cs), sr = std::round(sn);  // exactly 0 or ±1
  frame.e_p = {cr, sr, 0.0};
  frame.e_q = {0.0, 0.0, 1.0};
  frame.e_t = {-sr, cr, 0.0};
  const bool cut_p = o.domain == Domain::half_x || o.domain == Domain::quarter;  // yaw is 0 then
  const bool cut_t = o.domain == Domain::half_y || o.domain == Domain::quarter;
  const std::vector<int> sec = cut_p ? std::vector<int>{6, 7} : std::vector<int>{4, 5, 6, 7};
  const std::vector<int> quad = cut_p ? std::vector<int>{3} : std::vector<int>{2, 3};
  struct Span {
    double t0, t1;
    bool body_span;
  };
  std::vector<Span> spans;
  // the full length is two mirror halves, so that a half mesh is exactly half of it
  if (!cut_t) spans.push_back({-l_along, -half, false});
  if (!cut_t) spans.push_back({-half, 0.0, true});
  spans.push_back({0.0, half, true});
  spans.push_back({half, l_along, false});
  std::vector<Block> blocks;
  for (const Span& s : spans) {
    const int n_t = cells(s.t1 - s.t0, h);
    for (int k : sec) blocks.push_back(extrude(plan.ring(k), s.t0, s.t1, n_t, frame));
    if (s.body_span) continue;
    for (int k : sec) blocks.push_back(extrude(plan.inner_ring(k), s.t0, s.t1, n_t, frame));
    for (int q : quad) blocks.push_back(extrude(plan.core_quadrant(q), s.t0, s.t1, n_t, frame));
  }
  auto r = finish<E>(blocks, o, box_extents(o, lx, ly, depth));
  r.exact_volume = 0.5 * pi * radius * radius * length;
  r.exact_waterplane_area = 2.0 * radius * length;
  r.exact_centre_of_buoyancy = {o.placement.x, o.placement.y, -4.0 * radius / (3.0 * pi)};
  r.cells_per_quarter_arc = 2 * m;
  return r;
}

/// Several bodies, each in its own box, in one mesh (body and box ids as placed). The boxes
/// must be disjoint (check_boxes_disjoint in quality.hpp says which ones are not).
template <class E>
Mesh<E> combine(const std::vector<BodyMesh<E>>& parts)
{
  Mesh<E> out;
  for (const auto& p : parts) append(out, p.mesh);
  return out;
}

}  // namespace cfebi::mesh
