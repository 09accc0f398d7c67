#pragma once
/// \file
/// The collocation matrices of the exterior integral equation on S_J (docs/theory.md, "The
/// exterior integral equation on S_J"):
///
///   U_ij = 2π N_j(p_i) − ∫ N_j ∂G(p_i, q)/∂n_q dS_q      (n_flux × n_potential)
///   V_ij = −∫ G(p_i, q) M_j(q) dS_q                        (n_flux × n_flux)
///   W_ij = ∫ N_i M_j dS                                    (n_potential × n_flux)
///
/// so that U φ = V q on S_J, q = V⁻¹ U φ is the exterior Dirichlet-to-Neumann map, and
/// K2 = −W V⁻¹ U is the block the coupled solver adds to the condensed FE system.
///
/// G = S + (G − S). The analytic singular part S = 1/r + [1/r1] + [1/r2] − 2ν ln(r1 + |z + ζ|)
/// (images as the Green's function has them; SingularModel says which) is integrated once per
/// geometry, with a Duffy rule on the element that holds the collocation point and adaptive
/// subdivision near p_i and near its images; per frequency only the smooth remainder G − S is
/// integrated (tensor Gauss) and the factor ν of the logarithm applied. The constant part of a
/// Green's function's own logarithm scale (ln d, ln ν) is smooth and stays in the remainder.
///
/// Cost (docs/performance.md, "Boundary integral assembly"): per frequency, G at every
/// (collocation point, Gauss point) pair is nearly all of it; frequency_operators evaluates G for
/// all Gauss points of a collocation point at once, with the SIMD batch evaluator when the Green's
/// function has one (BatchGreenFunction: FiniteDepthGreen, InfiniteDepthGreen), 2.6× (finite
/// depth) and ≈ 2× (deep water, tabulated) faster than point by point.
///
/// For a single use at one frequency (the DtN checks of verification.hpp),
/// apply_dirichlet_to_neumann computes V⁻¹ U Φ for given potentials with the same integrals but
/// without U, W or V⁻¹ U: 16 n_flux² bytes (the complex V, factorised in place) instead of the
/// ≈ 110 n_flux² of static_operators + frequency_operators + dirichlet_to_neumann (n_potential ≈ n_flux).

#include <cfebi/simd/batch.hpp>  // first: see its note on GCC 12 intrinsic warnings
#include <cfebi/bie/surface.hpp>
#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/element/isoparametric.hpp>
#include <cfebi/green/finite_depth_batch.hpp>
#include <cfebi/green/green_value.hpp>
#include <cfebi/quadrature/gauss_legendre.hpp>
#include <cfebi/quadrature/singular/duffy.hpp>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <span>
#include <vector>

