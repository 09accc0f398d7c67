#pragma once
/// \file
/// The two-dimensional coupled method (docs/theory.md, "The two-dimensional method"): a body
/// section in the (x, z) plane inside the rectangle S_J, quadratic quadrilaterals (Quad8, Quad9)
/// in V1, and on S_J the 2D wave-source potential (InfiniteDepthGreen2D, FiniteDepthGreen2D,
/// normalised to −ln r) with the 2D jump π at the collocation points. Everything is per unit
/// length.
///
///   K1 = K_s − ν M_F (fem/assembly.hpp on the 2D mesh),  K2 = −W V⁻¹ U on the S_J nodes,
///   U_ij = π N_j(p_i) − ∫ N_j ∂G(p_i, q)/∂n_q ds,  V_ij = −∫ G(p_i, q) M_j ds,  W_ij = ∫ N_i M_j
///   ds,
///
/// with n out of V1, flux functions M_j discontinuous quadratic per S_J face (nodes at the Gauss
/// points s = −√(3/5), 0, √(3/5), collocated there). The logarithmic and near-logarithmic integrals
/// (the source point and its free-surface and seabed images) are integrated by bisection of the
/// face towards them. The coupled system is solved by a sparse LU of the complex matrix (the 2D
/// problems are small).
///
/// Modes of the section (index 0, 1, 2): sway (x), heave (z) and roll, the rotation about the y
/// axis through the reference point, n^B_2 = (z − z_r) n^B_x − (x − x_r) n^B_z (the y component of
/// r × n^B).
///
///   cfebi::hydro::SectionSolver<Quad9> s(mesh, {.rho = 1025, .depth = inf});
///   auto r = s.solve(omega);   // r.added_mass, r.damping, r.exciting (headings 0 and π),
///   r.haskind

#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/element/isoparametric.hpp>
#include <cfebi/element/line3.hpp>
#include <cfebi/fem/assembly.hpp>
#include <cfebi/green/green_2d.hpp>
#include <cfebi/mesh/mesh.hpp>
#include <cfebi/quadrature/gauss_legendre.hpp>
#include <cfebi/special/dispersion.hpp>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <vector>

namespace cfebi::hydro {

struct SectionWater {
  double rho = 1025;                                       ///< density [kg/m³]
  double gravity = 9.81;                                   ///< g [m/s²]
  double depth = std::numeric_limits<double>::infinity();  ///< d [m], +∞ deep water
  std::array<double, 2> reference{0.0, 0.0};               ///< (x_r, z_r), the roll axis
};

/// Per unit length: F_ij = ω² A_ij + iω B_ij for the modes 3b + (sway, heave, roll) of body b; X(i,
/// h) for the headings β = 0 (waves travelling to +x) and β = π, per unit wave amplitude, direct
/// and by Haskind.
struct SectionResult {
  double omega = 0, nu = 0, wavenumber = 0, group_velocity = 0;
  Eigen::MatrixXd added_mass, damping;  ///< 3 n_bodies square
  Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 2> exciting, haskind,
      froude_krylov;  ///< 3 n_bodies × 2
};

/// The irregular frequencies of the 2D box |x − x_c| ≤ b, bottom at z = −h (docs/theory.md):
/// φ_m = sin(mπ(x − x_c + b)/(2b)) Z(z), K_m = mπ/(2b); lifted box ν_m = K_m coth(K_m h),
/// on the seabed (h = d) ν_m = K_m tanh(K_m d). Odd m are even in x (heave), even m odd (sway,
/// roll).
struct SectionIrregularFrequency {
  int m = 0;
  double nu = 0;
  bool even_in_x = false;
};

inline std::vector<SectionIrregularFrequency> section_irregular_frequencies(double half_width,
                                                                            double box_depth,
                                                                            bool on_seabed,
                                                                            double nu_max)
{
  CFEBI_REQUIRE(half_width > 0 && box_depth > 0, "section_irregular_frequencies: box half width "
                                                     << half_width << " and depth " << box_depth
                                                     << " must be positive");
  std::vector<SectionIrregularFrequency> out;
  for (int m = 1;; ++m) {
    const double K = m * pi / (2 * half_width);
    const double nu = on_seabed ? K * std::tanh(K * box_depth) : K / std::tanh(K * box_depth);
    if (nu > nu_max) break;
    out.push_back({m, nu, m % 2 == 1});
  }
  return out;
}

namespace detail {

/// ∫ f(s) ds over [s0, s1] of a face, bisected towards the points `near` (physical, (x, z)) while a
/// piece is closer to one of them than 1.5 times its length (at most 24 times), N Gauss points per
/// piece: f(s, weight) accumulates itself.
template <int N, class Map, class F>
void integrate_towards(const Map& x_of, double s0, double s1,
                       const std::vector<std::array<double, 2>>& near, F&& f, int level = 0)
{
  using Rule = quadrature::GaussLegendre<N>;
  const auto a = x_of(s0), b = x_of(s1), m = x_of(0.5 * (s0 + s1));
  const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
  double dist = std::numeric_limits<double>::infinity();
  for (const auto& p : near)
    for (const auto& q : {a, b, m}) dist = std::min(dist, std::hypot(p[0] - q[0], p[1] - q[1]));
  if (dist < 1.5 * len && level < 24) {
    const double sm = 0.5 * (s0 + s1);
    integrate_towards<N>(x_of, s0, sm, near, f, level + 1);
    integrate_towards<N>(x_of, sm, s1, near, f, level + 1);
    return;
  }
  const double half = 0.5 * (s1 - s0);
  for (int i = 0; i < Rule::n_points; ++i)
    f(s0 + half * (Rule::points[i][0] + 1), half * Rule::weights[i]);
}

}  // namespace detail

template <class E>
class SectionSolver {
 public:
  static_assert(E::dim == 2, "SectionSolver: the cells must be 2D quadrilaterals (Quad8, Quad9)");
  using Face = typename E::FaceElement;
  using Complex = std::complex<double>;

