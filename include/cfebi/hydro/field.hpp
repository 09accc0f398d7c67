#pragma once
/// \file
/// The wave field anywhere in the fluid: potential φ, velocity ∇φ (complex amplitudes; the
/// physical velocity is Re{∇φ e^{−iωt}}) and, on z = 0, the free-surface elevation
/// η = (iω/g) φ (docs/theory.md "Field output"; for the incident wave η0 = A e^{ik(x cos β + y sin β)}), at a list of
/// points (docs/field-output.md).
///
/// Inside a box (V1) the finite-element solution is interpolated: the point is located in an
/// element (a uniform grid of element bounding boxes, then the isoparametric inverse map by
/// Newton), φ = Σ N_a φ_a and ∇φ = Σ ∇N_a φ_a. Outside every box (V2) the representation
/// formula of the exterior problem (docs/theory.md, "The exterior integral equation on S_J"),
/// with n the normal of S_J out of the boxes (into V2) and q = ∂φ/∂n on S_J:
///
///   4π φ(p) = ∫_{S_J} [ φ(x) ∂G(p, x)/∂n_x − G(p, x) q(x) ] dS_x,
///   4π ∇φ(p) = ∫_{S_J} [ φ(x) ∇_p ∂G(p, x)/∂n_x − ∇_p G(p, x) q(x) ] dS_x,
///
/// φ on S_J from the nodes (continuous), q face-wise from the integral equation, q = V⁻¹ U φ_J
/// (FrequencyResult::radiation_flux / diffraction_flux, kept from the solve). The integrals are
/// adaptive: each S_J element is subdivided until every piece is smaller than 0.75 × its
/// distance to p and to p's free-surface (and seabed) image, 6 × 6 Gauss points per piece.
/// ∇_p ∂G/∂n_x = ∂/∂n_x (∇_p G) needs second derivatives of G, which the Green's functions do
/// not provide: it is the fourth-order central difference of the exact ∇_p G along n_x, step
/// h = 0.01 min(|p − x|, 1/ν, d/π) (truncation ≈ h⁴/30 relative, measured in
/// docs/field-output.md), four more Green's-function evaluations per quadrature point.
///
/// Points within 10⁻⁶ × the smallest S_J element of a box count as inside it (the FE
/// interpolation is used: it is continuous across S_J, the formula jumps there). Bad points
/// throw cfebi::invalid_argument naming the point: NaN, above z = 0, below the seabed, inside a
/// box but in no element (inside a body). FluidField::classify makes these checks alone.
///
///   const hydro::CoupledSolver<element::Hex20> solver(body.mesh, water);
///   const hydro::Frequency f0 = solver.frequency_from_nu(nu);
///   const hydro::FrequencyResult r = solver.solve(f0, {0.0}, hydro::ModeSet({{0, 0, 0}}));
///   const hydro::FluidField field(solver.system());
///   const hydro::FieldValues f = field.evaluate(r, solver.green(f0), {{3, 0, 0}, {0, 0, -2}});
///   f.potential(p, 6 + h);  f.velocity[2](p, j);  f.elevation(p, 6 + h);   // columns: modes, then headings

#include <cfebi/bie/operators.hpp>
#include <cfebi/bie/surface.hpp>
#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/element/isoparametric.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/mesh/mesh.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace cfebi::hydro {

/// Where a field point was evaluated.
enum class FieldRegion {
  inner,  ///< inside a box (V1): finite-element interpolation
  outer,  ///< outside every box (V2): representation formula on S_J
};

/// Field values at n points for m columns. From FluidField::evaluate(FrequencyResult, ...) the
/// columns are the result's modes (φ_j per unit displacement), then its headings (per unit wave
/// amplitude: φ0 + φ7 by default, φ7 alone with FieldOptions::total = false).
struct FieldValues {
  std::vector<mesh::Point3> points;
  std::vector<FieldRegion> region;  ///< per point
  std::vector<int> element;         ///< inner: the FE element holding the point; outer: −1
  Eigen::MatrixXcd potential;       ///< n_points × m: φ
  std::array<Eigen::MatrixXcd, 3> velocity;  ///< ∂φ/∂x, ∂φ/∂y, ∂φ/∂z (n_points × m each; empty without)
  Eigen::MatrixXcd elevation;  ///< η = (iω/g) φ at points on z = 0, NaN at the others (empty if not asked)