namespace cfebi::bie {

/// Which analytic terms a Green's function's singular part has (see the file comment).
struct SingularModel {
  bool free_surface_image = false;  ///< 1/r1, r1 = |p − (ξ, η, −ζ)|
  double seabed_depth = std::numeric_limits<double>::infinity();  ///< 1/r2 if finite
  bool logarithm = false;           ///< −2ν ln(r1 + |z + ζ|)
};

/// Values of the singular terms at (p, q) and their normal derivatives at q (normal n).
struct SingularTerms {
  double direct = 0, direct_dn = 0;  ///< 1/r
  double images = 0, images_dn = 0;  ///< 1/r1 + 1/r2 (as the model has them)
  double log = 0, log_dn = 0;        ///< ln(r1 + |z + ζ|) (coefficient −2ν applied later)
};

namespace detail {

inline double dot3(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// The singular terms at field point p, source point q with unit normal n at q.
inline SingularTerms singular_terms(const SingularModel& m, const Point3& p, const Point3& q,
                                    const Point3& n, bool with_direct)
{
  SingularTerms t;
  const double dx = p[0] - q[0], dy = p[1] - q[1];
  const double rho2 = dx * dx + dy * dy;
  const double horizontal = dx * n[0] + dy * n[1];  // (p − q)_h · n_h
  if (with_direct) {
    const double dz = p[2] - q[2];
    const double r = std::sqrt(rho2 + dz * dz);
    t.direct = 1.0 / r;
    t.direct_dn = (horizontal + dz * n[2]) / (r * r * r);  // ∂(1/r)/∂n_q = n·(p − q)/r³
  }
  if (m.free_surface_image || m.logarithm) {
    const double Z = p[2] + q[2];  // z + ζ ≤ 0
    const double r1 = std::sqrt(rho2 + Z * Z);
    if (m.free_surface_image) {
      t.images += 1.0 / r1;
      // ∇_q(1/r1) = ((x − ξ), (y − η), −(z + ζ))/r1³
      t.images_dn += (horizontal - Z * n[2]) / (r1 * r1 * r1);
    }
    if (m.logarithm) {
      const double s = r1 - Z;  // r1 + |z + ζ|
      t.log = std::log(s);
      // ∂/∂ξ ln(r1 + |Z|) = −(x − ξ)/(r1 s); ∂/∂ζ = (Z/r1 − 1)/s = −1/r1
      t.log_dn = -horizontal / (r1 * s) - n[2] / r1;
    }
  }
  if (std::isfinite(m.seabed_depth)) {
    const double Z2 = p[2] + q[2] + 2 * m.seabed_depth;  // ≥ 0
    const double r2 = std::sqrt(rho2 + Z2 * Z2);
    t.images += 1.0 / r2;
    t.images_dn += (horizontal - Z2 * n[2]) / (r2 * r2 * r2);
  }
  return t;
}

/// Quadrature points of a face element from adaptive subdivision of the reference square:
/// a sub-square is split while its physical diameter exceeds `ratio` times its distance to the
/// nearest of `sources`; leaves get an N × N Gauss rule.
template <class F, int N = 5>
void subdivide(const element::NodeCoordinates<F, 3>& x, const std::vector<Point3>& sources,
               std::array<double, 2> lo, std::array<double, 2> hi, int depth,
               std::vector<quadrature::SurfaceQuadraturePoint<F>>& out, int element_index)
{
  // ratio × (1 + 1e-9): distances equal up to rounding (the mirror images of a pair, repeated
  // pairs of a structured mesh) take the same branch, so mirror-image pairs get mirror-image rules.
  constexpr double ratio = 0.75 * (1 + 1e-9);
  constexpr int max_depth = 12;
  std::array<Point3, 4> corner{};
  for (int c = 0; c < 4; ++c)
    corner[c] = element::map<F, 3>(x, {c % 2 ? hi[0] : lo[0], c / 2 ? hi[1] : lo[1]});
  Point3 centre = element::map<F, 3>(x, {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])});
  double diameter = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) {
      const Point3 d{corner[a][0] - corner[b][0], corner[a][1] - corner[b][1], corner[a][2] - corner[b][2]};
      diameter = std::max(diameter, std::sqrt(dot3(d, d)));
    }
  double distance = std::numeric_limits<double>::infinity();
  for (const auto& s : sources) {
    const Point3 d{centre[0] - s[0], centre[1] - s[1], centre[2] - s[2]};
    distance = std::min(distance, std::sqrt(dot3(d, d)));
  }
  if (depth < max_depth && diameter > ratio * distance) {
    const std::array<double, 2> mid{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])};
    subdivide<F, N>(x, sources, lo, mid, depth + 1, out, element_index);
    subdivide<F, N>(x, sources, {mid[0], lo[1]}, {hi[0], mid[1]}, depth + 1, out, element_index);
    subdivide<F, N>(x, sources, {lo[0], mid[1]}, {mid[0], hi[1]}, depth + 1, out, element_index);
    subdivide<F, N>(x, sources, mid, hi, depth + 1, out, element_index);
    return;
  }
  using G = quadrature::GaussLegendre<N>;
  const double jx = 0.5 * (hi[0] - lo[0]), jy = 0.5 * (hi[1] - lo[1]);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) {
      const std::array<double, 2> s{lo[0] + jx * (1 + G::nodes[i]), lo[1] + jy * (1 + G::nodes[j])};
      const auto sp = element::surface_map<F>(x, s, element_index);
      out.push_back({sp.x, sp.shape, sp.unit_normal, s, G::weights[i] * G::weights[j] * jx * jy * sp.area_element});
    }
}