  /// `references`: the roll axis (x_r, z_r) of each body (body ids of the mesh's body faces, 0 …
  /// n_bodies − 1); empty: water.reference for every body.
  SectionSolver(const mesh::Mesh<E>& mesh, const SectionWater& water,
                std::vector<std::array<double, 2>> references = {})
      : mesh_(mesh), water_(water)
  {
    CFEBI_REQUIRE(water.rho > 0 && water.gravity > 0 && water.depth > 0,
                  "SectionSolver: rho " << water.rho << ", gravity " << water.gravity << ", depth "
                                        << water.depth << " must be positive");
    ks_ = fem::assemble_stiffness(mesh);
    mf_ = fem::assemble_face_mass(mesh, mesh::BoundaryKind::free_surface);
    // S_J: the box faces, their nodes numbered in order of first use
    for (const auto& f : mesh.boundary_faces) {
      if (f.tag.kind != mesh::BoundaryKind::box_face) continue;
      JFace jf;
      const auto nodes = mesh.face_nodes(f);
      const auto x =
          element::face_coordinates<E>(mesh::cell_coordinates(mesh, f.element), f.local_face);
      for (int a = 0; a < Face::n_nodes; ++a) {
        const auto [it, inserted] = j_index_.emplace(nodes[a], static_cast<int>(j_nodes_.size()));
        if (inserted) j_nodes_.push_back(nodes[a]);
        jf.nodes[a] = it->second;
        jf.x[a] = x[a];
      }
      j_faces_.push_back(jf);
    }
    CFEBI_REQUIRE(!j_faces_.empty(), "SectionSolver: the mesh has no box_face boundary (S_J)");
    for (const auto& f : mesh.boundary_faces)
      if (f.tag.kind == mesh::BoundaryKind::body) body_faces_.push_back(f);
    CFEBI_REQUIRE(!body_faces_.empty(), "SectionSolver: the mesh has no body boundary");
    for (const auto& f : body_faces_) {
      CFEBI_REQUIRE(f.tag.body >= 0 && f.tag.body < 1000,
                    "SectionSolver: body id " << f.tag.body << " out of range");
      n_bodies_ = std::max(n_bodies_, f.tag.body + 1);
    }
    references_ = references.empty() ? std::vector<std::array<double, 2>>(
                                           static_cast<std::size_t>(n_bodies_), water.reference)
                                     : references;
    CFEBI_REQUIRE(static_cast<int>(references_.size()) == n_bodies_,
                  "SectionSolver: " << references_.size() << " reference points for " << n_bodies_
                                    << " bodies");
    // W_ij = ∫ N_i M_j ds (face by face, flux columns 3f + k)
    const int nq = 3 * static_cast<int>(j_faces_.size());
    w_ = Eigen::MatrixXd::Zero(static_cast<int>(j_nodes_.size()), nq);
    using Rule = quadrature::GaussLegendre<4>;
    for (std::size_t f = 0; f < j_faces_.size(); ++f)
      for (int q = 0; q < Rule::n_points; ++q) {
        const auto s = element::surface_map<Face>(j_faces_[f].x, Rule::points[q]);
        const auto mq = flux_shape(Rule::points[q][0]);
        for (int a = 0; a < Face::n_nodes; ++a)
          for (int k = 0; k < 3; ++k)
            w_(j_faces_[f].nodes[a], static_cast<int>(3 * f) + k) +=
                Rule::weights[q] * s.area_element * s.shape[a] * mq[k];
      }
    q_ = body_loads([](const auto&, const auto&) { return Complex(0); }, nullptr).real();
  }

