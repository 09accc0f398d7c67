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
#include <cstdint>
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

}  // namespace cfebi::mesh