/// Whether collocation point i lies on element e (its host, an element sharing its node, or the
/// element across the host edge it lies on); returns the reference point of p on e if so.
template <class F>
bool point_on_element(const BoundarySurface<F>& s, int i, int e, std::array<double, 2>& reference)
{
  const auto& c = s.collocation[i];
  if (c.element == e) {
    reference = c.reference;
    return true;
  }
  // An unshifted collocation point is a node: it lies on every element that has that node.
  const auto& host = s.elements[c.element];
  int node = -1;
  for (int a = 0; a < F::n_nodes; ++a)
    if (F::reference_nodes[a] == c.reference) node = host[a];
  if (node >= 0) {
    for (int a = 0; a < F::n_nodes; ++a)
      if (s.elements[e][a] == node) {
        reference = F::reference_nodes[a];
        return true;
      }
    return false;
  }
  // A collocation point inside an edge of its host (a mirror completion's point on a mirror,
  // bie/symmetrized.hpp; never on a surface numbered by number_flux_unknowns alone) lies on the
  // element across that edge too: the one holding both end vertices, at the same edge parameter.
  for (int k = 0; k < 2; ++k) {
    if (std::abs(c.reference[k]) != 1.0) continue;
    const double t = c.reference[1 - k];  // parameter along the host's edge, vertex v0 (−1) to v1 (+1)
    std::array<double, 2> r0{}, r1{};
    r0[k] = r1[k] = c.reference[k];
    r0[1 - k] = -1.0;
    r1[1 - k] = 1.0;
    int v0 = -1, v1 = -1;
    for (int a = 0; a < F::n_nodes; ++a) {
      if (F::reference_nodes[a] == r0) v0 = host[a];
      if (F::reference_nodes[a] == r1) v1 = host[a];
    }
    int a0 = -1, a1 = -1;
    for (int a = 0; a < F::n_nodes; ++a) {
      if (s.elements[e][a] == v0) a0 = a;
      if (s.elements[e][a] == v1) a1 = a;
    }
    if (v0 < 0 || v1 < 0 || a0 < 0 || a1 < 0) continue;
    const auto& p0 = F::reference_nodes[a0];
    const auto& p1 = F::reference_nodes[a1];
    reference = {0.5 * (p0[0] + p1[0]) + 0.5 * t * (p1[0] - p0[0]), 0.5 * (p0[1] + p1[1]) + 0.5 * t * (p1[1] - p0[1])};
    return true;
  }
  return false;
}

}  // namespace detail

/// The frequency-independent part of the operators for one surface and one singular model.
template <class F>
struct StaticOperators {
  SingularModel model;
  Eigen::MatrixXd collocation_shape;  ///< N_j(p_i), n_flux × n_potential
  Eigen::MatrixXd U_rankine, U_log;   ///< ∫ N_j ∂(1/r + images)/∂n, ∫ N_j ∂ln(r1 + |Z|)/∂n
  Eigen::MatrixXd V_rankine, V_log;   ///< ∫ (1/r + images) M_j,  ∫ ln(r1 + |Z|) M_j
  Eigen::MatrixXd W;                  ///< ∫ N_i M_j, n_potential × n_flux
  /// Regular Gauss points of every element (for the smooth remainder, per frequency).
  std::vector<std::vector<quadrature::SurfaceQuadraturePoint<F>>> gauss_points;
  /// The same points gathered, element after element (structure of arrays, length n_gauss):
  /// positions and unit normals.
  std::vector<double> gauss_x, gauss_y, gauss_z, gauss_nx, gauss_ny, gauss_nz;
  /// Weight × shape: entry (j, k) = w_k N_a(q_k) for the node a of q_k's element that carries
  /// unknown j. A row of ∫ f N_j dS over all elements is then shape_weight · (f(q_k))_k.
  Eigen::SparseMatrix<double, Eigen::RowMajor> shape_weight_potential;  ///< n_potential × n_gauss
  Eigen::SparseMatrix<double, Eigen::RowMajor> shape_weight_flux;       ///< n_flux × n_gauss
  int n_gauss() const { return static_cast<int>(gauss_x.size()); }
};

