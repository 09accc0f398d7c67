#pragma once
/// \file
/// Block-structured meshing: hexahedral blocks mapped by transfinite interpolation, cut into
/// quadratic (or linear) hexahedra, with nodes shared across blocks.
///
/// A Block is the image of the reference cube [−1, 1]³ (coordinates u, v, w) under the
/// Gordon–Hall transfinite map built from its 8 vertices, 12 edges and 6 faces:
///
///   x(u,v,w) = Σ_faces φ(face) F(face)  −  Σ_edges φφ(edge) E(edge)  +  Σ_vertices φφφ V,
///
/// φ₋(t) = (1 − t)/2 and φ₊(t) = (1 + t)/2 the linear blends. A face point F is the Coons patch
/// of the face's 4 edges, projected onto the face's Surface when it has one (plane, cylinder,
/// sphere); an edge is a straight line or a circular arc parametrised uniformly in length. The
/// map reproduces every edge and face exactly, so blocks that share an edge or a face (with the
/// same curves and surfaces) share their nodes.
///
/// Vertices are numbered as the Hex8 / gmsh vertices: 0(−,−,−) 1(+,−,−) 2(+,+,−) 3(−,+,−)
/// 4(−,−,+) 5(+,−,+) 6(+,+,+) 7(−,+,+) in (u, v, w). Faces are numbered as the elements' faces:
/// 0: u = −1, 1: u = +1, 2: v = −1, 3: v = +1, 4: w = −1, 5: w = +1.
///
/// Each direction d has n_cells[d] cells; grading[d] is the ratio (last cell)/(first cell) of a
/// geometric progression in the parameter (1 = uniform). A quadratic element's mid-edge node sits
/// at the parameter midpoint of its cell, so on an arc it sits at the mid-angle.
///
/// mesh_blocks<E>(blocks) cuts every block into n_cells[0]·n_cells[1]·n_cells[2] elements of type
/// E (any element whose reference nodes have coordinates in {−1, 0, 1}: Hex8, Hex20, Hex27),
/// element (i, j, k) of a block taking node a from the parameter lattice point
/// (2i + 1 + ξ_a, 2j + 1 + η_a, 2k + 1 + ζ_a) of that block; nodes of different blocks closer than
/// `merge_tolerance` are merged. Blocks that meet must therefore have matching cell counts and
/// grading along the shared edges: two blocks that share a whole face (its 4 corners) but not
/// all the nodes on it are refused with an error naming both blocks.
/// Boundary faces are then found and tagged by tag_boundary with a classifier (BoxClassifier for
/// a body in a box).

#include <cfebi/core/error.hpp>
#include <cfebi/mesh/mesh.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace cfebi::mesh {