  int n_boundary_nodes() const { return static_cast<int>(j_nodes_.size()); }
  int n_flux() const { return 3 * static_cast<int>(j_faces_.size()); }

  int n_bodies() const { return n_bodies_; }

  /// Q(a, i) = ∫_{S_B} n^B_i N_a ds, n^B the body normal into the fluid (out of the body); column
  /// 3b + i is mode i of body b (nonzero on body b's faces only).
  const Eigen::MatrixXd& normal_loads() const { return q_; }

  SectionResult solve(double omega) const
  {
    CFEBI_REQUIRE(std::isfinite(omega) && omega > 0,
                  "SectionSolver::solve: omega " << omega << " must be positive");
    const double nu = omega * omega / water_.gravity;
    if (std::isinf(water_.depth)) return solve_with(omega, green::InfiniteDepthGreen2D(nu));
    return solve_with(omega, green::FiniteDepthGreen2D(nu, water_.depth));
  }

  /// U (n_flux × n_boundary_nodes) and V (n_flux × n_flux) for a Green's function.
  template <class G>
  void boundary_operators(const G& green, Eigen::MatrixXcd& u, Eigen::MatrixXcd& v) const
  {
    const int nq = n_flux(), nj = n_boundary_nodes();
    u = Eigen::MatrixXcd::Zero(nq, nj);
    v = Eigen::MatrixXcd::Zero(nq, nq);
    const double depth = water_.depth;
    for (std::size_t fi = 0; fi < j_faces_.size(); ++fi)
      for (int ki = 0; ki < 3; ++ki) {
        const int i = static_cast<int>(3 * fi) + ki;
        const double si = flux_nodes[ki];
        const auto pi_pt = element::surface_map<Face>(j_faces_[fi].x, {si});
        const std::array<double, 2> p{pi_pt.x[0], pi_pt.x[1]};
        for (int a = 0; a < Face::n_nodes; ++a) u(i, j_faces_[fi].nodes[a]) += pi * pi_pt.shape[a];
        std::vector<std::array<double, 2>> near{p, {p[0], -p[1]}};
        if (!std::isinf(depth)) near.push_back({p[0], -2 * depth - p[1]});
        // G − S is smooth below the surface; its gradient has a log-weak point at the free-surface
        // image only when p is on z = 0, so its pieces are refined towards that image alone
        const std::vector<std::array<double, 2>> near_smooth{{p[0], -p[1]}};
        for (std::size_t f = 0; f < j_faces_.size(); ++f) {
          const auto& xf = j_faces_[f].x;
          auto x_of = [&](double s) {
            const auto m = element::surface_map<Face>(xf, {s});
            return std::array<double, 2>{m.x[0], m.x[1]};
          };
          // part = 0: the singular part S (logarithms only, cheap), part = 1: G − S (smooth)
          auto accumulate = [&](int part, double s, double weight) {
            const auto m = element::surface_map<Face>(xf, {s});
            // on the collocation point's own straight face x_q − x_p (vertical side) or z_q − z_p
            // (bottom) is zero; rounding (e.g. contracted multiply-adds in the face map) leaves
            // ~1e-16, which ∂(ln r)/∂n_q = (x_q − x_p)·n/r² amplifies near p: snap it
            double dx = p[0] - m.x[0], zq = m.x[1];
            if (std::abs(dx) < 4e-15 * (1 + std::abs(p[0]))) dx = 0;
            if (std::abs(zq - p[1]) < 4e-15 * (1 + std::abs(p[1]))) zq = p[1];
            const auto g = part == 0 ? green.singular(dx, p[1], zq) : green.smooth(dx, p[1], zq);
            // G(p, q), q the source: ∂G/∂n_q = −(∂G/∂R) n_x + (∂G/∂ζ) n_z
            const Complex dgdn = -g.d_dR * m.unit_normal[0] + g.d_dzeta * m.unit_normal[1];
            const double ds = weight * m.area_element;
            for (int a = 0; a < Face::n_nodes; ++a)
              u(i, j_faces_[f].nodes[a]) -= ds * m.shape[a] * dgdn;
            const auto mq = flux_shape(s);
            for (int k = 0; k < 3; ++k) v(i, static_cast<int>(3 * f) + k) -= ds * g.value * mq[k];
          };
          auto singular = [&](double s, double w) { accumulate(0, s, w); };
          auto smooth = [&](double s, double w) { accumulate(1, s, w); };
          if (f ==
              fi) {  // split at the collocation point: the log singularity sits at a piece's end
            detail::integrate_towards<8>(x_of, -1.0, si, near, singular);
            detail::integrate_towards<8>(x_of, si, 1.0, near, singular);
            detail::integrate_towards<4>(x_of, -1.0, si, near_smooth, smooth);
            detail::integrate_towards<4>(x_of, si, 1.0, near_smooth, smooth);
          } else {
            detail::integrate_towards<8>(x_of, -1.0, 1.0, near, singular);
            detail::integrate_towards<4>(x_of, -1.0, 1.0, near_smooth, smooth);
          }
        }
      }
  }

