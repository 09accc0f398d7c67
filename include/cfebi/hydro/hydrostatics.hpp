#pragma once
/// \file
/// Hydrostatics of floating bodies from their wetted faces in a Mesh: submerged volume V, centre
/// of buoyancy B, waterplane area A_w and its moments, and the restoring matrix C.
///
/// With n the body normal (out of the body into the fluid; the element faces' normal points the
/// other way, out of the fluid) and S_B the wetted faces, the divergence theorem over the
/// submerged volume, closed by the waterplane W (z = 0, n = +e_z), gives
///
///   V = ∫_SB z n_z dS,   V x_B = ∫_SB x z n_z dS,   V y_B = ∫_SB y z n_z dS,   V z_B = ∫_SB z²/2 n_z dS,
///   ∫_W f(x, y) dA = −∫_SB f(x, y) n_z dS   for f = 1, x, y, x², y², xy.
///
/// Each integrand is a polynomial on a quadratic face (degree ≤ 7 per variable for the x² n_z
/// terms), so the 4×4 Gauss rule integrates it exactly on the discrete geometry; the only error is
/// the geometric one of the quadratic faces. A mesh of part of a mirror-symmetric body (faces
/// tagged symmetry_x / symmetry_y present) is integrated over its mirror images too, so the
/// results are always those of the whole body.
///
/// Restoring matrix (about the reference point r; primes are coordinates relative to r, m the
/// mass, G the centre of gravity, ρ the density, g gravity), rows/columns surge … yaw:
///
///   C33 = ρg A_w            C34 = C43 = ρg ∫y' dA     C35 = C53 = −ρg ∫x' dA
///   C44 = ρg (∫y'² dA + V z_B') − m g z_G'            C45 = C54 = −ρg ∫x'y' dA
///   C55 = ρg (∫x'² dA + V z_B') − m g z_G'
///   C46 = −ρg V x_B' + m g x_G'                        C56 = −ρg V y_B' + m g y_G'
///
/// all other entries 0 (C64 = C65 = 0: C is not symmetric unless B and G are on one vertical).
/// Defaults for a freely floating body: m = ρV, G = B (the gravitational and buoyancy moments
/// then cancel in C44, C55; give G for a real body), r = (x_B, y_B, 0).
///
/// A body standing on the seabed is not closed by its wetted faces and the waterplane (its
/// footprint is missing): hydrostatics() refuses it; element_volume and free_surface_area give
/// its volume and waterplane from the fluid mesh instead.

#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/mesh/mesh.hpp>
#include <cfebi/mesh/quality.hpp>
#include <cfebi/quadrature/tensor_rule.hpp>

#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <vector>