namespace detail {
inline Point3 add(const Point3& a, const Point3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Point3 sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Point3 scale(double s, const Point3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Point3& a) { return std::sqrt(dot(a, a)); }
inline Point3 cross(const Point3& a, const Point3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double distance(const Point3& a, const Point3& b) { return norm(sub(a, b)); }

/// Vertex index of the corner with sign bits (iu, iv, iw) ∈ {0, 1}³ (0 = −1, 1 = +1).
constexpr int corner(int iu, int iv, int iw)
{
  constexpr int table[2][2][2] = {{{0, 4}, {3, 7}}, {{1, 5}, {2, 6}}};
  return table[iu][iv][iw];
}
/// The two directions other than d, increasing.
constexpr std::array<int, 2> others(int d) { return d == 0 ? std::array{1, 2} : d == 1 ? std::array{0, 2} : std::array{0, 1}; }
/// Edge index 4d + a + 2b of the edge along d whose other two coordinates have sign bits a, b.
constexpr int edge_index(int d, const std::array<int, 3>& bits)
{
  const auto o = others(d);
  return 4 * d + bits[o[0]] + 2 * bits[o[1]];
}
}  // namespace detail

/// A block edge: a straight segment or a circular arc (less than a half circle) from `start` to
/// `end` about `center`; parameter s ∈ [−1, 1], uniform in length.
struct Curve {
  enum class Kind : std::uint8_t { line, arc };
  Kind kind = Kind::line;
  Point3 start{}, end{}, center{};

  static Curve line(const Point3& a, const Point3& b) { return {Kind::line, a, b, {}}; }
  /// The arc from a to b about c; a and b must be at the same distance from c.
  static Curve arc(const Point3& a, const Point3& b, const Point3& c)
  {
    const double ra = detail::distance(a, c), rb = detail::distance(b, c);
    CFEBI_REQUIRE(ra > 0 && std::abs(ra - rb) <= 1e-12 * ra,
                  "arc end points must be equidistant from the centre (radii " << ra << " and " << rb << ")");
    const double cos_angle = detail::dot(detail::sub(a, c), detail::sub(b, c)) / (ra * rb);
    CFEBI_REQUIRE(cos_angle > -1.0 + 1e-9 && cos_angle < 1.0 - 1e-14,
                  "arc must span an angle in (0, pi) (cos of the angle " << cos_angle << ")");
    return {Kind::arc, a, b, c};
  }
  Curve reversed() const { return {kind, end, start, center}; }

  Point3 at(double s) const
  {
    if (s <= -1.0) return start;
    if (s >= 1.0) return end;
    const double t = 0.5 * (1.0 + s);
    if (kind == Kind::line) return detail::add(detail::scale(1.0 - t, start), detail::scale(t, end));
    const Point3 r0 = detail::sub(start, center), r1 = detail::sub(end, center);
    const double radius = detail::norm(r0);
    const Point3 e1 = detail::scale(1.0 / radius, r0);
    Point3 e2 = detail::sub(r1, detail::scale(detail::dot(r1, e1), e1));
    e2 = detail::scale(1.0 / detail::norm(e2), e2);
    const double angle = std::atan2(detail::dot(r1, e2), detail::dot(r1, e1));
    const double phi = t * angle;
    return detail::add(center, detail::scale(radius, detail::add(detail::scale(std::cos(phi), e1),
                                                                 detail::scale(std::sin(phi), e2))));
  }
};

/// An analytic surface a block face is projected onto (closest point).
struct Surface {
  enum class Kind : std::uint8_t { none, plane, cylinder, sphere };
  Kind kind = Kind::none;
  Point3 point{};   ///< a point of the plane, of the cylinder axis, or the sphere centre
  Point3 axis{};    ///< unit normal of the plane or unit axis of the cylinder
  double radius = 0;

  static Surface plane(const Point3& p, const Point3& normal)
  {
    const double n = detail::norm(normal);
    CFEBI_REQUIRE(n > 0, "plane normal must be non-zero");
    return {Kind::plane, p, detail::scale(1.0 / n, normal), 0.0};
  }
  static Surface cylinder(const Point3& p, const Point3& axis, double radius)
  {
    const double n = detail::norm(axis);
    CFEBI_REQUIRE(n > 0, "cylinder axis must be non-zero");
    CFEBI_REQUIRE(radius > 0, "cylinder radius " << radius << " must be positive");
    return {Kind::cylinder, p, detail::scale(1.0 / n, axis), radius};
  }
  static Surface sphere(const Point3& centre, double radius)
  {
    CFEBI_REQUIRE(radius > 0, "sphere radius " << radius << " must be positive");
    return {Kind::sphere, centre, {}, radius};
  }

  Point3 project(const Point3& x) const
  {
    using namespace detail;
    switch (kind) {
      case Kind::none: return x;
      case Kind::plane: return sub(x, scale(dot(sub(x, point), axis), axis));
      case Kind::cylinder: {
        const Point3 v = sub(x, point);
        const Point3 along = scale(dot(v, axis), axis);
        const Point3 r = sub(v, along);
        const double rn = norm(r);
        CFEBI_REQUIRE(rn > 0, "cannot project a point of the cylinder axis onto the cylinder");
        return add(add(point, along), scale(radius / rn, r));
      }
      case Kind::sphere: {
        const Point3 v = sub(x, point);
        const double vn = norm(v);
        CFEBI_REQUIRE(vn > 0, "cannot project the sphere centre onto the sphere");
        return add(point, scale(radius / vn, v));
      }
    }
    return x;
  }

  /// Unit normal of the surface at (or near) x: the plane normal, the cylinder's radial
  /// direction, the sphere's radial direction; zero for none.
  Point3 normal(const Point3& x) const
  {
    using namespace detail;
    switch (kind) {
      case Kind::none: return {0, 0, 0};
      case Kind::plane: return axis;
      case Kind::cylinder: {
        const Point3 v = sub(x, point);
        const Point3 r = sub(v, scale(dot(v, axis), axis));
        const double rn = norm(r);
        CFEBI_REQUIRE(rn > 0, "the cylinder has no normal on its axis");
        return scale(1.0 / rn, r);
      }
      case Kind::sphere: {
        const Point3 v = sub(x, point);
        const double vn = norm(v);
        CFEBI_REQUIRE(vn > 0, "the sphere has no normal at its centre");
        return scale(1.0 / vn, v);
      }
    }
    return {0, 0, 0};
  }
  bool curved() const { return kind == Kind::cylinder || kind == Kind::sphere; }
};

/// A hexahedral block (see the file comment for numbering and the map).
struct Block {
  std::array<Point3, 8> vertices{};
  /// Curved edges by index 4d + a + 2b (see detail::edge_index), oriented along +d; unset = line.
  std::array<std::optional<Curve>, 12> edges{};
  std::array<Surface, 6> faces{};
  std::array<int, 3> n_cells{1, 1, 1};
  std::array<double, 3> grading{1.0, 1.0, 1.0};

  /// Makes the edge between vertices i and j (which must be joined by a block edge) an arc
  /// about `center`.
  void set_arc(int i, int j, const Point3& center) { set_edge(i, j, Curve::arc(vertices[i], vertices[j], center)); }

  /// Sets the curve of the edge between vertices i and j; `c` runs from vertex i to vertex j.
  void set_edge(int i, int j, const Curve& c)
  {
    CFEBI_REQUIRE(i >= 0 && i < 8 && j >= 0 && j < 8 && i != j, "vertex indices " << i << ", " << j << " out of range");
    const auto bi = bits(i), bj = bits(j);
    int d = -1, n_diff = 0;
    for (int k = 0; k < 3; ++k)
      if (bi[k] != bj[k]) { d = k; ++n_diff; }
    CFEBI_REQUIRE(n_diff == 1, "vertices " << i << " and " << j << " are not joined by a block edge");
    const int e = detail::edge_index(d, bi);
    edges[e] = bi[d] == 0 ? c : c.reversed();
  }

  /// Sign bits of vertex v.
  static std::array<int, 3> bits(int v)
  {
    for (int iu = 0; iu < 2; ++iu)
      for (int iv = 0; iv < 2; ++iv)
        for (int iw = 0; iw < 2; ++iw)
          if (detail::corner(iu, iv, iw) == v) return {iu, iv, iw};
    return {0, 0, 0};
  }

  Point3 vertex(const std::array<int, 3>& b) const { return vertices[detail::corner(b[0], b[1], b[2])]; }

  /// Point of the edge along d at parameter s, the other coordinates' sign bits taken from b.
  Point3 edge_point(int d, const std::array<int, 3>& b, double s) const
  {
    const int e = detail::edge_index(d, b);
    if (edges[e]) return edges[e]->at(s);
    std::array<int, 3> lo = b, hi = b;
    lo[d] = 0;
    hi[d] = 1;
    const double t = 0.5 * (1.0 + s);
    return detail::add(detail::scale(1.0 - t, vertex(lo)), detail::scale(t, vertex(hi)));
  }

  /// Point of face (d, side) at the block parameters p (p[d] is ignored).
  Point3 face_point(int d, int side, const std::array<double, 3>& p) const
  {
    using namespace detail;
    const auto o = others(d);
    Point3 x{0, 0, 0};
    for (int k = 0; k < 2; ++k) {
      const int e = o[k], f = o[1 - k];  // edges along e, blended in f
      for (int sf = 0; sf < 2; ++sf) {
        std::array<int, 3> b{};
        b[d] = side;
        b[f] = sf;
        x = add(x, scale(blend(sf, p[f]), edge_point(e, b, p[e])));
      }
    }
    for (int s0 = 0; s0 < 2; ++s0)
      for (int s1 = 0; s1 < 2; ++s1) {
        std::array<int, 3> b{};
        b[d] = side;
        b[o[0]] = s0;
        b[o[1]] = s1;
        x = sub(x, scale(blend(s0, p[o[0]]) * blend(s1, p[o[1]]), vertex(b)));
      }
    return faces[2 * d + side].project(x);
  }

  /// The transfinite map of the block at (u, v, w) ∈ [−1, 1]³.
  Point3 map(double u, double v, double w) const
  {
    using namespace detail;
    const std::array<double, 3> p{u, v, w};
    Point3 x{0, 0, 0};
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side) x = add(x, scale(blend(side, p[d]), face_point(d, side, p)));
    for (int d = 0; d < 3; ++d) {
      const auto o = others(d);
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          std::array<int, 3> bb{};
          bb[o[0]] = a;
          bb[o[1]] = b;
          x = sub(x, scale(blend(a, p[o[0]]) * blend(b, p[o[1]]), edge_point(d, bb, p[d])));
        }
    }
    for (int iu = 0; iu < 2; ++iu)
      for (int iv = 0; iv < 2; ++iv)
        for (int iw = 0; iw < 2; ++iw)
          x = add(x, scale(blend(iu, u) * blend(iv, v) * blend(iw, w), vertex({iu, iv, iw})));
    return x;
  }

