#pragma once
/// \file
/// The mirror completion of a fundamental finite-element mesh: the half or quarter mesh of a
/// symmetric problem and its images under every element of the group, as one mesh of the whole
/// fluid region (docs/theory.md, "Symmetry", "Mirror completion and round-off agreement").
///
/// Node j of the fundamental mesh keeps its number; its image under g is node[g][j] (a node on
/// the mirror of g is its own image). Element e's image under g is element g·n_e + e, made of the
/// image nodes; when det g = −1 its local nodes are reordered by the reflection ξ → −ξ of the
/// reference cell, so that its Jacobian stays positive and E::faces still lists each face with
/// its normal out of the element. Boundary faces follow their elements; box faces keep their
/// BoxFace up to the mirror (x_min ↔ x_max under σ_x, y_min ↔ y_max under σ_y); faces tagged
/// symmetry_x / symmetry_y lie inside the completed region and are dropped. Bodies and boxes
/// that g maps onto another (mirror twins) take that one's id: `bodies` gives π_g on the tag
/// ids (an empty BodyPermutation maps every id onto itself).
///
///   const auto m = mesh::truncated_cylinder<element::Hex20>(1, 1, {.domain = mesh::Domain::quarter});
///   const auto full = symmetry::mirror_complete<symmetry::TwoPlanes>(m.mesh);
///   full.mesh;          // the whole mesh; full.node[g][j] the image of node j under element g

#include <cfebi/core/error.hpp>
#include <cfebi/mesh/mesh.hpp>
#include <cfebi/symmetry/group.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <vector>