namespace detail {

/// The regular Gauss points (SmoothPoints × SmoothPoints per element) for the smooth remainder
/// G − S: op.gauss_points, the gathered op.gauss_* and the weight × shape matrices.
template <int SmoothPoints, class F>
void smooth_quadrature(const BoundarySurface<F>& s, StaticOperators<F>& op)
{
  static_assert(SmoothPoints >= 1 && SmoothPoints <= 16, "static_operators: SmoothPoints in [1, 16]");
  const int nq = s.n_flux(), np = s.n_potential();
  op.gauss_points.assign(s.n_elements(), {});
  std::vector<Eigen::Triplet<double>> potential_entries, flux_entries;
  for (int e = 0; e < s.n_elements(); ++e) {
    const auto x = s.element_nodes(e);
    // With no sources `subdivide` does not split: a plain tensor Gauss rule.
    subdivide<F, SmoothPoints>(x, {}, {-1, -1}, {1, 1}, 0, op.gauss_points[e], e);
    for (const auto& q : op.gauss_points[e]) {
      const int k = op.n_gauss();
      op.gauss_x.push_back(q.x[0]);
      op.gauss_y.push_back(q.x[1]);
      op.gauss_z.push_back(q.x[2]);
      op.gauss_nx.push_back(q.unit_normal[0]);
      op.gauss_ny.push_back(q.unit_normal[1]);
      op.gauss_nz.push_back(q.unit_normal[2]);
      for (int a = 0; a < F::n_nodes; ++a) {
        potential_entries.emplace_back(s.elements[e][a], k, q.weight * q.shape[a]);
        flux_entries.emplace_back(s.element_flux[e][a], k, q.weight * q.shape[a]);
      }
    }
  }
  op.shape_weight_potential.resize(np, op.n_gauss());
  op.shape_weight_potential.setFromTriplets(potential_entries.begin(), potential_entries.end());
  op.shape_weight_flux.resize(nq, op.n_gauss());
  op.shape_weight_flux.setFromTriplets(flux_entries.begin(), flux_entries.end());
}

/// Where a row of the operators is evaluated: its collocation point (on_surface: p lies on the
/// surface, at the collocation point's element and reference point), or another point p (an image
/// of the collocation point, bie/symmetrized.hpp), which is then treated as off the surface —
/// near-singular pairs subdivided, no Duffy rule. skip: the row is not needed.
struct RowPoint {
  Point3 x{};
  bool on_surface = true;
  bool skip = false;
};

/// The default: every row at its collocation point.
struct AtCollocationPoints {
  template <class F>
  RowPoint operator()(const BoundarySurface<F>& s, int i) const
  {
    return {s.collocation[static_cast<std::size_t>(i)].x, true, false};
  }
};

/// The integrals of the singular terms, collocation point after collocation point: calls
/// row(i, u_rankine, u_log, v_rankine, v_log) with the dense rows i of U_rankine, U_log
/// (length n_potential) and V_rankine, V_log (length n_flux) of StaticOperators. `point_of(s, i)`
/// says where row i is evaluated (RowPoint; skipped rows are not handed to `row`).
template <class F, class Row, class PointOf = AtCollocationPoints>
void singular_rows(const BoundarySurface<F>& s, const SingularModel& model, Row&& row, PointOf point_of = {})
{
  const int nq = s.n_flux(), np = s.n_potential();
  // Singular terms: per collocation point and element. Elements far from p and from its
  // images (diameter ≤ 0.75 × distance, the criterion `subdivide` applies at its root) use a
  // cached 5 × 5 Gauss rule; the others are subdivided or, if they hold p, get a Duffy rule.
  std::vector<std::vector<quadrature::SurfaceQuadraturePoint<F>>> far_points(s.n_elements());
  std::vector<Point3> centre(s.n_elements());
  std::vector<double> diameter(s.n_elements());
  for (int e = 0; e < s.n_elements(); ++e) {
    const auto x = s.element_nodes(e);
    subdivide<F, 5>(x, {}, {-1, -1}, {1, 1}, 0, far_points[e], e);
    centre[e] = element::map<F, 3>(x, {0.0, 0.0});
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        const Point3 d{x[a][0] - x[b][0], x[a][1] - x[b][1], x[a][2] - x[b][2]};
        diameter[e] = std::max(diameter[e], std::sqrt(dot3(d, d)));
      }
  }
  // Row i is accumulated in contiguous buffers and handed over once: scattered writes into
  // column-major matrices would touch a new cache line per entry.
  Eigen::RowVectorXd u_rankine(np), u_log(np), v_rankine(nq), v_log(nq);
  for (int i = 0; i < nq; ++i) {
    u_rankine.setZero();
    u_log.setZero();
    v_rankine.setZero();
    v_log.setZero();
    const RowPoint where = point_of(s, i);
    if (where.skip) continue;
    const Point3 p = where.x;
    std::vector<Point3> image_sources;
    if (model.free_surface_image || model.logarithm) image_sources.push_back({p[0], p[1], -p[2]});
    if (std::isfinite(model.seabed_depth)) image_sources.push_back({p[0], p[1], -2 * model.seabed_depth - p[2]});
    auto all_sources = image_sources;
    all_sources.push_back(p);
    for (int e = 0; e < s.n_elements(); ++e) {
      auto accumulate = [&](const std::vector<quadrature::SurfaceQuadraturePoint<F>>& pts, bool direct,
                            bool images) {
        for (const auto& q : pts) {
          auto t = singular_terms(model, p, q.x, q.unit_normal, direct);
          if (!images) t.images = t.images_dn = t.log = t.log_dn = 0;
          for (int a = 0; a < F::n_nodes; ++a) {
            const double w = q.weight * q.shape[a];
            u_rankine(s.elements[e][a]) += w * (t.direct_dn + t.images_dn);
            u_log(s.elements[e][a]) += w * t.log_dn;
            v_rankine(s.element_flux[e][a]) += w * (t.direct + t.images);
            v_log(s.element_flux[e][a]) += w * t.log;
          }
        }
      };
      double distance = std::numeric_limits<double>::infinity();
      for (const auto& src : all_sources) {
        const Point3 d{centre[e][0] - src[0], centre[e][1] - src[1], centre[e][2] - src[2]};
        distance = std::min(distance, std::sqrt(dot3(d, d)));
      }
      if (diameter[e] <= 0.75 * (1 + 1e-9) * distance) {  // the criterion of `subdivide`, ties included
        accumulate(far_points[e], true, true);
        continue;
      }
      const auto x = s.element_nodes(e);
      std::array<double, 2> ref{};
      std::vector<quadrature::SurfaceQuadraturePoint<F>> pts;
      if (where.on_surface && point_on_element(s, i, e, ref)) {
        // 1/r by Duffy at p; its normal derivative vanishes on the planar element itself.
        accumulate(quadrature::singular_surface_points<F, 8, 12>(x, ref, e), true, false);
        if (!image_sources.empty()) {
          subdivide<F>(x, image_sources, {-1, -1}, {1, 1}, 0, pts, e);
          accumulate(pts, false, true);
        }
      } else {
        subdivide<F>(x, all_sources, {-1, -1}, {1, 1}, 0, pts, e);
        accumulate(pts, true, true);
      }
    }
    row(i, u_rankine, u_log, v_rankine, v_log);
  }
}

}  // namespace detail