  /// det of ∂x/∂(u,v,w) at (u, v, w), by central differences (used to check orientation).
  double jacobian_sign_estimate(double u = 0, double v = 0, double w = 0) const
  {
    using namespace detail;
    constexpr double h = 1e-4;
    const Point3 xu = sub(map(u + h, v, w), map(u - h, v, w));
    const Point3 xv = sub(map(u, v + h, w), map(u, v - h, w));
    const Point3 xw = sub(map(u, v, w + h), map(u, v, w - h));
    return dot(cross(xu, xv), xw);
  }

  /// The same block with u reversed (orientation flipped).
  Block flipped_u() const
  {
    Block r = *this;
    for (int iu = 0; iu < 2; ++iu)
      for (int iv = 0; iv < 2; ++iv)
        for (int iw = 0; iw < 2; ++iw) r.vertices[detail::corner(iu, iv, iw)] = vertices[detail::corner(1 - iu, iv, iw)];
    for (int d = 0; d < 3; ++d)
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          const int e = 4 * d + a + 2 * b;
          if (d == 0) {
            r.edges[e] = edges[e] ? std::optional<Curve>(edges[e]->reversed()) : std::nullopt;
          } else {
            r.edges[e] = edges[4 * d + (1 - a) + 2 * b];  // the u bit is the first of the others
          }
        }
    std::swap(r.faces[0], r.faces[1]);
    r.grading[0] = 1.0 / grading[0];
    return r;
  }

  /// This block, or flipped_u() if its map is left-handed at the centre.
  Block oriented() const { return jacobian_sign_estimate() < 0 ? flipped_u() : *this; }

 private:
  static double blend(int side, double t) { return side == 0 ? 0.5 * (1.0 - t) : 0.5 * (1.0 + t); }
};

