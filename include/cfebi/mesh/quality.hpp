#pragma once
/// \file
/// Mesh checks for the coupled method (docs/theory.md "The coupled system"). Each check throws cfebi::invalid_argument
/// naming the element, face, body or box that fails:
///
///   check_jacobians       det J > 0 at every point of the quadrature rule (default 3×3×3 Gauss)
///   check_conforming      every exposed element face is a tagged boundary face (no hanging
///                         or unmatched faces between blocks)
///   check_box_faces       each box face lies in its axis-aligned plane (x = const for x_min /
///                         x_max, …, z = const for the bottom and seabed), free-surface faces in z = 0
///   check_bodies_inside   every body node strictly inside its box (a body may stand on the seabed)
///   check_boxes_pierce    every box has free-surface faces and its side faces reach z = 0
///   check_boxes_disjoint  the boxes' plan rectangles do not overlap
///   check_mesh            all of the above
///
/// Box extents are read from the tagged faces (box_extents); a side replaced by a symmetry plane
/// is mirrored (x_min = −x_max when the mesh has symmetry_x faces).
///
/// min_scaled_jacobian gives the quality number of 03-meshes' min_scaled_jacobian column: the minimum
/// over all elements and all element nodes of det J / (|∂x/∂ξ| |∂x/∂η| |∂x/∂ζ|) (1 for a
/// rectangular brick, ≤ 0 for an inverted element).

#include <cfebi/core/error.hpp>
#include <cfebi/mesh/block_mesher.hpp>
#include <cfebi/mesh/mesh.hpp>
#include <cfebi/quadrature/tensor_rule.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace cfebi::mesh {

namespace detail {
/// The Jacobian matrix ∂x_i/∂ξ_k of element e at ξ, as columns J[k] = ∂x/∂ξ_k.
template <class E>
std::array<Point3, 3> jacobian_columns(const Mesh<E>& mesh, int e, const typename E::Point& xi)
{
  const auto g = E::gradients(xi);
  std::array<Point3, 3> j{};
  for (int a = 0; a < E::n_nodes; ++a) {
    const Point3& x = mesh.nodes[static_cast<std::size_t>(mesh.elements[static_cast<std::size_t>(e)][a])];
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) j[k][i] += x[i] * g[a][k];
  }
  return j;
}
inline double det(const std::array<Point3, 3>& j) { return dot(cross(j[0], j[1]), j[2]); }
}  // namespace detail

/// Throws if det J ≤ 0 (or not finite) at any point of Rule in any element.
template <class E, class Rule = quadrature::GaussHex<3>>
void check_jacobians(const Mesh<E>& mesh)
{
  for (int e = 0; e < mesh.n_elements(); ++e)
    for (int q = 0; q < Rule::n_points; ++q) {
      const double d = detail::det(detail::jacobian_columns(mesh, e, Rule::points[q]));
      CFEBI_REQUIRE(std::isfinite(d) && d > 0,
                    "element " << e << " has det J = " << d << " at quadrature point " << q << " ("
                               << Rule::points[q][0] << ", " << Rule::points[q][1] << ", " << Rule::points[q][2]
                               << ")");
    }
}

/// Minimum scaled Jacobian over all element nodes (see the file comment).
template <class E>
double min_scaled_jacobian(const Mesh<E>& mesh)
{
  double worst = std::numeric_limits<double>::infinity();
  for (int e = 0; e < mesh.n_elements(); ++e)
    for (int a = 0; a < E::n_nodes; ++a) {
      const auto j = detail::jacobian_columns(mesh, e, E::reference_nodes[a]);
      const double s = detail::det(j) / (detail::norm(j[0]) * detail::norm(j[1]) * detail::norm(j[2]));
      worst = std::min(worst, s);
    }
  return worst;
}

