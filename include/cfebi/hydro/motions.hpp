#pragma once
/// \file
/// Mass, restoring and the equations of motion of several bodies (docs/theory.md "Frequencies,
/// modes and equations of motion"):
///
///   [−ω²(M + A) − iω(B + B_ext) + C + C_ext] ξ = X
///
/// over the independent modes (rigid and generalised) of the free bodies, per unit wave amplitude
/// and heading; fixed bodies are held (ξ = 0), and a combined mode's motion is the same
/// combination of the motions, ξ_c = Σ c_i ξ_i.
///
/// Rigid block of body b about its reference point r (r_G = G − r):
///   M = [m 1, −m [r_G]×; m [r_G]×, I_G + m (|r_G|² 1 − r_G r_Gᵀ)],  C from hydro::hydrostatics.
/// Rows and columns of generalised modes (Newman 1994), the body as a homogeneous solid of mass m
/// filling its submerged volume V (ρ_m = m/V):
///   M_ij = ρ_m ∫_V u_i·u_j dV,
///   C_ij = −ρg ∫_{S_B} n^B_j (u_{i,z} + z ∇·u_i) dS + g ρ_m ∫_V (u_j·∇) u_{i,z} dV.
/// For the rigid modes the second formula gives back hydrostatics()'s C when G is the centroid
/// of the submerged volume (tests/hydro/test_motions.cpp).

#include <cfebi/core/error.hpp>
#include <cfebi/fem/assembly.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/hydro/hydrostatics.hpp>
#include <cfebi/hydro/modes.hpp>
#include <cfebi/mesh/mesh.hpp>
#include <cfebi/quadrature/gauss_legendre.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <vector>

namespace cfebi::hydro {

/// [a]× with [a]× v = a × v.
inline Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& a)
{
  Eigen::Matrix3d m;
  m << 0, -a(2), a(1), a(2), 0, -a(0), -a(1), a(0), 0;
  return m;
}

