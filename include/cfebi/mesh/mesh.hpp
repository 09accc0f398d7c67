#pragma once
/// \file
/// The unstructured mesh every part of cfebi works on: node coordinates, element connectivity
/// for one element type E (Hex20, Hex27, Hex8, …), and tagged boundary faces.
///
/// Conventions (docs/theory.md, "Meshes and tags"):
/// - element node numbering is gmsh's (see the element headers); E::faces lists each face's
///   local nodes so that the face map's normal points out of the element;
/// - a BoundaryFace is (element, local face, tag); the tag says which physical boundary the face
///   lies on and, where there are several, which one (body id, box id and box face).

#include <cfebi/core/error.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <type_traits>
#include <string_view>
#include <vector>

namespace cfebi::mesh {

using Point3 = std::array<double, 3>;

/// Physical boundaries of the coupled method (docs/theory.md "Meshes and tags").
enum class BoundaryKind : std::uint8_t {
  body,          ///< wetted body surface S_B; `body` holds the body id
  free_surface,  ///< z = 0 inside a box, S_F
  box_face,      ///< a submerged face of a box, part of S_J; `body` is the box id, `box_face` which
  seabed,        ///< z = −d
  symmetry_x,    ///< the plane x = 0 of a symmetric problem
  symmetry_y,    ///< the plane y = 0 of a symmetric problem
  other          ///< anything else (e.g. the sides of a test tank)
};

/// Faces of a rectangular box, in this order: x = x_min, x = x_max, y = y_min, y = y_max, bottom.
enum class BoxFace : std::uint8_t { x_min, x_max, y_min, y_max, bottom, none };

constexpr std::string_view to_string(BoundaryKind kind)
{
  switch (kind) {
    case BoundaryKind::body: return "body";
    case BoundaryKind::free_surface: return "free_surface";
    case BoundaryKind::box_face: return "box_face";
    case BoundaryKind::seabed: return "seabed";
    case BoundaryKind::symmetry_x: return "symmetry_x";
    case BoundaryKind::symmetry_y: return "symmetry_y";
    case BoundaryKind::other: return "other";
  }
  return "unknown";
}

struct BoundaryTag {
  BoundaryKind kind = BoundaryKind::other;
  int body = 0;                      ///< body id (body faces) or box id (box faces)
  BoxFace box_face = BoxFace::none;  ///< which face of the box, for box faces
  friend bool operator==(const BoundaryTag&, const BoundaryTag&) = default;
};

struct BoundaryFace {
  int element = 0;     ///< index into Mesh::elements
  int local_face = 0;  ///< index into E::faces
  BoundaryTag tag;
};

template <class E>
struct Mesh {
  using Element = E;
  static constexpr int nodes_per_element = E::n_nodes;

  std::vector<Point3> nodes;
  std::vector<std::array<int, E::n_nodes>> elements;
  std::vector<BoundaryFace> boundary_faces;

  int n_nodes() const { return static_cast<int>(nodes.size()); }
  int n_elements() const { return static_cast<int>(elements.size()); }

  /// The coordinates of element e's nodes, in the element's local order.
  std::array<Point3, E::n_nodes> element_nodes(int e) const
  {
    CFEBI_REQUIRE(e >= 0 && e < n_elements(),
                  "element index " << e << " out of range [0, " << n_elements() << ")");
    std::array<Point3, E::n_nodes> x{};
    for (int a = 0; a < E::n_nodes; ++a) x[a] = nodes[elements[e][a]];
    return x;
  }

  /// Global node indices of a boundary face, in the face element's local order.
  auto face_nodes(const BoundaryFace& f) const
  {
    const auto& local = E::faces[f.local_face];
    std::array<int, std::tuple_size_v<std::decay_t<decltype(local)>>> global{};
    for (std::size_t a = 0; a < local.size(); ++a) global[a] = elements[f.element][local[a]];
    return global;
  }

  /// All boundary faces whose tag kind is `kind`.
  std::vector<BoundaryFace> faces_of(BoundaryKind kind) const
  {
    std::vector<BoundaryFace> out;
    for (const auto& f : boundary_faces)
      if (f.tag.kind == kind) out.push_back(f);
    return out;
  }
};

/// The coordinates of element e's nodes in the cell's own space, in the element's local order:
/// the Point3 nodes for a 3D cell; (x, z) for a 2D cell, whose mesh lies in the plane y = 0 with
/// nodes (x, 0, z) (section meshes, docs/theory.md "The two-dimensional method").
template <class E>
std::array<std::array<double, E::dim>, E::n_nodes> cell_coordinates(const Mesh<E>& mesh, int e)
{
  static_assert(E::dim == 2 || E::dim == 3, "cell_coordinates: cells are 2D (x, z) or 3D");
  if constexpr (E::dim == 3) {
    return mesh.element_nodes(e);
  } else {
    const auto x3 = mesh.element_nodes(e);
    std::array<std::array<double, 2>, E::n_nodes> x{};
    for (int a = 0; a < E::n_nodes; ++a) x[a] = {x3[a][0], x3[a][2]};
    return x;
  }
}

/// Appends b's nodes and elements to a, b's nodes that coincide with a's (coordinates equal up to
/// round-off, far below `tolerance`: both are rounded to the lattice of spacing `tolerance`)
/// becoming a's. Boundary faces are not copied: tag the joined mesh's faces afterwards (e.g.
/// tag_boundary). For cells meshed separately that share faces node for node.
template <class E>
void append_merging(Mesh<E>& a, const Mesh<E>& b, double tolerance)
{
  CFEBI_REQUIRE(tolerance > 0 && std::isfinite(tolerance), "merge tolerance " << tolerance << " must be positive");
  using Key = std::array<long long, 3>;
  auto key = [&](const Point3& p) {
    return Key{std::llround(p[0] / tolerance), std::llround(p[1] / tolerance), std::llround(p[2] / tolerance)};
  };
  std::map<Key, int> index;
  for (int i = 0; i < a.n_nodes(); ++i) index.emplace(key(a.nodes[static_cast<std::size_t>(i)]), i);
  std::vector<int> renumber(static_cast<std::size_t>(b.n_nodes()));
  for (int i = 0; i < b.n_nodes(); ++i) {
    const Point3& p = b.nodes[static_cast<std::size_t>(i)];
    const auto [it, inserted] = index.emplace(key(p), a.n_nodes());
    if (inserted) a.nodes.push_back(p);
    renumber[static_cast<std::size_t>(i)] = it->second;
  }
  for (auto element : b.elements) {
    for (int& n : element) n = renumber[static_cast<std::size_t>(n)];
    a.elements.push_back(element);
  }
}

}  // namespace cfebi::mesh
