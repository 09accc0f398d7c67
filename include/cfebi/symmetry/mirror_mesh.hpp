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
#include <string>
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

}  // namespace detail

namespace detail {
using LatticeKey = std::tuple<long long, long long, long long>;
inline LatticeKey lattice_key(const Point3& p, double lattice)
{
  return {std::llround(p[0] / lattice), std::llround(p[1] / lattice), std::llround(p[2] / lattice)};
}
template <class E>
double mesh_scale(const mesh::Mesh<E>& m)
{
  double scale = 0;
  for (const auto& p : m.nodes) scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  return std::max(scale, 1e-300);
}
template <class Points>
Point3 centroid(const Points& x)
{
  Point3 c{0, 0, 0};
  for (const auto& p : x)
    for (int k = 0; k < 3; ++k) c[k] += p[k] / static_cast<double>(x.size());
  return c;
}
}  // namespace detail

/// Checks that `m` is a fundamental mesh of G: every node in the fundamental domain (x ≥ 0 if x = 0
/// is a mirror of G, y ≥ 0 if y = 0 is), and every face tagged symmetry_x / symmetry_y on a mirror
/// of G and on its plane. Throws cfebi::invalid_argument naming the node or face and `where`.
template <SymmetryGroup G, class E>
void check_fundamental_mesh(const mesh::Mesh<E>& m, const char* where)
{
  const double tol = 1e-9 * detail::mesh_scale(m);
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
/// the body ids, π_g(b) = bodies.image[g][b], and `boxes` the box ids (empty: as `bodies`, box b
/// holding body b); ids outside their range map onto themselves.
template <SymmetryGroup G, class E>
MirroredMesh<G, E> mirror_complete(const mesh::Mesh<E>& m, const BodyPermutation<G>& bodies = {},
                                   const BodyPermutation<G>& boxes = {})
{
  check_fundamental_mesh<G>(m, "mirror_complete");
  if (bodies.n_bodies() > 0) check(bodies);
  if (boxes.n_bodies() > 0) check(boxes);
  MirroredMesh<G, E> out;
  auto& full = out.mesh;
  const double lattice = 1e-9 * detail::mesh_scale(m);
  std::map<detail::LatticeKey, int> index;
  auto key = [&](const Point3& p) { return detail::lattice_key(p, lattice); };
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
  const auto map_id = [&](int g, int id, bool body) {
    const BodyPermutation<G>& p = body || boxes.n_bodies() == 0 ? bodies : boxes;
    if (p.n_bodies() == 0 || id < 0 || id >= p.n_bodies()) return id;
    return p.image[static_cast<std::size_t>(g)][static_cast<std::size_t>(id)];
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
      if (f.tag.kind != mesh::BoundaryKind::other)
        image.tag.body = map_id(g, f.tag.body, f.tag.kind == mesh::BoundaryKind::body);
      if (f.tag.kind == mesh::BoundaryKind::box_face) image.tag.box_face = mirror_box_face(op, f.tag.box_face);
      full.boundary_faces.push_back(image);
    }
  }
  return out;
}

/// Whether a whole mesh is its own image in the mirror x = 0 (axis 0) or y = 0 (axis 1), and
/// if so which body (and box) each body id maps onto. Nodes, elements (by centroid) and tagged
/// boundary faces must all have images, a face's image carrying the same kind of tag (box faces
/// with the mirrored BoxFace) and one id always mapping onto one id.
struct MirrorMatch {
  bool symmetric = false;
  int breaking_body = -1;    ///< the tag id of a body (or box) whose faces have no image, or −1
  std::string reason;        ///< why not, for a message
  std::map<int, int> image;      ///< body id → the id of its mirror image
  std::map<int, int> box_image;  ///< box id (box faces, free surface, seabed) → its image's
};


