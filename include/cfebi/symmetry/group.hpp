#pragma once
/// \file
/// Symmetry groups of the coupled method: the concept SymmetryGroup, the operations they are
/// made of, and what a solver asks of a group — characters, projections of data, the action on
/// points, polar vectors and rigid modes, the irrep of each rigid mode, the condition each irrep
/// takes on each mirror plane, and the combinations of mirror-twin bodies' modes.
///
/// docs/theory.md, "Symmetry", has the mathematics. In short: an operation g = diag(s_x, s_y, 1)
/// acts on points, polar vectors n → g n and pseudo-vectors θ → det(g) g θ; an irrep is a
/// character χ: G → {±1}; data f splits as Σ_χ P_χ f with P_χ f(x) = (1/|G|) Σ_g χ(g) f(g x); on
/// the mirror of g an irrep with χ(g) = +1 takes the natural condition ∂φ/∂n = 0, one with
/// χ(g) = −1 takes φ = 0.
///
/// A group is a plain struct (models: Trivial below, ReflectionX and ReflectionY in
/// reflection.hpp, TwoPlanes in two_planes.hpp) with
///   static constexpr int order;                                       // |G|
///   static constexpr std::array<Operation, order> elements;           // elements[0] = identity
///   static constexpr std::array<std::array<int, order>, order> characters;  // [irrep][element]
///   static constexpr std::array<std::string_view, order> irrep_names;
/// and SymmetryGroup<G> checks the tables at compile time: identity first, closure, each
/// character a homomorphism onto ±1, the characters distinct (hence orthogonal: abelian groups of
/// order ≤ 4 made of reflections have exactly |G| one-dimensional irreps), irrep 0 the symmetric
/// one (χ = 1).

#include <cfebi/core/error.hpp>
#include <cfebi/mesh/mesh.hpp>

#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <string_view>
#include <type_traits>
#include <vector>

namespace cfebi::symmetry {

using Point3 = std::array<double, 3>;

/// A horizontal reflection or half turn: g = diag(s_x, s_y, 1) with s_x, s_y = ±1.
struct Operation {
  int sx = 1, sy = 1;