  /// The exterior map K2 = −W V⁻¹ U on the S_J nodes (n_boundary_nodes square).
  template <class G>
  Eigen::MatrixXcd exterior_stiffness(const G& green) const
  {
    Eigen::MatrixXcd u, v;
    boundary_operators(green, u, v);
    return -w_.cast<Complex>() * v.partialPivLu().solve(u);
  }

  /// Solves (K1 + K2) φ = P for the columns of P (indexed by mesh nodes).
  template <class G>
  Eigen::MatrixXcd solve_potentials(const G& green, const Eigen::MatrixXcd& loads) const
  {
    const double nu = green.nu();
    const Eigen::MatrixXcd k2 = exterior_stiffness(green);
    std::vector<Eigen::Triplet<Complex>> t;
    const Eigen::SparseMatrix<double> k1 = ks_ - nu * mf_;
    for (int c = 0; c < k1.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(k1, c); it; ++it)
        t.emplace_back(it.row(), it.col(), it.value());
    for (int a = 0; a < k2.rows(); ++a)
      for (int b = 0; b < k2.cols(); ++b) t.emplace_back(j_nodes_[a], j_nodes_[b], k2(a, b));
    Eigen::SparseMatrix<Complex> s(mesh_.n_nodes(), mesh_.n_nodes());
    s.setFromTriplets(t.begin(), t.end());
    s.makeCompressed();
    Eigen::SparseLU<Eigen::SparseMatrix<Complex>> lu;
    lu.compute(s);
    CFEBI_REQUIRE(lu.info() == Eigen::Success,
                  "SectionSolver: the coupled system is singular at nu = " << nu);
    return lu.solve(loads);
  }

  /// ∫_{S_B} g(x, n^B) N_a ds for a complex g of the point (x, z) and the body normal; with
  /// `value` also ∫ g n^B_i ds for the three modes (Froude–Krylov integrals).
  template <class Gf>
  Eigen::MatrixXcd body_loads(Gf&& g, Eigen::VectorXcd* value) const
  {
    using Rule = quadrature::GaussLegendre<8>;
    const int nm = 3 * n_bodies_;
    Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(mesh_.n_nodes(), value ? 1 : nm);
    if (value) *value = Eigen::VectorXcd::Zero(nm);
    for (const auto& f : body_faces_) {
      const auto x =
          element::face_coordinates<E>(mesh::cell_coordinates(mesh_, f.element), f.local_face);
      const auto nodes = mesh_.face_nodes(f);
      for (int q = 0; q < Rule::n_points; ++q) {
        const auto s = element::surface_map<Face>(x, Rule::points[q]);
        const std::array<double, 2> nb{-s.unit_normal[0],
                                       -s.unit_normal[1]};  // out of V1 is into the body
        const auto modes = mode_normals(s.x, nb, f.tag.body);
        const int m0 = 3 * f.tag.body;
        const double ds = Rule::weights[q] * s.area_element;
        if (value) {
          const Complex gv = g(s.x, nb);
          for (int a = 0; a < Face::n_nodes; ++a) out(nodes[a], 0) += ds * gv * s.shape[a];
          for (int i = 0; i < 3; ++i) (*value)(m0 + i) += ds * gv * modes[i];
        } else {
          for (int a = 0; a < Face::n_nodes; ++a)
            for (int i = 0; i < 3; ++i) out(nodes[a], m0 + i) += ds * modes[i] * s.shape[a];
        }
      }
    }
    return out;
  }

 private:
  struct JFace {
    std::array<int, Face::n_nodes> nodes{};
    element::NodeCoordinates<Face, 2> x{};
  };

  static constexpr std::array<double, 3> flux_nodes{-0.7745966692414834, 0.0,
                                                    0.7745966692414834};  // ∓√(3/5), 0

