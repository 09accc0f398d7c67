#pragma once
/// \file
/// One hull of a catamaran semisubmersible in its box: a fully submerged rectangular pontoon
/// with vertical columns standing on it and piercing the free surface. Two hulls, each in its
/// own box and placed side by side, joined with combine(), make the catamaran.
///
/// In hull coordinates (p along the pontoon, q across it, z up; origin at the pontoon's plan
/// centre on z = 0) the pontoon is [−L_p/2, L_p/2] × [−B_p/2, B_p/2] × [−T, −(T − H_p)] and
/// column i stands on its top at p = p_i: a circle of radius r_c (or a square of half-width r_c)
/// from z = −(T − H_p) up through z = 0. Closed forms (A_c = π r_c² or 4 r_c² the column section,
/// I_c = π r_c⁴/4 or (2 r_c)⁴/12 its second moment, n_c columns, h_c = T − H_p):
///
///   V   = L_p B_p H_p + n_c A_c h_c
///   A_w = n_c A_c,   ∫p dA = A_c Σ p_i,   ∫p² dA = Σ (A_c p_i² + I_c),   ∫q² dA = n_c I_c
///   z_B = (L_p B_p H_p (H_p/2 − T) − n_c A_c h_c²/2) / V,   p_B = A_c h_c Σ p_i / V
///
/// Block structure (docs/mesh.md): a Cartesian grid of plan cells, cut at the box, the pontoon's
/// ends and sides, q = 0, p = 0 (unless it falls inside a column's cell) and, for each column,
/// p_i − B_p/2, p_i, p_i + B_p/2; swept through three layers (under the pontoon, beside it, above
/// it up to z = 0). The square cell of half-width s = B_p/2 around each column holds, in the
/// column layer, an O-grid ring of 8 blocks (one per 45°) between the column and the square,
/// like the truncated cylinder's; in the pontoon layer it is solid (the pontoon), and below the
/// pontoon it is four plain quadrants. So a column must fit in the pontoon's beam: r_c < B_p/2
/// (a square column may be as wide as the pontoon, r_c = B_p/2: then there is no ring), and the
/// columns' cells must lie on the pontoon without overlapping (|p_i − p_j| ≥ B_p, |p_i| ≤
/// (L_p − B_p)/2). The cell size is h = (B_p/2)/(2·level + 1), the barge's rule on the pontoon's
/// beam: 2·level + 1 cells along each half side of a column's square, so 2·(2·level + 1) per
/// quarter arc of a circular column, as for the other shapes; every other count follows from h
/// (along the pontoon outside the columns' cells: from axial_cell_ratio·h).
///
/// Measured accuracy (tests/mesh/test_semisubmersible.cpp, the default hull, Hex20 = Hex27):
/// circular columns, relative errors at levels 1, 2, 3 of A_w 9.8e-6, 1.3e-6, 3.3e-7 (the
/// truncated cylinder's, order 4), ∫q² dA twice that, V 1.8e-6, 2.4e-7, 6.2e-8 (the pontoon is
/// exact); square columns exact to round-off (≤ 2.3e-13).

#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/mesh/block_mesher.hpp>
#include <cfebi/mesh/mesh.hpp>
#include <cfebi/mesh/shapes.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace cfebi::mesh {

/// Cross-section of a semisubmersible's columns.
enum class ColumnShape : std::uint8_t {
  circular,  ///< radius column_radius
  square     ///< sides 2·column_radius, parallel to the pontoon's
};

/// Dimensions of one semisubmersible hull (lengths in the units of the mesh), before placement.
struct SemisubmersibleHull {
  double pontoon_length = 1.0;  ///< L_p, along the hull's axis (x before yaw)
  double pontoon_beam = 0.2;    ///< B_p, across it
  double pontoon_height = 0.1;  ///< H_p
  double draft = 0.25;          ///< T: pontoon bottom at z = −T, its top at z = −(T − H_p)
  double column_radius = 0.07;  ///< r_c: radius, or half-width of a square column
  /// p_i, the column axes along the hull from its centre
  std::vector<double> column_positions{-0.35, 0.35};
  ColumnShape column_shape = ColumnShape::circular;
  /// Meshing, not geometry (≥ 1): the cells along the pontoon outside the columns' cells may be
  /// this many times the level's cell size h long (1: h, as everywhere else). Fewer nodes along
  /// a long pontoon; the waterplane and the columns' cells are unchanged.
  double axial_cell_ratio = 1.0;

