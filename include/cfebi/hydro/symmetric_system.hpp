#pragma once
/// \file
/// The coupled system of a symmetric problem, solved one irrep at a time on the fundamental mesh
/// and presented as the coupled system of its mirror completion (docs/theory.md, "Symmetry",
/// "The coupled solve per irrep").
///
/// Given the fundamental mesh (x ≥ 0 and/or y ≥ 0, planes tagged symmetry_x / symmetry_y) and a
/// group G, SymmetricCoupledSystem<E, G> behaves as CoupledSystem<E> of the mirror-completed mesh
/// with the mirror-completed S_J surface (symmetry::mirror_complete, bie::mirror_completion):
/// mesh() and surface() are the full ones, and solve / solve_with_flux take full loads and return
/// full potentials and fluxes. Inside, for each irrep χ:
///
///   loads:  P_χ^D(j) = (1/s_j) (1/|G|) Σ_g χ(g) P(g x_j)   (s_j the stabiliser size of node j),
///   system: (K_s^D − ν M_F^D + K2_χ) φ_χ = P_χ^D on the fundamental mesh, φ_χ = 0 on the planes
///           where χ is odd, K2_χ = −W^D V_χ⁻¹ U_χ from the image-combined operators,
///   output: φ(g x_j) = Σ_χ χ(g) φ_χ(x_j), and the flux likewise from q_χ = V_χ⁻¹ U_χ φ_χ.
///
/// Everything downstream — solve_frequency's A, B, X (direct and Haskind), body_pressures,
/// FluidField, motions — sees the full problem unchanged. The real condensation of K_s^D is done
/// once per distinct Dirichlet pattern (|G| patterns for a body on the planes, one for mirror twins
/// that do not touch them); the wave part of the image integrals once per frequency for all
/// irreps (bie::symmetrized_frequency_operators). A column whose projection onto an irrep is zero
/// (a rigid mode of another irrep) is not solved in that irrep.
///
/// Measured (tests/coupled/test_symmetric_system.cpp, docs/accuracy.md): against CoupledSystem of
/// the mirror-completed mesh and surface, A, B, X and X^H agree to ≤ 2.6e-14 of the largest entry,
/// the potentials to ≤ 1.5e-13 and the S_J fluxes to ≤ 7.7e-12 (hemisphere, barge, truncated
/// cylinder, one plane only, mirror twins). Cost (bench/bench_symmetry.cpp, docs/performance.md):
/// per frequency 0.37–0.43 of the unreduced time with one plane, 0.12–0.23 with two.
///
///   const auto quarter = mesh::truncated_cylinder<element::Hex20>(1, 1, {.domain = mesh::Domain::quarter});
///   const hydro::SymmetricCoupledSystem<element::Hex20, symmetry::TwoPlanes> system(quarter.mesh, model);
///   const auto r = hydro::solve_frequency(system, g, f, headings, modes);   // as for the full mesh

#include <cfebi/bie/symmetrized.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/symmetry/group.hpp>
#include <cfebi/symmetry/mirror_mesh.hpp>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <complex>
#include <memory>
#include <mutex>
#include <vector>

