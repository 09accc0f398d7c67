#pragma once
/// \file
/// Radiation problem of a rigid body: added mass A and radiation damping B of the six rigid
/// modes (surge, sway, heave, roll, pitch, yaw), from the coupled FE/BIE system.
///
/// Time dependence e^{−iωt} (docs/theory.md "Radiation forces"). A displacement ξ_j e^{−iωt} of mode j moves the wetted
/// surface with normal velocity −iω ξ_j n^B_j, n^B the unit body normal INTO the fluid and the
/// generalised normal
///
///   n^B_j = n^B_j (j = 1, 2, 3),   n^B_{3+k} = ((x − x_ref) × n^B)_k (k = 1, 2, 3).
///
/// With φ_j the potential per unit ξ_j, ∂φ_j/∂n^B = −iω n^B_j; the weak form's datum uses the
/// normal n = −n^B out of V1, so its load is P_j = iω Q_j with
///
///   Q_j(a) = ∫_{S_B} n^B_j N_a dS.
///
/// By linearity φ_j = iω ψ_j with ψ_j the solution for the load Q_j. The pressure is
/// p_j = −ρ ∂Φ/∂t = iωρ φ_j and the force on the body (fluid acts along −n^B)
///
///   F_ij = −∫_{S_B} p_j n^B_i dS = −iωρ Q_iᵀ φ_j = ω²ρ Q_iᵀ ψ_j
///
/// (φ_j = Σ_a φ_j(a) N_a on the face, so ∫ φ_j n^B_i = Q_iᵀ φ_j). Writing the force as
/// F = −A ξ̈ − B ξ̇ = (ω² A + iω B) ξ:
///
///   A_ij = Re F_ij / ω² = ρ Re(Q_iᵀ ψ_j),   B_ij = Im F_ij / ω = ωρ Im(Q_iᵀ ψ_j).
///
/// Derivation and checks in docs/theory.md "Radiation forces"; validation against Hulme (1982)
/// in tests/coupled/test_hemisphere.cpp and examples/05-hemisphere.
///
///   const hydro::CoupledSystem<element::Hex20> system(mesh, bie::singular_model(g));
///   const auto r = hydro::radiation(system, g, nu, {0, 0, 0});
///   double a33 = r.added_mass(2, 2), b33 = r.damping(2, 2);   // ρ = 1, g = 1 by default

#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/modes.hpp>
#include <cfebi/mesh/mesh.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <complex>
#include <string_view>

namespace cfebi::hydro {

/// Q (n_nodes × 6): Q(a, j) = ∫_{S_B} n^B_j N_a dS over the faces of kind body, n^B into the
/// fluid (the mesh's face normal out of V1, reversed). The unit-velocity radiation loads of the
/// weak form are iω Q; the same columns integrate φ against n^B_i for the forces.
template <class E>
Eigen::MatrixXd body_normal_loads(const mesh::Mesh<E>& mesh, const mesh::Point3& reference)
{
  Eigen::MatrixXd q(mesh.n_nodes(), 6);
  for (int j = 0; j < 6; ++j)
    q.col(j) = fem::assemble_neumann_load(mesh, mesh::BoundaryKind::body, [&](const auto& x, const auto& n) {
      const mesh::Point3 n_body{-n[0], -n[1], -n[2]};
      return generalised_normal({x[0], x[1], x[2]}, n_body, reference)[static_cast<std::size_t>(j)];
    });
  CFEBI_REQUIRE(q.col(2).cwiseAbs().sum() > 0, "the mesh has no body faces (BoundaryKind::body)");
  return q;
}

/// Added mass and damping of the six rigid modes at one frequency.
struct RadiationCoefficients {
  double nu = 0;     ///< ω²/g
  double omega = 0;  ///< √(ν g)
  Eigen::Matrix<double, 6, 6> added_mass;        ///< A_ij, force i per unit acceleration of mode j
  Eigen::Matrix<double, 6, 6> damping;           ///< B_ij, force i per unit velocity of mode j
  Eigen::Matrix<std::complex<double>, 6, 6> force;  ///< F_ij = ω² A_ij + iω B_ij per unit ξ_j
};

/// The radiation problem of the six rigid modes of the body in `system` at ν = ω²/g: one
/// coupled solve with six right-hand sides. `reference` is the centre of the rotations.
template <class E, class VolumeRule, class FaceRule, class Green>
RadiationCoefficients radiation(const CoupledSystem<E, VolumeRule, FaceRule>& system, const Green& g, double nu,
                                const mesh::Point3& reference, double density = 1.0,
                                double gravity = 1.0)
{
  CFEBI_REQUIRE(std::isfinite(nu) && nu > 0, "frequency nu = " << nu << " must be positive");
  CFEBI_REQUIRE(std::isfinite(density) && density > 0, "density " << density << " must be positive");
  CFEBI_REQUIRE(std::isfinite(gravity) && gravity > 0, "gravity " << gravity << " must be positive");
  const Eigen::MatrixXd q = body_normal_loads(system.mesh(), reference);
  const Eigen::MatrixXcd psi = system.solve(g, nu, q.cast<std::complex<double>>());
  const Eigen::Matrix<std::complex<double>, 6, 6> qpsi = q.transpose().cast<std::complex<double>>() * psi;
  RadiationCoefficients r;
  r.nu = nu;
  r.omega = std::sqrt(nu * gravity);
  r.added_mass = density * qpsi.real();
  r.damping = density * r.omega * qpsi.imag();
  r.force = density * r.omega * r.omega * qpsi;
  return r;
}

}  // namespace cfebi::hydro