/// Throws if an exposed face of the elements is not listed in mesh.boundary_faces, or a listed
/// boundary face is shared by two elements (a non-conforming junction between blocks shows up as
/// exposed faces inside the domain, which the positional classifier would have called body faces:
/// so the check also compares the count of exposed faces with the count of tagged ones).
template <class E>
void check_conforming(const Mesh<E>& mesh)
{
  const auto exposed = exposed_faces(mesh);
  std::set<std::pair<int, int>> tagged;
  for (const auto& f : mesh.boundary_faces) {
    CFEBI_REQUIRE(tagged.insert({f.element, f.local_face}).second,
                  "boundary face (element " << f.element << ", face " << f.local_face << ") is listed twice");
  }
  for (const auto& [e, f] : exposed)
    CFEBI_REQUIRE(tagged.count({e, f}) == 1, "face " << f << " of element " << e
                                                     << " is exposed but not a tagged boundary face (non-conforming mesh?)");
  CFEBI_REQUIRE(exposed.size() == tagged.size(), "mesh lists " << tagged.size() << " boundary faces but "
                                                                << exposed.size() << " element faces are exposed");
}

/// Box extents (x_min, x_max, y_min, y_max, bottom) read from the faces tagged with box `box`.
template <class E>
BoxExtents box_extents(const Mesh<E>& mesh, int box)
{
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, 5> lo{inf, inf, inf, inf, inf}, hi{-inf, -inf, -inf, -inf, -inf};
  bool sym_x = false, sym_y = false, seabed = false, any = false;
  for (const auto& f : mesh.boundary_faces) {
    if (f.tag.body != box) continue;
    int slot = -1, axis = 0;
    switch (f.tag.kind) {
      case BoundaryKind::box_face:
        slot = static_cast<int>(f.tag.box_face);
        axis = slot < 2 ? 0 : slot < 4 ? 1 : 2;
        break;
      case BoundaryKind::seabed:
        slot = 4;
        axis = 2;
        seabed = true;
        break;
      case BoundaryKind::symmetry_x: sym_x = true; break;
      case BoundaryKind::symmetry_y: sym_y = true; break;
      default: break;
    }
    if (slot < 0 || slot > 4) continue;
    any = true;
    for (int id : mesh.face_nodes(f)) {
      const double v = mesh.nodes[static_cast<std::size_t>(id)][axis];
      lo[static_cast<std::size_t>(slot)] = std::min(lo[static_cast<std::size_t>(slot)], v);
      hi[static_cast<std::size_t>(slot)] = std::max(hi[static_cast<std::size_t>(slot)], v);
    }
  }
  CFEBI_REQUIRE(any, "box " << box << " has no tagged box faces");
  BoxExtents b;
  auto value = [&](int slot) { return 0.5 * (lo[static_cast<std::size_t>(slot)] + hi[static_cast<std::size_t>(slot)]); };
  auto present = [&](int slot) { return lo[static_cast<std::size_t>(slot)] <= hi[static_cast<std::size_t>(slot)]; };
  b.x_max = present(1) ? value(1) : 0.0;
  b.x_min = present(0) ? value(0) : (sym_x ? -b.x_max : 0.0);
  b.y_max = present(3) ? value(3) : 0.0;
  b.y_min = present(2) ? value(2) : (sym_y ? -b.y_max : 0.0);
  CFEBI_REQUIRE(present(0) || sym_x, "box " << box << " has no x_min face and no symmetry plane x = 0");
  CFEBI_REQUIRE(present(1), "box " << box << " has no x_max face");
  CFEBI_REQUIRE(present(2) || sym_y, "box " << box << " has no y_min face and no symmetry plane y = 0");
  CFEBI_REQUIRE(present(3), "box " << box << " has no y_max face");
  CFEBI_REQUIRE(present(4), "box " << box << " has neither a bottom face nor a seabed");
  b.bottom = value(4);
  b.on_seabed = seabed;
  return b;
}

