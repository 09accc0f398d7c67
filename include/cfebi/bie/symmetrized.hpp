#pragma once
/// \file
/// The integral equation on S_J for a symmetric problem, one irrep at a time (docs/theory.md,
/// "Symmetry", "The reduced problem per irrep"). The surface is the fundamental part S^D of S_J
/// (x ≥ 0 and/or y ≥ 0; built by box_surface with BoxSurfaceOptions::fundamental, or by
/// extract_surface from a half or quarter mesh). For irrep χ of the group G the kernel is the
/// image-combined G_χ(p, q) = Σ_g χ(g) G(p, g q) = Σ_g χ(g) G(g p, q), so
///
///   U_χ = 2π N(p) − Σ_g χ(g) A_g^U,   A_g^U(i, j) = ∫_{S^D} N_j ∂G(g p_i, q)/∂n_q dS_q,
///   V_χ = −Σ_g χ(g) A_g^V,            A_g^V(i, j) = ∫_{S^D} G(g p_i, q) M_j dS_q,
///
/// and U_χ φ = V_χ q for φ, q of type χ on S^D. Each image integral A_g is the row of the ordinary
/// operators at the image point g p_i (operators.hpp's integrators with RowPoint): its analytic
/// singular part once per geometry (symmetrized_static_operators), its wave part once per
/// frequency (symmetrized_frequency_operators), both shared by all |G| irreps. A collocation point
/// on the mirror of g is its own image: A_g's row is then the direct (Duffy) row itself; one near
/// a mirror has its image near S^D, integrated with the same adaptive subdivision as a
/// near-singular direct pair.
///
/// For an irrep odd on a mirror, the rows of collocation points on it vanish identically, and so
/// do the flux and potential unknowns of its nodes: active_unknowns lists the others and
/// symmetrized_dirichlet_to_neumann solves on them. mirror_completion builds the full surface
/// (the fundamental one and its images, with a mirror-symmetric collocation set) and the index
/// maps that extend a fundamental vector of type χ to it (extend) or split a full vector into its
/// irreps (project) and recombine them (recombine).
///
/// Measured (tests/bie/test_symmetrized.cpp): the full operators of the mirror completion applied
/// to vectors of type χ equal U_χ, V_χ applied to their fundamental parts to ≤ 1.5e-14 relative
/// (max norm), and the DtN maps to ≤ 6e-14: deep and finite depth, x = 0, y = 0, both planes,
/// lifted and seabed boxes, mirror twins. The irreps' DtN maps reproduce exact outgoing solutions
/// of their parity with the full map's error (order ≥ 2.4). Cost: the wave part evaluates G at
/// |G| n_flux × n_gauss pairs of the fundamental surface (≈ 1/|G| of the full surface's), and each
/// irrep factorises a V_χ of the fundamental size (docs/theory.md, "Symmetry").

#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/bie/operators.hpp>
#include <cfebi/bie/surface.hpp>
#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/symmetry/group.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <map>
#include <tuple>
#include <vector>