/// Integrates S over the surface: everything that does not change with the frequency.
/// SmoothPoints is the Gauss order per direction used per frequency for G − S on each element.
template <int SmoothPoints = 4, class F>
StaticOperators<F> static_operators(const BoundarySurface<F>& s, const SingularModel& model)
{
  static_assert(SmoothPoints >= 1 && SmoothPoints <= 16, "static_operators: SmoothPoints in [1, 16]");
  const int nq = s.n_flux(), np = s.n_potential();
  StaticOperators<F> op;
  op.model = model;
  op.collocation_shape = Eigen::MatrixXd::Zero(nq, np);
  op.U_rankine = Eigen::MatrixXd::Zero(nq, np);
  op.U_log = Eigen::MatrixXd::Zero(nq, np);
  op.V_rankine = Eigen::MatrixXd::Zero(nq, nq);
  op.V_log = Eigen::MatrixXd::Zero(nq, nq);
  op.W = Eigen::MatrixXd::Zero(np, nq);

  for (int i = 0; i < nq; ++i) {
    const auto& c = s.collocation[i];
    const auto n = F::shape(c.reference);
    for (int a = 0; a < F::n_nodes; ++a) op.collocation_shape(i, s.elements[c.element][a]) += n[a];
  }

  detail::smooth_quadrature<SmoothPoints>(s, op);
  for (int e = 0; e < s.n_elements(); ++e) {
    // W with 3 × 3 Gauss: exact for the biquartic products on flat (affine) elements.
    std::vector<quadrature::SurfaceQuadraturePoint<F>> pts;
    detail::subdivide<F, 3>(s.element_nodes(e), {}, {-1, -1}, {1, 1}, 0, pts, e);
    for (const auto& q : pts)
      for (int a = 0; a < F::n_nodes; ++a)
        for (int b = 0; b < F::n_nodes; ++b)
          op.W(s.elements[e][a], s.element_flux[e][b]) += q.weight * q.shape[a] * q.shape[b];
  }

  detail::singular_rows(s, model,
                        [&](int i, const Eigen::RowVectorXd& u_rankine, const Eigen::RowVectorXd& u_log,
                            const Eigen::RowVectorXd& v_rankine, const Eigen::RowVectorXd& v_log) {
                          op.U_rankine.row(i) = u_rankine;
                          op.U_log.row(i) = u_log;
                          op.V_rankine.row(i) = v_rankine;
                          op.V_log.row(i) = v_log;
                        });
  return op;
}