namespace detail {

/// Cell boundaries in [−1, 1] for n cells whose sizes grow geometrically by the total ratio
/// `grading` (last/first).
inline std::vector<double> cell_boundaries(int n, double grading)
{
  CFEBI_REQUIRE(n >= 1, "a block direction needs at least one cell (got " << n << ")");
  CFEBI_REQUIRE(grading > 0 && std::isfinite(grading), "grading " << grading << " must be positive");
  std::vector<double> t(static_cast<std::size_t>(n) + 1);
  const double q = n > 1 ? std::pow(grading, 1.0 / (n - 1)) : 1.0;
  std::vector<double> h(static_cast<std::size_t>(n));
  double total = 0;
  for (int i = 0; i < n; ++i) total += (h[static_cast<std::size_t>(i)] = std::pow(q, i));
  t[0] = -1.0;
  double acc = 0;
  for (int i = 0; i < n; ++i) {
    acc += h[static_cast<std::size_t>(i)];
    t[static_cast<std::size_t>(i) + 1] = -1.0 + 2.0 * acc / total;
  }
  t[static_cast<std::size_t>(n)] = 1.0;
  return t;
}

/// Lattice parameters 0 … 2n: cell boundaries at even indices, cell midpoints at odd ones.
inline std::vector<double> lattice_parameters(int n, double grading)
{
  const auto t = cell_boundaries(n, grading);
  std::vector<double> p(2 * static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) p[2 * static_cast<std::size_t>(i)] = t[static_cast<std::size_t>(i)];
  for (int i = 0; i < n; ++i)
    p[2 * static_cast<std::size_t>(i) + 1] = 0.5 * (t[static_cast<std::size_t>(i)] + t[static_cast<std::size_t>(i) + 1]);
  return p;
}

/// Merges points closer than a tolerance, by a hash grid of cells 100 tolerances wide.
class PointMerger {
 public:
  explicit PointMerger(double tolerance) : tol_(tolerance), cell_(100.0 * tolerance)
  {
    CFEBI_REQUIRE(tolerance > 0, "merge tolerance " << tolerance << " must be positive");
  }
  /// Index of x in `nodes` (appending it when no point is within the tolerance).
  int insert(const Point3& x, std::vector<Point3>& nodes)
  {
    const auto key = cell_of(x);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid_.find(hash({key[0] + dx, key[1] + dy, key[2] + dz}));
          if (it == grid_.end()) continue;
          for (int id : it->second)
            if (distance(nodes[static_cast<std::size_t>(id)], x) <= tol_) return id;
        }
    const int id = static_cast<int>(nodes.size());
    nodes.push_back(x);
    grid_[hash(key)].push_back(id);
    return id;
  }

