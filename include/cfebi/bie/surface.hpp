#pragma once
/// \file
/// The boundary S_J as the integral equation sees it: quadratic face elements on the
/// submerged faces of one or more boxes, the potential unknowns (continuous, at the surface
/// nodes) and the flux unknowns (continuous inside each box face, duplicated across box edges so
/// that ∂φ/∂n may jump where the normal turns), with one collocation point per flux unknown.
///
/// docs/theory.md, "The exterior integral equation on S_J", explains the choices. Collocation
/// points of flux unknowns on the rim of a box face (box edges, the waterline z = 0, the seabed)
/// are moved into the face to the reference coordinate ±collocation_shift of an adjacent element,
/// so that every collocation point lies strictly inside a planar face: c(p) = 2π everywhere.
///
/// A fundamental surface of a symmetric problem (docs/theory.md, "Symmetry") ends on the mirror
/// planes x = 0 and/or y = 0 (SymmetryPlanes), which are not rims: the full box face goes on
/// beyond them. Its nodes on a mirror keep their collocation points on the mirror (moved, if on
/// a rim, only along the mirror), so that the mirror completion has a mirror-symmetric set.

#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/element/isoparametric.hpp>
#include <cfebi/mesh/mesh.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <vector>

namespace cfebi::bie {

using Point3 = std::array<double, 3>;

/// The axis and sign of the outward (out of the box, into V2) normal of each box face.
constexpr std::pair<int, double> box_face_normal(mesh::BoxFace f)
{
  switch (f) {
    case mesh::BoxFace::x_min: return {0, -1.0};
    case mesh::BoxFace::x_max: return {0, 1.0};
    case mesh::BoxFace::y_min: return {1, -1.0};
    case mesh::BoxFace::y_max: return {1, 1.0};
    case mesh::BoxFace::bottom: return {2, -1.0};
    case mesh::BoxFace::none: break;
  }
  return {-1, 0.0};
}

/// Checks a set of boxes for the coupled method: each valid, pairwise disjoint (their closed
/// plans may not overlap: two boxes that touch would share a face of S_J). Throws
/// cfebi::invalid_argument naming the pair.
inline void check_boxes(const std::vector<Box>& boxes)
{
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    detail::check_box(boxes[i], "check_boxes");
    for (std::size_t j = 0; j < i; ++j) {
      const Box& a = boxes[i];
      const Box& b = boxes[j];
      const bool apart_x = std::abs(a.center_x - b.center_x) > a.half_x + b.half_x;
      const bool apart_y = std::abs(a.center_y - b.center_y) > a.half_y + b.half_y;
      CFEBI_REQUIRE(apart_x || apart_y, "boxes " << j << " and " << i << " overlap or touch: box " << j
                                                  << " spans x ∈ [" << b.center_x - b.half_x << ", "
                                                  << b.center_x + b.half_x << "], y ∈ [" << b.center_y - b.half_y
                                                  << ", " << b.center_y + b.half_y << "], box " << i << " x ∈ ["
                                                  << a.center_x - a.half_x << ", " << a.center_x + a.half_x
                                                  << "], y ∈ [" << a.center_y - a.half_y << ", "
                                                  << a.center_y + a.half_y << "]");
    }
  }
}

/// The mirror planes x = 0 (x) and y = 0 (y) on which a fundamental surface ends.
struct SymmetryPlanes {
  bool x = false;
  bool y = false;
};

/// One collocation point: where it is, on which element and at which reference point.
struct CollocationPoint {
  Point3 x{};
  int element = 0;
  std::array<double, 2> reference{};
};

template <class FaceElement>
struct BoundarySurface {
  using Face = FaceElement;
  static constexpr int nodes_per_element = FaceElement::n_nodes;

  std::vector<Point3> nodes;                                      ///< potential nodes
  std::vector<std::array<int, FaceElement::n_nodes>> elements;    ///< into `nodes`
  std::vector<int> element_box;                                   ///< box id per element
  std::vector<mesh::BoxFace> element_face;                        ///< box face per element
  std::vector<std::array<int, FaceElement::n_nodes>> element_flux;  ///< flux unknowns per element
  std::vector<CollocationPoint> collocation;                      ///< one per flux unknown
  std::vector<int> mesh_node;  ///< the FE mesh node of each surface node (−1 if none)

  int n_potential() const { return static_cast<int>(nodes.size()); }
  int n_flux() const { return static_cast<int>(collocation.size()); }
  int n_elements() const { return static_cast<int>(elements.size()); }