/// The operators at one frequency: U, V (complex) for the Green's function g whose singular
/// part is `op.model` with logarithm coefficient −2ν.
struct FrequencyOperators {
  Eigen::MatrixXcd U;  ///< n_flux × n_potential
  Eigen::MatrixXcd V;  ///< n_flux × n_flux
};

/// A Green's function with a many-points evaluator, found by argument-dependent lookup:
/// evaluate_many(g, R, z, ζ, out) on spans of equal length (green/finite_depth_batch.hpp for
/// FiniteDepthGreen). frequency_operators uses it when it exists, g.evaluate point by point
/// otherwise.
template <class G>
concept BatchGreenFunction =
    green::GreenFunction<G> && requires(const G& g, std::span<const double> a, std::span<green::GreenValue<double>> out) {
      evaluate_many(g, a, a, a, out);
    };

namespace detail {

/// G at p for all gathered Gauss points of `op` (R, z, ζ prepared by the caller).
template <class Green>
void green_at_gauss_points(const Green& g, std::span<const double> R, std::span<const double> z,
                           std::span<const double> zeta, std::span<green::GreenValue<double>> out)
{
  if constexpr (BatchGreenFunction<Green>) {
    evaluate_many(g, R, z, zeta, out);
  } else {
    for (std::size_t k = 0; k < R.size(); ++k) out[k] = g.evaluate(R[k], z[k], zeta[k]);
  }
}

}  // namespace detail

namespace detail {

/// The smooth remainder G − S at one frequency, a block of collocation points i0 … i0 + nb − 1
/// at a time: calls block(i0, nb, v, u) with v (n_flux × 2nb) and u (n_potential × 2nb) holding
/// ∫ (G − S)(p_i, q) M_j dS and ∫ N_j ∂(G − S)(p_i, q)/∂n_q dS, real and imaginary parts of
/// point i0 + b in columns 2b and 2b + 1 (see frequency_operators). `point_of(s, i).x` is where
/// row i is evaluated (its collocation point by default; the remainder is smooth everywhere).
template <class F, class Green, class Block, class PointOf = AtCollocationPoints>
void smooth_blocks(const BoundarySurface<F>& s, const StaticOperators<F>& op, const Green& g,
                   double log_coefficient, Block&& block, PointOf point_of = {})
{
  const int nq = s.n_flux(), ng = op.n_gauss();
  using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  constexpr int block_rows = 16;  // collocation points per sparse product
  Rows smooth_block(ng, 2 * block_rows), smooth_dn_block(ng, 2 * block_rows);
  std::vector<double> R(ng), z(ng);
  std::vector<green::GreenValue<double>> gv(ng);
  const std::span<const double> zeta(op.gauss_z);
  for (int i0 = 0; i0 < nq; i0 += block_rows) {
    const int nb = std::min(block_rows, nq - i0);
    for (int b = 0; b < nb; ++b) {
      const Point3 p = point_of(s, i0 + b).x;
      for (int k = 0; k < ng; ++k) {
        const double dx = p[0] - op.gauss_x[k], dy = p[1] - op.gauss_y[k];
        R[k] = std::sqrt(dx * dx + dy * dy);
        z[k] = p[2];
      }
      green_at_gauss_points(g, R, z, zeta, gv);
      for (int k = 0; k < ng; ++k) {
        const Point3 q{op.gauss_x[k], op.gauss_y[k], op.gauss_z[k]};
        const Point3 n{op.gauss_nx[k], op.gauss_ny[k], op.gauss_nz[k]};
        const auto t = singular_terms(op.model, p, q, n, true);
        const std::complex<double> smooth = gv[k].value - (t.direct + t.images + log_coefficient * t.log);
        // ∂R/∂n_q = −(p − q)_h · n_h / R
        const double dR_dn = R[k] > 0 ? -((p[0] - q[0]) * n[0] + (p[1] - q[1]) * n[1]) / R[k] : 0.0;
        const std::complex<double> smooth_dn = gv[k].d_dR * dR_dn + gv[k].d_dzeta * n[2] -
                                               (t.direct_dn + t.images_dn + log_coefficient * t.log_dn);
        smooth_block(k, 2 * b) = smooth.real();
        smooth_block(k, 2 * b + 1) = smooth.imag();
        smooth_dn_block(k, 2 * b) = smooth_dn.real();
        smooth_dn_block(k, 2 * b + 1) = smooth_dn.imag();
      }
    }
    const Eigen::MatrixXd v = op.shape_weight_flux * smooth_block.leftCols(2 * nb);          // nq × 2nb
    const Eigen::MatrixXd u = op.shape_weight_potential * smooth_dn_block.leftCols(2 * nb);  // np × 2nb
    block(i0, nb, v, u);
  }
}

}  // namespace detail