  int n_points() const { return static_cast<int>(points.size()); }
  int n_columns() const { return static_cast<int>(potential.cols()); }
};

struct FieldOptions {
  bool total = true;     ///< heading columns: incident + scattered (true) or scattered only
  bool velocity = true;  ///< compute ∇φ (outside the boxes: 5× the Green's-function evaluations)
};

/// φ0 and ∇φ0 of the unit-amplitude incident waves of `headings` at `points` (one column per
/// heading), and η0 = (iω/g) φ0 on z = 0.
inline FieldValues incident_field(const Frequency& f, const std::vector<double>& headings,
                                  const std::vector<mesh::Point3>& points)
{
  FieldValues out;
  out.points = points;
  const int n = static_cast<int>(points.size()), m = static_cast<int>(headings.size());
  out.region.assign(points.size(), FieldRegion::outer);
  out.element.assign(points.size(), -1);
  out.potential = Eigen::MatrixXcd::Zero(n, m);
  for (auto& v : out.velocity) v = Eigen::MatrixXcd::Zero(n, m);
  out.elevation = Eigen::MatrixXcd::Constant(n, m, std::numeric_limits<double>::quiet_NaN());
  const std::complex<double> factor(0, f.omega() / f.water().gravity);  // iω/g
  for (int h = 0; h < m; ++h) {
    const IncidentWave wave(f, headings[static_cast<std::size_t>(h)]);
    for (int p = 0; p < n; ++p) {
      const auto& x = points[static_cast<std::size_t>(p)];
      CFEBI_REQUIRE(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]),
                    "point " << p << " (" << x[0] << ", " << x[1] << ", " << x[2] << ") is not finite");
      const auto v = wave.evaluate(x);
      out.potential(p, h) = v.potential;
      for (int i = 0; i < 3; ++i) out.velocity[static_cast<std::size_t>(i)](p, h) = v.gradient[static_cast<std::size_t>(i)];
      if (x[2] == 0) out.elevation(p, h) = factor * v.potential;
    }
  }
  return out;
}

/// The field of one geometry's coupled solutions at arbitrary points (see the file comment).
/// Built once per geometry (the element grid and the boxes); keeps references to the mesh and
/// the S_J surface, which must outlive it.
template <class E>
class FluidField {
  static_assert(E::dim == 3, "FluidField<E>: E must be a 3-D element with faces (e.g. element::Hex20)");

 public:
  using Face = typename E::FaceElement;
  using Complex = std::complex<double>;

  /// The axis-aligned extent of one box of S_J (its top is z = 0).
  struct BoxExtent {
    int id = 0;  ///< the surface's element_box id
    std::array<double, 3> lo{}, hi{};
  };

  template <class VolumeRule, class FaceRule>
  explicit FluidField(const CoupledSystem<E, VolumeRule, FaceRule>& system) : FluidField(system.mesh(), system.surface())
  {
  }

  /// `surface` must be the S_J of `mesh` as CoupledSystem numbers it (bie::extract_surface(mesh)).
  FluidField(const mesh::Mesh<E>& mesh, const bie::BoundarySurface<Face>& surface) : mesh_(mesh), surface_(surface)
  {
    CFEBI_REQUIRE(mesh.n_elements() > 0, "the mesh has no elements");
    CFEBI_REQUIRE(surface.n_elements() > 0 && static_cast<int>(surface.mesh_node.size()) == surface.n_potential(),
                  "the S_J surface has no elements or no mesh-node map");
    build_boxes();
    build_grid();
  }

  const std::vector<BoxExtent>& boxes() const { return boxes_; }

  /// Points closer than this to a box count as inside it (10⁻⁶ × the smallest S_J element).
  double snap_distance() const { return snap_; }

  /// Where each point would be evaluated, without evaluating: the checks of evaluate (throws
  /// cfebi::invalid_argument naming a bad point: NaN, above z = 0, below the seabed at `depth`,
  /// inside a box but in no element). For validating user points before a sweep.
  std::vector<FieldRegion> classify(std::vector<mesh::Point3> points,
                                    double depth = std::numeric_limits<double>::infinity()) const
  {
    std::vector<FieldRegion> out;
    for (int p = 0; p < static_cast<int>(points.size()); ++p) {
      mesh::Point3& x = points[static_cast<std::size_t>(p)];
      check_point(p, x, depth);
      const int box = containing_box(x);
      if (box >= 0) locate(p, x, box);
      out.push_back(box >= 0 ? FieldRegion::inner : FieldRegion::outer);
    }
    return out;
  }