  constexpr int determinant() const { return sx * sy; }
  /// g e_axis = sign(axis) e_axis.
  constexpr int sign(int axis) const { return axis == 0 ? sx : axis == 1 ? sy : 1; }
  /// The point g x (also the action on a polar vector: velocity, translation, normal).
  constexpr Point3 apply(const Point3& x) const { return {sx * x[0], sy * x[1], x[2]}; }
  /// A pseudo-vector (rotation): θ → det(g) g θ.
  constexpr Point3 apply_pseudo(const Point3& theta) const
  {
    const double d = determinant();
    return {d * sx * theta[0], d * sy * theta[1], d * theta[2]};
  }
  friend constexpr Operation operator*(const Operation& a, const Operation& b)
  {
    return {a.sx * b.sx, a.sy * b.sy};
  }
  friend constexpr bool operator==(const Operation&, const Operation&) = default;
};

inline constexpr Operation identity{1, 1};

/// The box face onto which g maps face f (x_min ↔ x_max when s_x = −1, y_min ↔ y_max when
/// s_y = −1; the bottom onto itself).
constexpr mesh::BoxFace mirror_box_face(const Operation& g, mesh::BoxFace f)
{
  using mesh::BoxFace;
  if (g.sx < 0 && (f == BoxFace::x_min || f == BoxFace::x_max)) return f == BoxFace::x_min ? BoxFace::x_max : BoxFace::x_min;
  if (g.sy < 0 && (f == BoxFace::y_min || f == BoxFace::y_max)) return f == BoxFace::y_min ? BoxFace::y_max : BoxFace::y_min;
  return f;
}

namespace detail {

template <class G>
constexpr int find(const Operation& op)
{
  for (int g = 0; g < G::order; ++g)
    if (G::elements[static_cast<std::size_t>(g)] == op) return g;
  return -1;
}

/// The table checks of SymmetryGroup (all at compile time).
template <class G>
constexpr bool valid_tables()
{
  constexpr int n = G::order;
  if (n < 1 || G::elements[0] != identity) return false;
  for (const auto& a : G::elements) {
    if ((a.sx != 1 && a.sx != -1) || (a.sy != 1 && a.sy != -1)) return false;
    for (const auto& b : G::elements)
      if (find<G>(a * b) < 0) return false;  // closure
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < i; ++j)
      if (G::elements[static_cast<std::size_t>(i)] == G::elements[static_cast<std::size_t>(j)])
        return false;
  for (const auto& chi : G::characters) {
    for (int g = 0; g < n; ++g) {
      const int c = chi[static_cast<std::size_t>(g)];
      if (c != 1 && c != -1) return false;
      for (int h = 0; h < n; ++h) {
        const int gh = find<G>(G::elements[static_cast<std::size_t>(g)] *
                               G::elements[static_cast<std::size_t>(h)]);
        if (chi[static_cast<std::size_t>(gh)] != c * chi[static_cast<std::size_t>(h)])
          return false;  // homomorphism
      }
    }
  }
  for (int a = 0; a < n; ++a)  // orthogonality: Σ_g χ_a(g) χ_b(g) = |G| δ_ab
    for (int b = 0; b < n; ++b) {
      int sum = 0;
      for (int g = 0; g < n; ++g)
        sum += G::characters[static_cast<std::size_t>(a)][static_cast<std::size_t>(g)] *
               G::characters[static_cast<std::size_t>(b)][static_cast<std::size_t>(g)];
      if (sum != (a == b ? n : 0)) return false;
    }
  for (int g = 0; g < n; ++g)  // irrep 0 is the symmetric one
    if (G::characters[0][static_cast<std::size_t>(g)] != 1) return false;
  return true;
}

}  // namespace detail

/// A symmetry group of the coupled method (see the file comment for the members).
template <class G>
concept SymmetryGroup = requires
{
  {
    G::order
    } -> std::convertible_to<int>;
  {
    G::elements[0]
    } -> std::convertible_to<Operation>;
  {
    G::characters[0][0]
    } -> std::convertible_to<int>;
  {
    G::irrep_names[0]
    } -> std::convertible_to<std::string_view>;
}
&&(std::tuple_size_v<std::decay_t<decltype(G::elements)>> == static_cast<std::size_t>(G::order)) &&
    (std::tuple_size_v<std::decay_t<decltype(G::characters)>> ==
     static_cast<std::size_t>(G::order)) &&
    detail::valid_tables<G>();

/// The trivial group {e}: no symmetry, one irrep.
struct Trivial {
  static constexpr int order = 1;
  static constexpr std::array<Operation, 1> elements{identity};
  static constexpr std::array<std::array<int, 1>, 1> characters{{{1}}};
  static constexpr std::array<std::string_view, 1> irrep_names{"all"};
};
static_assert(SymmetryGroup<Trivial>, "Trivial must model SymmetryGroup");

/// χ(g) of irrep `irrep` at element `g` (indices into G::characters, G::elements); 0, which no
/// character takes, for indices out of range.
template <SymmetryGroup G>
constexpr int character(int irrep, int g)
{
  if (irrep < 0 || irrep >= G::order || g < 0 || g >= G::order) return 0;
  return G::characters[static_cast<std::size_t>(irrep)][static_cast<std::size_t>(g)];
}

/// The index of an operation in G::elements, or −1 if G does not contain it.
template <SymmetryGroup G>
constexpr int element_index(const Operation& op)
{
  return detail::find<G>(op);
}

/// Whether the mirror x = 0 (axis 0) or y = 0 (axis 1) is a symmetry plane of G.
template <SymmetryGroup G>
constexpr bool has_mirror(int axis)
{
  return element_index<G>(axis == 0 ? Operation{-1, 1} : Operation{1, -1}) >= 0;
}

/// The condition an irrep takes on a mirror plane of its group.
enum class PlaneCondition {
  natural,   ///< ∂φ/∂n = 0: nothing to impose in the weak form (χ = +1 on the mirror)
  dirichlet  ///< φ = 0 (χ = −1 on the mirror)
};

/// The condition irrep `irrep` takes on the mirror x = 0 (axis 0) or y = 0 (axis 1).
template <SymmetryGroup G>
PlaneCondition plane_condition(int irrep, int axis)
{
  CFEBI_REQUIRE(irrep >= 0 && irrep < G::order, "symmetry::plane_condition: irrep "
                                                    << irrep << " is not in [0, " << G::order
                                                    << ")");
  CFEBI_REQUIRE(axis == 0 || axis == 1, "symmetry::plane_condition: axis "
                                            << axis << " is neither 0 (x = 0) nor 1 (y = 0)");
  const int g = element_index<G>(axis == 0 ? Operation{-1, 1} : Operation{1, -1});
  CFEBI_REQUIRE(g >= 0, "symmetry::plane_condition: the plane "
                            << (axis == 0 ? "x" : "y") << " = 0 is not a mirror of the group");
  return character<G>(irrep, g) > 0 ? PlaneCondition::natural : PlaneCondition::dirichlet;
}

/// The same for a mesh tag: BoundaryKind::symmetry_x (x = 0) or symmetry_y (y = 0).
template <SymmetryGroup G>
PlaneCondition plane_condition(int irrep, mesh::BoundaryKind plane)
{
  CFEBI_REQUIRE(plane == mesh::BoundaryKind::symmetry_x || plane == mesh::BoundaryKind::symmetry_y,
                "symmetry::plane_condition: boundary kind " << mesh::to_string(plane)
                                                            << " is not a symmetry plane");
  return plane_condition<G>(irrep, plane == mesh::BoundaryKind::symmetry_x ? 0 : 1);
}

/// The nodes of a half or quarter mesh on which irrep `irrep` takes φ = 0: the nodes of its faces
/// tagged symmetry_x / symmetry_y whose plane is odd for the irrep (sorted, each once). The even
/// planes need nothing (natural condition).
template <SymmetryGroup G, class Mesh>
std::vector<int> dirichlet_nodes(const Mesh& m, int irrep)
{
  CFEBI_REQUIRE(irrep >= 0 && irrep < G::order, "symmetry::dirichlet_nodes: irrep "
                                                    << irrep << " is not in [0, " << G::order
                                                    << ")");
  std::vector<char> on(static_cast<std::size_t>(m.n_nodes()), 0);
  for (const auto& f : m.boundary_faces) {
    if (f.tag.kind != mesh::BoundaryKind::symmetry_x &&
        f.tag.kind != mesh::BoundaryKind::symmetry_y)
      continue;
    if (plane_condition<G>(irrep, f.tag.kind) != PlaneCondition::dirichlet) continue;
    for (int node : m.face_nodes(f)) on[static_cast<std::size_t>(node)] = 1;
  }
  std::vector<int> nodes;
  for (int n = 0; n < m.n_nodes(); ++n)
    if (on[static_cast<std::size_t>(n)]) nodes.push_back(n);
  return nodes;
}

/// The projection P_χ f(x) = (1/|G|) Σ_g χ(g) f(g x) of a point function f (real or complex
/// values) at x.
template <SymmetryGroup G, class Function>
auto project(int irrep, const Function& f, const Point3& x)
{
  using Value = decltype(f(x));
  Value sum{};
  for (int g = 0; g < G::order; ++g)
    sum += static_cast<double>(character<G>(irrep, g)) *
           f(G::elements[static_cast<std::size_t>(g)].apply(x));
  return sum / static_cast<double>(G::order);
}

/// The projection of normal-derivative data f(x, n) = ∇ψ(x) · n on a mirror-symmetric surface
/// (the diffraction data −∂φ0/∂n of an incident wave, with ψ = −φ0): the normal at g x is g n, so
/// P_χ f(x, n) = (1/|G|) Σ_g χ(g) ∇ψ(g x) · (g n). `gradient(x)` returns ∇ψ (three real or complex
/// components). The result is of type χ: P_χ f(g x, g n) = χ(g) P_χ f(x, n).
template <SymmetryGroup G, class Gradient>
auto project_normal_derivative(int irrep, const Gradient& gradient, const Point3& x,
                               const Point3& n)
{
  using Value = std::decay_t<decltype(gradient(x)[0])>;
  Value sum{};
  for (int g = 0; g < G::order; ++g) {
    const Operation op = G::elements[static_cast<std::size_t>(g)];
    const auto d = gradient(op.apply(x));
    const Point3 gn = op.apply(n);
    sum +=
        static_cast<double>(character<G>(irrep, g)) * (d[0] * gn[0] + d[1] * gn[1] + d[2] * gn[2]);
  }
  return sum / static_cast<double>(G::order);
}

/// σ_j(g): the sign with which rigid mode j (0 … 5: surge, sway, heave, roll, pitch, yaw) of a
/// body mapped onto itself by g transforms, n_j(g x) = σ_j(g) n_j(x): s_j for the translations,
/// det(g) s_j for the rotations (docs/theory.md, "Rigid modes of a symmetric body").
constexpr int rigid_mode_sign(const Operation& g, int mode)
{
  return mode < 3 ? g.sign(mode) : g.determinant() * g.sign(mode - 3);
}

/// A rigid displacement (translation t, rotation θ about the reference point) mapped by g:
/// (g t, det(g) g θ).
constexpr std::array<double, 6> apply_rigid(const Operation& g, const std::array<double, 6>& xi)
{
  const Point3 t = g.apply({xi[0], xi[1], xi[2]});
  const Point3 r = g.apply_pseudo({xi[3], xi[4], xi[5]});
  return {t[0], t[1], t[2], r[0], r[1], r[2]};
}

/// The irrep of rigid mode j of a body mapped onto itself by every element of G (reference point
/// on the mirrors): the χ with χ(g) = σ_j(g) for all g.
template <SymmetryGroup G>
constexpr int rigid_mode_irrep(int mode)
{
  for (int chi = 0; chi < G::order; ++chi) {
    bool match = true;
    for (int g = 0; g < G::order; ++g)
      match = match && character<G>(chi, g) ==
                           rigid_mode_sign(G::elements[static_cast<std::size_t>(g)], mode);
    if (match) return chi;
  }
  return -1;  // unreachable for cfebi's groups: every sign pattern of a reflection group is a
              // character
}

/// For each group element g, the body π_g(b) onto which g maps body b (mirror twins); a body on
/// the mirrors maps onto itself. image[g][b] = π_g(b).
template <SymmetryGroup G>
struct BodyPermutation {
  std::array<std::vector<int>, static_cast<std::size_t>(G::order)> image;
  int n_bodies() const { return static_cast<int>(image[0].size()); }
};

/// Checks a body permutation: identity for e, each image[g] a permutation, π_gh = π_g π_h.
/// Throws cfebi::invalid_argument naming the element and the body.
template <SymmetryGroup G>
void check(const BodyPermutation<G>& p)
{
  const int n = p.n_bodies();
  for (int g = 0; g < G::order; ++g) {
    const auto& img = p.image[static_cast<std::size_t>(g)];
    CFEBI_REQUIRE(static_cast<int>(img.size()) == n, "symmetry::check: element "
                                                         << g << " maps " << img.size()
                                                         << " bodies, the identity " << n);
    std::vector<int> seen(static_cast<std::size_t>(n), 0);
    for (int b = 0; b < n; ++b) {
      const int c = img[static_cast<std::size_t>(b)];
      CFEBI_REQUIRE(c >= 0 && c < n, "symmetry::check: element "
                                         << g << " maps body " << b << " to " << c
                                         << ", not a body in [0, " << n << ")");
      CFEBI_REQUIRE(g != 0 || c == b,
                    "symmetry::check: the identity maps body " << b << " to " << c);
      CFEBI_REQUIRE(++seen[static_cast<std::size_t>(c)] == 1,
                    "symmetry::check: element " << g << " maps two bodies onto body " << c);
    }
    for (int h = 0; h < G::order; ++h) {
      const int gh = element_index<G>(G::elements[static_cast<std::size_t>(g)] *
                                      G::elements[static_cast<std::size_t>(h)]);
      for (int b = 0; b < n; ++b)
        CFEBI_REQUIRE(p.image[static_cast<std::size_t>(gh)][static_cast<std::size_t>(b)] ==
                          img[static_cast<std::size_t>(
                              p.image[static_cast<std::size_t>(h)][static_cast<std::size_t>(b)])],
                      "symmetry::check: the permutations of elements "
                          << g << " and " << h << " do not compose to that of their product (body "
                          << b << ")");
    }
  }
}

/// The body permutation of G from the bodies' reference points: π_g(b) is the body whose
/// reference point is g x_ref(b), to `tolerance` (absolute). Throws if g x_ref(b) is no body's.
template <SymmetryGroup G>
BodyPermutation<G> body_permutation(const std::vector<Point3>& reference_points,
                                    double tolerance = 1e-9)
{
  BodyPermutation<G> p;
  const int n = static_cast<int>(reference_points.size());
  CFEBI_REQUIRE(n >= 1, "symmetry::body_permutation: no bodies");
  for (int g = 0; g < G::order; ++g)
    for (int b = 0; b < n; ++b) {
      const Point3 y = G::elements[static_cast<std::size_t>(g)].apply(
          reference_points[static_cast<std::size_t>(b)]);
      int found = -1;
      for (int c = 0; c < n; ++c) {
        const auto& x = reference_points[static_cast<std::size_t>(c)];
        if (std::abs(x[0] - y[0]) <= tolerance && std::abs(x[1] - y[1]) <= tolerance &&
            std::abs(x[2] - y[2]) <= tolerance)
          found = c;
      }
      CFEBI_REQUIRE(found >= 0, "symmetry::body_permutation: element "
                                    << g
                                    << " (s_x = " << G::elements[static_cast<std::size_t>(g)].sx
                                    << ", s_y = " << G::elements[static_cast<std::size_t>(g)].sy
                                    << ") maps the reference point of body " << b << " to (" << y[0]
                                    << ", " << y[1] << ", " << y[2] << "), which is no body's");
      p.image[static_cast<std::size_t>(g)].push_back(found);
    }
  check(p);
  return p;
}

/// The irrep-adapted combination of rigid mode j of body b: P_χ u_{b,j} = Σ_{b'} c_{b'} u_{b',j}
/// with c_{b'} = (1/|G|) Σ_{g : π_g(b) = b'} χ(g) σ_j(g) (docs/theory.md, "Mirror twins").
/// For a catamaran under ReflectionX: the even irrep takes surge, pitch and yaw as
/// ½(b0 − b1), sway, heave and roll as ½(b0 + b1). All zero if the mode has no part in χ.
template <SymmetryGroup G>
std::vector<double> twin_combination(const BodyPermutation<G>& p, int irrep, int body, int mode)
{
  CFEBI_REQUIRE(irrep >= 0 && irrep < G::order, "symmetry::twin_combination: irrep "
                                                    << irrep << " is not in [0, " << G::order
                                                    << ")");
  CFEBI_REQUIRE(body >= 0 && body < p.n_bodies(), "symmetry::twin_combination: body "
                                                      << body << " is not in [0, " << p.n_bodies()
                                                      << ")");
  CFEBI_REQUIRE(mode >= 0 && mode < 6,
                "symmetry::twin_combination: rigid mode " << mode << " is not in [0, 6)");
  std::vector<double> c(static_cast<std::size_t>(p.n_bodies()), 0.0);
  for (int g = 0; g < G::order; ++g)
    c[static_cast<std::size_t>(
        p.image[static_cast<std::size_t>(g)][static_cast<std::size_t>(body)])] +=
        character<G>(irrep, g) * rigid_mode_sign(G::elements[static_cast<std::size_t>(g)], mode) /
        static_cast<double>(G::order);
  return c;
}

}  // namespace cfebi::symmetry