namespace cfebi::hydro {

/// The whole problem a fundamental mesh stands for: the mirror-completed mesh and the mirror
/// completion of the fundamental S_J surface, whose potential nodes point at the full mesh's
/// nodes. CoupledSystem(problem.mesh(), problem.surface(), …) is the unreduced solve that
/// SymmetricCoupledSystem equals to round-off.
template <symmetry::SymmetryGroup G, class E>
struct MirrorCompletedProblem {
  symmetry::MirroredMesh<G, E> mirrored;
  bie::MirrorCompletion<G, typename E::FaceElement> completion;
  const mesh::Mesh<E>& mesh() const { return mirrored.mesh; }
  const bie::BoundarySurface<typename E::FaceElement>& surface() const { return completion.surface; }
};

template <symmetry::SymmetryGroup G, class E>
MirrorCompletedProblem<G, E> mirror_completed_problem(const mesh::Mesh<E>& fundamental,
                                                      const bie::BoundarySurface<typename E::FaceElement>& fundamental_surface,
                                                      const symmetry::BodyPermutation<G>& bodies = {},
                                                      const symmetry::BodyPermutation<G>& boxes = {})
{
  const symmetry::BodyPermutation<G>& box_map = boxes.n_bodies() > 0 ? boxes : bodies;
  MirrorCompletedProblem<G, E> p{symmetry::mirror_complete<G>(fundamental, bodies, boxes),
                                 bie::mirror_completion<G>(fundamental_surface, box_map)};
  auto& s = p.completion.surface;
  for (int g = 0; g < G::order; ++g)
    for (int j = 0; j < fundamental_surface.n_potential(); ++j)
      s.mesh_node[static_cast<std::size_t>(p.completion.potential[static_cast<std::size_t>(g)][static_cast<std::size_t>(j)])] =
          p.mirrored.node[static_cast<std::size_t>(g)][static_cast<std::size_t>(fundamental_surface.mesh_node[static_cast<std::size_t>(j)])];
  return p;
}

/// The same from the fundamental mesh alone (its S_J surface extracted).
template <symmetry::SymmetryGroup G, class E>
MirrorCompletedProblem<G, E> mirror_completed_problem(const mesh::Mesh<E>& fundamental,
                                                      const symmetry::BodyPermutation<G>& bodies = {},
                                                      const symmetry::BodyPermutation<G>& boxes = {})
{
  return mirror_completed_problem<G>(fundamental, bie::extract_surface(fundamental), bodies, boxes);
}

template <class E, symmetry::SymmetryGroup G, class VolumeRule = fem::DefaultRule<E>,
          class FaceRule = fem::DefaultRule<typename E::FaceElement>>
class SymmetricCoupledSystem {
  static_assert(element::ElementWithFaces<E>, "SymmetricCoupledSystem<E, G, ...>: E must be an element type with faces");
  static_assert(CompileTimeRule<VolumeRule, E::dim> && CompileTimeRule<FaceRule, E::dim - 1>,
                "SymmetricCoupledSystem<E, G, VolumeRule, FaceRule>: the rules must be compile-time quadrature rules");

 public:
  using Element = E;
  using Group = G;
  using Face = typename E::FaceElement;
  using Complex = std::complex<double>;
  static constexpr int n_irreps = G::order;

  /// `fundamental`: the mesh of the fundamental domain; `bodies`: π_g on the body ids for mirror
  /// twins (empty: every body is mapped onto itself, i.e. lies on the mirrors); `boxes`: π_g on
  /// the box ids (empty: as `bodies`, box b holding body b); `factor_memory_cap` > 0: the frontal
  /// factors out of core (as CoupledSystem's).
  SymmetricCoupledSystem(const mesh::Mesh<E>& fundamental, const bie::SingularModel& model,
                         const symmetry::BodyPermutation<G>& bodies = {}, SolveStrategy strategy = SolveStrategy::frontal,
                         const symmetry::BodyPermutation<G>& boxes = {}, std::size_t factor_memory_cap = 0)
      : fundamental_(fundamental),
        fundamental_surface_(bie::extract_surface(fundamental)),
        problem_(mirror_completed_problem<G>(fundamental, fundamental_surface_, bodies, boxes)),
        stiffness_(fem::assemble_stiffness<E, VolumeRule>(fundamental)),
        surface_mass_(fem::assemble_face_mass<E, FaceRule>(fundamental, mesh::BoundaryKind::free_surface)),
        static_(bie::symmetrized_static_operators<G>(fundamental_surface_, model)),
        strategy_(strategy),
        factor_memory_cap_(factor_memory_cap)
  {
    const auto& s = problem_.completion.surface;
    flux_origin_.assign(static_cast<std::size_t>(s.n_flux()), {-1, -1});
    for (int g = G::order - 1; g >= 0; --g)  // the identity last: fixed unknowns keep (e, i)
      for (int i = 0; i < fundamental_surface_.n_flux(); ++i)
        flux_origin_[static_cast<std::size_t>(problem_.completion.flux[static_cast<std::size_t>(g)][static_cast<std::size_t>(i)])] = {g, i};
    for (int chi = 0; chi < G::order; ++chi) {
      auto& irrep = irreps_[static_cast<std::size_t>(chi)];
      irrep.dirichlet = symmetry::dirichlet_nodes<G>(fundamental, chi);
      irrep.is_dirichlet.assign(static_cast<std::size_t>(fundamental.n_nodes()), 0);
      for (int a : irrep.dirichlet) irrep.is_dirichlet[static_cast<std::size_t>(a)] = 1;
      irrep.stage = stage_for(irrep.dirichlet);
    }
    if (strategy_ == SolveStrategy::frontal)
      for (int chi = 0; chi < G::order; ++chi) (void)condensation(chi);
  }