  /// The field of the result's potentials at `points`: columns modes then headings (FieldValues),
  /// elevation (iω/g) φ at the points with z = 0. g must be the solve's Green's function (its ν
  /// and depth: make_green(r.frequency)).
  template <class Green>
  FieldValues evaluate(const FrequencyResult& r, const Green& g, const std::vector<mesh::Point3>& points,
                       const FieldOptions& options = {}) const
  {
    detail::check_green(g, r.frequency);
    CFEBI_REQUIRE(r.radiation_potential.rows() == mesh_.n_nodes() && r.diffraction_potential.rows() == mesh_.n_nodes(),
                  "the result has potentials on " << r.radiation_potential.rows() << " nodes, the mesh has "
                                                  << mesh_.n_nodes());
    CFEBI_REQUIRE(r.radiation_flux.rows() == surface_.n_flux() && r.diffraction_flux.rows() == surface_.n_flux() &&
                      r.radiation_flux.cols() == r.radiation_potential.cols() &&
                      r.diffraction_flux.cols() == r.diffraction_potential.cols(),
                  "the result has no S_J flux for this surface (" << r.radiation_flux.rows() << " rows, the surface has "
                                                                  << surface_.n_flux()
                                                                  << " flux unknowns): solve with solve_frequency, or "
                                                                     "fill it with CoupledSystem::jump_flux");
    const int nm = r.n_modes(), nh = r.n_headings();
    Eigen::MatrixXcd phi(mesh_.n_nodes(), nm + nh), flux(surface_.n_flux(), nm + nh);
    phi << r.radiation_potential, r.diffraction_potential;
    flux << r.radiation_flux, r.diffraction_flux;
    FieldValues out = evaluate(phi, flux, g, points, options.velocity);
    if (options.total && nh > 0) {
      const FieldValues inc = incident_field(r.frequency, r.headings, points);
      out.potential.rightCols(nh) += inc.potential;
      if (options.velocity)
        for (std::size_t i = 0; i < 3; ++i) out.velocity[i].rightCols(nh) += inc.velocity[i];
    }
    const Complex factor(0, r.omega() / r.water().gravity);  // iω/g
    out.elevation = Eigen::MatrixXcd::Constant(out.n_points(), nm + nh, std::numeric_limits<double>::quiet_NaN());
    for (int p = 0; p < out.n_points(); ++p)
      if (out.points[static_cast<std::size_t>(p)][2] == 0) out.elevation.row(p) = factor * out.potential.row(p);
    return out;
  }