  /// A_c, the section of one column.
  double column_area() const
  {
    return column_shape == ColumnShape::circular ? pi * column_radius * column_radius
                                                 : 4.0 * column_radius * column_radius;
  }
  /// I_c = ∫ q² dA over one column's section about its axis.
  double column_second_moment() const
  {
    const double r2 = column_radius * column_radius;
    return column_shape == ColumnShape::circular ? 0.25 * pi * r2 * r2 : 16.0 * r2 * r2 / 12.0;
  }
  /// V, the submerged volume (pontoon + the columns' submerged length).
  double volume() const
  {
    return pontoon_length * pontoon_beam * pontoon_height +
           static_cast<double>(column_positions.size()) * column_area() * (draft - pontoon_height);
  }
};

/// One semisubmersible hull in its box (see the file comment): ShapeOptions as for the other
/// shapes (level, box, water depth, placement, domain, radial_grading). The placement's yaw must
/// be a multiple of π/2 (the box is axis-aligned; yaw π/2 turns the hull's axis along y). Half
/// and quarter domains need the hull's symmetry about its own axis planes: half_y always holds,
/// half_x and quarter need column positions symmetric about p = 0. Automatic box: half-lengths
/// L_p/2 + B_p/2 along the hull and B_p across it, depth T + B_p/2 (clipped to the seabed);
/// ShapeOptions::radial_grading grades the cells between the pontoon and the box's sides.
/// cells_per_quarter_arc is 2·(2·level + 1) for circular columns, 0 for square ones.
template <class E>
BodyMesh<E> semisubmersible_hull(const SemisubmersibleHull& hull, const ShapeOptions& o = {})
{
  using namespace detail;
  check_options(o);
  const double L = hull.pontoon_length, B = hull.pontoon_beam, H = hull.pontoon_height,
               T = hull.draft;
  const double r = hull.column_radius, s = 0.5 * B;
  CFEBI_REQUIRE(L > 0 && B > 0 && H > 0, "pontoon length " << L << ", beam " << B << " and height "
                                                           << H << " must be positive");
  CFEBI_REQUIRE(T > H && T < o.water_depth, "draft " << T << " must be in (pontoon height " << H
                                                     << ", water depth " << o.water_depth << ")");
  CFEBI_REQUIRE(!hull.column_positions.empty(), "a semisubmersible hull needs at least one column");
  CFEBI_REQUIRE(hull.axial_cell_ratio >= 1 && std::isfinite(hull.axial_cell_ratio),
                "axial cell ratio " << hull.axial_cell_ratio << " must be at least 1");
  const bool circular = hull.column_shape == ColumnShape::circular;
  CFEBI_REQUIRE(
      r > 0 && (circular ? r < s : r <= s),
      "column radius " << r << " must be in (0, pontoon beam/2 = " << s << (circular ? ")" : "]"));
  std::vector<double> cols = hull.column_positions;
  std::sort(cols.begin(), cols.end());
  const double tol = 1e-12 * std::max(L, B);
  for (std::size_t i = 0; i < cols.size(); ++i) {
    CFEBI_REQUIRE(std::abs(cols[i]) <= 0.5 * L - s + tol,
                  "column at " << cols[i] << ": its cell (half-width pontoon beam/2 = " << s
                               << ") must lie on the pontoon, |position| <= " << 0.5 * L - s);
    if (i > 0)
      CFEBI_REQUIRE(cols[i] - cols[i - 1] >= B - tol,
                    "columns at " << cols[i - 1] << " and " << cols[i]
                                  << " are closer than the pontoon beam " << B);
  }
  const bool cut_x = o.domain == Domain::half_x || o.domain == Domain::quarter;
  const bool cut_y = o.domain == Domain::half_y || o.domain == Domain::quarter;
  if (cut_x)
    for (std::size_t i = 0; i < cols.size(); ++i)
      CFEBI_REQUIRE(std::abs(cols[i] + cols[cols.size() - 1 - i]) <= tol,
                    "a domain cut at x = 0 needs column positions symmetric about 0 ("
                        << cols[i] << " has no mirror)");
  const double quarter_turns = o.placement.yaw / (0.5 * pi);
  const long turns = std::lround(quarter_turns);
  CFEBI_REQUIRE(
      std::abs(quarter_turns - static_cast<double>(turns)) < 1e-12,
      "a semisubmersible hull's yaw must be a multiple of pi/2 (got " << o.placement.yaw << ")");
  const bool along_x = turns % 2 == 0;
  const double auto_along = 0.5 * L + s, auto_across = B;
  const double lx =
      o.box.half_length_x > 0 ? o.box.half_length_x : (along_x ? auto_along : auto_across);
  const double ly =
      o.box.half_length_y > 0 ? o.box.half_length_y : (along_x ? auto_across : auto_along);
  const double lp = along_x ? lx : ly, lq = along_x ? ly : lx;
  const double depth = box_depth(o, T + s);
  CFEBI_REQUIRE(lp > 0.5 * L && lq > s && depth > T,
                "box (" << lx << ", " << ly << ", depth " << depth << ") must contain the hull");

  const int m = 2 * o.level + 1;
  const double h = s / m;
  // plan breaks along p (with the segments that are halves of a column's cell) and along q
  std::vector<double> bp{-lp, -0.5 * L, 0.5 * L, lp};
  for (double c : cols) bp.insert(bp.end(), {c - s, c, c + s});
  const bool zero_in_cell = std::any_of(cols.begin(), cols.end(), [&](double c) {
    return std::abs(c) > tol && std::abs(c) < s - tol;
  });
  if (!zero_in_cell) bp.push_back(0.0);
  std::sort(bp.begin(), bp.end());
  bp.erase(
      std::unique(bp.begin(), bp.end(), [&](double a, double b) { return std::abs(a - b) <= tol; }),
      bp.end());
  const std::vector<double> bq{-lq, -s, 0.0, s, lq};
  // a p segment that is half of a column's cell has m cells (its ring's sector); one along the
  // pontoon outside the columns' cells cells(length, axial_cell_ratio·h); any other cells(length,
  // h)
  auto in_column_cell = [&](double p0, double p1) {
    return std::any_of(cols.begin(), cols.end(),
                       [&](double c) { return p0 >= c - s - tol && p1 <= c + s + tol; });
  };
  auto n_along = [&](double p0, double p1) {
    if (in_column_cell(p0, p1)) return m;
    const bool on_pontoon = p0 >= -0.5 * L - tol && p1 <= 0.5 * L + tol;
    return cells(p1 - p0, on_pontoon ? hull.axial_cell_ratio * h : h);
  };
  auto n_across = [&](double q0, double q1) {
    return q0 >= -s - tol && q1 <= s + tol ? m : cells(q1 - q0, h);
  };
  // grading away from the body, in +parameter order
  auto outer = [&](double a0, double a1, double l) {
    return a0 <= -l + tol ? 1.0 / o.radial_grading : a1 >= l - tol ? o.radial_grading : 1.0;
  };

  Frame frame;
  frame.origin = {o.placement.x, o.placement.y, 0.0};
  const double cr = std::round(std::cos(0.5 * pi * static_cast<double>(turns)));
  const double sr = std::round(std::sin(0.5 * pi * static_cast<double>(turns)));  // exactly 0 or ±1
  frame.e_p = {cr, sr, 0.0};
  frame.e_q = {-sr, cr, 0.0};
  frame.e_t = {0.0, 0.0, 1.0};

  const double z_top = -(T - H);  // pontoon top
  struct Slab {
    double z0, z1;
    int n_z;
  };
  const Slab below{-depth, -T, cells(depth - T, h)}, beside{-T, z_top, cells(H, h)},
      above{z_top, 0.0, cells(-z_top, h)};
  std::vector<Block> blocks;
  auto cartesian = [&](double p0, double p1, double q0, double q1, int n_p, int n_q, double g_p,
                       double g_q, const Slab& z) {
    PlanQuad quad;
    quad.corners = {Point2{p0, q0}, Point2{p1, q0}, Point2{p1, q1}, Point2{p0, q1}};
    quad.n_u = n_p;
    quad.n_v = n_q;
    Block b = extrude(quad, z.z0, z.z1, z.n_z, frame);  // a rotation: never flipped
    b.grading = {g_p, g_q, 1.0};
    blocks.push_back(b);
  };
  for (std::size_t i = 0; i + 1 < bp.size(); ++i) {
    const double p0 = bp[i], p1 = bp[i + 1];
    if (cut_x && p0 < -tol) continue;
    for (std::size_t j = 0; j + 1 < bq.size(); ++j) {
      const double q0 = bq[j], q1 = bq[j + 1];
      if (cut_y && q0 < -tol) continue;
      const bool across_pontoon = q0 >= -s - tol && q1 <= s + tol;
      const bool on_pontoon = across_pontoon && p0 >= -0.5 * L - tol && p1 <= 0.5 * L + tol;
      const bool column_cell = across_pontoon && in_column_cell(p0, p1);
      const int n_p = n_along(p0, p1), n_q = n_across(q0, q1);
      const double g_p = outer(p0, p1, lp), g_q = outer(q0, q1, lq);
      cartesian(p0, p1, q0, q1, n_p, n_q, g_p, g_q, below);
      if (!on_pontoon) cartesian(p0, p1, q0, q1, n_p, n_q, g_p, g_q, beside);
      if (!column_cell) cartesian(p0, p1, q0, q1, n_p, n_q, g_p, g_q, above);
    }
  }
  // the O-grid rings around the columns, above the pontoon
  for (double c : cols) {
    if (cut_x && c < -tol) continue;
    if (!circular && r >= s - tol)
      continue;  // a square column as wide as the pontoon fills its cell
    RingPlan plan;
    for (int k = 0; k <= 8; ++k) {
      const Point2 u = square_point(k);
      plan.box[static_cast<std::size_t>(k)] = {c + s * u[0], s * u[1]};
      if (circular) {
        const Point2 e = circle_point(k, r);
        plan.body[static_cast<std::size_t>(k)] = {c + e[0], e[1]};
      } else {
        plan.body[static_cast<std::size_t>(k)] = {c + r * u[0], r * u[1]};
      }
    }
    plan.centre = {c, 0.0};
    if (circular) plan.arc_centre = plan.centre;
    plan.m_a = plan.m_b = m;
    // the ring is s − r thick at 0°, s√2 − r at 45° (s√2 − r√2 for a square column)
    const double thick = circular ? s * std::sqrt(2.0) - r : std::sqrt(2.0) * (s - r);
    plan.n_radial = cells(0.5 * ((s - r) + thick), h);
    for (int k = 0; k < 8; ++k) {
      // sector k covers [45k°, 45(k + 1)°]: keep it when it lies in the meshed domain
      const bool x_ok = !cut_x || c > tol || k == 6 || k == 7 || k == 0 || k == 1;
      const bool y_ok = !cut_y || k <= 3;
      if (x_ok && y_ok)
        blocks.push_back(extrude(plan.ring(k), above.z0, above.z1, above.n_z, frame));
    }
  }

  auto result = finish<E>(blocks, o, box_extents(o, lx, ly, depth));
  const double n_c = static_cast<double>(cols.size());
  const double a_c = hull.column_area(), h_c = T - H, v = hull.volume();
  double sum_p = 0;
  for (double c : cols) sum_p += c;
  const double p_b = a_c * h_c * sum_p / v;
  const double z_b = (L * B * H * (0.5 * H - T) - n_c * a_c * h_c * h_c * 0.5) / v;
  result.exact_volume = v;
  result.exact_waterplane_area = n_c * a_c;
  result.exact_centre_of_buoyancy = {o.placement.x + cr * p_b, o.placement.y + sr * p_b, z_b};
  result.cells_per_quarter_arc = circular ? 2 * m : 0;
  return result;
}

}  // namespace cfebi::mesh