 private:
  std::array<std::int64_t, 3> cell_of(const Point3& x) const
  {
    return {static_cast<std::int64_t>(std::floor(x[0] / cell_)), static_cast<std::int64_t>(std::floor(x[1] / cell_)),
            static_cast<std::int64_t>(std::floor(x[2] / cell_))};
  }
  static std::uint64_t hash(const std::array<std::int64_t, 3>& k)
  {
    std::uint64_t h = 1469598103934665603ull;
    for (auto v : k) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
    return h;
  }
  double tol_, cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> grid_;  // hash collisions only cost a distance test
};

}  // namespace detail

/// Cuts the blocks into elements of type E and merges coincident nodes (see the file comment).
/// Throws if a block is left-handed (negative Jacobian of its map at the centre), if two blocks
/// share a face but not its nodes, or if a reference node of E is not on the {−1, 0, 1} lattice.
template <class E>
Mesh<E> mesh_blocks(const std::vector<Block>& blocks, double merge_tolerance)
{
  std::array<std::array<int, 3>, E::n_nodes> offset{};
  for (int a = 0; a < E::n_nodes; ++a)
    for (int i = 0; i < 3; ++i) {
      const double r = E::reference_nodes[a][i];
      CFEBI_REQUIRE(r == -1.0 || r == 0.0 || r == 1.0,
                    "element reference node " << a << " is not on the {-1, 0, 1} lattice");
      offset[a][i] = static_cast<int>(r) + 1;
    }
  Mesh<E> mesh;
  detail::PointMerger merger(merge_tolerance);
  std::map<std::array<int, 4>, std::pair<int, std::vector<int>>> block_faces;  // corners → (block, nodes)
  for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
    const Block& b = blocks[bi];
    CFEBI_REQUIRE(b.jacobian_sign_estimate() > 0,
                  "block " << bi << " is left-handed or degenerate (use Block::oriented())");
    std::array<std::vector<double>, 3> p;
    for (int d = 0; d < 3; ++d) p[d] = detail::lattice_parameters(b.n_cells[d], b.grading[d]);
    const int nu = 2 * b.n_cells[0] + 1, nv = 2 * b.n_cells[1] + 1, nw = 2 * b.n_cells[2] + 1;
    std::vector<int> id(static_cast<std::size_t>(nu) * nv * nw, -1);
    auto node = [&](int i, int j, int k) {
      int& n = id[(static_cast<std::size_t>(k) * nv + j) * nu + i];
      if (n < 0)
        n = merger.insert(b.map(p[0][static_cast<std::size_t>(i)], p[1][static_cast<std::size_t>(j)],
                                p[2][static_cast<std::size_t>(k)]),
                          mesh.nodes);
      return n;
    };
    for (int k = 0; k < b.n_cells[2]; ++k)
      for (int j = 0; j < b.n_cells[1]; ++j)
        for (int i = 0; i < b.n_cells[0]; ++i) {
          std::array<int, E::n_nodes> el{};
          for (int a = 0; a < E::n_nodes; ++a)
            el[a] = node(2 * i + offset[a][0], 2 * j + offset[a][1], 2 * k + offset[a][2]);
          mesh.elements.push_back(el);
        }
    // Each block face, keyed by its 4 corner nodes, with the nodes on it: two blocks that meet
    // on a whole face must put the same nodes on it (same counts and grading).
    const std::array<int, 3> n_lat{nu, nv, nw};
    for (int d = 0; d < 3; ++d)
      for (int side = 0; side < 2; ++side) {
        const auto o = detail::others(d);
        std::vector<int> on_face;
        std::array<int, 4> corners{};
        int c = 0;
        for (int s = 0; s < n_lat[o[0]]; ++s)
          for (int t = 0; t < n_lat[o[1]]; ++t) {
            std::array<int, 3> ijk{};
            ijk[d] = side ? n_lat[d] - 1 : 0;
            ijk[o[0]] = s;
            ijk[o[1]] = t;
            const int n = id[(static_cast<std::size_t>(ijk[2]) * nv + ijk[1]) * nu + ijk[0]];
            if (n >= 0) on_face.push_back(n);
            if ((s == 0 || s == n_lat[o[0]] - 1) && (t == 0 || t == n_lat[o[1]] - 1)) corners[c++] = n;
          }
        std::sort(corners.begin(), corners.end());
        std::sort(on_face.begin(), on_face.end());
        auto [it, inserted] = block_faces.try_emplace(corners, static_cast<int>(bi), on_face);
        CFEBI_REQUIRE(inserted || it->second.second == on_face,
                      "blocks " << it->second.first << " and " << bi
                                << " share a face but not its nodes (different cell counts or grading across it)");
      }
  }
  return mesh;
}