  static std::array<double, 3> flux_shape(double s)
  {
    const double a = flux_nodes[2];
    return {s * (s - a) / (2 * a * a), (a * a - s * s) / (a * a), s * (s + a) / (2 * a * a)};
  }

  std::array<double, 3> mode_normals(const std::array<double, 2>& x,
                                     const std::array<double, 2>& nb, int body) const
  {
    const auto& ref = references_[static_cast<std::size_t>(body)];
    const double rx = x[0] - ref[0], rz = x[1] - ref[1];
    return {nb[0], nb[1], rz * nb[0] - rx * nb[1]};
  }

  template <class G>
  SectionResult solve_with(double omega, const G& green) const
  {
    const double nu = green.nu(), g = water_.gravity, rho = water_.rho, d = water_.depth;
    SectionResult r;
    r.omega = omega;
    r.nu = nu;
    r.wavenumber = special::wavenumber(nu, d);
    r.group_velocity = special::group_velocity(omega, d, g);
    const double k = r.wavenumber;
    // incident wave φ0 = −(ig/ω) f(z) e^{ikx cos β}, β = 0, π (docs/theory.md "The two-dimensional
    // method")
    auto f = [&](double z) {
      return std::isinf(d)
                 ? std::exp(k * z)
                 : (std::exp(k * z) + std::exp(-k * (z + 2 * d))) / (1 + std::exp(-2 * k * d));
    };
    auto fs = [&](double z) {
      return std::isinf(d)
                 ? std::exp(k * z)
                 : (std::exp(k * z) - std::exp(-k * (z + 2 * d))) / (1 + std::exp(-2 * k * d));
    };
    const Complex I(0, 1);
    const int nm = 3 * n_bodies_;
    Eigen::MatrixXcd loads(mesh_.n_nodes(), nm + 2);
    loads.leftCols(nm) = q_.cast<Complex>();
    std::array<Eigen::VectorXcd, 2> fk;
    for (int h = 0; h < 2; ++h) {
      const double c = h == 0 ? 1.0 : -1.0;
      auto phi0 = [&](const std::array<double, 2>& x) {
        return -I * g / omega * f(x[1]) * std::exp(I * k * c * x[0]);
      };
      auto dphi0_dn = [&](const std::array<double, 2>& x, const std::array<double, 2>& nb) {
        const Complex e = -I * g / omega * std::exp(I * k * c * x[0]);
        return e * (I * k * c * f(x[1]) * nb[0] + k * fs(x[1]) * nb[1]);
      };
      body_loads([&](const auto& x, const auto&) { return phi0(x); }, &fk[h]);
      Eigen::VectorXcd unused;
      loads.col(nm + h) = body_loads(dphi0_dn, &unused).col(0);  // P7 = ∫ (∇φ0 · n^B) N_a ds
    }
    const Eigen::MatrixXcd phi = solve_potentials(green, loads);
    const Eigen::MatrixXcd qc = q_.cast<Complex>();
    const Eigen::MatrixXcd qpsi = qc.transpose() * phi.leftCols(nm);
    r.exciting.resize(nm, 2);
    r.haskind.resize(nm, 2);
    r.froude_krylov.resize(nm, 2);
    r.added_mass = rho * qpsi.real();
    r.damping = omega * rho * qpsi.imag();
    for (int h = 0; h < 2; ++h) {
      r.froude_krylov.col(h) = -I * omega * rho * fk[h];
      r.exciting.col(h) = -I * omega * rho * (fk[h] + qc.transpose() * phi.col(nm + h));
      r.haskind.col(h) =
          -I * omega * rho * (fk[h] + phi.leftCols(nm).transpose() * loads.col(nm + h));
    }
    return r;
  }

  const mesh::Mesh<E>& mesh_;
  SectionWater water_;
  Eigen::SparseMatrix<double> ks_, mf_;
  std::vector<JFace> j_faces_;
  std::vector<int> j_nodes_;
  std::map<int, int> j_index_;
  std::vector<mesh::BoundaryFace> body_faces_;
  int n_bodies_ = 1;
  std::vector<std::array<double, 2>> references_;
  Eigen::MatrixXd w_, q_;
};

/// The 2D energy relation (docs/theory.md): B_ij = [X_i(0) X̄_j(0) + X_i(π) X̄_j(π)] / (4ρ g C_g).
inline Eigen::MatrixXd section_energy_damping(const SectionResult& r, double rho, double gravity)
{
  const Eigen::MatrixXcd xx = r.exciting * r.exciting.adjoint();
  return xx.real() / (4 * rho * gravity * r.group_velocity);
}

}  // namespace cfebi::hydro