namespace cfebi::bie {

/// The singular integrals at the images g p_i of the collocation points, for one group element g
/// (the same members as StaticOperators' U_rankine, U_log, V_rankine, V_log).
struct ImageIntegrals {
  Eigen::MatrixXd U_rankine, U_log, V_rankine, V_log;
};

/// The frequency-independent part of the irreps' operators on a fundamental surface.
template <symmetry::SymmetryGroup G, class F>
struct SymmetrizedStaticOperators {
  using Group = G;
  /// The fundamental surface's own operators: the identity's integrals, W, the Gauss points.
  StaticOperators<F> direct;
  /// images[g] for g = 1 … |G| − 1 (images[0] stays empty: the identity is `direct`).
  std::array<ImageIntegrals, static_cast<std::size_t>(G::order)> images;
  /// fixed[i][g]: g p_i = p_i (collocation point i lies on the mirror of g).
  std::vector<std::array<bool, static_cast<std::size_t>(G::order)>> fixed;
};

namespace detail {

/// Which group elements fix each collocation point (to 1e-9 of its element's size).
template <symmetry::SymmetryGroup G, class F>
std::vector<std::array<bool, static_cast<std::size_t>(G::order)>> fixed_collocation_points(
    const BoundarySurface<F>& s)
{
  std::vector<std::array<bool, static_cast<std::size_t>(G::order)>> fixed(
      static_cast<std::size_t>(s.n_flux()));
  for (int i = 0; i < s.n_flux(); ++i) {
    const auto& c = s.collocation[static_cast<std::size_t>(i)];
    const auto x = s.element_nodes(c.element);
    double extent = 0;
    for (const auto& y : x)
      for (int k = 0; k < 3; ++k) extent = std::max(extent, std::abs(y[k] - x[0][k]));
    for (int g = 0; g < G::order; ++g) {
      const Point3 y = G::elements[static_cast<std::size_t>(g)].apply(c.x);
      fixed[static_cast<std::size_t>(i)][static_cast<std::size_t>(g)] =
          std::abs(y[0] - c.x[0]) <= 1e-9 * extent && std::abs(y[1] - c.x[1]) <= 1e-9 * extent;
    }
  }
  return fixed;
}

/// Every node of a fundamental surface lies in the fundamental domain of G.
template <symmetry::SymmetryGroup G, class F>
void check_fundamental(const BoundarySurface<F>& s, const char* function)
{
  double scale = 0;
  for (const auto& p : s.nodes)
    scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  for (int axis = 0; axis < 2; ++axis) {
    if (!symmetry::has_mirror<G>(axis)) continue;
    for (int j = 0; j < s.n_potential(); ++j)
      CFEBI_REQUIRE(s.nodes[static_cast<std::size_t>(j)][axis] >= -1e-12 * scale,
                    function << ": surface node " << j << " has "
                             << "xy"[axis] << " = " << s.nodes[static_cast<std::size_t>(j)][axis]
                             << " < 0: the surface must be the fundamental part ("
                             << "xy"[axis] << " >= 0) of a surface symmetric about "
                             << "xy"[axis] << " = 0");
  }
}

/// Rows at the images g p_i; fixed points are skipped (singular part: their row is the direct
/// one) or taken at p_i itself (smooth part: exactly the direct remainder).
template <symmetry::SymmetryGroup G>
struct ImagePoints {
  int g = 0;
  const std::vector<std::array<bool, static_cast<std::size_t>(G::order)>>* fixed = nullptr;
  bool skip_fixed = true;
  template <class F>
  RowPoint operator()(const BoundarySurface<F>& s, int i) const
  {
    const Point3& p = s.collocation[static_cast<std::size_t>(i)].x;
    if ((*fixed)[static_cast<std::size_t>(i)][static_cast<std::size_t>(g)])
      return {p, true, skip_fixed};
    return {G::elements[static_cast<std::size_t>(g)].apply(p), false, false};
  }
};

}  // namespace detail

/// Integrates the singular part S over the fundamental surface at every collocation point and at
/// its images: everything of the irreps' operators that does not change with the frequency.
template <symmetry::SymmetryGroup G, int SmoothPoints = 4, class F>
SymmetrizedStaticOperators<G, F> symmetrized_static_operators(const BoundarySurface<F>& s,
                                                              const SingularModel& model)
{
  detail::check_fundamental<G>(s, "symmetrized_static_operators");
  SymmetrizedStaticOperators<G, F> op;
  op.direct = static_operators<SmoothPoints>(s, model);
  op.fixed = detail::fixed_collocation_points<G>(s);
  const int nq = s.n_flux(), np = s.n_potential();
  for (int g = 1; g < G::order; ++g) {
    auto& im = op.images[static_cast<std::size_t>(g)];
    im.U_rankine = Eigen::MatrixXd::Zero(nq, np);
    im.U_log = Eigen::MatrixXd::Zero(nq, np);
    im.V_rankine = Eigen::MatrixXd::Zero(nq, nq);
    im.V_log = Eigen::MatrixXd::Zero(nq, nq);
    detail::singular_rows(
        s, model,
        [&](int i, const Eigen::RowVectorXd& u_rankine, const Eigen::RowVectorXd& u_log,
            const Eigen::RowVectorXd& v_rankine, const Eigen::RowVectorXd& v_log) {
          im.U_rankine.row(i) = u_rankine;
          im.U_log.row(i) = u_log;
          im.V_rankine.row(i) = v_rankine;
          im.V_log.row(i) = v_log;
        },
        detail::ImagePoints<G>{g, &op.fixed, true});
    for (int i = 0; i < nq; ++i)
      if (op.fixed[static_cast<std::size_t>(i)][static_cast<std::size_t>(g)]) {
        im.U_rankine.row(i) = op.direct.U_rankine.row(i);
        im.U_log.row(i) = op.direct.U_log.row(i);
        im.V_rankine.row(i) = op.direct.V_rankine.row(i);
        im.V_log.row(i) = op.direct.V_log.row(i);
      }
  }
  return op;
}

/// U_χ and V_χ of every irrep χ at one frequency (result[χ], χ indexing G::characters). The wave
/// part of each image integral is computed once (G at |G| n_flux × n_gauss pairs) and added to
/// every irrep with its character.
template <symmetry::SymmetryGroup G, class F, class Green>
std::array<FrequencyOperators, static_cast<std::size_t>(G::order)> symmetrized_frequency_operators(
    const BoundarySurface<F>& s, const SymmetrizedStaticOperators<G, F>& op, const Green& green,
    double nu)
{
  static_assert(green::GreenFunction<Green>,
                "symmetrized_frequency_operators: Green must model GreenFunction");
  const int nq = s.n_flux(), np = s.n_potential();
  CFEBI_REQUIRE(
      op.direct.shape_weight_flux.rows() == nq && op.direct.shape_weight_potential.rows() == np &&
          static_cast<int>(op.fixed.size()) == nq,
      "symmetrized_frequency_operators: the static operators ("
          << op.direct.shape_weight_flux.rows() << " flux, "
          << op.direct.shape_weight_potential.rows()
          << " potential unknowns) belong to another surface (" << nq << ", " << np << ")");
  const double c = op.direct.model.logarithm ? -2.0 * nu : 0.0;
  std::array<FrequencyOperators, static_cast<std::size_t>(G::order)> out;
  for (auto& f : out) {
    f.U = (two_pi * op.direct.collocation_shape).template cast<std::complex<double>>();
    f.V = Eigen::MatrixXcd::Zero(nq, nq);
  }
  Eigen::MatrixXcd AU(nq, np), AV(nq, nq);
  for (int g = 0; g < G::order; ++g) {
    const auto& im = op.images[static_cast<std::size_t>(g)];
    if (g == 0) {
      AU = (op.direct.U_rankine + c * op.direct.U_log).template cast<std::complex<double>>();
      AV = (op.direct.V_rankine + c * op.direct.V_log).template cast<std::complex<double>>();
    } else {
      AU = (im.U_rankine + c * im.U_log).template cast<std::complex<double>>();
      AV = (im.V_rankine + c * im.V_log).template cast<std::complex<double>>();
    }
    detail::smooth_blocks(
        s, op.direct, green, c,
        [&](int i0, int nb, const Eigen::MatrixXd& v, const Eigen::MatrixXd& u) {
          for (int j = 0; j < nq; ++j)
            for (int b = 0; b < nb; ++b)
              AV(i0 + b, j) += std::complex<double>(v(j, 2 * b), v(j, 2 * b + 1));
          for (int j = 0; j < np; ++j)
            for (int b = 0; b < nb; ++b)
              AU(i0 + b, j) += std::complex<double>(u(j, 2 * b), u(j, 2 * b + 1));
        },
        detail::ImagePoints<G>{g, &op.fixed, false});
    for (int chi = 0; chi < G::order; ++chi) {
      const double sign = symmetry::character<G>(chi, g);
      out[static_cast<std::size_t>(chi)].U -= sign * AU;
      out[static_cast<std::size_t>(chi)].V -= sign * AV;
    }
  }
  return out;
}

/// The unknowns of irrep χ that are not zero by parity: flux unknowns (and their rows) whose
/// collocation point, and potential unknowns whose node, lies on no mirror on which χ is odd.
struct ActiveUnknowns {
  std::vector<int> flux, potential;
};

template <symmetry::SymmetryGroup G, class F>
ActiveUnknowns active_unknowns(const BoundarySurface<F>& s, int irrep)
{
  CFEBI_REQUIRE(irrep >= 0 && irrep < G::order,
                "active_unknowns: irrep " << irrep << " is not in [0, " << G::order << ")");
  ActiveUnknowns a;
  const auto fixed = detail::fixed_collocation_points<G>(s);
  for (int i = 0; i < s.n_flux(); ++i) {
    bool active = true;
    for (int g = 0; g < G::order; ++g)
      active = active && !(fixed[static_cast<std::size_t>(i)][static_cast<std::size_t>(g)] &&
                           symmetry::character<G>(irrep, g) < 0);
    if (active) a.flux.push_back(i);
  }
  double scale = 0;
  for (const auto& p : s.nodes)
    scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  for (int j = 0; j < s.n_potential(); ++j) {
    bool active = true;
    for (int g = 0; g < G::order; ++g) {
      const Point3& x = s.nodes[static_cast<std::size_t>(j)];
      const Point3 y = G::elements[static_cast<std::size_t>(g)].apply(x);
      const bool on_mirror =
          std::abs(y[0] - x[0]) <= 1e-12 * scale && std::abs(y[1] - x[1]) <= 1e-12 * scale;
      active = active && !(on_mirror && symmetry::character<G>(irrep, g) < 0);
    }
    if (active) a.potential.push_back(j);
  }
  return a;
}

/// The DtN map of irrep χ, D_χ (n_flux × n_potential, q = D_χ φ for φ of type χ on the
/// fundamental surface): V_χ⁻¹ U_χ on the active unknowns, zero rows for the flux unknowns and
/// zero columns for the potential unknowns that vanish by parity.
template <symmetry::SymmetryGroup G, class F>
Eigen::MatrixXcd symmetrized_dirichlet_to_neumann(const BoundarySurface<F>& s,
                                                  const FrequencyOperators& f, int irrep)
{
  CFEBI_REQUIRE(f.V.rows() == s.n_flux() && f.U.cols() == s.n_potential(),
                "symmetrized_dirichlet_to_neumann: operators of size "
                    << f.V.rows() << " × " << f.U.cols() << " for a surface with " << s.n_flux()
                    << " flux and " << s.n_potential() << " potential unknowns");
  const auto a = active_unknowns<G>(s, irrep);
  const auto nf = static_cast<Eigen::Index>(a.flux.size()),
             npa = static_cast<Eigen::Index>(a.potential.size());
  Eigen::MatrixXcd V(nf, nf), U(nf, npa);
  for (Eigen::Index r = 0; r < nf; ++r) {
    for (Eigen::Index k = 0; k < nf; ++k)
      V(r, k) = f.V(a.flux[static_cast<std::size_t>(r)], a.flux[static_cast<std::size_t>(k)]);
    for (Eigen::Index k = 0; k < npa; ++k)
      U(r, k) = f.U(a.flux[static_cast<std::size_t>(r)], a.potential[static_cast<std::size_t>(k)]);
  }
  const Eigen::MatrixXcd d = Eigen::PartialPivLU<Eigen::MatrixXcd>(V).solve(U);
  Eigen::MatrixXcd D = Eigen::MatrixXcd::Zero(s.n_flux(), s.n_potential());
  for (Eigen::Index r = 0; r < nf; ++r)
    for (Eigen::Index k = 0; k < npa; ++k)
      D(a.flux[static_cast<std::size_t>(r)], a.potential[static_cast<std::size_t>(k)]) = d(r, k);
  return D;
}

/// The full surface made of a fundamental surface and its images, with index maps:
/// potential[g][j] is the full node at g x_j, flux[g][i] the full flux unknown that is the image
/// of fundamental flux unknown i (fundamental unknowns keep their numbers: potential[0][j] = j,
/// flux[0][i] = i). Nodes and flux unknowns on a mirror are shared with their images.
template <symmetry::SymmetryGroup G, class F>
struct MirrorCompletion {
  BoundarySurface<F> surface;
  std::array<std::vector<int>, static_cast<std::size_t>(G::order)> potential, flux;
};

/// Builds the mirror completion. Image elements are oriented so that their normals are the images
/// of the normals (their reference coordinates swapped when det g = −1), and the image of a
/// collocation point is the image element's collocation point: the full collocation set is
/// mirror-symmetric, so the full operators commute with G. Box ids map through `boxes`
/// (π_g of symmetry::BodyPermutation, for mirror twins) or, if it is empty, onto themselves.
template <symmetry::SymmetryGroup G, class F>
MirrorCompletion<G, F> mirror_completion(const BoundarySurface<F>& s,
                                         const symmetry::BodyPermutation<G>& boxes = {})
{
  detail::check_fundamental<G>(s, "mirror_completion");
  // σ: reference_nodes[σ(a)] = reference_nodes[a] with its coordinates swapped
  std::array<int, F::n_nodes> swap{};
  for (int a = 0; a < F::n_nodes; ++a) {
    swap[a] = -1;
    for (int b = 0; b < F::n_nodes; ++b)
      if (F::reference_nodes[b][0] == F::reference_nodes[a][1] &&
          F::reference_nodes[b][1] == F::reference_nodes[a][0])
        swap[a] = b;
    CFEBI_REQUIRE(
        swap[a] >= 0,
        "mirror_completion: the face element has no node at the swapped reference point of node "
            << a);
  }
  MirrorCompletion<G, F> m;
  auto& full = m.surface;
  double scale = 0;
  for (const auto& p : s.nodes)
    scale = std::max({scale, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  detail::PointIndex index(1e-9 * scale);
  for (int g = 0; g < G::order; ++g) {
    const auto op = G::elements[static_cast<std::size_t>(g)];
    auto& pm = m.potential[static_cast<std::size_t>(g)];
    for (int j = 0; j < s.n_potential(); ++j) {
      const int before = full.n_potential();
      const int k = index.find_or_add(op.apply(s.nodes[static_cast<std::size_t>(j)]), full.nodes);
      if (k == before)
        full.mesh_node.push_back(g == 0 ? s.mesh_node[static_cast<std::size_t>(j)] : -1);
      CFEBI_REQUIRE(g != 0 || k == j,
                    "mirror_completion: surface nodes " << k << " and " << j << " coincide");
      pm.push_back(k);
    }
  }
  const int ne = s.n_elements();
  std::map<std::tuple<int, int, int>, int> flux_index;  // (box, face, node) → flux unknown
  full.element_flux.resize(static_cast<std::size_t>(G::order * ne));
  for (int g = 0; g < G::order; ++g) {
    const auto op = G::elements[static_cast<std::size_t>(g)];
    const bool reversed = op.determinant() < 0;
    const auto& pm = m.potential[static_cast<std::size_t>(g)];
    auto& fm = m.flux[static_cast<std::size_t>(g)];
    fm.assign(static_cast<std::size_t>(s.n_flux()), -1);
    for (int e = 0; e < ne; ++e) {
      std::array<int, F::n_nodes> conn{};
      const int box =
          boxes.n_bodies() > 0
              ? boxes.image[static_cast<std::size_t>(g)]
                           [static_cast<std::size_t>(s.element_box[static_cast<std::size_t>(e)])]
              : s.element_box[static_cast<std::size_t>(e)];
      const auto face = symmetry::mirror_box_face(op, s.element_face[static_cast<std::size_t>(e)]);
      const int image_element = g * ne + e;
      for (int a = 0; a < F::n_nodes; ++a) {
        const int a0 = reversed ? swap[a] : a;  // the fundamental local node imaged to local node a
        conn[a] = pm[static_cast<std::size_t>(s.elements[static_cast<std::size_t>(e)][a0])];
        const int i = s.element_flux[static_cast<std::size_t>(e)][a0];
        const auto [it, added] =
            flux_index.try_emplace({box, static_cast<int>(face), conn[a]}, full.n_flux());
        if (added) {
          const auto& c = s.collocation[static_cast<std::size_t>(i)];
          CFEBI_REQUIRE(g != 0 || it->second == i,
                        "mirror_completion: the fundamental flux unknowns are not numbered by "
                        "(box, face, node)");
          const std::array<double, 2> ref =
              reversed ? std::array<double, 2>{c.reference[1], c.reference[0]} : c.reference;
          full.collocation.push_back({op.apply(c.x), g * ne + c.element, ref});
        }
        fm[static_cast<std::size_t>(i)] = it->second;
        full.element_flux[static_cast<std::size_t>(image_element)][a] = it->second;
      }
      full.elements.push_back(conn);
      full.element_box.push_back(box);
      full.element_face.push_back(face);
    }
  }
  return m;
}

/// The full vector (rows of `map`'s target, e.g. MirrorCompletion::potential or ::flux) of type χ
/// whose fundamental part is `x`: full[map[g][j]] = χ(g) x[j]. Entries fixed by an element on which
/// χ is odd must be zero in x (active_unknowns); they are written as χ(g) x[j] by every g.
template <symmetry::SymmetryGroup G>
Eigen::VectorXcd extend(const std::array<std::vector<int>, static_cast<std::size_t>(G::order)>& map,
                        int n_full, int irrep, const Eigen::VectorXcd& x)
{
  CFEBI_REQUIRE(static_cast<Eigen::Index>(map[0].size()) == x.size(),
                "extend: " << x.size() << " fundamental values for a map of " << map[0].size());
  Eigen::VectorXcd full = Eigen::VectorXcd::Zero(n_full);
  for (int g = G::order - 1; g >= 0; --g)  // the identity last: fixed entries keep x[j]
    for (std::size_t j = 0; j < map[0].size(); ++j)
      full(map[static_cast<std::size_t>(g)][j]) =
          static_cast<double>(symmetry::character<G>(irrep, g)) * x(static_cast<Eigen::Index>(j));
  return full;
}

/// The fundamental part of the projection P_χ of a full vector:
/// x[j] = (1/|G|) Σ_g χ(g) full[map[g][j]].
template <symmetry::SymmetryGroup G>
Eigen::VectorXcd project(
    const std::array<std::vector<int>, static_cast<std::size_t>(G::order)>& map, int irrep,
    const Eigen::VectorXcd& full)
{
  Eigen::VectorXcd x = Eigen::VectorXcd::Zero(static_cast<Eigen::Index>(map[0].size()));
  for (int g = 0; g < G::order; ++g)
    for (std::size_t j = 0; j < map[0].size(); ++j)
      x(static_cast<Eigen::Index>(j)) += static_cast<double>(symmetry::character<G>(irrep, g)) *
                                         full(map[static_cast<std::size_t>(g)][j]);
  return x / static_cast<double>(G::order);
}

/// The inverse combination: the full vector φ with φ(g x_j) = Σ_χ χ(g) φ_χ(x_j), from the
/// irreps' fundamental solutions parts[χ].
template <symmetry::SymmetryGroup G>
Eigen::VectorXcd recombine(
    const std::array<std::vector<int>, static_cast<std::size_t>(G::order)>& map, int n_full,
    const std::array<Eigen::VectorXcd, static_cast<std::size_t>(G::order)>& parts)
{
  Eigen::VectorXcd full = Eigen::VectorXcd::Zero(n_full);
  for (int chi = 0; chi < G::order; ++chi)
    full += extend<G>(map, n_full, chi, parts[static_cast<std::size_t>(chi)]);
  return full;
}

/// Which irreps of G an irregular frequency of a box affects (docs/theory.md, "Irregular
/// frequencies per irrep"). The irrep χ's integral equation is singular only for box
/// eigenfunctions of its own type: for a box centred on the mirror of g (a reflection of G in
/// x = 0 or y = 0) the eigenfunction's parity in that coordinate must be χ(g) (even: +1, odd: −1).
/// A box off a mirror (a mirror twin's box) puts no condition on that plane: the eigenfunction
/// u of one box and its image make both combinations u ± g u, one of each parity.
template <symmetry::SymmetryGroup G>
std::array<bool, static_cast<std::size_t>(G::order)> affected_irreps(const Box& box, const IrregularFrequency& f)
{
  const double scale = std::max({box.half_x, box.half_y, std::abs(box.center_x), std::abs(box.center_y)});
  std::array<bool, static_cast<std::size_t>(G::order)> out{};
  for (int chi = 0; chi < G::order; ++chi) {
    bool affected = true;
    for (int axis = 0; axis < 2; ++axis) {
      if (!symmetry::has_mirror<G>(axis)) continue;
      const double centre = axis == 0 ? box.center_x : box.center_y;
      if (std::abs(centre) > 1e-12 * scale) continue;  // a twin's box: both parities
      const int g = symmetry::element_index<G>(axis == 0 ? symmetry::Operation{-1, 1} : symmetry::Operation{1, -1});
      const Parity parity = axis == 0 ? f.symmetry.x : f.symmetry.y;
      affected = affected && (symmetry::character<G>(chi, g) > 0) == (parity == Parity::even);
    }
    out[static_cast<std::size_t>(chi)] = affected;
  }
  return out;
}

}  // namespace cfebi::bie