  element::NodeCoordinates<FaceElement, 3> element_nodes(int e) const
  {
    element::NodeCoordinates<FaceElement, 3> x{};
    for (int a = 0; a < FaceElement::n_nodes; ++a) x[a] = nodes[elements[e][a]];
    return x;
  }
};

namespace detail {

/// Exact-key map from a point to an index, with coordinates rounded to a lattice much finer
/// than any element (nodes of a structured quadratic surface coincide to round-off).
class PointIndex {
 public:
  explicit PointIndex(double scale) : scale_(scale) {}
  int find_or_add(const Point3& p, std::vector<Point3>& points)
  {
    const auto key = std::make_tuple(std::llround(p[0] / scale_), std::llround(p[1] / scale_),
                                     std::llround(p[2] / scale_));
    const auto [it, added] = index_.try_emplace(key, static_cast<int>(points.size()));
    if (added) points.push_back(p);
    return it->second;
  }

 private:
  double scale_;
  std::map<std::tuple<long long, long long, long long>, int> index_;
};

/// Numbers the flux unknowns of a surface whose elements and faces are set: one unknown per
/// (box, box face, surface node); collocation at the node, or moved into an adjacent element
/// when the node lies on the rim of its box face. A node on one of `planes` counts the mirror
/// images of its elements too (that plane is no rim), and if it is on a rim its collocation point
/// moves only in the reference directions that stay on the plane.
template <class F>
void number_flux_unknowns(BoundarySurface<F>& s, double collocation_shift, const SymmetryPlanes& planes = {})
{
  CFEBI_REQUIRE(collocation_shift > 0 && collocation_shift < 1,
                "collocation shift " << collocation_shift << " must lie in (0, 1)");
  // A node is on the rim of its box face if it is not surrounded by elements of that face:
  // count, per (face, node), how many element corners/edges touch it and compare with the
  // interior counts (4 elements at a vertex, 2 at a mid-edge, 1 at a centre node).
  std::map<std::tuple<int, int, int>, int> touches;  // (box, face, node) → element count
  for (int e = 0; e < s.n_elements(); ++e)
    for (int a = 0; a < F::n_nodes; ++a)
      ++touches[{s.element_box[e], static_cast<int>(s.element_face[e]), s.elements[e][a]}];
  std::map<std::tuple<int, int, int>, int> flux_index;
  s.element_flux.assign(s.elements.size(), {});
  s.collocation.clear();
  for (int e = 0; e < s.n_elements(); ++e) {
    const auto x = s.element_nodes(e);
    for (int a = 0; a < F::n_nodes; ++a) {
      const std::tuple<int, int, int> key{s.element_box[e], static_cast<int>(s.element_face[e]),
                                          s.elements[e][a]};
      const auto [it, added] = flux_index.try_emplace(key, s.n_flux());
      s.element_flux[e][a] = it->second;
      if (!added) continue;
      const auto& xi = F::reference_nodes[a];
      const bool vertex = std::abs(xi[0]) == 1 && std::abs(xi[1]) == 1;
      const bool mid_edge = !vertex && (std::abs(xi[0]) == 1 || std::abs(xi[1]) == 1);
      const int interior_count = vertex ? 4 : mid_edge ? 2 : 1;
      CollocationPoint c{s.nodes[s.elements[e][a]], e, xi};
      // On a mirror plane (to round-off relative to the element's size)?
      double extent = 0;
      for (const auto& y : x)
        for (int i = 0; i < 3; ++i) extent = std::max(extent, std::abs(y[i] - x[0][i]));
      const std::array<bool, 2> on_plane{planes.x && std::abs(c.x[0]) <= 1e-9 * extent,
                                         planes.y && std::abs(c.x[1]) <= 1e-9 * extent};
      const int mirrored = (on_plane[0] ? 2 : 1) * (on_plane[1] ? 2 : 1);
      if (touches[key] * mirrored < interior_count) {
        // On the rim: move towards the centre of element e, in every coordinate at ±1 — except,
        // on a mirror, the directions that leave the mirror.
        for (int i = 0; i < 2; ++i) {
          if (std::abs(xi[i]) != 1) continue;
          auto inward = xi;
          inward[i] = 0;
          const Point3 y = element::map<F, 3>(x, inward);
          const Point3 t{y[0] - c.x[0], y[1] - c.x[1], y[2] - c.x[2]};
          const double length = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
          const bool leaves_mirror = (on_plane[0] && std::abs(t[0]) > 0.5 * length) ||
                                     (on_plane[1] && std::abs(t[1]) > 0.5 * length);
          if (!leaves_mirror) c.reference[i] = xi[i] * (1 - collocation_shift);
        }
        c.x = element::map<F, 3>(x, c.reference);
        // keep a point on a mirror exactly on it
        for (int k = 0; k < 2; ++k)
          if (on_plane[k]) c.x[k] = 0.0;
      }
      s.collocation.push_back(c);
    }
  }
}

}  // namespace detail

