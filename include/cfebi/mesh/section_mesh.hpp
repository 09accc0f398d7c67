#pragma once
/// \file
/// Meshes of two-dimensional sections in the (x, z) plane (docs/theory.md, "The two-dimensional
/// method"): a body inside the rectangle |x| ≤ b, −h ≤ z ≤ 0 (the box S_J of the 2D coupled
/// method), meshed with quadratic quadrilaterals (Quad8, Quad9). Nodes are stored as Point3 (x, 0,
/// z), the section lying in the plane y = 0; `cell_coordinates` (mesh.hpp) hands the cells (x, z).
///
/// circle_in_rectangle: the fluid between a half-immersed circle of radius a centred at the origin
/// and the rectangle, as one structured 3n × n grid of an O-type map: the tangential index runs
/// clockwise along the wetted arc, from (a, 0) under the body to (−a, 0), and along the rectangle's
/// right side, bottom and left side (three blocks of n cells, split at the arc angles that point to
/// the bottom corners); the radial index runs from the arc (j = 0) to the rectangle (j = n − 1)
/// with x = (1 − v) x_arc(u) + v x_rect(u). Every node lies on its curve (the arc exactly).
///
/// Tags (mesh.hpp): the arc body (body 0), the two free-surface segments a ≤ |x| ≤ b free_surface,
/// the rectangle's sides box_face (box 0, BoxFace::x_min, x_max) and its bottom box_face
/// (BoxFace::bottom) or seabed when the rectangle reaches the seabed (h = d: pass on_seabed).
///
///   auto m = cfebi::mesh::circle_in_rectangle<Quad9>({.radius = 1, .half_width = 2, .depth = 2, .n
///   = 8});

#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/mesh/mesh.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <vector>