namespace cfebi::hydro {

using mesh::Point3;

/// What the user knows of a body's mass; unset members take the defaults of the file comment.
struct MassProperties {
  std::optional<double> mass;
  std::optional<Point3> centre_of_gravity;
  std::optional<Point3> reference_point;
};

struct Hydrostatics {
  int body = 0;
  double volume = 0;                        ///< V
  Point3 centre_of_buoyancy{};              ///< B (global coordinates)
  double waterplane_area = 0;               ///< A_w
  std::array<double, 2> centre_of_flotation{};  ///< centroid of the waterplane (global)
  /// Waterplane moments about the reference point: ∫x' dA, ∫y' dA, ∫x'² dA, ∫y'² dA, ∫x'y' dA.
  double first_moment_x = 0, first_moment_y = 0;
  double second_moment_xx = 0, second_moment_yy = 0, second_moment_xy = 0;
  double mass = 0;
  Point3 centre_of_gravity{};
  Point3 reference_point{};
  std::array<std::array<double, 6>, 6> restoring{};  ///< C, rows and columns surge … yaw
};

namespace detail {

/// The mirror images of a point that a symmetric mesh stands for: (sx, sy) sign pairs.
template <class E>
std::vector<std::array<double, 2>> images(const mesh::Mesh<E>& m)
{
  bool sx = false, sy = false;
  for (const auto& f : m.boundary_faces) {
    sx = sx || f.tag.kind == mesh::BoundaryKind::symmetry_x;
    sy = sy || f.tag.kind == mesh::BoundaryKind::symmetry_y;
  }
  std::vector<std::array<double, 2>> out{{1.0, 1.0}};
  if (sx) out.push_back({-1.0, 1.0});
  if (sy) out.push_back({1.0, -1.0});
  if (sx && sy) out.push_back({-1.0, -1.0});
  return out;
}

/// Raw moments of one body: V, ∫x z n_z, ∫y z n_z, ∫z²/2 n_z, and over the waterplane
/// ∫1, ∫x, ∫y, ∫x², ∫y², ∫xy (global coordinates).
struct RawMoments {
  double v = 0, vx = 0, vy = 0, vz = 0;
  double a = 0, ax = 0, ay = 0, axx = 0, ayy = 0, axy = 0;
};

template <class E, class Rule = quadrature::GaussQuad<4>>
std::map<int, RawMoments> raw_moments(const mesh::Mesh<E>& m)
{
  using F = typename E::FaceElement;
  const auto imgs = images(m);
  std::map<int, RawMoments> out;
  for (const auto& face : m.boundary_faces) {
    if (face.tag.kind != mesh::BoundaryKind::body) continue;
    RawMoments& r = out[face.tag.body];
    const auto ids = m.face_nodes(face);
    for (int q = 0; q < Rule::n_points; ++q) {
      const auto n = F::shape(Rule::points[q]);
      const auto g = F::gradients(Rule::points[q]);
      Point3 x{}, ts{}, tt{};
      for (int a = 0; a < F::n_nodes; ++a) {
        const Point3& p = m.nodes[static_cast<std::size_t>(ids[static_cast<std::size_t>(a)])];
        for (int i = 0; i < 3; ++i) {
          x[i] += n[a] * p[i];
          ts[i] += g[a][0] * p[i];
          tt[i] += g[a][1] * p[i];
        }
      }
      // body normal = −(face normal); only its z component enters
      const double nz = -(ts[0] * tt[1] - ts[1] * tt[0]) * Rule::weights[q];
      for (const auto& s : imgs) {
        const double X = s[0] * x[0], Y = s[1] * x[1], Z = x[2];
        r.v += Z * nz;
        r.vx += X * Z * nz;
        r.vy += Y * Z * nz;
        r.vz += 0.5 * Z * Z * nz;
        r.a -= nz;
        r.ax -= X * nz;
        r.ay -= Y * nz;
        r.axx -= X * X * nz;
        r.ayy -= Y * Y * nz;
        r.axy -= X * Y * nz;
      }
    }
  }
  return out;
}

}  // namespace detail

/// The ids of the bodies that stand on the seabed: a body node on the level of a seabed face of
/// the same box (their wetted faces do not close their volume; such bodies are held fixed).
template <class E>
std::vector<int> bodies_on_seabed(const mesh::Mesh<E>& m)
{
  const double tol = 1e-9 * mesh::mesh_length_scale(m);
  std::map<int, double> seabed;
  for (const auto& f : m.boundary_faces)
    if (f.tag.kind == mesh::BoundaryKind::seabed) seabed[f.tag.body] = m.nodes[static_cast<std::size_t>(m.face_nodes(f)[0])][2];
  std::set<int> out;
  for (const auto& f : m.boundary_faces) {
    if (f.tag.kind != mesh::BoundaryKind::body) continue;
    const auto it = seabed.find(f.tag.body);
    if (it == seabed.end()) continue;
    for (int id : m.face_nodes(f))
      if (!(m.nodes[static_cast<std::size_t>(id)][2] > it->second + tol)) out.insert(f.tag.body);
  }
  return {out.begin(), out.end()};
}

/// Hydrostatics of every body of the mesh (see the file comment), in increasing body id.
/// `bodies` gives the mass properties of some bodies by id.
template <class E>
std::vector<Hydrostatics> hydrostatics(const mesh::Mesh<E>& m, double density, double gravity = default_gravity,
                                       const std::map<int, MassProperties>& bodies = {})
{
  CFEBI_REQUIRE(density > 0 && std::isfinite(density), "density " << density << " must be positive");
  CFEBI_REQUIRE(gravity > 0 && std::isfinite(gravity), "gravity " << gravity << " must be positive");
  for (int id : bodies_on_seabed(m))
    CFEBI_REQUIRE(false, "body " << id << " stands on the seabed: its wetted faces do not close its volume "
                                        "(use element_volume and free_surface_area)");
  for (const auto& [id, p] : bodies)
    CFEBI_REQUIRE(!p.mass || (*p.mass > 0 && std::isfinite(*p.mass)), "body " << id << ": mass " << *p.mass
                                                                             << " must be positive");
  const auto raw = detail::raw_moments(m);
  for (const auto& [id, p] : bodies)
    CFEBI_REQUIRE(raw.count(id) == 1, "mass properties given for body " << id << ", which has no wetted faces");
  std::vector<Hydrostatics> out;
  const double rg = density * gravity;
  for (const auto& [id, r] : raw) {
    CFEBI_REQUIRE(r.v > 0, "body " << id << " has non-positive submerged volume " << r.v
                                   << " (are its faces oriented with the normal out of the fluid?)");
    CFEBI_REQUIRE(r.a > 0, "body " << id << " has non-positive waterplane area " << r.a
                                   << " (a body must pierce the free surface)");
    Hydrostatics h;
    h.body = id;
    h.volume = r.v;
    h.centre_of_buoyancy = {r.vx / r.v, r.vy / r.v, r.vz / r.v};
    h.waterplane_area = r.a;
    h.centre_of_flotation = {r.ax / r.a, r.ay / r.a};
    const auto it = bodies.find(id);
    const MassProperties p = it == bodies.end() ? MassProperties{} : it->second;
    h.mass = p.mass.value_or(density * r.v);
    h.centre_of_gravity = p.centre_of_gravity.value_or(h.centre_of_buoyancy);
    h.reference_point = p.reference_point.value_or(Point3{h.centre_of_buoyancy[0], h.centre_of_buoyancy[1], 0.0});
    const double xr = h.reference_point[0], yr = h.reference_point[1], zr = h.reference_point[2];
    h.first_moment_x = r.ax - xr * r.a;
    h.first_moment_y = r.ay - yr * r.a;
    h.second_moment_xx = r.axx - 2 * xr * r.ax + xr * xr * r.a;
    h.second_moment_yy = r.ayy - 2 * yr * r.ay + yr * yr * r.a;
    h.second_moment_xy = r.axy - xr * r.ay - yr * r.ax + xr * yr * r.a;
    const double xb = h.centre_of_buoyancy[0] - xr, yb = h.centre_of_buoyancy[1] - yr, zb = h.centre_of_buoyancy[2] - zr;
    const double xg = h.centre_of_gravity[0] - xr, yg = h.centre_of_gravity[1] - yr, zg = h.centre_of_gravity[2] - zr;
    auto& c = h.restoring;
    const double mg = h.mass * gravity;
    c[2][2] = rg * h.waterplane_area;
    c[2][3] = c[3][2] = rg * h.first_moment_y;
    c[2][4] = c[4][2] = -rg * h.first_moment_x;
    c[3][3] = rg * (h.second_moment_yy + r.v * zb) - mg * zg;
    c[3][4] = c[4][3] = -rg * h.second_moment_xy;
    c[3][5] = -rg * r.v * xb + mg * xg;
    c[4][4] = rg * (h.second_moment_xx + r.v * zb) - mg * zg;
    c[4][5] = -rg * r.v * yb + mg * yg;
    out.push_back(h);
  }
  return out;
}

/// Volume of the fluid elements, ∫ det J dξ with the 3×3×3 Gauss rule (exact for quadratic
/// hexahedra), over the mesh as it is (no mirror images).
template <class E, class Rule = quadrature::GaussHex<3>>
double element_volume(const mesh::Mesh<E>& m)
{
  long double v = 0;  // many small positive terms: accumulate in extended precision
  for (int e = 0; e < m.n_elements(); ++e)
    for (int q = 0; q < Rule::n_points; ++q)
      v += Rule::weights[q] * mesh::detail::det(mesh::detail::jacobian_columns(m, e, Rule::points[q]));
  return static_cast<double>(v);
}

/// Area of the faces of one kind (e.g. free_surface) of box / body `id`, over the mesh as it is.
template <class E, class Rule = quadrature::GaussQuad<4>>
double tagged_area(const mesh::Mesh<E>& m, mesh::BoundaryKind kind, int id)
{
  using F = typename E::FaceElement;
  double area = 0;
  for (const auto& face : m.boundary_faces) {
    if (face.tag.kind != kind || face.tag.body != id) continue;
    const auto ids = m.face_nodes(face);
    for (int q = 0; q < Rule::n_points; ++q) {
      const auto g = F::gradients(Rule::points[q]);
      Point3 ts{}, tt{};
      for (int a = 0; a < F::n_nodes; ++a)
        for (int i = 0; i < 3; ++i) {
          ts[i] += g[a][0] * m.nodes[static_cast<std::size_t>(ids[static_cast<std::size_t>(a)])][i];
          tt[i] += g[a][1] * m.nodes[static_cast<std::size_t>(ids[static_cast<std::size_t>(a)])][i];
        }
      area += Rule::weights[q] * mesh::detail::norm(mesh::detail::cross(ts, tt));
    }
  }
  return area;
}

/// Displaced volume and waterplane area of the body in a one-box mesh, from the fluid mesh:
/// (box volume − element volume) and (box top area − free-surface area), times the number of
/// mirror images. Works for bodies on the seabed too.
template <class E>
std::array<double, 2> volume_and_waterplane_from_fluid(const mesh::Mesh<E>& m, int box = 0)
{
  const auto b = mesh::box_extents(m, box);
  const double n_images = static_cast<double>(detail::images(m).size());
  const double top = (b.x_max - b.x_min) * (b.y_max - b.y_min) / n_images;
  const double v = top * (-b.bottom) - element_volume(m);
  const double a = top - tagged_area(m, mesh::BoundaryKind::free_surface, box);
  return {n_images * v, n_images * a};
}

}  // namespace cfebi::hydro