struct BoxSurfaceOptions {
  double collocation_shift = 1.0 / 3.0;  ///< rim collocation points move to ±(1 − shift)
  int box_id = 0;
  bool closed = false;  ///< also mesh the top face z = 0 (for full-space tests only)
  /// Mesh only the part x ≥ 0 (fundamental.x) and/or y ≥ 0 (fundamental.y) of a box centred on
  /// that plane: the fundamental surface of a symmetric problem; faces on a plane are left out.
  SymmetryPlanes fundamental{};
};

/// The submerged faces of a box (sides, and the bottom unless the box stands on the seabed)
/// divided into quadratic elements of size at most `element_size`; normals point out of the box.
template <class F>
BoundarySurface<F> box_surface(const Box& box, double element_size,
                               const BoxSurfaceOptions& options = {})
{
  detail::check_box(box, "box_surface");
  CFEBI_REQUIRE(std::isfinite(element_size) && element_size > 0,
                "element size " << element_size << " must be positive");
  CFEBI_REQUIRE(!options.fundamental.x || box.center_x == 0,
                "box_surface: a fundamental surface cut at x = 0 needs the box centred on x = 0 (centre x = " << box.center_x << ")");
  CFEBI_REQUIRE(!options.fundamental.y || box.center_y == 0,
                "box_surface: a fundamental surface cut at y = 0 needs the box centred on y = 0 (centre y = " << box.center_y << ")");
  BoundarySurface<F> s;
  const double lo[3] = {options.fundamental.x ? 0.0 : box.center_x - box.half_x,
                        options.fundamental.y ? 0.0 : box.center_y - box.half_y, -box.depth};
  const double hi[3] = {box.center_x + box.half_x, box.center_y + box.half_y, 0.0};
  detail::PointIndex index(1e-9 * element_size);
  auto count = [&](int axis) {
    return std::max(1, static_cast<int>(std::ceil((hi[axis] - lo[axis]) / element_size - 1e-9)));
  };
  std::vector<mesh::BoxFace> faces;
  if (!options.fundamental.x) faces.push_back(mesh::BoxFace::x_min);
  faces.push_back(mesh::BoxFace::x_max);
  if (!options.fundamental.y) faces.push_back(mesh::BoxFace::y_min);
  faces.push_back(mesh::BoxFace::y_max);
  if (!box.to_seabed) faces.push_back(mesh::BoxFace::bottom);
  if (options.closed) faces.push_back(mesh::BoxFace::none);  // the top, z = 0
  for (auto face : faces) {
    const auto [axis, sign] = face == mesh::BoxFace::none ? std::pair{2, 1.0} : box_face_normal(face);
    // Tangent axes (u, v) with e_u × e_v = sign · e_axis, so the face map's normal points out.
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    if (sign < 0) std::swap(u, v);
    const int nu = count(u), nv = count(v);
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        std::array<int, F::n_nodes> conn{};
        for (int a = 0; a < F::n_nodes; ++a) {
          const auto& xi = F::reference_nodes[a];
          Point3 p{};
          p[axis] = sign < 0 ? lo[axis] : hi[axis];
          p[u] = lo[u] + (hi[u] - lo[u]) * (i + 0.5 * (1 + xi[0])) / nu;
          p[v] = lo[v] + (hi[v] - lo[v]) * (j + 0.5 * (1 + xi[1])) / nv;
          conn[a] = index.find_or_add(p, s.nodes);
        }
        s.elements.push_back(conn);
        s.element_box.push_back(options.box_id);
        s.element_face.push_back(face);
      }
  }
  s.mesh_node.assign(s.nodes.size(), -1);
  detail::number_flux_unknowns(s, options.collocation_shift, options.fundamental);
  return s;
}