/// Element faces that belong to one element only: (element, local face) pairs, in element order.
/// Faces are matched by their vertex nodes (the first 4 of the face list).
template <class E>
std::vector<std::pair<int, int>> exposed_faces(const Mesh<E>& mesh)
{
  std::map<std::array<int, 4>, std::pair<int, int>> count;  // key → (count, first owner code)
  for (int e = 0; e < mesh.n_elements(); ++e)
    for (int f = 0; f < E::n_faces; ++f) {
      std::array<int, 4> key{};
      for (int a = 0; a < 4; ++a) key[a] = mesh.elements[e][E::faces[f][a]];
      std::sort(key.begin(), key.end());
      auto [it, inserted] = count.try_emplace(key, 0, e * E::n_faces + f);
      ++it->second.first;
    }
  std::vector<std::pair<int, int>> out;
  for (const auto& [key, v] : count)
    if (v.first == 1) out.emplace_back(v.second / E::n_faces, v.second % E::n_faces);
  std::sort(out.begin(), out.end());
  return out;
}

/// Replaces mesh.boundary_faces by the exposed faces, each tagged by classify(face node
/// coordinates), which returns a BoundaryTag.
template <class E, class Classifier>
void tag_boundary(Mesh<E>& mesh, Classifier&& classify)
{
  mesh.boundary_faces.clear();
  for (const auto& [e, f] : exposed_faces(mesh)) {
    BoundaryFace face{e, f, {}};
    const auto ids = mesh.face_nodes(face);
    std::vector<Point3> x;
    x.reserve(ids.size());
    for (int id : ids) x.push_back(mesh.nodes[static_cast<std::size_t>(id)]);
    face.tag = classify(x);
    mesh.boundary_faces.push_back(face);
  }
}

/// How the faces of serendipity elements (Hex20: faces without a centre node) on a curved
/// block Surface (cylinder, sphere) meet it. Elements with face-centre nodes (Hex27) and linear
/// ones (Hex8) always interpolate.
enum class SurfaceFit : std::uint8_t {
  /// every face node on the surface: a Quad8 face then misses the ξ²η² term of the surface's
  /// map and sits inside (or outside) it by ≈ c_f (1 − ξ²)(1 − η²), c_f of one sign
  interpolate,
  /// corners on the surface; each free mid-edge node moved along the surface normal by O(h⁴)
  /// so that the faces' mean normal deviation from the surface vanishes to leading order (see
  /// fit_mean_preserving)
  mean_preserving
};