/// The wave part at one frequency. Per collocation point p_i: G at every gathered Gauss point at
/// once (batch evaluator if the Green's function has one), the smooth remainder G − S and its
/// normal derivative at each, stored for a block of collocation points as real (n_gauss × 2B)
/// matrices (real and imaginary parts side by side); the element integrals are then the sparse
/// products shape_weight · block, which give rows i0 … i0 + B of U and V.
template <class F, class Green>
FrequencyOperators frequency_operators(const BoundarySurface<F>& s, const StaticOperators<F>& op,
                                       const Green& g, double nu)
{
  static_assert(green::GreenFunction<Green>, "frequency_operators: Green must model GreenFunction");
  const int nq = s.n_flux(), np = s.n_potential();
  CFEBI_REQUIRE(op.shape_weight_flux.rows() == nq && op.shape_weight_potential.rows() == np,
                "the static operators (" << op.shape_weight_flux.rows() << " flux, " << op.shape_weight_potential.rows()
                                         << " potential unknowns) belong to another surface (" << nq << ", " << np << ")");
  const double log_coefficient = op.model.logarithm ? -2.0 * nu : 0.0;
  FrequencyOperators f;
  f.U = (two_pi * op.collocation_shape - op.U_rankine - log_coefficient * op.U_log).template cast<std::complex<double>>();
  f.V = (-(op.V_rankine + log_coefficient * op.V_log)).template cast<std::complex<double>>();
  detail::smooth_blocks(s, op, g, log_coefficient,
                        [&](int i0, int nb, const Eigen::MatrixXd& v, const Eigen::MatrixXd& u) {
                          for (int j = 0; j < nq; ++j)
                            for (int b = 0; b < nb; ++b) f.V(i0 + b, j) -= std::complex<double>(v(j, 2 * b), v(j, 2 * b + 1));
                          for (int j = 0; j < np; ++j)
                            for (int b = 0; b < nb; ++b) f.U(i0 + b, j) -= std::complex<double>(u(j, 2 * b), u(j, 2 * b + 1));
                        });
  return f;
}

/// The exterior Dirichlet-to-Neumann map D = V⁻¹ U (n_flux × n_potential): q = D φ.
inline Eigen::MatrixXcd dirichlet_to_neumann(const FrequencyOperators& f)
{
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu(f.V);
  return lu.solve(f.U);
}

/// K2 = −W D (n_potential × n_potential) from the Dirichlet-to-Neumann map D = V⁻¹ U.
template <class F>
Eigen::MatrixXcd coupling_block(const StaticOperators<F>& op, const Eigen::MatrixXcd& dtn)
{
  return -(op.W.template cast<std::complex<double>>() * dtn);
}

/// K2 = −W V⁻¹ U (n_potential × n_potential), the block added to the condensed FE system.
template <class F>
Eigen::MatrixXcd coupling_block(const StaticOperators<F>& op, const FrequencyOperators& f)
{
  return coupling_block(op, dirichlet_to_neumann(f));
}

/// The rows of FE mesh-node values (n_mesh_nodes × m) at the surface's potential nodes
/// (n_potential × m), through BoundarySurface::mesh_node.
template <class F>
Eigen::MatrixXcd surface_values(const BoundarySurface<F>& s, const Eigen::MatrixXcd& node_values)
{
  Eigen::MatrixXcd out(s.n_potential(), node_values.cols());
  for (int j = 0; j < s.n_potential(); ++j) {
    const int node = s.mesh_node[static_cast<std::size_t>(j)];
    CFEBI_REQUIRE(node >= 0 && node < node_values.rows(),
                  "surface node " << j << " has mesh node " << node << ", the values have " << node_values.rows()
                                  << " rows");
    out.row(j) = node_values.row(node);
  }
  return out;
}