  /// The field of arbitrary solutions: mesh-node potentials phi (n_nodes × m) and their S_J flux
  /// (n_flux × m, CoupledSystem::solve_with_flux or jump_flux) for the Green's function g.
  /// Points on z = 0 within round-off are put on it (FieldValues::points).
  template <class Green>
  FieldValues evaluate(const Eigen::MatrixXcd& phi, const Eigen::MatrixXcd& flux, const Green& g,
                       const std::vector<mesh::Point3>& points, bool with_velocity = true) const
  {
    static_assert(green::GreenFunction<Green>, "FluidField::evaluate: Green must model green::GreenFunction");
    CFEBI_REQUIRE(phi.rows() == mesh_.n_nodes(), "the potentials have " << phi.rows() << " rows, the mesh "
                                                                        << mesh_.n_nodes() << " nodes");
    CFEBI_REQUIRE(flux.rows() == surface_.n_flux() && flux.cols() == phi.cols(),
                  "the flux is " << flux.rows() << " × " << flux.cols() << ", expected " << surface_.n_flux() << " × "
                                 << phi.cols() << " (S_J flux unknowns × columns)");
    double depth = std::numeric_limits<double>::infinity();
    if constexpr (requires { g.depth(); }) depth = g.depth();
    const int n = static_cast<int>(points.size()), m = static_cast<int>(phi.cols());
    FieldValues out;
    out.points = points;
    out.region.assign(points.size(), FieldRegion::outer);
    out.element.assign(points.size(), -1);
    out.potential = Eigen::MatrixXcd::Zero(n, m);
    if (with_velocity)
      for (auto& v : out.velocity) v = Eigen::MatrixXcd::Zero(n, m);
    const Eigen::MatrixXcd phi_surface = bie::surface_values(surface_, phi);

    for (int p = 0; p < n; ++p) {
      mesh::Point3& x = out.points[static_cast<std::size_t>(p)];
      check_point(p, x, depth);
      const int box = containing_box(x);
      if (box >= 0) {
        const Located loc = locate(p, x, box);
        out.region[static_cast<std::size_t>(p)] = FieldRegion::inner;
        out.element[static_cast<std::size_t>(p)] = loc.element;
        const auto xe = mesh_.element_nodes(loc.element);
        const auto v = element::volume_map<E>(xe, loc.xi, loc.element);
        const auto& conn = mesh_.elements[static_cast<std::size_t>(loc.element)];
        for (int a = 0; a < E::n_nodes; ++a) {
          out.potential.row(p) += v.shape[static_cast<std::size_t>(a)] * phi.row(conn[static_cast<std::size_t>(a)]);
          if (with_velocity)
            for (std::size_t i = 0; i < 3; ++i)
              out.velocity[i].row(p) += v.gradients[static_cast<std::size_t>(a)][i] * phi.row(conn[static_cast<std::size_t>(a)]);
        }
      } else {
        representation(x, g, depth, phi_surface, flux, with_velocity, p, out);
      }
    }
    return out;
  }

 private:
  struct Located {
    int element = -1;
    std::array<double, 3> xi{};
  };

  static double dot(const std::array<double, 3>& a, const std::array<double, 3>& b)
  {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  }