namespace cfebi::symmetry {

/// A mirror-completed mesh and its index maps.
template <SymmetryGroup G, class E>
struct MirroredMesh {
  mesh::Mesh<E> mesh;
  /// node[g][j]: the node of `mesh` at g x_j (node[0][j] = j).
  std::array<std::vector<int>, static_cast<std::size_t>(G::order)> node;
  /// For each node of `mesh`, the group element and fundamental node it was made from (the
  /// first g in G::elements order: the identity for fundamental nodes).
  std::vector<std::pair<int, int>> origin;
  /// stabiliser[j]: how many elements of G map fundamental node j onto itself (1, 2 or 4).
  std::vector<int> stabiliser;
};

namespace detail {

/// σ(a): the local node of E at the reference point of node a reflected in ξ (ξ → −ξ).
template <class E>
std::array<int, E::n_nodes> reference_reflection()
{
  std::array<int, E::n_nodes> r{};
  for (int a = 0; a < E::n_nodes; ++a) {
    r[a] = -1;
    const auto& p = E::reference_nodes[a];
    for (int b = 0; b < E::n_nodes; ++b) {
      const auto& q = E::reference_nodes[b];
      bool same = q[0] == -p[0];
      for (int k = 1; k < E::dim; ++k) same = same && q[k] == p[k];
      if (same) r[a] = b;
    }
    CFEBI_REQUIRE(r[a] >= 0, "mirror_complete: element type has no node at the reflected reference point of node " << a);
  }
  return r;
}

/// The local face of E whose node set is the image under the node permutation r of face f's.
template <class E>
int reflected_face(const std::array<int, E::n_nodes>& r, int f)
{
  std::vector<int> image;
  for (int a : E::faces[f]) image.push_back(r[a]);
  std::sort(image.begin(), image.end());
  for (int h = 0; h < E::n_faces; ++h) {
    std::vector<int> nodes(E::faces[h].begin(), E::faces[h].end());
    std::sort(nodes.begin(), nodes.end());
    if (nodes == image) return h;
  }
  CFEBI_REQUIRE(false, "mirror_complete: face " << f << " has no reflected face");
  return -1;
}

inline mesh::BoxFace mirrored_box_face(const Operation& g, mesh::BoxFace f)
{
  using mesh::BoxFace;
  if (g.sx < 0 && (f == BoxFace::x_min || f == BoxFace::x_max)) return f == BoxFace::x_min ? BoxFace::x_max : BoxFace::x_min;
  if (g.sy < 0 && (f == BoxFace::y_min || f == BoxFace::y_max)) return f == BoxFace::y_min ? BoxFace::y_max : BoxFace::y_min;
  return f;
}

}  // namespace detail

/// Checks that `m` is a fundamental mesh of G: every node in the fundamental domain (x ≥ 0 if x = 0
/// is a mirror of G, y ≥ 0 if y = 0 is), and every face tagged symmetry_x / symmetry_y on a mirror
/// of G and on its plane. Throws cfebi::invalid_argument naming the node or face and `where`.
template <SymmetryGroup G, class E>
void check_fundamental_mesh(const mesh::Mesh<E>& m, const char* where)
{
  double scale = 0;
  for (const auto& p : m.nodes) scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  const double tol = 1e-9 * scale;
  for (const auto& f : m.boundary_faces) {
    const bool x = f.tag.kind == mesh::BoundaryKind::symmetry_x, y = f.tag.kind == mesh::BoundaryKind::symmetry_y;
    if (!x && !y) continue;
    const int axis = x ? 0 : 1;
    CFEBI_REQUIRE(has_mirror<G>(axis), where << ": face " << f.local_face << " of element " << f.element << " is tagged "
                                             << mesh::to_string(f.tag.kind) << ", but the symmetry group has no mirror "
                                             << "xy"[axis] << " = 0");
    for (int n : m.face_nodes(f))
      CFEBI_REQUIRE(std::abs(m.nodes[static_cast<std::size_t>(n)][axis]) <= tol,
                    where << ": face " << f.local_face << " of element " << f.element << " is tagged "
                          << mesh::to_string(f.tag.kind) << " but its node " << n << " has " << "xy"[axis] << " = "
                          << m.nodes[static_cast<std::size_t>(n)][axis] << ", not on the plane");
  }
  for (int axis = 0; axis < 2; ++axis) {
    if (!has_mirror<G>(axis)) continue;
    for (int j = 0; j < m.n_nodes(); ++j)
      CFEBI_REQUIRE(m.nodes[static_cast<std::size_t>(j)][axis] >= -tol,
                    where << ": node " << j << " has " << "xy"[axis] << " = " << m.nodes[static_cast<std::size_t>(j)][axis]
                          << " < 0: the mesh must be the part " << "xy"[axis] << " >= 0 of a problem symmetric about "
                          << "xy"[axis] << " = 0");
  }
}

/// The mirror completion of a fundamental mesh (see the file comment). `bodies` (optional) maps
/// the tag ids of bodies and boxes, π_g(b) = bodies.image[g][b]; ids outside its range map onto
/// themselves.
template <SymmetryGroup G, class E>
MirroredMesh<G, E> mirror_complete(const mesh::Mesh<E>& m, const BodyPermutation<G>& bodies = {})
{
  check_fundamental_mesh<G>(m, "mirror_complete");
  if (bodies.n_bodies() > 0) check(bodies);
  MirroredMesh<G, E> out;
  auto& full = out.mesh;
  double scale = 0;
  for (const auto& p : m.nodes) scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  const double lattice = 1e-9 * std::max(scale, 1e-300);
  std::map<std::tuple<long long, long long, long long>, int> index;
  auto key = [&](const Point3& p) {
    return std::make_tuple(std::llround(p[0] / lattice), std::llround(p[1] / lattice), std::llround(p[2] / lattice));
  };
  out.stabiliser.assign(static_cast<std::size_t>(m.n_nodes()), 0);
  for (int g = 0; g < G::order; ++g) {
    const Operation op = G::elements[static_cast<std::size_t>(g)];
    auto& map = out.node[static_cast<std::size_t>(g)];
    map.reserve(static_cast<std::size_t>(m.n_nodes()));
    for (int j = 0; j < m.n_nodes(); ++j) {
      const Point3 y = op.apply(m.nodes[static_cast<std::size_t>(j)]);
      const auto [it, added] = index.try_emplace(key(y), full.n_nodes());
      if (added) {
        full.nodes.push_back(y);
        out.origin.emplace_back(g, j);
      }
      CFEBI_REQUIRE(g != 0 || it->second == j, "mirror_complete: nodes " << it->second << " and " << j << " coincide");
      map.push_back(it->second);
      if (it->second == j) ++out.stabiliser[static_cast<std::size_t>(j)];
    }
  }
  const auto r = detail::reference_reflection<E>();
  const auto map_id = [&](int g, int id) {
    if (bodies.n_bodies() == 0 || id < 0 || id >= bodies.n_bodies()) return id;
    return bodies.image[static_cast<std::size_t>(g)][static_cast<std::size_t>(id)];
  };
  const int ne = m.n_elements();
  full.elements.reserve(static_cast<std::size_t>(G::order * ne));
  for (int g = 0; g < G::order; ++g) {
    const Operation op = G::elements[static_cast<std::size_t>(g)];
    const bool reversed = op.determinant() < 0;
    const auto& map = out.node[static_cast<std::size_t>(g)];
    for (int e = 0; e < ne; ++e) {
      std::array<int, E::n_nodes> conn{};
      for (int a = 0; a < E::n_nodes; ++a)
        conn[a] = map[static_cast<std::size_t>(m.elements[static_cast<std::size_t>(e)][reversed ? r[a] : a])];
      full.elements.push_back(conn);
    }
    for (const auto& f : m.boundary_faces) {
      if (f.tag.kind == mesh::BoundaryKind::symmetry_x || f.tag.kind == mesh::BoundaryKind::symmetry_y) continue;
      mesh::BoundaryFace image = f;
      image.element = g * ne + f.element;
      image.local_face = reversed ? detail::reflected_face<E>(r, f.local_face) : f.local_face;
      if (f.tag.kind != mesh::BoundaryKind::other) image.tag.body = map_id(g, f.tag.body);
      if (f.tag.kind == mesh::BoundaryKind::box_face) image.tag.box_face = detail::mirrored_box_face(op, f.tag.box_face);
      full.boundary_faces.push_back(image);
    }
  }
  return out;
}

}  // namespace cfebi::symmetry
