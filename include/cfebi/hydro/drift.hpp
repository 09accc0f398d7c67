#pragma once
/// \file
/// Mean (second-order, time-averaged) drift forces in regular waves from one frequency's
/// first-order solution, by two independent methods (docs/theory.md "Mean drift forces"):
///
/// - far field, momentum through each box S_J (n out of the box): for the bodies inside it,
///     F̄_h = ∫_{S_J} [(ρ/4)|∇φ|² n_h − (ρ/2) Re(∇_hφ ∂φ*/∂n)] dS − (ρg/4) ∮_{S_J ∩ z=0} |η|² n_h dl,
///   h = x, y, and the same with the lever arm for the yaw moment;
/// - near field, pressure on each body (n^B out of the body, into the fluid):
///     F̄ = (ρ/4)∫|∇φ|² n^B dS − (ρg/4)∮_WL |η_r|² N dl − ½Re∫(X·∇p1*) n^B dS + ½Re(α × F1*) + F̄_hs,
///   all six components about the body's reference point.
///
/// φ = φ0 + φ7 + Σ_j ξ_j φ_j is the total potential of a heading with the motions ξ of the
/// independent modes (zero for fixed bodies), per unit wave amplitude, so every drift force is per
/// unit amplitude squared (N/m², N m/m²), on the body, in global axes. On the body and on S_J the
/// gradient is the surface gradient of the interpolated nodal φ plus the normal derivative from the
/// boundary condition (body: Σ_j ξ_j (−iω n^B_j)) or from the integral equation's flux (S_J); φ0
/// and ∇φ0 are exact. Surface integrals use BodyQuadrature (4 × 4 Gauss points on a quadratic
/// face), line integrals 4 Gauss points per edge.
///
/// Near field, what is left out (docs/theory.md): second-order mean displacements (set-down, mean
/// heel), so the vertical force, roll and pitch moments of a floating body carry no hydrostatic
/// term; the motion terms of generalised (deforming) modes — a body with a free generalised mode
/// gets NaN near-field drift (its far field is complete). Measured accuracy: docs/validation.md
/// "Mean drift forces".
///
///   const DriftForces d = drift_forces(system.mesh(), system.surface(), r, motions, hydrostatics);
///   d.near_field(h, 6 * b + 0);   // mean surge force on body b, heading h
///   d.far_field(h, 3 * k + 2);    // mean yaw moment from box k's momentum flux

#include <cfebi/bie/surface.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/element/element.hpp>
#include <cfebi/element/isoparametric.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/hydro/hydrostatics.hpp>
#include <cfebi/hydro/waves.hpp>
#include <cfebi/mesh/mesh.hpp>
#include <cfebi/quadrature/gauss_legendre.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <utility>
#include <vector>