template <class E>
MirrorMatch find_mirror(const mesh::Mesh<E>& m, int axis)
{
  CFEBI_REQUIRE(axis == 0 || axis == 1, "find_mirror: axis " << axis << " is neither 0 (x = 0) nor 1 (y = 0)");
  const Operation op = axis == 0 ? Operation{-1, 1} : Operation{1, -1};
  const double lattice = 1e-9 * detail::mesh_scale(m);
  MirrorMatch out;
  const char plane = "xy"[axis];
  // boundary faces, body by body first, so that the message can name the body
  struct FaceInfo {
    mesh::BoundaryKind kind;
    int id;
    mesh::BoxFace box_face;
  };
  std::map<detail::LatticeKey, FaceInfo> faces;
  std::vector<std::pair<Point3, FaceInfo>> list;
  for (const auto& f : m.boundary_faces) {
    if (f.tag.kind == mesh::BoundaryKind::symmetry_x || f.tag.kind == mesh::BoundaryKind::symmetry_y) {
      out.reason = "it is already a half or quarter mesh (faces tagged " + std::string(mesh::to_string(f.tag.kind)) + ")";
      return out;
    }
    std::vector<Point3> x;
    for (int n : m.face_nodes(f)) x.push_back(m.nodes[static_cast<std::size_t>(n)]);
    const Point3 c = detail::centroid(x);
    const FaceInfo info{f.tag.kind, f.tag.body, f.tag.box_face};
    faces.emplace(detail::lattice_key(c, lattice), info);
    list.emplace_back(c, info);
  }
  for (const auto& [c, info] : list) {
    const auto it = faces.find(detail::lattice_key(op.apply(c), lattice));
    const bool has_id = info.kind != mesh::BoundaryKind::other;
    const bool found = it != faces.end() && it->second.kind == info.kind &&
                       (info.kind != mesh::BoundaryKind::box_face || it->second.box_face == mirror_box_face(op, info.box_face));
    if (!found) {
      out.breaking_body = has_id ? info.id : -1;
      out.reason = "the " + std::string(mesh::to_string(info.kind)) + " face at (" + std::to_string(c[0]) + ", " +
                   std::to_string(c[1]) + ", " + std::to_string(c[2]) + ") has no mirror image in " + plane + " = 0";
      return out;
    }
    if (!has_id) continue;
    const bool body = info.kind == mesh::BoundaryKind::body;
    auto& image = body ? out.image : out.box_image;
    const auto [at, added] = image.try_emplace(info.id, it->second.id);
    if (!added && at->second != it->second.id) {
      out.breaking_body = info.id;
      out.reason = std::string("the faces of ") + (body ? "body " : "box ") + std::to_string(info.id) +
                   " have images on two different " + (body ? "bodies" : "boxes") + " in " + plane + " = 0";
      return out;
    }
  }
  // nodes and elements
  std::map<detail::LatticeKey, int> nodes;
  for (int j = 0; j < m.n_nodes(); ++j) nodes.emplace(detail::lattice_key(m.nodes[static_cast<std::size_t>(j)], lattice), j);
  for (int j = 0; j < m.n_nodes(); ++j)
    if (!nodes.count(detail::lattice_key(op.apply(m.nodes[static_cast<std::size_t>(j)]), lattice))) {
      const auto& p = m.nodes[static_cast<std::size_t>(j)];
      out.reason = "node " + std::to_string(j) + " at (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
                   std::to_string(p[2]) + ") has no mirror image in " + plane + " = 0";
      return out;
    }
  std::map<detail::LatticeKey, int> elements;
  for (int e = 0; e < m.n_elements(); ++e) elements.emplace(detail::lattice_key(detail::centroid(m.element_nodes(e)), lattice), e);
  for (int e = 0; e < m.n_elements(); ++e)
    if (!elements.count(detail::lattice_key(op.apply(detail::centroid(m.element_nodes(e))), lattice))) {
      out.reason = "element " + std::to_string(e) + " has no mirror image in " + plane + " = 0";
      return out;
    }
  out.symmetric = true;
  return out;
}

/// The permutations of G on the body ids and on the box ids of a whole mesh symmetric under G
/// (one find_mirror per mirror of G); ids 0 … max id, unused ids mapped onto themselves. Usually
/// box b holds body b and the two are equal; a box around several bodies makes them differ.
template <SymmetryGroup G>
struct MeshPermutations {
  BodyPermutation<G> bodies, boxes;
};