/// The rigid-body mass matrix about `reference` of a body of mass m, centre of gravity G and
/// inertia tensor I_G about G (see the file comment).
inline Eigen::Matrix<double, 6, 6> rigid_body_mass(double mass, const mesh::Point3& centre_of_gravity,
                                                   const Eigen::Matrix3d& inertia, const mesh::Point3& reference)
{
  CFEBI_REQUIRE(std::isfinite(mass) && mass >= 0, "mass " << mass << " must be non-negative");
  CFEBI_REQUIRE(inertia.allFinite() && (inertia - inertia.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * (1 + inertia.cwiseAbs().maxCoeff()),
                "the inertia tensor must be finite and symmetric");
  const Eigen::Vector3d rg(centre_of_gravity[0] - reference[0], centre_of_gravity[1] - reference[1],
                           centre_of_gravity[2] - reference[2]);
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  m.topLeftCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
  m.topRightCorner<3, 3>() = -mass * cross_matrix(rg);
  m.bottomLeftCorner<3, 3>() = mass * cross_matrix(rg);
  m.bottomRightCorner<3, 3>() = inertia + mass * (rg.squaredNorm() * Eigen::Matrix3d::Identity() - rg * rg.transpose());
  return m;
}

/// ∫_V f dV over the submerged volume of body `id` (BoundaryTag::body), closed by the waterplane:
/// ∫_{S_B} F n^B_z dS with F(x, y, z) = ∫_0^z f(x, y, s) ds by Gauss–Legendre with N points in s
/// (exact for f of degree < 2N in z). Over the mesh as it is (no mirror images).
template <int N = 6, class E, class F>
double submerged_volume_integral(const mesh::Mesh<E>& mesh, int id, F&& f)
{
  using Rule = quadrature::GaussLegendre<N>;
  return fem::assemble_face_load(
             mesh, [id](const mesh::BoundaryFace& face) { return face.tag.kind == mesh::BoundaryKind::body && face.tag.body == id; },
             [&](const auto& x, const auto& n, const mesh::BoundaryFace&) {
               double inner = 0;  // ∫_0^z f ds, s = z (1 + t)/2
               for (int q = 0; q < Rule::n_points; ++q)
                 inner += Rule::weights[q] * f(mesh::Point3{x[0], x[1], 0.5 * x[2] * (1 + Rule::points[q][0])});
               return 0.5 * x[2] * inner * -n[2];  // n is out of the fluid: n^B_z = −n_z
             })
      .sum();  // the shape functions sum to 1
}

/// Inertia tensor about `g` of the submerged volume of body `id` as a homogeneous solid of
/// mass m.
template <class E>
Eigen::Matrix3d submerged_volume_inertia(const mesh::Mesh<E>& mesh, int id, double mass, const mesh::Point3& g)
{
  const double v = submerged_volume_integral(mesh, id, [](const mesh::Point3&) { return 1.0; });
  CFEBI_REQUIRE(v > 0, "body " << id << " has no submerged volume (" << v << ")");
  Eigen::Matrix3d i = Eigen::Matrix3d::Zero();
  for (int r = 0; r < 3; ++r)
    for (int s = r; s < 3; ++s)
      i(r, s) = i(s, r) = submerged_volume_integral(mesh, id, [&](const mesh::Point3& x) {
        const Eigen::Vector3d d(x[0] - g[0], x[1] - g[1], x[2] - g[2]);
        return (r == s ? d.squaredNorm() : 0.0) - d(r) * d(s);
      });
  return (mass / v) * i;
}

/// Mass and restoring rows and columns of the generalised modes (see the file comment), entries
/// (i, j) for every pair of independent modes of body index b of which at least one is
/// generalised (with rigid_pairs, the rigid-rigid pairs too); the other entries are left as they
/// are. mass: the body's mass m; id its BoundaryTag::body.
template <class E, class Rule = BodyQuadrature<E>>
void add_generalised_mass_and_restoring(const mesh::Mesh<E>& mesh, int id, int b, const ModeSet& modes, double mass,
                                        const WaveConditions& water, Eigen::MatrixXd& m, Eigen::MatrixXd& c,
                                        bool rigid_pairs = false)
{
  std::vector<int> own;
  bool any = false;
  for (int i = 0; i < modes.n_independent(); ++i)
    if (modes.body(i) == b) {
      own.push_back(i);
      any = any || modes.mode(i).terms.front().rigid < 0;
    }
  if (!any && !rigid_pairs) return;
  const double v = submerged_volume_integral(mesh, id, [](const mesh::Point3&) { return 1.0; });
  CFEBI_REQUIRE(v > 0, "body " << id << " has no submerged volume (" << v << ")");
  const double rho_m = mass / v, rg = water.density * water.gravity;
  auto generalised = [&](int i) { return modes.mode(i).terms.front().rigid < 0; };
  const std::vector<int> ids = body_ids(mesh);
  // ∂u_{i,z}/∂x_k by central differences (exact for the quadratic fields of beam modes up to round-off)
  auto grad_uz = [&](int i, const mesh::Point3& x) {
    Eigen::Vector3d g;
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-5 * (1 + std::abs(x[static_cast<std::size_t>(k)]));
      mesh::Point3 xp = x, xm = x;
      xp[static_cast<std::size_t>(k)] += h;
      xm[static_cast<std::size_t>(k)] -= h;
      g(k) = (modes.displacement(i, b, xp)[2] - modes.displacement(i, b, xm)[2]) / (2 * h);
    }
    return g;
  };
  for (int i : own)
    for (int j : own) {
      if (!rigid_pairs && !generalised(i) && !generalised(j)) continue;
      m(i, j) = rho_m * submerged_volume_integral(mesh, id, [&](const mesh::Point3& x) {
        const auto ui = modes.displacement(i, b, x), uj = modes.displacement(j, b, x);
        return ui[0] * uj[0] + ui[1] * uj[1] + ui[2] * uj[2];
      });
      const double gravity_part = water.gravity * rho_m * submerged_volume_integral(mesh, id, [&](const mesh::Point3& x) {
        const auto uj = modes.displacement(j, b, x);
        return Eigen::Vector3d(uj[0], uj[1], uj[2]).dot(grad_uz(i, x));
      });
      double pressure_part = 0;
      detail::for_each_body_point<E, Rule>(mesh, ids, [&](int bb, int, const auto& s, double w, const auto&) {
        if (bb != b) return;
        const mesh::Point3 x{s.x[0], s.x[1], s.x[2]};
        const mesh::Point3 nb{-s.unit_normal[0], -s.unit_normal[1], -s.unit_normal[2]};
        const auto uj = modes.displacement(j, b, x);
        const double nj = uj[0] * nb[0] + uj[1] * nb[1] + uj[2] * nb[2];
        pressure_part += w * nj * (modes.displacement(i, b, x)[2] + x[2] * modes.divergence(i, b, x));
      });
      c(i, j) = -rg * pressure_part + gravity_part;
    }
}