/// Moves the mid-edge nodes of the body faces of `mesh` (built by mesh_blocks<E>(blocks) and
/// tagged) that lie on curved block Surfaces, so that each face keeps the mean of the surface
/// it approximates (docs/theory.md, "Meshes and tags"). For a face f, x_c is the block map at the
/// face centre (where a Quad9 centre node would sit), x₈(0,0) the Quad8 face map's centre,
/// n the surface normal at x_c and c_f = n·(x_c − x₈(0,0)); the face map differs from the
/// surface-interpolating Quad9 map by −c_f (1 − ξ²)(1 − η²), whose reference mean is (4/9) c_f.
/// A mid-edge shape function has reference mean 1/3, so moving the face's mid-edge nodes by δ_e
/// along n restores the face's mean when Σ_e δ_e = (4/3) c_f. Each face asks this of its free
/// mid-edge nodes in equal parts, (4/3) c_f / n_free, and a node takes the mean of what its
/// (one or two) faces ask: exact for every face where c varies slowly, and the sum over the
/// surface of the restored means is exact whatever c does (each request is counted once).
/// Fixed (not moved): mid-edge nodes also on another boundary face (free surface, box, a planar
/// body face) other than a symmetry plane — so the waterline stays where it is, and a half or
/// quarter mesh moves its symmetry-plane nodes exactly as the full mesh does (the mirror face
/// asks the same). Swept surfaces (cylinders from arcs and lines) have c_f = 0 to round-off.
/// The nodes stay shared, so the mesh stays watertight. No-op unless E's faces have 8 nodes.
/// Returns the largest |δ_e| applied (on a sphere of radius R with cells of angle θ:
/// ≈ 0.013 R θ⁴, docs/validation.md).
template <class E>
double fit_mean_preserving(Mesh<E>& mesh, const std::vector<Block>& blocks)
{
  using namespace detail;
  constexpr auto face_size = std::tuple_size_v<std::decay_t<decltype(E::faces[0])>>;
  if constexpr (face_size != 8) {
    return 0.0;
  } else {
    std::map<std::pair<int, int>, BoundaryKind> kind_of;  // (element, local face) → tag kind
    for (const auto& f : mesh.boundary_faces) kind_of[{f.element, f.local_face}] = f.tag.kind;
    struct CurvedFace {
      int element, local_face;
      const Surface* surface;
      Point3 centre;  // x_c
    };
    std::vector<CurvedFace> curved;
    std::set<std::pair<int, int>> is_curved;
    int element_offset = 0;
    for (const Block& b : blocks) {
      const std::array<int, 3> n = b.n_cells;
      std::array<std::vector<double>, 3> p;
      for (int d = 0; d < 3; ++d) p[d] = lattice_parameters(n[d], b.grading[d]);
      for (int fi = 0; fi < 6; ++fi) {
        if (!b.faces[fi].curved()) continue;
        const int d = fi / 2, side = fi % 2;
        for (int k = 0; k < n[2]; ++k)
          for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i) {
              const std::array<int, 3> ijk{i, j, k};
              if (ijk[d] != (side ? n[d] - 1 : 0)) continue;
              const int e = element_offset + (k * n[1] + j) * n[0] + i;
              const auto it = kind_of.find({e, fi});
              if (it == kind_of.end() || it->second != BoundaryKind::body) continue;
              std::array<double, 3> q{};
              for (int a = 0; a < 3; ++a)
                q[a] = a == d ? (side ? 1.0 : -1.0) : p[a][2 * static_cast<std::size_t>(ijk[a]) + 1];
              curved.push_back({e, fi, &b.faces[fi], b.map(q[0], q[1], q[2])});
              is_curved.insert({e, fi});
            }
      }
      element_offset += n[0] * n[1] * n[2];
    }
    CFEBI_REQUIRE(element_offset == mesh.n_elements(), "fit_mean_preserving: the mesh was not built from these blocks ("
                                                           << mesh.n_elements() << " elements, the blocks make "
                                                           << element_offset << ")");
    // mid-edge nodes on any other non-symmetry boundary face stay where they are
    std::set<int> fixed;
    for (const auto& f : mesh.boundary_faces) {
      if (is_curved.count({f.element, f.local_face}) || f.tag.kind == BoundaryKind::symmetry_x ||
          f.tag.kind == BoundaryKind::symmetry_y)
        continue;
      for (int id : mesh.face_nodes(f)) fixed.insert(id);
    }
    struct Shift {
      double sum = 0;
      int count = 0;
      Point3 normal{0, 0, 0};
    };
    std::map<int, Shift> shift;  // mid-edge node → accumulated c_f/3 and normals
    for (const CurvedFace& cf : curved) {
      const auto& local = E::faces[static_cast<std::size_t>(cf.local_face)];
      const auto o = others(cf.local_face / 2);
      Point3 x8{0, 0, 0};  // the Quad8 face map at the face centre: −¼ Σ corners + ½ Σ mid-edge
      for (int a : local) {
        const auto& r = E::reference_nodes[static_cast<std::size_t>(a)];
        const bool mid = r[o[0]] == 0.0 || r[o[1]] == 0.0;
        x8 = add(x8, scale(mid ? 0.5 : -0.25, mesh.nodes[static_cast<std::size_t>(mesh.elements[cf.element][a])]));
      }
      const double c = dot(cf.surface->normal(cf.centre), sub(cf.centre, x8));
      std::vector<int> free_mid;
      for (int a : local) {
        const auto& r = E::reference_nodes[static_cast<std::size_t>(a)];
        if (r[o[0]] != 0.0 && r[o[1]] != 0.0) continue;  // a corner
        const int id = mesh.elements[cf.element][a];
        if (!fixed.count(id)) free_mid.push_back(id);
      }
      for (int id : free_mid) {
        Shift& s = shift[id];
        s.sum += 4.0 * c / (3.0 * static_cast<double>(free_mid.size()));
        ++s.count;
        s.normal = add(s.normal, cf.surface->normal(mesh.nodes[static_cast<std::size_t>(id)]));
      }
    }
    double largest = 0;
    for (const auto& [id, s] : shift) {
      const double delta = s.sum / s.count;
      Point3& x = mesh.nodes[static_cast<std::size_t>(id)];
      x = add(x, scale(delta / norm(s.normal), s.normal));
      largest = std::max(largest, std::abs(delta));
    }
    return largest;
  }
}