/// Every element of a box face lies in one axis-aligned plane with the face's outward normal
/// (the integrators rely on it: ∂(1/r)/∂n vanishes on the element that holds the collocation
/// point). Throws cfebi::invalid_argument naming the element.
template <class F>
void check_planar_axis_aligned(const BoundarySurface<F>& s)
{
  std::map<std::pair<int, int>, double> plane;  // (box, face) → coordinate of its plane
  for (int e = 0; e < s.n_elements(); ++e) {
    const auto [axis, sign] = box_face_normal(s.element_face[e]);
    CFEBI_REQUIRE(axis >= 0, "surface element " << e << " has no box face");
    const auto x = s.element_nodes(e);
    double lo = x[0][axis], hi = x[0][axis], extent = 0;
    for (const auto& p : x) {
      lo = std::min(lo, p[axis]);
      hi = std::max(hi, p[axis]);
      for (int i = 0; i < 3; ++i) extent = std::max(extent, std::abs(p[i] - x[0][i]));
    }
    const auto key = std::pair{s.element_box[e], static_cast<int>(s.element_face[e])};
    const auto [it, added] = plane.try_emplace(key, x[0][axis]);
    CFEBI_REQUIRE(hi - lo <= 1e-9 * extent && std::abs(it->second - x[0][axis]) <= 1e-9 * std::max(1.0, std::abs(it->second)),
                  "box " << s.element_box[e] << " face " << static_cast<int>(s.element_face[e]) << ": surface element " << e
                         << " is not in the face's plane " << "xyz"[axis] << " = " << it->second
                         << " (its nodes span " << lo << " … " << hi << ")");
    const auto sp = element::surface_map<F>(x, {0.0, 0.0}, e);
    CFEBI_REQUIRE(sp.unit_normal[axis] * sign > 1 - 1e-9,
                  "box " << s.element_box[e] << " face " << static_cast<int>(s.element_face[e]) << ": surface element " << e
                         << " has normal (" << sp.unit_normal[0] << ", " << sp.unit_normal[1] << ", " << sp.unit_normal[2]
                         << "), not the box face's outward normal");
  }
}

/// The union of the surfaces of several boxes (their nodes are distinct: boxes are disjoint).
template <class F>
BoundarySurface<F> merge(const std::vector<BoundarySurface<F>>& parts, double collocation_shift = 1.0 / 3.0,
                         const SymmetryPlanes& planes = {})
{
  BoundarySurface<F> s;
  for (const auto& p : parts) {
    const int offset = s.n_potential();
    s.nodes.insert(s.nodes.end(), p.nodes.begin(), p.nodes.end());
    s.mesh_node.insert(s.mesh_node.end(), p.mesh_node.begin(), p.mesh_node.end());
    for (auto conn : p.elements) {
      for (int& n : conn) n += offset;
      s.elements.push_back(conn);
    }
    s.element_box.insert(s.element_box.end(), p.element_box.begin(), p.element_box.end());
    s.element_face.insert(s.element_face.end(), p.element_face.begin(), p.element_face.end());
  }
  detail::number_flux_unknowns(s, collocation_shift, planes);
  return s;
}

/// The S_J surface of a finite-element mesh: every boundary face tagged box_face, with the
/// potential unknowns at the mesh's nodes (mesh_node maps them back). A half or quarter mesh (faces
/// tagged symmetry_x / symmetry_y) gives the fundamental surface, with those planes as
/// SymmetryPlanes (faces on them are not box faces, hence not part of S_J).
template <class E>
BoundarySurface<typename E::FaceElement> extract_surface(const mesh::Mesh<E>& m,
                                                         double collocation_shift = 1.0 / 3.0)
{
  using F = typename E::FaceElement;
  BoundarySurface<F> s;
  SymmetryPlanes planes;
  std::map<int, int> surface_node;  // mesh node → surface node
  for (const auto& bf : m.boundary_faces) {
    planes.x = planes.x || bf.tag.kind == mesh::BoundaryKind::symmetry_x;
    planes.y = planes.y || bf.tag.kind == mesh::BoundaryKind::symmetry_y;
    if (bf.tag.kind != mesh::BoundaryKind::box_face) continue;
    CFEBI_REQUIRE(bf.tag.box_face != mesh::BoxFace::none,
                  "boundary face " << bf.local_face << " of element " << bf.element
                                   << " is tagged box_face without saying which face");
    const auto global = m.face_nodes(bf);
    std::array<int, F::n_nodes> conn{};
    for (int a = 0; a < F::n_nodes; ++a) {
      const auto [it, added] = surface_node.try_emplace(global[a], s.n_potential());
      if (added) {
        s.nodes.push_back(m.nodes[global[a]]);
        s.mesh_node.push_back(global[a]);
      }
      conn[a] = it->second;
    }
    s.elements.push_back(conn);
    s.element_box.push_back(bf.tag.body);
    s.element_face.push_back(bf.tag.box_face);
  }
  CFEBI_REQUIRE(!s.elements.empty(), "the mesh has no face tagged box_face");
  check_planar_axis_aligned(s);
  detail::number_flux_unknowns(s, collocation_shift, planes);
  return s;
}

}  // namespace cfebi::bie