/// q = V⁻¹ U Φ for the columns of Φ (n_potential × m) at one frequency, when the operators are
/// used once (a DtN check: bie::dtn_errors). The same integrals as static_operators,
/// frequency_operators and dirichlet_to_neumann (agreement to round-off), but U is applied to Φ
/// row by row as it is integrated — U, W and V⁻¹ U are never formed, and nothing is kept for
/// another frequency — and V is assembled once, complex, and LU-factorised in place. Memory
/// ≈ 16 n_flux² bytes (V) against ≈ 110 n_flux² for the three steps; time: G at every
/// (collocation point, Gauss point) pair, the singular rows, and one LU (≈ 8/3 n_flux³ flops).
template <int SmoothPoints = 4, class F, class Green>
Eigen::MatrixXcd apply_dirichlet_to_neumann(const BoundarySurface<F>& s, const SingularModel& model, const Green& g,
                                            double nu, const Eigen::MatrixXcd& phi)
{
  static_assert(green::GreenFunction<Green>, "apply_dirichlet_to_neumann: Green must model GreenFunction");
  const int nq = s.n_flux(), np = s.n_potential();
  const auto m = phi.cols();
  CFEBI_REQUIRE(phi.rows() == np, "apply_dirichlet_to_neumann: the potentials have " << phi.rows()
                                      << " rows, the surface has " << np << " potential unknowns");
  CFEBI_REQUIRE(m >= 1, "apply_dirichlet_to_neumann: no potentials to map");
  const double log_coefficient = model.logarithm ? -2.0 * nu : 0.0;
  const Eigen::MatrixXd phi_re = phi.real(), phi_im = phi.imag();
  Eigen::MatrixXd u_phi_re(nq, m), u_phi_im(nq, m);
  Eigen::MatrixXcd V(nq, nq);

  // Singular part, row by row: U's row as frequency_operators forms it, applied to Φ at once.
  Eigen::RowVectorXd shape = Eigen::RowVectorXd::Zero(np), u_row(np);
  detail::singular_rows(s, model,
                        [&](int i, const Eigen::RowVectorXd& u_rankine, const Eigen::RowVectorXd& u_log,
                            const Eigen::RowVectorXd& v_rankine, const Eigen::RowVectorXd& v_log) {
                          const auto& c = s.collocation[i];
                          const auto n = F::shape(c.reference);
                          for (int a = 0; a < F::n_nodes; ++a) shape(s.elements[c.element][a]) += n[a];
                          u_row = two_pi * shape - u_rankine - log_coefficient * u_log;
                          for (int a = 0; a < F::n_nodes; ++a) shape(s.elements[c.element][a]) = 0;
                          u_phi_re.row(i).noalias() = u_row * phi_re;
                          u_phi_im.row(i).noalias() = u_row * phi_im;
                          V.row(i) = (-(v_rankine + log_coefficient * v_log)).template cast<std::complex<double>>();
                        });

  // Smooth part, a block of rows at a time: (U_smooth Φ)(i0 + b, :) = Σ_j u_b(j) Φ(j, :).
  StaticOperators<F> quadrature;
  quadrature.model = model;
  detail::smooth_quadrature<SmoothPoints>(s, quadrature);
  detail::smooth_blocks(s, quadrature, g, log_coefficient,
                        [&](int i0, int nb, const Eigen::MatrixXd& v, const Eigen::MatrixXd& u) {
                          for (int j = 0; j < nq; ++j)
                            for (int b = 0; b < nb; ++b) V(i0 + b, j) -= std::complex<double>(v(j, 2 * b), v(j, 2 * b + 1));
                          const Eigen::MatrixXd ut_re = u.transpose() * phi_re, ut_im = u.transpose() * phi_im;  // 2nb × m
                          for (int b = 0; b < nb; ++b) {
                            u_phi_re.row(i0 + b) -= ut_re.row(2 * b) - ut_im.row(2 * b + 1);
                            u_phi_im.row(i0 + b) -= ut_im.row(2 * b) + ut_re.row(2 * b + 1);
                          }
                        });

  Eigen::MatrixXcd rhs(nq, m);
  rhs.real() = u_phi_re;
  rhs.imag() = u_phi_im;
  const Eigen::PartialPivLU<Eigen::Ref<Eigen::MatrixXcd>> lu(V);  // in place: V holds the factors
  return lu.solve(rhs);
}

}  // namespace cfebi::bie