  void build_boxes()
  {
    std::map<int, BoxExtent> by_id;
    double smallest = std::numeric_limits<double>::infinity();
    for (int e = 0; e < surface_.n_elements(); ++e) {
      const int id = surface_.element_box[static_cast<std::size_t>(e)];
      auto [it, added] = by_id.try_emplace(id);
      BoxExtent& b = it->second;
      if (added) {
        b.id = id;
        b.lo = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0.0};
        b.hi = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 0.0};
      }
      const auto x = surface_.element_nodes(e);
      std::array<double, 3> lo = x[0], hi = x[0];
      for (const auto& q : x)
        for (int i = 0; i < 3; ++i) {
          lo[static_cast<std::size_t>(i)] = std::min(lo[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(i)]);
          hi[static_cast<std::size_t>(i)] = std::max(hi[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(i)]);
        }
      for (std::size_t i = 0; i < 3; ++i) {
        b.lo[i] = std::min(b.lo[i], lo[i]);
        b.hi[i] = std::max(b.hi[i], hi[i]);
      }
      double size = 0;
      for (std::size_t i = 0; i < 3; ++i) size = std::max(size, hi[i] - lo[i]);
      smallest = std::min(smallest, size);
    }
    for (const auto& [id, b] : by_id) boxes_.push_back(b);
    snap_ = 1e-6 * smallest;
    for (const auto& b : boxes_) scale_ = std::max({scale_, b.hi[0] - b.lo[0], b.hi[1] - b.lo[1], -b.lo[2]});
  }

  /// Elements by a uniform grid of cells over the mesh: each element is listed in every cell its
  /// node bounding box (padded by 10 % of its size, for curved faces) overlaps.
  void build_grid()
  {
    const int ne = mesh_.n_elements();
    grid_lo_ = mesh_.nodes[0];
    std::array<double, 3> hi = mesh_.nodes[0];
    for (const auto& x : mesh_.nodes)
      for (std::size_t i = 0; i < 3; ++i) {
        grid_lo_[i] = std::min(grid_lo_[i], x[i]);
        hi[i] = std::max(hi[i], x[i]);
      }
    double volume = 1;
    for (std::size_t i = 0; i < 3; ++i) volume *= std::max(hi[i] - grid_lo_[i], 1e-300);
    const double cell = std::cbrt(volume / ne);
    for (std::size_t i = 0; i < 3; ++i) {
      cells_[i] = std::clamp(static_cast<int>(std::ceil((hi[i] - grid_lo_[i]) / cell)), 1, 256);
      cell_size_[i] = std::max(hi[i] - grid_lo_[i], 1e-300) / cells_[i];
    }
    grid_.assign(static_cast<std::size_t>(cells_[0] * cells_[1] * cells_[2]), {});
    element_lo_.resize(static_cast<std::size_t>(ne));
    element_hi_.resize(static_cast<std::size_t>(ne));
    for (int e = 0; e < ne; ++e) {
      const auto x = mesh_.element_nodes(e);
      std::array<double, 3> lo = x[0], up = x[0];
      for (const auto& q : x)
        for (std::size_t i = 0; i < 3; ++i) {
          lo[i] = std::min(lo[i], q[i]);
          up[i] = std::max(up[i], q[i]);
        }
      double size = 0;
      for (std::size_t i = 0; i < 3; ++i) size = std::max(size, up[i] - lo[i]);
      std::array<int, 3> c0{}, c1{};
      for (std::size_t i = 0; i < 3; ++i) {
        lo[i] -= 0.1 * size;
        up[i] += 0.1 * size;
        c0[i] = cell_index(i, lo[i]);
        c1[i] = cell_index(i, up[i]);
      }
      element_lo_[static_cast<std::size_t>(e)] = lo;
      element_hi_[static_cast<std::size_t>(e)] = up;
      for (int a = c0[0]; a <= c1[0]; ++a)
        for (int b = c0[1]; b <= c1[1]; ++b)
          for (int c = c0[2]; c <= c1[2]; ++c) grid_[static_cast<std::size_t>((a * cells_[1] + b) * cells_[2] + c)].push_back(e);
    }
  }

  int cell_index(std::size_t axis, double x) const
  {
    return std::clamp(static_cast<int>(std::floor((x - grid_lo_[axis]) / cell_size_[axis])), 0, cells_[axis] - 1);
  }

  void check_point(int p, mesh::Point3& x, double depth) const
  {
    CFEBI_REQUIRE(std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]),
                  "point " << p << " (" << x[0] << ", " << x[1] << ", " << x[2] << ") is not finite");
    const double tol = 1e-12 * std::max(scale_, std::abs(x[0]) + std::abs(x[1]));
    CFEBI_REQUIRE(x[2] <= tol, "point " << p << " (" << x[0] << ", " << x[1] << ", " << x[2]
                                        << ") is above the mean free surface z = 0");
    if (x[2] > 0) x[2] = 0;
    CFEBI_REQUIRE(!(x[2] < -depth * (1 + 1e-12)), "point " << p << " (" << x[0] << ", " << x[1] << ", " << x[2]
                                                           << ") is below the seabed z = " << -depth);
  }

  /// The box whose closed region (grown by snap_) holds x, −1 if none.
  int containing_box(const mesh::Point3& x) const
  {
    for (std::size_t b = 0; b < boxes_.size(); ++b) {
      const auto& bx = boxes_[b];
      double d2 = 0;
      for (std::size_t i = 0; i < 3; ++i) {
        const double below = bx.lo[i] - x[i], above = i == 2 ? 0.0 : x[i] - bx.hi[i];
        const double d = std::max({0.0, below, above});
        d2 += d * d;
      }
      if (d2 <= snap_ * snap_) return static_cast<int>(b);
    }
    return -1;
  }

  /// The element holding x (inside box `box`) and its reference point; throws if none does.
  Located locate(int p, const mesh::Point3& x, int box) const
  {
    std::array<int, 3> c{};
    for (std::size_t i = 0; i < 3; ++i) c[i] = cell_index(i, x[i]);
    const auto& candidates = grid_[static_cast<std::size_t>((c[0] * cells_[1] + c[1]) * cells_[2] + c[2])];
    Located best;
    double best_excess = std::numeric_limits<double>::infinity();
    for (int e : candidates) {
      const auto& lo = element_lo_[static_cast<std::size_t>(e)];
      const auto& up = element_hi_[static_cast<std::size_t>(e)];
      if (x[0] < lo[0] || x[0] > up[0] || x[1] < lo[1] || x[1] > up[1] || x[2] < lo[2] || x[2] > up[2]) continue;
      std::array<double, 3> xi{};
      if (!inverse_map(e, x, xi)) continue;
      const double excess = std::max({std::abs(xi[0]), std::abs(xi[1]), std::abs(xi[2])}) - 1;
      if (excess <= 1e-5) return {e, xi};
      if (excess < best_excess) {
        best_excess = excess;
        best = {e, xi};
      }
    }
    CFEBI_REQUIRE(false, "point " << p << " (" << x[0] << ", " << x[1] << ", " << x[2] << ") lies in box "
                                  << boxes_[static_cast<std::size_t>(box)].id
                                  << " but in no fluid element: inside a body"
                                  << (best.element < 0 ? std::string(" (no element's bounding box holds it)")
                                                       : " (nearest element " + std::to_string(best.element) +
                                                             ", reference coordinates outside [-1, 1] by " +
                                                             std::to_string(best_excess) + ")"));
    return best;
  }

  /// Newton on x(ξ) = x from ξ = 0, steps limited to |ξ_i| ≤ 1.5; true if it converged.
  bool inverse_map(int e, const mesh::Point3& x, std::array<double, 3>& xi) const
  {
    const auto xe = mesh_.element_nodes(e);
    const double size = std::max({element_hi_[static_cast<std::size_t>(e)][0] - element_lo_[static_cast<std::size_t>(e)][0],
                                  element_hi_[static_cast<std::size_t>(e)][1] - element_lo_[static_cast<std::size_t>(e)][1],
                                  element_hi_[static_cast<std::size_t>(e)][2] - element_lo_[static_cast<std::size_t>(e)][2]});
    xi = {0.0, 0.0, 0.0};
    for (int it = 0; it < 50; ++it) {
      const auto y = element::map<E, 3>(xe, xi);
      const Eigen::Vector3d residual(y[0] - x[0], y[1] - x[1], y[2] - x[2]);
      if (residual.norm() <= 1e-13 * size) return true;
      const Eigen::Matrix3d j = element::jacobian<E, 3>(xe, xi);
      const double det = j.determinant();
      if (!(std::abs(det) > 0) || !std::isfinite(det)) return false;
      const Eigen::Vector3d step = j.inverse() * residual;
      for (int i = 0; i < 3; ++i) xi[static_cast<std::size_t>(i)] = std::clamp(xi[static_cast<std::size_t>(i)] - step(i), -1.5, 1.5);
      if (step.cwiseAbs().maxCoeff() < 1e-14) {
        const auto z = element::map<E, 3>(xe, xi);
        const double r = std::sqrt((z[0] - x[0]) * (z[0] - x[0]) + (z[1] - x[1]) * (z[1] - x[1]) + (z[2] - x[2]) * (z[2] - x[2]));
        return r <= 1e-10 * size;
      }
    }
    return false;
  }

  /// ∇_p G at p for the source point q (p − q = d, horizontal distance R).
  template <class Green>
  static std::array<Complex, 3> gradient_p(const Green& g, const mesh::Point3& p, const mesh::Point3& q)
  {
    const double dx = p[0] - q[0], dy = p[1] - q[1], R = std::sqrt(dx * dx + dy * dy);
    const auto v = g.evaluate(R, p[2], q[2]);
    const Complex h = R > 0 ? v.d_dR / R : Complex(0);
    return {h * dx, h * dy, v.d_dz};
  }

  /// The representation formula at the outer point p (row p of out).
  template <class Green>
  void representation(const mesh::Point3& p, const Green& g, double depth, const Eigen::MatrixXcd& phi,
                      const Eigen::MatrixXcd& flux, bool with_velocity, int row, FieldValues& out) const
  {
    double length = std::isfinite(depth) ? depth / pi : std::numeric_limits<double>::infinity();
    if constexpr (requires { g.nu(); }) length = std::min(length, 1.0 / g.nu());
    std::vector<bie::Point3> sources{{p[0], p[1], p[2]}, {p[0], p[1], -p[2]}};
    if (std::isfinite(depth)) sources.push_back({p[0], p[1], -2 * depth - p[2]});
    const int m = static_cast<int>(phi.cols());
    Eigen::RowVectorXcd value = Eigen::RowVectorXcd::Zero(m);
    std::array<Eigen::RowVectorXcd, 3> gradient;
    for (auto& v : gradient) v = Eigen::RowVectorXcd::Zero(m);
    std::vector<quadrature::SurfaceQuadraturePoint<Face>> pts;
    for (int e = 0; e < surface_.n_elements(); ++e) {
      pts.clear();
      bie::detail::subdivide<Face, 6>(surface_.element_nodes(e), sources, {-1, -1}, {1, 1}, 0, pts, e);
      // Moments per element node: ∫ N_a ∂G/∂n, ∫ N_a G and their p-gradients.
      std::array<Complex, Face::n_nodes> double_layer{}, single_layer{};
      std::array<std::array<Complex, 3>, Face::n_nodes> double_grad{}, single_grad{};
      for (const auto& q : pts) {
        const auto& n = q.unit_normal;
        const double dx = p[0] - q.x[0], dy = p[1] - q.x[1], dz = p[2] - q.x[2];
        const double R = std::sqrt(dx * dx + dy * dy);
        const auto v = g.evaluate(R, p[2], q.x[2]);
        const double dR_dn = R > 0 ? -(dx * n[0] + dy * n[1]) / R : 0.0;
        const Complex dG_dn = v.d_dR * dR_dn + v.d_dzeta * n[2];
        std::array<Complex, 3> grad_G{}, grad_dG_dn{};
        if (with_velocity) {
          const Complex h = R > 0 ? v.d_dR / R : Complex(0);
          grad_G = {h * dx, h * dy, v.d_dz};
          // ∇_p ∂G/∂n_q = ∂/∂n_q ∇_p G: fourth-order central difference along n.
          double step = 0.01 * std::min(std::sqrt(R * R + dz * dz), length);
          if (n[2] < 0 && std::isfinite(depth)) step = std::min(step, 0.4 * (q.x[2] + depth) / -n[2]);
          if (n[2] > 0) step = std::min(step, 0.4 * -q.x[2] / n[2]);
          auto shifted = [&](double t) {
            return gradient_p(g, p, {q.x[0] + t * n[0], q.x[1] + t * n[1], q.x[2] + t * n[2]});
          };
          const auto f1 = shifted(step), f_1 = shifted(-step), f2 = shifted(2 * step), f_2 = shifted(-2 * step);
          for (std::size_t i = 0; i < 3; ++i) grad_dG_dn[i] = (8.0 * (f1[i] - f_1[i]) - (f2[i] - f_2[i])) / (12 * step);
        }
        for (int a = 0; a < Face::n_nodes; ++a) {
          const double w = q.weight * q.shape[static_cast<std::size_t>(a)];
          double_layer[static_cast<std::size_t>(a)] += w * dG_dn;
          single_layer[static_cast<std::size_t>(a)] += w * v.value;
          if (with_velocity)
            for (std::size_t i = 0; i < 3; ++i) {
              double_grad[static_cast<std::size_t>(a)][i] += w * grad_dG_dn[i];
              single_grad[static_cast<std::size_t>(a)][i] += w * grad_G[i];
            }
        }
      }
      const auto& nodes = surface_.elements[static_cast<std::size_t>(e)];
      const auto& fluxes = surface_.element_flux[static_cast<std::size_t>(e)];
      for (int a = 0; a < Face::n_nodes; ++a) {
        const auto s = static_cast<std::size_t>(a);
        value += double_layer[s] * phi.row(nodes[s]) - single_layer[s] * flux.row(fluxes[s]);
        if (with_velocity)
          for (std::size_t i = 0; i < 3; ++i)
            gradient[i] += double_grad[s][i] * phi.row(nodes[s]) - single_grad[s][i] * flux.row(fluxes[s]);
      }
    }
    out.potential.row(row) = value / (4 * pi);
    if (with_velocity)
      for (std::size_t i = 0; i < 3; ++i) out.velocity[i].row(row) = gradient[i] / (4 * pi);
  }

  const mesh::Mesh<E>& mesh_;
  const bie::BoundarySurface<Face>& surface_;
  std::vector<BoxExtent> boxes_;
  double snap_ = 0, scale_ = 0;
  std::array<double, 3> grid_lo_{}, cell_size_{};
  std::array<int, 3> cells_{};
  std::vector<std::vector<int>> grid_;
  std::vector<std::array<double, 3>> element_lo_, element_hi_;
};

template <class E, class VolumeRule, class FaceRule>
FluidField(const CoupledSystem<E, VolumeRule, FaceRule>&) -> FluidField<E>;

}  // namespace cfebi::hydro