namespace cfebi::hydro {

/// The mean drift forces of one frequency (per unit wave amplitude squared).
struct DriftForces {
  /// n_headings × 6 n_bodies: body b's mean force (x, y, z) and moment about its reference point
  /// (x, y, z) by pressure integration; NaN for a body moved by a free generalised mode.
  Eigen::MatrixXd near_field;
  /// n_headings × 3 n_boxes: the mean force (x, y) and yaw moment on the bodies inside box k
  /// (boxes in ascending id) from the momentum flux through its surface; the moment about
  /// box_reference[k].
  Eigen::MatrixXd far_field;
  std::vector<int> box_ids;                    ///< the boxes' ids, ascending
  std::vector<std::vector<int>> box_bodies;    ///< the bodies (indices b) inside each box
  std::vector<mesh::Point3> box_reference;     ///< the reference point of the box's body (one body), else the origin
};

namespace detail {

using Complex = std::complex<double>;
using CVector3 = Eigen::Vector3cd;

/// The surface gradient of face interpolations at reference point s of face element F with node
/// coordinates x: ∇_s f = Σ_k (∂f/∂ξ_k) t^k with the dual tangents t^k = Σ_l g^{kl} t_l
/// (t_k = ∂x/∂ξ_k, g_kl = t_k · t_l). Made once per point, applied to the nodal values of every
/// heading.
template <class F>
class SurfaceGradient {
 public:
  SurfaceGradient(const element::NodeCoordinates<F, 3>& x, const typename F::Point& s) : g_(F::gradients(s))
  {
    std::array<Eigen::Vector3d, 2> t{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    for (int a = 0; a < F::n_nodes; ++a)
      for (int k = 0; k < 2; ++k) t[static_cast<std::size_t>(k)] += g_[a][k] * Eigen::Vector3d(x[a][0], x[a][1], x[a][2]);
    Eigen::Matrix2d metric;
    metric << t[0].dot(t[0]), t[0].dot(t[1]), t[1].dot(t[0]), t[1].dot(t[1]);
    const Eigen::Matrix2d inv = metric.inverse();
    for (int k = 0; k < 2; ++k)
      dual_[static_cast<std::size_t>(k)] = (inv(k, 0) * t[0] + inv(k, 1) * t[1]).cast<Complex>();
  }

  template <class Values>
  CVector3 operator()(const Values& f) const
  {
    std::array<Complex, 2> df{};
    for (int a = 0; a < F::n_nodes; ++a)
      for (int k = 0; k < 2; ++k) df[static_cast<std::size_t>(k)] += g_[a][k] * f[a];
    return df[0] * dual_[0] + df[1] * dual_[1];
  }

 private:
  decltype(F::gradients(std::declval<typename F::Point>())) g_;
  std::array<CVector3, 2> dual_{};
};

/// The edges (quad_edges numbering) of a quadratic quadrilateral face whose three nodes lie on
/// z = 0 (within tol).
template <class F>
std::vector<int> waterline_edges(const element::NodeCoordinates<F, 3>& x, double tol)
{
  static_assert(F::n_nodes == 8 || F::n_nodes == 9, "waterline_edges: a quadratic quadrilateral face");
  std::vector<int> out;
  for (int e = 0; e < 4; ++e) {
    const auto& edge = element::detail::quad_edges[static_cast<std::size_t>(e)];
    if (std::abs(x[edge[0]][2]) <= tol && std::abs(x[edge[1]][2]) <= tol && std::abs(x[edge[2]][2]) <= tol) out.push_back(e);
  }
  return out;
}

/// Calls f(s, dξ/dt, w) at the points t of a 4-point Gauss rule (weights w) along edge e of the
/// reference square, ξ(t) from the edge's first vertex (t = −1) to its second (t = 1); the length
/// element is edge_length_element(x, s, dξ/dt).
template <class F, class G>
void for_each_edge_point(int e, G&& f)
{
  using Rule = quadrature::GaussLegendre<4>;
  const auto& edge = element::detail::quad_edges[static_cast<std::size_t>(e)];
  const auto& a = F::reference_nodes[edge[0]];
  const auto& b = F::reference_nodes[edge[1]];
  for (int q = 0; q < Rule::n_points; ++q) {
    const double t = Rule::points[q][0];
    const typename F::Point s{0.5 * (1 - t) * a[0] + 0.5 * (1 + t) * b[0], 0.5 * (1 - t) * a[1] + 0.5 * (1 + t) * b[1]};
    const std::array<double, 2> ds_dt{0.5 * (b[0] - a[0]), 0.5 * (b[1] - a[1])};
    f(s, ds_dt, Rule::weights[q]);
  }
}

/// |∂x/∂t| along an edge: Σ_a x_a (∇N_a · dξ/dt).
template <class F>
double edge_length_element(const element::NodeCoordinates<F, 3>& x, const typename F::Point& s, const std::array<double, 2>& ds_dt)
{
  const auto g = F::gradients(s);
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (int a = 0; a < F::n_nodes; ++a) t += (g[a][0] * ds_dt[0] + g[a][1] * ds_dt[1]) * Eigen::Vector3d(x[a][0], x[a][1], x[a][2]);
  return t.norm();
}

inline Eigen::Vector3d vec(const mesh::Point3& p) { return {p[0], p[1], p[2]}; }

/// a × b of complex vectors without conjugation (Eigen's cross() conjugates complex results).
inline CVector3 cross(const CVector3& a, const CVector3& b)
{
  return {a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0)};
}

/// Total scattered + radiated nodal potential of each heading: φ7 + Σ_j ξ_j φ_j over the
/// independent modes (n_nodes × n_headings).
inline Eigen::MatrixXcd disturbance_potential(const FrequencyResult& r, const Eigen::MatrixXcd& xi, int n_independent)
{
  return r.diffraction_potential + r.radiation_potential.leftCols(n_independent) * xi.leftCols(n_independent).transpose();
}

/// The motions used: n_headings × n_modes, zero if `motions` is empty (every body held).
inline Eigen::MatrixXcd drift_motions(const FrequencyResult& r, const Eigen::MatrixXcd& motions)
{
  if (motions.size() == 0) return Eigen::MatrixXcd::Zero(r.n_headings(), r.n_modes());
  CFEBI_REQUIRE(motions.rows() == r.n_headings() && motions.cols() == r.n_modes(),
                "drift: the motions are " << motions.rows() << " x " << motions.cols() << ", the result has "
                                          << r.n_headings() << " headings and " << r.n_modes() << " modes");
  CFEBI_REQUIRE(motions.allFinite(), "drift: the motions are not finite");
  return motions;
}

}  // namespace detail

/// Near-field (pressure-integration) drift of every body: n_headings × 6 n_bodies (see the file
/// comment). `motions` (n_headings × n_modes, the study's motions; empty = all bodies fixed) and,
/// for each body that moves, its `hydrostatics` (waterplane moments about its reference point).
template <class E, class Rule = BodyQuadrature<E>>
Eigen::MatrixXd near_field_drift(const mesh::Mesh<E>& mesh, const FrequencyResult& r, const Eigen::MatrixXcd& motions = {},
                                 const std::vector<Hydrostatics>& hydrostatics = {})
{
  using Face = typename E::FaceElement;
  using detail::Complex;
  using detail::CVector3;
  static_assert(E::dim == 3, "near_field_drift: a three-dimensional mesh");
  CFEBI_REQUIRE(r.radiation_potential.rows() == mesh.n_nodes(),
                "drift: the result has potentials on " << r.radiation_potential.rows() << " nodes, the mesh has " << mesh.n_nodes());
  const std::vector<int> ids = body_ids(mesh);
  CFEBI_REQUIRE(ids == r.body_ids, "drift: the mesh's bodies are not the result's");
  const ModeSet& modes = r.mode_set;
  const int nb = r.n_bodies(), nh = r.n_headings(), ni = modes.n_independent(), nm = modes.n_modes();
  const Eigen::MatrixXcd xi = detail::drift_motions(r, motions);
  const double rho = r.water().density, g = r.water().gravity, omega = r.omega();
  const Complex i_omega(0, omega);

  // which bodies move, and whether by a generalised mode
  std::vector<char> moves(static_cast<std::size_t>(nb), 0), deforms(static_cast<std::size_t>(nb), 0);
  for (int i = 0; i < ni; ++i) {
    const int b = modes.body(i);
    if (xi.col(i).cwiseAbs().maxCoeff() == 0) continue;
    moves[static_cast<std::size_t>(b)] = 1;
    if (i >= modes.n_rigid()) deforms[static_cast<std::size_t>(b)] = 1;
  }
  for (int b = 0; b < nb; ++b)
    CFEBI_REQUIRE(!moves[static_cast<std::size_t>(b)] || static_cast<int>(hydrostatics.size()) == nb,
                  "drift: body " << b << " moves, and the hydrostatics of the " << nb << " bodies are not given");

  const Eigen::MatrixXcd phi_nodes = detail::disturbance_potential(r, xi, ni);
  std::vector<IncidentWave> waves;
  for (double beta : r.headings) waves.emplace_back(r.frequency, beta);

  // accumulators per heading and body
  const auto zero3 = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> force(static_cast<std::size_t>(nh * nb), zero3), moment(force);
  std::vector<CVector3> f1(static_cast<std::size_t>(nh * nb), CVector3::Zero()), m1(f1);
  auto slot = [nb](int h, int b) { return static_cast<std::size_t>(h * nb + b); };
  auto rigid = [&](int h, int b, int k) { return xi(h, 6 * b + k); };

  double length = 0;  // the mesh's size, for the waterline tolerance
  for (const auto& p : mesh.nodes) length = std::max({length, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  const double tol = 1e-9 * (1 + length);

  Eigen::VectorXd n_i(nm);
  std::array<Complex, Face::n_nodes> values{};
  for (const auto& face : mesh.boundary_faces) {
    if (face.tag.kind != mesh::BoundaryKind::body) continue;
    const int b = static_cast<int>(std::lower_bound(ids.begin(), ids.end(), face.tag.body) - ids.begin());
    const Eigen::Vector3d ref = detail::vec(modes.reference_points()[static_cast<std::size_t>(b)]);
    const auto x = element::face_coordinates<E>(mesh.element_nodes(face.element), face.local_face);
    const auto nodes = mesh.face_nodes(face);
    // -- the wetted surface
    for (int q = 0; q < Rule::n_points; ++q) {
      const auto s = element::surface_map<Face>(x, Rule::points[q], face.local_face);
      const detail::SurfaceGradient<Face> surface_gradient(x, Rule::points[q]);
      const double w = Rule::weights[q] * s.area_element;
      const mesh::Point3 p{s.x[0], s.x[1], s.x[2]};
      const Eigen::Vector3d n(-s.unit_normal[0], -s.unit_normal[1], -s.unit_normal[2]);
      const Eigen::Vector3d arm = detail::vec(p) - ref;
      modes.normals(b, p, {n(0), n(1), n(2)}, n_i);
      for (int h = 0; h < nh; ++h) {
        const auto v = waves[static_cast<std::size_t>(h)].evaluate(p);
        const CVector3 grad0(v.gradient[0], v.gradient[1], v.gradient[2]);
        Complex phi = v.potential, dn = 0;
        for (int a = 0; a < Face::n_nodes; ++a) {
          values[static_cast<std::size_t>(a)] = phi_nodes(nodes[a], h);
          phi += s.shape[a] * values[static_cast<std::size_t>(a)];
        }
        for (int i = 0; i < ni; ++i)
          if (modes.body(i) == b) dn += xi(h, i) * (-i_omega * n_i(i));
        const CVector3 grad = surface_gradient(values) + grad0 -
                              (n.cast<Complex>() * (n(0) * grad0(0) + n(1) * grad0(1) + n(2) * grad0(2))) +
                              n.cast<Complex>() * dn;
        const Complex p1 = i_omega * rho * phi;
        double pressure = 0.25 * rho * grad.squaredNorm();  // (ρ/4)|∇φ|², on the body as −p̄ n
        if (moves[static_cast<std::size_t>(b)]) {
          const CVector3 xi_t(rigid(h, b, 0), rigid(h, b, 1), rigid(h, b, 2));
          const CVector3 alpha(rigid(h, b, 3), rigid(h, b, 4), rigid(h, b, 5));
          const CVector3 X = xi_t + detail::cross(alpha, arm.cast<Complex>());
          const CVector3 grad_p1 = i_omega * rho * grad;
          // X · ∇p1*: both complex amplitudes, no conjugation of X
          const Complex x_grad_p = X(0) * std::conj(grad_p1(0)) + X(1) * std::conj(grad_p1(1)) + X(2) * std::conj(grad_p1(2));
          pressure -= 0.5 * x_grad_p.real();
        }
        force[slot(h, b)] += (w * pressure) * n;
        moment[slot(h, b)] += (w * pressure) * arm.cross(n);
        f1[slot(h, b)] -= (w * p1) * n.cast<Complex>();
        m1[slot(h, b)] -= (w * p1) * arm.cross(n).cast<Complex>();
      }
    }
    // -- the waterline strip
    for (int e : detail::waterline_edges<Face>(x, tol)) {
      detail::for_each_edge_point<Face>(e, [&](const typename Face::Point& sp, const std::array<double, 2>& ds_dt, double wq) {
        const auto s = element::surface_map<Face>(x, sp, face.local_face);
        const double dl = wq * detail::edge_length_element<Face>(x, sp, ds_dt);
        const mesh::Point3 p{s.x[0], s.x[1], 0.0};
        Eigen::Vector3d n(-s.unit_normal[0], -s.unit_normal[1], -s.unit_normal[2]);
        const double nh_len = std::hypot(n(0), n(1));
        CFEBI_REQUIRE(nh_len > 1e-3, "drift: body " << b << " meets the free surface horizontally at (" << p[0] << ", " << p[1]
                                                     << "): the waterline term needs a hull that pierces the surface");
        const Eigen::Vector3d strip = n / nh_len;  // N: the strip's normal per unit height
        const Eigen::Vector3d arm = detail::vec(p) - ref;
        for (int h = 0; h < nh; ++h) {
          Complex phi = waves[static_cast<std::size_t>(h)].evaluate(p).potential;
          for (int a = 0; a < Face::n_nodes; ++a) phi += s.shape[a] * phi_nodes(nodes[a], h);
          Complex eta_r = (i_omega / g) * phi;
          if (moves[static_cast<std::size_t>(b)]) {
            const CVector3 alpha(rigid(h, b, 3), rigid(h, b, 4), rigid(h, b, 5));
            eta_r -= rigid(h, b, 2) + (alpha(0) * arm(1) - alpha(1) * arm(0));
          }
          const double line = -0.25 * rho * g * std::norm(eta_r) * dl;
          force[slot(h, b)] += line * strip;
          moment[slot(h, b)] += line * arm.cross(strip);
        }
      });
    }
  }

  Eigen::MatrixXd out(nh, 6 * nb);
  for (int h = 0; h < nh; ++h)
    for (int b = 0; b < nb; ++b) {
      Eigen::Vector3d f = force[slot(h, b)], m = moment[slot(h, b)];
      if (moves[static_cast<std::size_t>(b)]) {
        const CVector3 xi_t(rigid(h, b, 0), rigid(h, b, 1), rigid(h, b, 2));
        const CVector3 alpha(rigid(h, b, 3), rigid(h, b, 4), rigid(h, b, 5));
        auto mean_cross = [](const CVector3& a, const CVector3& c) {  // ½ Re(a × c*)
          return Eigen::Vector3d(0.5 * detail::cross(a, c.conjugate()).real());
        };
        f += mean_cross(alpha, f1[slot(h, b)]);
        m += mean_cross(alpha, m1[slot(h, b)]) + mean_cross(xi_t, f1[slot(h, b)]);
        // hydrostatic pressure on the moved hull: horizontal force and yaw moment
        const Hydrostatics& hs = hydrostatics[static_cast<std::size_t>(b)];
        const Complex z_area = xi_t(2) * hs.waterplane_area + alpha(0) * hs.first_moment_y - alpha(1) * hs.first_moment_x;
        const Complex qx = xi_t(2) * hs.first_moment_x + alpha(0) * hs.second_moment_xy - alpha(1) * hs.second_moment_xx;
        const Complex qy = xi_t(2) * hs.first_moment_y + alpha(0) * hs.second_moment_yy - alpha(1) * hs.second_moment_xy;
        f(0) += -0.5 * rho * g * (z_area * std::conj(alpha(1))).real();
        f(1) += -0.5 * rho * g * (z_area * std::conj(-alpha(0))).real();
        m(2) += -0.5 * rho * g * (qx * std::conj(-alpha(0)) - qy * std::conj(alpha(1))).real();
      }
      const bool unknown = deforms[static_cast<std::size_t>(b)] != 0;
      for (int k = 0; k < 3; ++k) {
        out(h, 6 * b + k) = unknown ? std::numeric_limits<double>::quiet_NaN() : f(k);
        out(h, 6 * b + 3 + k) = unknown ? std::numeric_limits<double>::quiet_NaN() : m(k);
      }
    }
  return out;
}

/// Far-field (momentum-flux) drift through every box of `surface` (the S_J of the solve, with
/// its mesh): fills far_field, box_ids, box_bodies and box_reference of `out`.
template <class E, class Face>
void far_field_drift(const mesh::Mesh<E>& mesh, const bie::BoundarySurface<Face>& surface, const FrequencyResult& r,
                     const Eigen::MatrixXcd& motions, DriftForces& out)
{
  using detail::Complex;
  using detail::CVector3;
  using Rule = quadrature::TensorRule<quadrature::GaussLegendre<Face::degree + 2>, 2>;
  CFEBI_REQUIRE(r.radiation_flux.rows() == surface.n_flux() && r.diffraction_flux.rows() == surface.n_flux(),
                "drift: the result's S_J flux has " << r.radiation_flux.rows() << " rows, the surface " << surface.n_flux()
                                                    << " flux unknowns (a result of this system's solve is needed)");
  CFEBI_REQUIRE(r.radiation_potential.rows() == mesh.n_nodes(), "drift: the result is not of this mesh");
  const ModeSet& modes = r.mode_set;
  const int nh = r.n_headings(), ni = modes.n_independent();
  const Eigen::MatrixXcd xi = detail::drift_motions(r, motions);
  const Eigen::MatrixXcd phi_nodes = detail::disturbance_potential(r, xi, ni);
  const Eigen::MatrixXcd flux = r.diffraction_flux + r.radiation_flux.leftCols(ni) * xi.leftCols(ni).transpose();
  const double rho = r.water().density, g = r.water().gravity;
  const Complex i_omega(0, r.omega());
  std::vector<IncidentWave> waves;
  for (double beta : r.headings) waves.emplace_back(r.frequency, beta);

  // the boxes, their plans, the bodies inside them
  out.box_ids = surface.element_box;
  std::sort(out.box_ids.begin(), out.box_ids.end());
  out.box_ids.erase(std::unique(out.box_ids.begin(), out.box_ids.end()), out.box_ids.end());
  const int nk = static_cast<int>(out.box_ids.size());
  auto box_index = [&](int id) { return static_cast<int>(std::lower_bound(out.box_ids.begin(), out.box_ids.end(), id) - out.box_ids.begin()); };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::array<double, 4>> plan(static_cast<std::size_t>(nk), {inf, -inf, inf, -inf});
  for (int e = 0; e < surface.n_elements(); ++e) {
    auto& pl = plan[static_cast<std::size_t>(box_index(surface.element_box[static_cast<std::size_t>(e)]))];
    for (int a : surface.elements[static_cast<std::size_t>(e)]) {
      const auto& p = surface.nodes[static_cast<std::size_t>(a)];
      pl = {std::min(pl[0], p[0]), std::max(pl[1], p[0]), std::min(pl[2], p[1]), std::max(pl[3], p[1])};
    }
  }
  const std::vector<int> ids = body_ids(mesh);
  out.box_bodies.assign(static_cast<std::size_t>(nk), {});
  for (const auto& face : mesh.boundary_faces) {
    if (face.tag.kind != mesh::BoundaryKind::body) continue;
    const int b = static_cast<int>(std::lower_bound(ids.begin(), ids.end(), face.tag.body) - ids.begin());
    const auto& p = mesh.nodes[static_cast<std::size_t>(mesh.face_nodes(face)[0])];
    for (int k = 0; k < nk; ++k) {
      const auto& pl = plan[static_cast<std::size_t>(k)];
      auto& list = out.box_bodies[static_cast<std::size_t>(k)];
      if (p[0] >= pl[0] && p[0] <= pl[1] && p[1] >= pl[2] && p[1] <= pl[3] && std::find(list.begin(), list.end(), b) == list.end())
        list.push_back(b);
    }
  }
  out.box_reference.assign(static_cast<std::size_t>(nk), mesh::Point3{0, 0, 0});
  for (int k = 0; k < nk; ++k) {
    auto& list = out.box_bodies[static_cast<std::size_t>(k)];
    std::sort(list.begin(), list.end());
    if (list.size() == 1) out.box_reference[static_cast<std::size_t>(k)] = modes.reference_points()[static_cast<std::size_t>(list[0])];
  }

  double length = 0;
  for (const auto& p : surface.nodes) length = std::max({length, std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
  const double tol = 1e-9 * (1 + length);

  out.far_field = Eigen::MatrixXd::Zero(nh, 3 * nk);
  std::array<Complex, Face::n_nodes> values{};
  for (int e = 0; e < surface.n_elements(); ++e) {
    const int k = box_index(surface.element_box[static_cast<std::size_t>(e)]);
    const Eigen::Vector3d ref = detail::vec(out.box_reference[static_cast<std::size_t>(k)]);
    const auto [axis, sign] = bie::box_face_normal(surface.element_face[static_cast<std::size_t>(e)]);
    CFEBI_REQUIRE(axis >= 0, "drift: surface element " << e << " is on no box face");
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n(axis) = sign;
    const auto x = surface.element_nodes(e);
    const auto& el = surface.elements[static_cast<std::size_t>(e)];
    const auto& fl = surface.element_flux[static_cast<std::size_t>(e)];
    std::array<int, Face::n_nodes> node{};
    for (int a = 0; a < Face::n_nodes; ++a) {
      node[static_cast<std::size_t>(a)] = surface.mesh_node[static_cast<std::size_t>(el[static_cast<std::size_t>(a)])];
      CFEBI_REQUIRE(node[static_cast<std::size_t>(a)] >= 0, "drift: surface node " << el[static_cast<std::size_t>(a)] << " has no mesh node");
    }
    // a horizontal force density (fx, fy) at p: the force, and its yaw moment (arm × f)_z, which is
    // (ρ/4)|∇φ|² (arm × n)_z − (ρ/2) Re((arm × ∇φ)_z ∂φ*/∂n) for the surface term
    auto add = [&](int h, double w, const Eigen::Vector3d& p, double fx, double fy) {
      const Eigen::Vector3d arm = p - ref;
      out.far_field(h, 3 * k) += w * fx;
      out.far_field(h, 3 * k + 1) += w * fy;
      out.far_field(h, 3 * k + 2) += w * (arm(0) * fy - arm(1) * fx);
    };
    for (int q = 0; q < Rule::n_points; ++q) {
      const auto s = element::surface_map<Face>(x, Rule::points[q]);
      const detail::SurfaceGradient<Face> surface_gradient(x, Rule::points[q]);
      const double w = Rule::weights[q] * s.area_element;
      const mesh::Point3 p{s.x[0], s.x[1], s.x[2]};
      for (int h = 0; h < nh; ++h) {
        const auto v = waves[static_cast<std::size_t>(h)].evaluate(p);
        const CVector3 grad0(v.gradient[0], v.gradient[1], v.gradient[2]);
        Complex dn = grad0(axis) * sign;
        for (int a = 0; a < Face::n_nodes; ++a) {
          values[static_cast<std::size_t>(a)] = phi_nodes(node[static_cast<std::size_t>(a)], h);
          dn += s.shape[a] * flux(fl[static_cast<std::size_t>(a)], h);
        }
        CVector3 grad = surface_gradient(values) + grad0;
        grad(axis) = sign * dn;  // the normal component: the integral equation's flux (and ∂φ0/∂n)
        // (ρ/4)|∇φ|² n_h − (ρ/2) Re(∂_hφ ∂φ*/∂n), h = x, y
        const double quad = 0.25 * rho * grad.squaredNorm();
        const double fx = quad * n(0) - 0.5 * rho * (grad(0) * std::conj(dn)).real();
        const double fy = quad * n(1) - 0.5 * rho * (grad(1) * std::conj(dn)).real();
        add(h, w, detail::vec(p), fx, fy);
      }
    }
    if (axis == 2) continue;  // the bottom has no waterline
    for (int edge : detail::waterline_edges<Face>(x, tol)) {
      detail::for_each_edge_point<Face>(edge, [&](const typename Face::Point& sp, const std::array<double, 2>& ds_dt, double wq) {
        const auto s = element::surface_map<Face>(x, sp);
        const double dl = wq * detail::edge_length_element<Face>(x, sp, ds_dt);
        const mesh::Point3 p{s.x[0], s.x[1], 0.0};
        for (int h = 0; h < nh; ++h) {
          Complex phi = waves[static_cast<std::size_t>(h)].evaluate(p).potential;
          for (int a = 0; a < Face::n_nodes; ++a) phi += s.shape[a] * phi_nodes(node[static_cast<std::size_t>(a)], h);
          const double line = -0.25 * rho * g * std::norm((i_omega / g) * phi);
          add(h, dl, detail::vec(p), line * n(0), line * n(1));
        }
      });
    }
  }
}

/// Both methods at once (see the file comment): `mesh` and `surface` those of the solve
/// (system.mesh(), system.surface()), `motions` the study's (empty: every body held).
template <class E, class Face>
DriftForces drift_forces(const mesh::Mesh<E>& mesh, const bie::BoundarySurface<Face>& surface, const FrequencyResult& r,
                         const Eigen::MatrixXcd& motions = {}, const std::vector<Hydrostatics>& hydrostatics = {})
{
  DriftForces out;
  out.near_field = near_field_drift(mesh, r, motions, hydrostatics);
  far_field_drift(mesh, surface, r, motions, out);
  return out;
}

}  // namespace cfebi::hydro