/// The frequency-independent matrices of the equations of motion over the independent modes of a
/// ModeSet (n_independent²) and which of those modes are free coordinates.
struct MotionModel {
  Eigen::MatrixXd mass, restoring, external_stiffness, external_damping;
  std::vector<char> free;  ///< per independent mode: 1 if its body floats freely

  explicit MotionModel(int n = 0)
      : mass(Eigen::MatrixXd::Zero(n, n)),
        restoring(Eigen::MatrixXd::Zero(n, n)),
        external_stiffness(Eigen::MatrixXd::Zero(n, n)),
        external_damping(Eigen::MatrixXd::Zero(n, n)),
        free(static_cast<std::size_t>(n), 0)
  {
  }
  int n_modes() const { return static_cast<int>(free.size()); }
};

/// ξ (n_headings × n_modes of r) per unit wave amplitude: the equations of motion over the free
/// independent modes, 0 for the modes of fixed bodies, and ξ_c = Σ C(c, j) ξ_j for combined modes.
inline Eigen::MatrixXcd solve_motions(const MotionModel& model, const FrequencyResult& r)
{
  using Complex = std::complex<double>;
  const int ni = r.mode_set.n_independent();
  CFEBI_REQUIRE(model.n_modes() == ni, "the motion model has " << model.n_modes() << " modes, the result "
                                                                << ni << " independent modes");
  std::vector<int> free;
  for (int i = 0; i < ni; ++i)
    if (model.free[static_cast<std::size_t>(i)]) free.push_back(i);
  const int nf = static_cast<int>(free.size()), nh = r.n_headings();
  Eigen::MatrixXcd xi_independent = Eigen::MatrixXcd::Zero(nh, ni);
  if (nf > 0) {
    const double w = r.omega();
    Eigen::MatrixXcd z(nf, nf);
    Eigen::MatrixXcd x(nf, nh);
    for (int p = 0; p < nf; ++p) {
      const int i = free[static_cast<std::size_t>(p)];
      for (int q = 0; q < nf; ++q) {
        const int j = free[static_cast<std::size_t>(q)];
        z(p, q) = Complex(-w * w * (model.mass(i, j) + r.added_mass(i, j)) + model.restoring(i, j) + model.external_stiffness(i, j),
                          -w * (r.damping(i, j) + model.external_damping(i, j)));
      }
      x.row(p) = r.excitation.col(i).transpose();
    }
    const Eigen::FullPivLU<Eigen::MatrixXcd> lu(z);
    CFEBI_NUMERIC_CHECK(lu.isInvertible(), "the equations of motion are singular at omega = " << w
                                                                                             << " (a free mode without restoring "
                                                                                                "or inertia?)");
    const Eigen::MatrixXcd sol = lu.solve(x);
    for (int p = 0; p < nf; ++p) xi_independent.col(free[static_cast<std::size_t>(p)]) = sol.row(p).transpose();
  }
  const Eigen::MatrixXd c = r.mode_set.combination<Eigen::MatrixXd>();
  return xi_independent * c.transpose().cast<Complex>();
}

}  // namespace cfebi::hydro