/// Extents of an axis-aligned box whose top is the mean free surface z = 0.
struct BoxExtents {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  double bottom = 0;          ///< z of the box bottom (< 0)
  bool on_seabed = false;     ///< the bottom is the seabed (tag seabed) rather than a box face
};

/// Tags the faces of a body-in-box mesh by position: z = 0 → free surface; a symmetry plane of
/// the mesh (x = 0 when symmetry_x, y = 0 when symmetry_y) → symmetry; a box plane → box face
/// (box id = `box`) or seabed; anything else → the body `body`. A face is on a plane when all its
/// nodes are within `tolerance` of it.
struct BoxClassifier {
  BoxExtents box;
  int body = 0;
  int box_id = 0;
  bool symmetry_x = false;
  bool symmetry_y = false;
  double tolerance = 1e-9;

  BoundaryTag operator()(const std::vector<Point3>& x) const
  {
    auto all_on = [&](int axis, double value) {
      return std::all_of(x.begin(), x.end(), [&](const Point3& p) { return std::abs(p[axis] - value) <= tolerance; });
    };
    if (all_on(2, 0.0)) return {BoundaryKind::free_surface, box_id, BoxFace::none};
    if (symmetry_x && all_on(0, 0.0)) return {BoundaryKind::symmetry_x, box_id, BoxFace::none};
    if (symmetry_y && all_on(1, 0.0)) return {BoundaryKind::symmetry_y, box_id, BoxFace::none};
    if (all_on(0, box.x_min)) return {BoundaryKind::box_face, box_id, BoxFace::x_min};
    if (all_on(0, box.x_max)) return {BoundaryKind::box_face, box_id, BoxFace::x_max};
    if (all_on(1, box.y_min)) return {BoundaryKind::box_face, box_id, BoxFace::y_min};
    if (all_on(1, box.y_max)) return {BoundaryKind::box_face, box_id, BoxFace::y_max};
    if (all_on(2, box.bottom))
      return box.on_seabed ? BoundaryTag{BoundaryKind::seabed, box_id, BoxFace::none}
                           : BoundaryTag{BoundaryKind::box_face, box_id, BoxFace::bottom};
    return {BoundaryKind::body, body, BoxFace::none};
  }
};

/// Appends mesh b to mesh a (node and element indices of b are shifted; nothing is merged).
template <class E>
void append(Mesh<E>& a, const Mesh<E>& b)
{
  const int node_offset = a.n_nodes(), element_offset = a.n_elements();
  a.nodes.insert(a.nodes.end(), b.nodes.begin(), b.nodes.end());
  for (auto el : b.elements) {
    for (int& n : el) n += node_offset;
    a.elements.push_back(el);
  }
  for (auto f : b.boundary_faces) {
    f.element += element_offset;
    a.boundary_faces.push_back(f);
  }
}

}  // namespace cfebi::mesh