  /// The mirror-completed mesh and S_J surface: the numbering of every full-problem output.
  const mesh::Mesh<E>& mesh() const { return problem_.mirrored.mesh; }
  const bie::BoundarySurface<Face>& surface() const { return problem_.completion.surface; }
  /// The fundamental mesh and surface the irreps are solved on.
  const mesh::Mesh<E>& fundamental_mesh() const { return fundamental_; }
  const bie::BoundarySurface<Face>& fundamental_surface() const { return fundamental_surface_; }
  const symmetry::MirroredMesh<G, E>& mirrored() const { return problem_.mirrored; }
  const bie::MirrorCompletion<G, Face>& completion() const { return problem_.completion; }
  SolveStrategy strategy() const { return strategy_; }

  /// The statistics of irrep χ's condensation (the first irrep's by default).
  CondensationInfo condensation_info(int irrep = 0) const { return condensation(check_irrep(irrep)).info(); }

  /// Full potentials (mesh() numbering) for full loads (n_nodes of mesh() × n_rhs).
  template <class Green>
  Eigen::MatrixXcd solve(const Green& g, double nu, const Eigen::MatrixXcd& loads) const
  {
    Eigen::MatrixXcd flux;
    return solve_with_flux(g, nu, loads, flux);
  }

  /// solve() with the S_J flux of each solution, numbered by surface().element_flux.
  template <class Green>
  Eigen::MatrixXcd solve_with_flux(const Green& g, double nu, const Eigen::MatrixXcd& loads, Eigen::MatrixXcd& flux) const
  {
    CFEBI_REQUIRE(std::isfinite(nu) && nu > 0, "frequency nu = " << nu << " must be positive");
    CFEBI_REQUIRE(loads.rows() == mesh().n_nodes(),
                  "loads have " << loads.rows() << " rows, the mirror-completed mesh " << mesh().n_nodes() << " nodes");
    const auto operators = bie::symmetrized_frequency_operators(fundamental_surface_, static_, g, nu);
    const int n = fundamental_.n_nodes(), m = static_cast<int>(loads.cols());
    std::array<Eigen::MatrixXcd, static_cast<std::size_t>(G::order)> phi, q;
    for (int chi = 0; chi < G::order; ++chi) {
      const auto& irrep = irreps_[static_cast<std::size_t>(chi)];
      // The projected loads on the fundamental mesh; columns without a part in χ are skipped.
      Eigen::MatrixXcd projected = Eigen::MatrixXcd::Zero(n, m);
      for (int gi = 0; gi < G::order; ++gi) {
        const double c = symmetry::character<G>(chi, gi);
        const auto& map = problem_.mirrored.node[static_cast<std::size_t>(gi)];
        for (int j = 0; j < n; ++j) projected.row(j) += c * loads.row(map[static_cast<std::size_t>(j)]);
      }
      for (int j = 0; j < n; ++j) {
        if (irrep.is_dirichlet[static_cast<std::size_t>(j)])
          projected.row(j).setZero();
        else
          projected.row(j) /= static_cast<double>(G::order * problem_.mirrored.stabiliser[static_cast<std::size_t>(j)]);
      }
      std::vector<int> active;
      for (int c = 0; c < m; ++c) {
        const double full_size = loads.col(c).cwiseAbs().maxCoeff();
        if (projected.col(c).cwiseAbs().maxCoeff() > 1e-13 * full_size) active.push_back(c);
      }
      phi[static_cast<std::size_t>(chi)] = Eigen::MatrixXcd::Zero(n, m);
      q[static_cast<std::size_t>(chi)] = Eigen::MatrixXcd::Zero(fundamental_surface_.n_flux(), m);
      if (active.empty()) continue;
      Eigen::MatrixXcd rhs(n, static_cast<Eigen::Index>(active.size()));
      for (std::size_t k = 0; k < active.size(); ++k) rhs.col(static_cast<Eigen::Index>(k)) = projected.col(active[k]);
      const Eigen::MatrixXcd dtn = bie::symmetrized_dirichlet_to_neumann<G>(fundamental_surface_,
                                                                            operators[static_cast<std::size_t>(chi)], chi);
      const Eigen::MatrixXcd k2 = bie::coupling_block(static_.direct, dtn);
      SolveProfile p;
      const Eigen::MatrixXcd x = strategy_ == SolveStrategy::frontal
                                     ? condensation(chi).solve(k2, nu, rhs, p)
                                     : detail::solve_sparse(stiffness_, surface_mass_, fundamental_surface_.mesh_node,
                                                            irrep.is_dirichlet, k2, nu, rhs, p);
      const Eigen::MatrixXcd qx = dtn * bie::surface_values(fundamental_surface_, x);
      for (std::size_t k = 0; k < active.size(); ++k) {
        phi[static_cast<std::size_t>(chi)].col(active[k]) = x.col(static_cast<Eigen::Index>(k));
        q[static_cast<std::size_t>(chi)].col(active[k]) = qx.col(static_cast<Eigen::Index>(k));
      }
    }
    // The inverse combination: value(g x_j) = Σ_χ χ(g) value_χ(x_j).
    Eigen::MatrixXcd full = Eigen::MatrixXcd::Zero(mesh().n_nodes(), m);
    for (int k = 0; k < mesh().n_nodes(); ++k) {
      const auto [gi, j] = problem_.mirrored.origin[static_cast<std::size_t>(k)];
      for (int chi = 0; chi < G::order; ++chi)
        full.row(k) += static_cast<double>(symmetry::character<G>(chi, gi)) * phi[static_cast<std::size_t>(chi)].row(j);
    }
    flux = Eigen::MatrixXcd::Zero(surface().n_flux(), m);
    for (int k = 0; k < surface().n_flux(); ++k) {
      const auto [gi, i] = flux_origin_[static_cast<std::size_t>(k)];
      for (int chi = 0; chi < G::order; ++chi)
        flux.row(k) += static_cast<double>(symmetry::character<G>(chi, gi)) * q[static_cast<std::size_t>(chi)].row(i);
    }
    return full;
  }