/// Ids of the boxes of a mesh (the ids on box, free-surface and seabed faces).
template <class E>
std::vector<int> box_ids(const Mesh<E>& mesh)
{
  std::set<int> ids;
  for (const auto& f : mesh.boundary_faces)
    if (f.tag.kind == BoundaryKind::box_face || f.tag.kind == BoundaryKind::free_surface ||
        f.tag.kind == BoundaryKind::seabed)
      ids.insert(f.tag.body);
  return {ids.begin(), ids.end()};
}

/// Typical length of the mesh (largest bounding-box side), for relative tolerances.
template <class E>
double mesh_length_scale(const Mesh<E>& mesh)
{
  std::array<double, 3> lo{}, hi{};
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  for (const auto& x : mesh.nodes)
    for (int i = 0; i < 3; ++i) {
      lo[static_cast<std::size_t>(i)] = std::min(lo[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(i)]);
      hi[static_cast<std::size_t>(i)] = std::max(hi[static_cast<std::size_t>(i)], x[static_cast<std::size_t>(i)]);
    }
  double s = 0;
  for (int i = 0; i < 3; ++i) s = std::max(s, hi[static_cast<std::size_t>(i)] - lo[static_cast<std::size_t>(i)]);
  return s;
}

/// Throws unless every box face lies in the axis-aligned plane of its kind, the same plane for
/// all faces of one (box, side), and every free-surface face lies in z = 0. `tolerance` is
/// relative to the mesh size.
template <class E>
void check_box_faces(const Mesh<E>& mesh, double tolerance = 1e-9)
{
  const double tol = tolerance * mesh_length_scale(mesh);
  std::map<std::pair<int, int>, double> plane;  // (box, side) → coordinate of the first face
  for (std::size_t i = 0; i < mesh.boundary_faces.size(); ++i) {
    const auto& f = mesh.boundary_faces[i];
    int axis = -1, side = -1;
    if (f.tag.kind == BoundaryKind::free_surface) { axis = 2; side = 5; }
    if (f.tag.kind == BoundaryKind::seabed) { axis = 2; side = 4; }
    if (f.tag.kind == BoundaryKind::box_face) {
      side = static_cast<int>(f.tag.box_face);
      CFEBI_REQUIRE(side >= 0 && side <= 4, "box face " << i << " (element " << f.element << ") names no side of box "
                                                        << f.tag.body);
      axis = side < 2 ? 0 : side < 4 ? 1 : 2;
    }
    if (axis < 0) continue;
    const auto ids = mesh.face_nodes(f);
    const double ref = side == 5 ? 0.0 : mesh.nodes[static_cast<std::size_t>(ids[0])][static_cast<std::size_t>(axis)];
    auto [it, inserted] = plane.try_emplace({f.tag.body, side}, ref);
    for (int id : ids) {
      const double v = mesh.nodes[static_cast<std::size_t>(id)][static_cast<std::size_t>(axis)];
      CFEBI_REQUIRE(std::abs(v - it->second) <= tol,
                    (side == 5 ? std::string("free-surface") : std::string(to_string(f.tag.kind)))
                        << " face " << i << " (element " << f.element << ", face " << f.local_face << ") of box "
                        << f.tag.body << " is not in the plane " << "xyz"[axis] << " = " << it->second
                        << ": node " << id << " has " << "xyz"[axis] << " = " << v);
    }
  }
}

/// Throws unless every node of the faces of body b lies strictly inside box b (laterally and
/// above its bottom; a body may touch the seabed when its box reaches the seabed).
template <class E>
void check_bodies_inside(const Mesh<E>& mesh, double tolerance = 1e-9)
{
  const double tol = tolerance * mesh_length_scale(mesh);
  std::map<int, BoxExtents> boxes;
  for (int b : box_ids(mesh)) boxes[b] = box_extents(mesh, b);
  for (const auto& f : mesh.boundary_faces) {
    if (f.tag.kind != BoundaryKind::body) continue;
    const auto it = boxes.find(f.tag.body);
    CFEBI_REQUIRE(it != boxes.end(), "body " << f.tag.body << " has no box (no box faces with its id)");
    const BoxExtents& b = it->second;
    for (int id : mesh.face_nodes(f)) {
      const Point3& x = mesh.nodes[static_cast<std::size_t>(id)];
      const bool lateral = x[0] > b.x_min + tol && x[0] < b.x_max - tol && x[1] > b.y_min + tol && x[1] < b.y_max - tol;
      const bool vertical = x[2] <= tol && (b.on_seabed ? x[2] >= b.bottom - tol : x[2] > b.bottom + tol);
      CFEBI_REQUIRE(lateral && vertical, "body " << f.tag.body << " is not strictly inside its box: node " << id << " ("
                                                 << x[0] << ", " << x[1] << ", " << x[2] << ") vs box [" << b.x_min << ", "
                                                 << b.x_max << "] x [" << b.y_min << ", " << b.y_max << "] x ["
                                                 << b.bottom << ", 0]");
    }
  }
}