template <SymmetryGroup G, class E>
MeshPermutations<G> mesh_permutations(const mesh::Mesh<E>& m)
{
  int max_id = 0;
  for (const auto& f : m.boundary_faces) max_id = std::max(max_id, f.tag.body);
  std::array<MirrorMatch, 2> match;
  for (int axis = 0; axis < 2; ++axis) {
    if (!has_mirror<G>(axis)) continue;
    match[static_cast<std::size_t>(axis)] = find_mirror(m, axis);
    CFEBI_REQUIRE(match[static_cast<std::size_t>(axis)].symmetric,
                  "mesh_permutations: the mesh is not symmetric about " << "xy"[axis] << " = 0: "
                                                                        << match[static_cast<std::size_t>(axis)].reason);
  }
  auto permutation = [&](bool boxes) {
    auto through = [&](int axis, int id) {
      const auto& map = boxes ? match[static_cast<std::size_t>(axis)].box_image : match[static_cast<std::size_t>(axis)].image;
      const auto it = map.find(id);
      return it == map.end() ? id : it->second;
    };
    BodyPermutation<G> p;
    for (int g = 0; g < G::order; ++g) {
      const Operation op = G::elements[static_cast<std::size_t>(g)];
      for (int id = 0; id <= max_id; ++id) {
        int image = id;
        if (op.sx < 0) image = through(0, image);
        if (op.sy < 0) image = through(1, image);
        p.image[static_cast<std::size_t>(g)].push_back(image);
      }
    }
    check(p);
    return p;
  };
  return {permutation(false), permutation(true)};
}

/// The fundamental part of a whole mesh symmetric under G: the elements in x ≥ 0 (if x = 0 is a
/// mirror of G) and y ≥ 0, their boundary faces, and their faces on the planes tagged symmetry_x /
/// symmetry_y. Elements must not cross a plane (a mesh made by mirror_complete, or by the shape
/// generators, never does).
template <SymmetryGroup G, class E>
mesh::Mesh<E> fundamental_part(const mesh::Mesh<E>& m)
{
  const double tol = 1e-9 * detail::mesh_scale(m);
  mesh::Mesh<E> out;
  std::vector<int> node(static_cast<std::size_t>(m.n_nodes()), -1), element(static_cast<std::size_t>(m.n_elements()), -1);
  for (int e = 0; e < m.n_elements(); ++e) {
    const auto x = m.element_nodes(e);
    const Point3 c = detail::centroid(x);
    bool inside = true;
    for (int axis = 0; axis < 2; ++axis) {
      if (!has_mirror<G>(axis)) continue;
      if (c[axis] < 0) inside = false;
      for (const auto& p : x)
        CFEBI_REQUIRE((p[axis] >= -tol) == (c[axis] >= 0) || std::abs(p[axis]) <= tol,
                      "fundamental_part: element " << e << " crosses the plane " << "xy"[axis] << " = 0");
    }
    if (!inside) continue;
    element[static_cast<std::size_t>(e)] = out.n_elements();
    std::array<int, E::n_nodes> conn{};
    for (int a = 0; a < E::n_nodes; ++a) {
      int& n = node[static_cast<std::size_t>(m.elements[static_cast<std::size_t>(e)][a])];
      if (n < 0) {
        n = out.n_nodes();
        out.nodes.push_back(m.nodes[static_cast<std::size_t>(m.elements[static_cast<std::size_t>(e)][a])]);
      }
      conn[a] = n;
    }
    out.elements.push_back(conn);
  }
  CFEBI_REQUIRE(out.n_elements() > 0, "fundamental_part: no element lies in the fundamental domain");
  std::map<std::pair<int, int>, bool> tagged;
  for (const auto& f : m.boundary_faces) {
    const int e = element[static_cast<std::size_t>(f.element)];
    if (e < 0) continue;
    mesh::BoundaryFace g = f;
    g.element = e;
    out.boundary_faces.push_back(g);
    tagged[{e, f.local_face}] = true;
  }
  for (int e = 0; e < out.n_elements(); ++e)
    for (int lf = 0; lf < E::n_faces; ++lf) {
      if (tagged.count({e, lf})) continue;
      for (int axis = 0; axis < 2; ++axis) {
        if (!has_mirror<G>(axis)) continue;
        bool on = true;
        for (int a : E::faces[lf]) on = on && std::abs(out.nodes[static_cast<std::size_t>(out.elements[static_cast<std::size_t>(e)][a])][axis]) <= tol;
        if (on)
          out.boundary_faces.push_back(
              {e, lf, {axis == 0 ? mesh::BoundaryKind::symmetry_x : mesh::BoundaryKind::symmetry_y, 0, mesh::BoxFace::none}});
      }
    }
  return out;
}

}  // namespace cfebi::symmetry