namespace cfebi::mesh {

struct CircleInRectangle {
  double radius = 1;       ///< a, the circle's centre at the origin (half immersed)
  double half_width = 2;   ///< b > a: the rectangle is |x| ≤ b
  double depth = 2;        ///< h > a: the rectangle's bottom at z = −h
  int n = 4;               ///< cells per block side: 3n × n cells in all
  bool on_seabed = false;  ///< the bottom z = −h is the seabed (tag seabed, not part of S_J)
  double centre = 0;       ///< x of the circle's centre (and of the rectangle's)
  int body = 0;            ///< the body id of the arc and the box id of the rectangle
};

namespace detail {
/// The node list of lattice cell (i, j) of a structured mesh of degree-p cells: node k of the
/// cell sits at lattice index (p i + p(ξ_k + 1)/2, p j + p(η_k + 1)/2); `id` (lattice_i columns,
/// −1 where no node yet) numbers the lattice points, new ones are added to `mesh` at
/// position(I, J).
template <class E, class Position>
std::array<int, E::n_nodes> lattice_cell(int i, int j, int p, long lattice_i, std::vector<int>& id, Mesh<E>& mesh,
                                         Position&& position)
{
  std::array<int, E::n_nodes> conn{};
  for (int k = 0; k < E::n_nodes; ++k) {
    const auto& xi = E::reference_nodes[k];
    const long I = p * i + std::lround(p * (xi[0] + 1) / 2);
    const long J = p * j + std::lround(p * (xi[1] + 1) / 2);
    int& node = id[static_cast<std::size_t>(I + lattice_i * J)];
    if (node < 0) {
      node = mesh.n_nodes();
      mesh.nodes.push_back(position(I, J));
    }
    conn[k] = node;
  }
  return conn;
}
}  // namespace detail

template <class E>
Mesh<E> circle_in_rectangle(const CircleInRectangle& s)
{
  static_assert(E::dim == 2 && E::degree == 2,
                "circle_in_rectangle: the element must be a quadratic quadrilateral");
  CFEBI_REQUIRE(s.radius > 0 && std::isfinite(s.radius),
                "radius " << s.radius << " must be positive");
  CFEBI_REQUIRE(s.half_width > s.radius && std::isfinite(s.half_width),
                "half width " << s.half_width << " must exceed the radius " << s.radius);
  CFEBI_REQUIRE(s.depth > s.radius && std::isfinite(s.depth),
                "box depth " << s.depth << " must exceed the radius " << s.radius);
  CFEBI_REQUIRE(s.n >= 1 && s.n <= 1000, "cells per block n = " << s.n << " must be in [1, 1000]");
  constexpr int p = 2;
  const int nt = 3 * s.n, nr = s.n;
  const double a = s.radius, b = s.half_width, h = s.depth;
  const double theta1 = std::atan2(h, b);  // clockwise from +x: the direction of the corner (b, −h)
  // the arc angle and the rectangle point at tangential lattice index I (0 … p nt)
  auto position = [&](long I, long J) {
    const double u = static_cast<double>(I) / (p * s.n);  // 0 … 3, one unit per block
    const int block = std::min(2, static_cast<int>(u));
    const double t = u - block;
    double theta = 0;
    std::array<double, 2> outer{};
    if (block == 0) {
      theta = t * theta1;
      outer = {b, -t * h};
    } else if (block == 1) {
      theta = theta1 + t * (pi - 2 * theta1);
      outer = {b - 2 * t * b, -h};
    } else {
      theta = pi - theta1 + t * theta1;
      outer = {-b, -h + t * h};
    }
    const std::array<double, 2> arc{a * std::cos(theta), -a * std::sin(theta)};
    const double v = static_cast<double>(J) / (p * nr);
    return Point3{s.centre + (1 - v) * arc[0] + v * outer[0], 0.0, (1 - v) * arc[1] + v * outer[1]};
  };

  const long lattice_i = p * nt + 1L;
  std::vector<int> id(static_cast<std::size_t>(lattice_i * (p * nr + 1L)), -1);
  Mesh<E> mesh;
  for (int j = 0; j < nr; ++j)
    for (int i = 0; i < nt; ++i) {
      const auto conn = detail::lattice_cell<E>(i, j, p, lattice_i, id, mesh, position);
      const int e = mesh.n_elements();
      mesh.elements.push_back(conn);
      // quadrilateral faces 0 … 3 are ξ = −1, +1, η = −1, +1 (element.hpp); ξ runs clockwise, η
      // outward
      if (i == 0)
        mesh.boundary_faces.push_back({e, 0, {BoundaryKind::free_surface, s.body, BoxFace::none}});
      if (i == nt - 1)
        mesh.boundary_faces.push_back({e, 1, {BoundaryKind::free_surface, s.body, BoxFace::none}});
      if (j == 0)
        mesh.boundary_faces.push_back({e, 2, {BoundaryKind::body, s.body, BoxFace::none}});
      if (j == nr - 1) {
        const int block = i / s.n;
        BoundaryTag tag{BoundaryKind::box_face, s.body,
                        block == 0   ? BoxFace::x_max
                        : block == 1 ? BoxFace::bottom
                                     : BoxFace::x_min};
        if (block == 1 && s.on_seabed) tag = {BoundaryKind::seabed, s.body, BoxFace::none};
        mesh.boundary_faces.push_back({e, 3, tag});
      }
    }
  return mesh;
}

/// rectangle_in_rectangle: the fluid around a floating rectangular section |x| ≤ c, −T ≤ z ≤ 0
/// inside the rectangle |x| ≤ b, −h ≤ z ≤ 0, as a tensor grid over the x breakpoints −b, −c, c, b
/// and the z breakpoints −h, −T, 0 without the body's cells. Cell sizes: `n` cells across the draft
/// and about that size elsewhere, graded geometrically towards the body's bottom corners with ratio
/// `grading` (1: uniform), where the potential's gradient is singular. Tags as for
/// circle_in_rectangle: body (sides x = ±c and bottom z = −T), free_surface, box_face (x_min,
/// x_max, bottom) or seabed.
struct RectangleInRectangle {
  double half_breadth = 1;  ///< c
  double draft = 1;         ///< T
  double half_width = 2;    ///< b > c
  double depth = 2;         ///< h > T
  int n = 4;                ///< cells across the draft
  double grading = 1;       ///< ratio of the largest to the smallest cell in each graded interval
  bool on_seabed = false;   ///< the bottom z = −h is the seabed
};

namespace detail {
/// n cells on [lo, hi], graded geometrically towards `towards` (lo or hi) with size ratio `ratio`.
inline std::vector<double> graded(double lo, double hi, int n, double ratio, bool towards_hi)
{
  std::vector<double> x(static_cast<std::size_t>(n) + 1);
  const double q = n > 1 ? std::pow(ratio, 1.0 / (n - 1)) : 1.0;  // successive size ratio
  double total = 0, size = 1;
  std::vector<double> sizes(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    sizes[static_cast<std::size_t>(i)] = size;
    total += size;
    size *= q;
  }
  // sizes grow away from the corner: the first cell (at `towards`) is the smallest
  x[0] = 0;
  for (int i = 0; i < n; ++i)
    x[static_cast<std::size_t>(i) + 1] =
        x[static_cast<std::size_t>(i)] + sizes[static_cast<std::size_t>(i)] / total;
  std::vector<double> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    out[i] = towards_hi ? hi - (hi - lo) * x[x.size() - 1 - i] : lo + (hi - lo) * x[i];
  return out;
}
}  // namespace detail

template <class E>
Mesh<E> rectangle_in_rectangle(const RectangleInRectangle& s)
{
  static_assert(E::dim == 2 && E::degree == 2,
                "rectangle_in_rectangle: the element must be a quadratic quadrilateral");
  const double c = s.half_breadth, t = s.draft, b = s.half_width, h = s.depth;
  CFEBI_REQUIRE(c > 0 && t > 0 && b > c && h > t && std::isfinite(b) && std::isfinite(h),
                "rectangle_in_rectangle: need 0 < c = " << c << " < b = " << b
                                                        << " and 0 < T = " << t << " < h = " << h);
  CFEBI_REQUIRE(s.n >= 1 && s.n <= 1000,
                "rectangle_in_rectangle: n = " << s.n << " must be in [1, 1000]");
  CFEBI_REQUIRE(s.grading >= 1 && s.grading <= 1e3,
                "rectangle_in_rectangle: grading " << s.grading << " must be in [1, 1000]");
  const double size = t / s.n;
  auto cells = [&](double length) {
    return std::max(1, static_cast<int>(std::lround(length / size)));
  };
  // cell edges in x and z, each interval graded towards the body's corners (x = ±c, z = −T)
  std::vector<double> xe, ze;
  auto append = [](std::vector<double>& v, const std::vector<double>& w) {
    v.insert(v.end(), w.begin() + (v.empty() ? 0 : 1), w.end());
  };
  const int nx_side = cells(b - c), nx_body = std::max(2, cells(2 * c)), nz_gap = cells(h - t),
            nz_draft = s.n;
  append(xe, detail::graded(-b, -c, nx_side, s.grading, true));
  {
    const int half = (nx_body + 1) / 2;
    append(xe, detail::graded(-c, 0, half, s.grading, false));
    append(xe, detail::graded(0, c, half, s.grading, true));
  }
  append(xe, detail::graded(c, b, nx_side, s.grading, false));
  append(ze, detail::graded(-h, -t, nz_gap, s.grading, true));
  append(ze, detail::graded(-t, 0, nz_draft, s.grading, false));
  const int nx = static_cast<int>(xe.size()) - 1, nz = static_cast<int>(ze.size()) - 1;
  auto coordinate = [](const std::vector<double>& e,
                       long I) {  // lattice index: even at edges, odd at midpoints
    const std::size_t i = static_cast<std::size_t>(I / 2);
    return I % 2 == 0 ? e[i] : 0.5 * (e[i] + e[i + 1]);
  };
  auto in_body = [&](int i, int j) {
    const double xm = 0.5 * (xe[static_cast<std::size_t>(i)] + xe[static_cast<std::size_t>(i) + 1]);
    const double zm = 0.5 * (ze[static_cast<std::size_t>(j)] + ze[static_cast<std::size_t>(j) + 1]);
    return std::abs(xm) < c && zm > -t;
  };
  constexpr int p = 2;
  const long lattice_i = p * nx + 1L;
  std::vector<int> id(static_cast<std::size_t>(lattice_i * (p * nz + 1L)), -1);
  Mesh<E> mesh;
  constexpr double tol = 1e-12;
  for (int j = 0; j < nz; ++j)
    for (int i = 0; i < nx; ++i) {
      if (in_body(i, j)) continue;
      const auto conn = detail::lattice_cell<E>(i, j, p, lattice_i, id, mesh, [&](long I, long J) {
        return Point3{coordinate(xe, I), 0.0, coordinate(ze, J)};
      });
      const int e = mesh.n_elements();
      mesh.elements.push_back(conn);
      const double x0 = xe[static_cast<std::size_t>(i)], x1 = xe[static_cast<std::size_t>(i) + 1];
      const double z0 = ze[static_cast<std::size_t>(j)], z1 = ze[static_cast<std::size_t>(j) + 1];
      const BoundaryTag body{BoundaryKind::body, 0, BoxFace::none};
      // faces 0 … 3: ξ = −1 (left), +1 (right), η = −1 (bottom), +1 (top)
      if (i == 0)
        mesh.boundary_faces.push_back({e, 0, {BoundaryKind::box_face, 0, BoxFace::x_min}});
      if (i == nx - 1)
        mesh.boundary_faces.push_back({e, 1, {BoundaryKind::box_face, 0, BoxFace::x_max}});
      if (j == 0)
        mesh.boundary_faces.push_back(
            {e, 2,
             s.on_seabed ? BoundaryTag{BoundaryKind::seabed, 0, BoxFace::none}
                         : BoundaryTag{BoundaryKind::box_face, 0, BoxFace::bottom}});
      if (j == nz - 1)
        mesh.boundary_faces.push_back({e, 3, {BoundaryKind::free_surface, 0, BoxFace::none}});
      if (std::abs(z1 + t) < tol && std::abs(0.5 * (x0 + x1)) < c)
        mesh.boundary_faces.push_back({e, 3, body});
      if (std::abs(x1 + c) < tol && z0 > -t - tol) mesh.boundary_faces.push_back({e, 1, body});
      if (std::abs(x0 - c) < tol && z0 > -t - tol) mesh.boundary_faces.push_back({e, 0, body});
    }
  return mesh;
}

/// Joins section b to section a: b's nodes that coincide with a's become a's (mesh.hpp's
/// append_merging), b's boundary faces are appended, and a face that lies on both (two boxes that
/// touch along a side) is dropped with its twin: it is now inside the fluid. Two circles side by
/// side in touching rectangles thus make one enclosing box; in rectangles apart, two boxes.
template <class E>
void join_sections(Mesh<E>& a, const Mesh<E>& b, double tolerance = 1e-9)
{
  const int offset = a.n_elements();
  append_merging(a, b, tolerance);
  for (auto f : b.boundary_faces) {
    f.element += offset;
    a.boundary_faces.push_back(f);
  }
  using Key = std::vector<int>;
  auto key = [&](const BoundaryFace& f) {
    const auto n = a.face_nodes(f);
    Key k(n.begin(), n.end());
    std::sort(k.begin(), k.end());
    return k;
  };
  std::map<Key, int> count;
  for (const auto& f : a.boundary_faces) ++count[key(f)];
  std::vector<BoundaryFace> kept;
  for (const auto& f : a.boundary_faces)
    if (count[key(f)] == 1) kept.push_back(f);
  a.boundary_faces = std::move(kept);
}

}  // namespace cfebi::mesh