/// Throws unless every box has free-surface faces and its side faces reach z = 0.
template <class E>
void check_boxes_pierce(const Mesh<E>& mesh, double tolerance = 1e-9)
{
  const double tol = tolerance * mesh_length_scale(mesh);
  for (int b : box_ids(mesh)) {
    bool free_surface = false;
    double top = -std::numeric_limits<double>::infinity();
    for (const auto& f : mesh.boundary_faces) {
      if (f.tag.body != b) continue;
      if (f.tag.kind == BoundaryKind::free_surface) free_surface = true;
      if (f.tag.kind == BoundaryKind::box_face && f.tag.box_face != BoxFace::bottom)
        for (int id : mesh.face_nodes(f)) top = std::max(top, mesh.nodes[static_cast<std::size_t>(id)][2]);
    }
    CFEBI_REQUIRE(free_surface, "box " << b << " does not pierce the free surface: it has no free-surface faces");
    CFEBI_REQUIRE(std::abs(top) <= tol, "box " << b << " does not pierce the free surface: its side faces reach z = "
                                               << top << ", not 0");
  }
}

/// Throws if the plan rectangles of two boxes overlap.
template <class E>
void check_boxes_disjoint(const Mesh<E>& mesh, double tolerance = 1e-9)
{
  const double tol = tolerance * mesh_length_scale(mesh);
  const auto ids = box_ids(mesh);
  std::vector<BoxExtents> ext;
  for (int b : ids) ext.push_back(box_extents(mesh, b));
  for (std::size_t i = 0; i < ids.size(); ++i)
    for (std::size_t j = i + 1; j < ids.size(); ++j) {
      const BoxExtents &a = ext[i], &b = ext[j];
      const bool apart = a.x_max <= b.x_min + tol || b.x_max <= a.x_min + tol || a.y_max <= b.y_min + tol ||
                         b.y_max <= a.y_min + tol;
      CFEBI_REQUIRE(apart, "boxes " << ids[i] << " and " << ids[j] << " overlap: [" << a.x_min << ", " << a.x_max << "] x ["
                                    << a.y_min << ", " << a.y_max << "] and [" << b.x_min << ", " << b.x_max << "] x ["
                                    << b.y_min << ", " << b.y_max << "]");
    }
}

/// All checks.
template <class E>
void check_mesh(const Mesh<E>& mesh)
{
  check_jacobians(mesh);
  check_conforming(mesh);
  check_box_faces(mesh);
  check_bodies_inside(mesh);
  check_boxes_pierce(mesh);
  check_boxes_disjoint(mesh);
}

/// The longest straight element edge (vertex to vertex, E::edges' first two nodes) of the mesh.
template <class E>
double max_edge(const Mesh<E>& mesh)
{
  double h = 0;
  for (const auto& el : mesh.elements)
    for (const auto& e : E::edges) {
      const auto& p = mesh.nodes[static_cast<std::size_t>(el[static_cast<std::size_t>(e[0])])];
      const auto& q = mesh.nodes[static_cast<std::size_t>(el[static_cast<std::size_t>(e[1])])];
      h = std::max(h, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
    }
  return h;
}

}  // namespace cfebi::mesh
