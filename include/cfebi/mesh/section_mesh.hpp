#pragma once
/// \file
/// Meshes of two-dimensional sections in the (x, z) plane (docs/theory.md, "The two-dimensional
/// method"): a body inside the rectangle |x| ≤ b, −h ≤ z ≤ 0 (the box S_J of the 2D coupled method),
/// meshed with quadratic quadrilaterals (Quad8, Quad9). Nodes are stored as Point3 (x, 0, z), the
/// section lying in the plane y = 0; `cell_coordinates` (mesh.hpp) hands the cells (x, z).
///
/// circle_in_rectangle: the fluid between a half-immersed circle of radius a centred at the origin
/// and the rectangle, as one structured 3n × n grid of an O-type map: the tangential index runs
/// clockwise along the wetted arc, from (a, 0) under the body to (−a, 0), and along the rectangle's
/// right side, bottom and left side (three blocks of n cells, split at the arc angles that point to
/// the bottom corners); the radial index runs from the arc (j = 0) to the rectangle (j = n − 1) with
/// x = (1 − v) x_arc(u) + v x_rect(u). Every node lies on its curve (the arc exactly).
///
/// Tags (mesh.hpp): the arc body (body 0), the two free-surface segments a ≤ |x| ≤ b free_surface,
/// the rectangle's sides box_face (box 0, BoxFace::x_min, x_max) and its bottom box_face
/// (BoxFace::bottom) or seabed when the rectangle reaches the seabed (h = d: pass on_seabed).
///
///   auto m = cfebi::mesh::circle_in_rectangle<Quad9>({.radius = 1, .half_width = 2, .depth = 2, .n = 8});

#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/mesh/mesh.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace cfebi::mesh {

struct CircleInRectangle {
  double radius = 1;       ///< a, the circle's centre at the origin (half immersed)
  double half_width = 2;   ///< b > a: the rectangle is |x| ≤ b
  double depth = 2;        ///< h > a: the rectangle's bottom at z = −h
  int n = 4;               ///< cells per block side: 3n × n cells in all
  bool on_seabed = false;  ///< the bottom z = −h is the seabed (tag seabed, not part of S_J)
};

template <class E>
Mesh<E> circle_in_rectangle(const CircleInRectangle& s)
{
  static_assert(E::dim == 2 && E::degree == 2, "circle_in_rectangle: the element must be a quadratic quadrilateral");
  CFEBI_REQUIRE(s.radius > 0 && std::isfinite(s.radius), "radius " << s.radius << " must be positive");
  CFEBI_REQUIRE(s.half_width > s.radius && std::isfinite(s.half_width),
                "half width " << s.half_width << " must exceed the radius " << s.radius);
  CFEBI_REQUIRE(s.depth > s.radius && std::isfinite(s.depth), "box depth " << s.depth << " must exceed the radius " << s.radius);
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
    return Point3{(1 - v) * arc[0] + v * outer[0], 0.0, (1 - v) * arc[1] + v * outer[1]};
  };

  const long lattice_i = p * nt + 1L;
  std::vector<int> id(static_cast<std::size_t>(lattice_i * (p * nr + 1L)), -1);
  Mesh<E> mesh;
  for (int j = 0; j < nr; ++j)
    for (int i = 0; i < nt; ++i) {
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
      const int e = mesh.n_elements();
      mesh.elements.push_back(conn);
      // quadrilateral faces 0 … 3 are ξ = −1, +1, η = −1, +1 (element.hpp); ξ runs clockwise, η outward
      if (i == 0) mesh.boundary_faces.push_back({e, 0, {BoundaryKind::free_surface, 0, BoxFace::none}});
      if (i == nt - 1) mesh.boundary_faces.push_back({e, 1, {BoundaryKind::free_surface, 0, BoxFace::none}});
      if (j == 0) mesh.boundary_faces.push_back({e, 2, {BoundaryKind::body, 0, BoxFace::none}});
      if (j == nr - 1) {
        const int block = i / s.n;
        BoundaryTag tag{BoundaryKind::box_face, 0, block == 0 ? BoxFace::x_max : block == 1 ? BoxFace::bottom : BoxFace::x_min};
        if (block == 1 && s.on_seabed) tag = {BoundaryKind::seabed, 0, BoxFace::none};
        mesh.boundary_faces.push_back({e, 3, tag});
      }
    }
  return mesh;
}

}  // namespace cfebi::mesh
