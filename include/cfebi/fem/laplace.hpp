#pragma once
/// \file
/// The FE Laplace problem of the inner region on its own (no exterior coupling), the first rung
/// of the validation ladder (docs/validation.md §1):
///
///   ∇²φ = 0 in V,   ∂φ/∂n = ν φ on S_F (free_surface faces),   ∂φ/∂n = q on the other faces,
///
/// weak form ∫_V ∇φ·∇w − ν ∫_{S_F} φ w = ∫_{∂V∖S_F} q w, i.e. (K_s − ν M_F) φ = P.
/// K_s − ν M_F is symmetric and indefinite for ν > 0, so it is factorised with Eigen's SparseLU
/// (COLAMD ordering); the frontal solver (solver/) replaces this later.
///
/// And the error norms that measure convergence against an exact solution:
///   ‖φ − φ_h‖_L2 = (∫_V (φ − φ_h)²)^{1/2},  |φ − φ_h|_H1 = (∫_V |∇φ − ∇φ_h|²)^{1/2}.
///
///   auto phi = cfebi::fem::solve_free_surface_laplace(mesh, nu, flux);   // flux(x, n, face)
///   auto err = cfebi::fem::error_norms(mesh, phi, exact, exact_gradient);

#include <cfebi/core/error.hpp>
#include <cfebi/fem/assembly.hpp>

#include <Eigen/Core>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>

#include <cmath>

namespace cfebi::fem {

/// Solves (K_s − ν M_F) φ = P with P = Σ_{faces not free_surface} ∫ flux(x, n, face) N_a dS
/// (n the outward unit normal of V). Throws cfebi::numerical_error if the factorisation fails
/// (ν at an eigenvalue of the sloshing problem makes the matrix singular).
template <element::ElementWithFaces E, class Rule = DefaultRule<E>,
          class FaceRule = quadrature::TensorRule<quadrature::GaussLegendre<E::degree + 2>, E::dim - 1>, class Flux>
Eigen::VectorXd solve_free_surface_laplace(const mesh::Mesh<E>& mesh, double nu, Flux&& flux)
{
  CFEBI_REQUIRE(std::isfinite(nu) && nu >= 0, "frequency parameter nu = " << nu << " must be finite and >= 0");
  using mesh::BoundaryFace;
  using mesh::BoundaryKind;
  const Eigen::SparseMatrix<double> ks = assemble_stiffness<E, Rule>(mesh);
  const Eigen::SparseMatrix<double> mf = assemble_face_mass<E>(mesh, BoundaryKind::free_surface);
  const Eigen::VectorXd p = assemble_face_load<E, FaceRule>(
      mesh, [](const BoundaryFace& f) { return f.tag.kind != BoundaryKind::free_surface; }, flux);
  Eigen::SparseMatrix<double> k1 = ks - nu * mf;
  k1.makeCompressed();
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(k1);
  CFEBI_NUMERIC_CHECK(lu.info() == Eigen::Success,
                      "SparseLU failed on K_s - nu M_F (" << k1.rows() << " unknowns, nu = " << nu
                                                          << "): " << lu.lastErrorMessage());
  Eigen::VectorXd phi = lu.solve(p);
  CFEBI_NUMERIC_CHECK(lu.info() == Eigen::Success, "SparseLU solve failed (" << k1.rows() << " unknowns)");
  return phi;
}

struct ErrorNorms {
  double l2 = 0;       ///< ‖φ − φ_h‖_L2
  double h1 = 0;       ///< |φ − φ_h|_H1 (the gradient part of the H1 norm)
  double l2_exact = 0; ///< ‖φ‖_L2, for relative errors
  double h1_exact = 0; ///< |φ|_H1
};

/// L2 and H1-seminorm errors of the nodal field phi against exact(x) and exact_gradient(x)
/// (→ std::array<double, 3>), with a rule two orders above the default.
template <element::Element E, class Rule = quadrature::TensorRule<quadrature::GaussLegendre<E::degree + 3>, E::dim>,
          class Exact, class ExactGradient>
ErrorNorms error_norms(const mesh::Mesh<E>& mesh, const Eigen::VectorXd& phi, Exact&& exact,
                       ExactGradient&& exact_gradient)
{
  CFEBI_REQUIRE(phi.size() == mesh.n_nodes(),
                "field has " << phi.size() << " values, the mesh " << mesh.n_nodes() << " nodes");
  ErrorNorms n;
  for (int e = 0; e < mesh.n_elements(); ++e) {
    const auto x = mesh.element_nodes(e);
    const auto& conn = mesh.elements[e];
    for (int q = 0; q < Rule::n_points; ++q) {
      const auto v = element::volume_map<E>(x, Rule::points[q], e);
      double uh = 0;
      std::array<double, E::dim> guh{};
      for (int a = 0; a < E::n_nodes; ++a) {
        const double c = phi(conn[a]);
        uh += c * v.shape[a];
        for (int i = 0; i < E::dim; ++i) guh[i] += c * v.gradients[a][i];
      }
      const double u = exact(v.x);
      const auto gu = exact_gradient(v.x);
      const double w = Rule::weights[q] * v.det_jacobian;
      n.l2 += w * (u - uh) * (u - uh);
      n.l2_exact += w * u * u;
      for (int i = 0; i < E::dim; ++i) {
        n.h1 += w * (gu[i] - guh[i]) * (gu[i] - guh[i]);
        n.h1_exact += w * gu[i] * gu[i];
      }
    }
  }
  n.l2 = std::sqrt(n.l2);
  n.h1 = std::sqrt(n.h1);
  n.l2_exact = std::sqrt(n.l2_exact);
  n.h1_exact = std::sqrt(n.h1_exact);
  return n;
}

}  // namespace cfebi::fem