  /// The rows of full mesh-node values at the full S_J surface nodes.
  Eigen::MatrixXcd surface_potentials(const Eigen::MatrixXcd& phi) const
  {
    CFEBI_REQUIRE(phi.rows() == mesh().n_nodes(),
                  "the potentials have " << phi.rows() << " rows, the mesh " << mesh().n_nodes() << " nodes");
    return bie::surface_values(surface(), phi);
  }

 private:
  using Condensation = detail::FrontalCondensation<E, VolumeRule>;
  struct Stage {
    std::vector<int> dirichlet;
    std::once_flag once;
    std::unique_ptr<Condensation> condensation;
  };
  struct Irrep {
    std::vector<int> dirichlet;
    std::vector<char> is_dirichlet;
    std::shared_ptr<Stage> stage;  // shared by irreps with the same Dirichlet nodes
  };

  static int check_irrep(int irrep)
  {
    CFEBI_REQUIRE(irrep >= 0 && irrep < G::order, "irrep " << irrep << " is not in [0, " << G::order << ")");
    return irrep;
  }

  std::shared_ptr<Stage> stage_for(const std::vector<int>& dirichlet)
  {
    for (const auto& irrep : irreps_)
      if (irrep.stage && irrep.stage->dirichlet == dirichlet) return irrep.stage;
    auto s = std::make_shared<Stage>();
    s->dirichlet = dirichlet;
    return s;
  }

  const Condensation& condensation(int chi) const
  {
    Stage& s = *irreps_[static_cast<std::size_t>(chi)].stage;
    std::call_once(s.once, [&] {
      s.condensation = std::make_unique<Condensation>(fundamental_, surface_mass_, fundamental_surface_.mesh_node, s.dirichlet,
                                                      factor_memory_cap_);
    });
    return *s.condensation;
  }

  const mesh::Mesh<E>& fundamental_;
  bie::BoundarySurface<Face> fundamental_surface_;
  MirrorCompletedProblem<G, E> problem_;
  Eigen::SparseMatrix<double> stiffness_;
  Eigen::SparseMatrix<double> surface_mass_;
  bie::SymmetrizedStaticOperators<G, Face> static_;
  std::vector<std::pair<int, int>> flux_origin_;  // full flux unknown → (g, fundamental unknown)
  SolveStrategy strategy_;
  std::size_t factor_memory_cap_ = 0;
  std::array<Irrep, static_cast<std::size_t>(G::order)> irreps_;
};

}  // namespace cfebi::hydro
