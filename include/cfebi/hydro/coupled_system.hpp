#pragma once
/// \file
/// The coupled finite-element / boundary-integral system of one geometry (docs/theory.md "The coupled system"):
///
///   (K_s − ν M_F + K2(ν)) φ = P,   K2 = −W V⁻¹ U on the S_J nodes,
///
/// with every normal of the weak form pointing out of V1 (on the body that is into the body).
///
/// Two ways to solve it (SolveStrategy; docs/solver.md "The coupled solve"):
/// - `frontal` (default): the frontal solver condenses K_s — frequency independent, symmetric
///   positive definite once the free-surface and S_J nodes are retained — onto R = S_F ∪ S_J in
///   real arithmetic, once per geometry (in the constructor). Each frequency then adds −ν M_F
///   (on S_F) and K2 (on S_J) to the dense retained block, solves it by a dense complex LU for
///   all right-hand sides at once, and back-substitutes the interior through the stored real
///   factors. No interior pivot depends on ν, so the solve is as robust at the inner region's
///   Dirichlet-sloshing eigenvalues (docs/solver.md) as anywhere else.
/// - `sparse_lu`: a sparse LU of the whole complex system per frequency: the reference path.
///
/// Frequency-independent work — K_s, M_F, the S_J surface, the singular parts of its integral
/// operators and (frontal) the condensation — is done once in the constructor; `solve` does the
/// per-frequency part: the smooth Green's-function integrals, the dense K2 and the solve.
///
///   const hydro::CoupledSystem<element::Hex20> system(mesh, bie::singular_model(g));
///   Eigen::MatrixXcd phi = system.solve(g, nu, loads);             // n_nodes × n_rhs
///   Eigen::MatrixXcd k2 = system.coupling_block(g, nu);            // or in two steps
///   phi = system.solve_with_coupling(k2, nu, loads, hydro::SolveStrategy::sparse_lu);
///
/// Compile-time composition (docs/solver.md "Composition at compile time"): the element E, the
/// volume rule of K_s (default fem::DefaultRule<E>, (degree + 1)^3 Gauss points) and the face
/// rule of M_F (default fem::DefaultRule<E::FaceElement>) are template parameters:
///
///   using Gauss4 = quadrature::TensorRule<quadrature::GaussLegendre<4>, 3>;
///   const hydro::CoupledSystem<element::Hex20, Gauss4> system(mesh, bie::singular_model(g));
///
/// The Green's function is the type parameter of solve (and of hydro::solve_frequency);
/// hydro::CoupledSolver (diffraction.hpp) fixes all of them in one type.

#include <cfebi/bie/green_models.hpp>
#include <cfebi/bie/operators.hpp>
#include <cfebi/bie/surface.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/fem/assembly.hpp>
#include <cfebi/fem/element_matrices.hpp>
#include <cfebi/mesh/mesh.hpp>
#include <cfebi/quadrature/tensor_rule.hpp>
#include <cfebi/solver/element_ordering.hpp>
#include <cfebi/solver/element_topology.hpp>
#include <cfebi/solver/frontal_solver.hpp>

#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <chrono>
#include <cmath>
#include <complex>
#include <concepts>
#include <memory>
#include <mutex>
#include <vector>

namespace cfebi::hydro {

/// How CoupledSystem::solve solves the complex system (docs/solver.md "The coupled solve").
enum class SolveStrategy {
  frontal,    ///< K_s condensed once onto S_F ∪ S_J (real, SPD); per ν a dense complex LU there
  sparse_lu,  ///< sparse LU of the whole complex system at every ν (reference)
};

/// Where the time of one solve went (seconds; filled by solve_with_coupling on request).
struct SolveProfile {
  double assemble = 0;  ///< forming the complex matrix (dense retained block, or sparse)
  double condense = 0;  ///< frontal: forward elimination of the loads through the real factors
  double factor = 0;    ///< dense (frontal) or sparse LU factorisation and solve
  double back = 0;      ///< frontal: back substitution of the interior
  int retained = 0;     ///< frontal: size of the dense complex system
};

/// Statistics of the frequency-independent condensation (frontal strategy).
struct CondensationInfo {
  double seconds = 0;                  ///< wall time of the real condensation
  int retained = 0;                    ///< size of the retained block (|S_F ∪ S_J| + delayed)
  int free_surface_nodes = 0;          ///< |S_F|
  int jump_nodes = 0;                  ///< |S_J|
  solver::FrontalStatistics frontal;  ///< front widths, flops, bytes of the stored factors
};

/// A compile-time quadrature rule on the reference cell [−1, 1]^Dim: quadrature::QuadratureRule
/// with static `n_points`, `points` and `weights` (GaussLegendre, TensorRule).
template <class R, int Dim>
concept CompileTimeRule = quadrature::QuadratureRule<R> && requires {
  { R::n_points } -> std::convertible_to<int>;
  R::points[0];
  R::weights[0];
} && (R::dim == Dim);

namespace detail {

/// The real condensation of K_s onto R = S_F ∪ S_J (mesh-node variables), with φ = 0 imposed at
/// a set of Dirichlet nodes (the odd mirror planes of a symmetric problem's irrep; none
/// otherwise), and the per-frequency dense solve on R. A Dirichlet node keeps its variable with
/// the equation φ = 1·φ = 0: its rows and columns of every element matrix are zeroed and the
/// diagonal set to 1, and in the dense block its row and column are cleared once −ν M_F and K2
/// are added.
template <class E, class VolumeRule>
class FrontalCondensation {
 public:
  using Complex = std::complex<double>;
  using Clock = std::chrono::steady_clock;
  static double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  /// `jump_nodes` are the mesh nodes of the S_J potential unknowns (in surface order),
  /// `dirichlet` the mesh nodes held at φ = 0 (sorted or not; may be empty).
  /// `memory_cap` > 0: the factors go out of core (solver::FrontalOptions::memory_cap).
  FrontalCondensation(const mesh::Mesh<E>& mesh, const Eigen::SparseMatrix<double>& surface_mass,
                      const std::vector<int>& jump_nodes, const std::vector<int>& dirichlet, std::size_t memory_cap = 0)
  {
    const auto t0 = Clock::now();
    const int n = mesh.n_nodes();
    std::vector<char> keep(static_cast<std::size_t>(n), 0);
    is_dirichlet_.assign(static_cast<std::size_t>(n), 0);
    for (int a : dirichlet) is_dirichlet_[static_cast<std::size_t>(a)] = 1;
    for (int j = 0; j < surface_mass.outerSize(); ++j)
      for (Eigen::SparseMatrix<double>::InnerIterator it(surface_mass, j); it; ++it) {
        if (!keep[static_cast<std::size_t>(it.row())]) ++info_.free_surface_nodes;
        keep[static_cast<std::size_t>(it.row())] = 1;
      }
    for (int a : jump_nodes) keep[static_cast<std::size_t>(a)] = 1;
    info_.jump_nodes = static_cast<int>(jump_nodes.size());
    std::vector<int> retained;
    for (int a = 0; a < n; ++a)
      if (keep[static_cast<std::size_t>(a)]) retained.push_back(a);

    solver::ElementTopology topology(n);
    for (int e = 0; e < mesh.n_elements(); ++e) topology.add_element(mesh.elements[e]);
    solver::OrderingOptions oo;
    oo.retained_last = true;
    std::vector<int> order = solver::order_elements(topology, retained, oo);
    solver::FrontalOptions fo;
    fo.memory_cap = memory_cap;
    solver_ = std::make_unique<solver::FrontalSolver<double>>(std::move(topology), fo);
    solver_->set_retained(retained);
    solver_->set_element_order(std::move(order));
    // K_s on the eliminated nodes is symmetric positive definite (each part of V1 touches R),
    // so threshold pivoting never delays; if it did, the delayed nodes join the block.
    const solver::Condensation<double> c = solver_->factorize(
        [&](int e, solver::ElementMatrices<double>& em) {
          em.matrix = fem::element_stiffness<E, VolumeRule>(mesh.element_nodes(e), e);
          for (int a = 0; a < E::n_nodes; ++a) {
            if (!is_dirichlet_[static_cast<std::size_t>(mesh.elements[e][a])]) continue;
            em.matrix.row(a).setZero();
            em.matrix.col(a).setZero();
            em.matrix(a, a) = 1.0;
          }
        },
        0);
    CFEBI_NUMERIC_CHECK(c.row_variables == c.col_variables,
                        "the condensation of K_s has different row and column variables");
    retained_ = c.matrix;
    variables_ = c.col_variables;
    std::vector<int> position(static_cast<std::size_t>(n), -1);
    for (std::size_t i = 0; i < variables_.size(); ++i)
      position[static_cast<std::size_t>(variables_[i])] = static_cast<int>(i);
    for (int a : jump_nodes) {
      CFEBI_NUMERIC_CHECK(position[static_cast<std::size_t>(a)] >= 0, "S_J node " << a << " was eliminated");
      surface_position_.push_back(position[static_cast<std::size_t>(a)]);
    }
    for (int j = 0; j < surface_mass.outerSize(); ++j)
      for (Eigen::SparseMatrix<double>::InnerIterator it(surface_mass, j); it; ++it) {
        const int r = position[static_cast<std::size_t>(it.row())], q = position[static_cast<std::size_t>(it.col())];
        CFEBI_NUMERIC_CHECK(r >= 0 && q >= 0, "free-surface node " << it.row() << " was eliminated");
        mf_.emplace_back(r, q, it.value());
      }
    for (std::size_t i = 0; i < variables_.size(); ++i)
      if (is_dirichlet_[static_cast<std::size_t>(variables_[i])]) dirichlet_position_.push_back(static_cast<int>(i));
    info_.retained = static_cast<int>(variables_.size());
    info_.frontal = solver_->statistics();
    info_.seconds = since(t0);
  }

  const CondensationInfo& info() const { return info_; }
  bool is_dirichlet(int node) const { return is_dirichlet_[static_cast<std::size_t>(node)] != 0; }

  /// φ at every mesh node for the loads (n_nodes × n_rhs; their rows at Dirichlet nodes are
  /// ignored), K2 (surface numbering) and ν.
  Eigen::MatrixXcd solve(const Eigen::MatrixXcd& k2, double nu, const Eigen::MatrixXcd& loads, SolveProfile& p) const
  {
    auto t = Clock::now();
    Eigen::MatrixXcd a = retained_.template cast<Complex>();
    for (const auto& m : mf_) a(m.row(), m.col()) -= nu * m.value();
    const auto& pos = surface_position_;
    for (Eigen::Index j = 0; j < k2.cols(); ++j)
      for (Eigen::Index i = 0; i < k2.rows(); ++i) a(pos[i], pos[j]) += k2(i, j);
    for (int d : dirichlet_position_) {
      a.row(d).setZero();
      a.col(d).setZero();
      a(d, d) = 1.0;
    }
    p.assemble = since(t);
    p.retained = static_cast<int>(a.rows());

    const Eigen::Index r = loads.cols();
    Eigen::MatrixXd split(loads.rows(), 2 * r);
    split.leftCols(r) = loads.real();
    split.rightCols(r) = loads.imag();
    for (Eigen::Index node = 0; node < loads.rows(); ++node)
      if (is_dirichlet_[static_cast<std::size_t>(node)]) split.row(node).setZero();
    // the substitutions are const on the shared factors, with this call's own workspace: one
    // condensation serves concurrent frequencies
    t = Clock::now();
    Eigen::MatrixXd workspace;
    const Eigen::MatrixXd y = solver_->condense_rhs(split, workspace);
    Eigen::MatrixXcd b(y.rows(), r);
    b.real() = y.leftCols(r);
    b.imag() = y.rightCols(r);
    p.condense = since(t);

    t = Clock::now();
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(a);
    const Eigen::MatrixXcd x = lu.solve(b);
    p.factor = since(t);
    CFEBI_NUMERIC_CHECK(x.allFinite(), "the dense coupled system on S_F ∪ S_J (" << a.rows()
                                                                               << " unknowns) is singular at nu = " << nu);
    t = Clock::now();
    Eigen::MatrixXcd phi = solver_->back_substitute(workspace, x);
    p.back = since(t);
    return phi;
  }

 private:
  std::unique_ptr<solver::FrontalSolver<double>> solver_;
  Eigen::MatrixXd retained_;                 // condensed K_s on variables_
  std::vector<int> variables_;               // mesh nodes of the retained block
  std::vector<int> surface_position_;        // S_J surface node → position in the block
  std::vector<Eigen::Triplet<double>> mf_;   // M_F entries at block positions
  std::vector<char> is_dirichlet_;           // per mesh node
  std::vector<int> dirichlet_position_;      // block positions of Dirichlet nodes
  CondensationInfo info_;
};

/// The reference path: a sparse LU of the whole complex system K_s − ν M_F + K2, with φ = 0 at
/// the `dirichlet` mesh nodes (rows and columns replaced by the identity, loads there ignored).
inline Eigen::MatrixXcd solve_sparse(const Eigen::SparseMatrix<double>& stiffness,
                                     const Eigen::SparseMatrix<double>& surface_mass, const std::vector<int>& jump_nodes,
                                     const std::vector<char>& is_dirichlet, const Eigen::MatrixXcd& k2, double nu,
                                     const Eigen::MatrixXcd& loads, SolveProfile& p)
{
  using Complex = std::complex<double>;
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const auto dirichlet = [&](Eigen::Index a) {
    return !is_dirichlet.empty() && is_dirichlet[static_cast<std::size_t>(a)] != 0;
  };
  auto t = Clock::now();
  const Eigen::Index n = stiffness.rows();
  std::vector<Eigen::Triplet<Complex>> tr;
  tr.reserve(static_cast<std::size_t>(stiffness.nonZeros() + k2.size()));
  const Eigen::SparseMatrix<double> k1 = stiffness - nu * surface_mass;
  for (int c = 0; c < k1.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(k1, c); it; ++it)
      if (!dirichlet(it.row()) && !dirichlet(it.col())) tr.emplace_back(it.row(), it.col(), it.value());
  for (int j = 0; j < k2.cols(); ++j)
    for (int i = 0; i < k2.rows(); ++i) {
      const int r = jump_nodes[static_cast<std::size_t>(i)], c = jump_nodes[static_cast<std::size_t>(j)];
      if (!dirichlet(r) && !dirichlet(c)) tr.emplace_back(r, c, k2(i, j));
    }
  Eigen::MatrixXcd b = loads;
  for (Eigen::Index a = 0; a < n; ++a)
    if (dirichlet(a)) {
      tr.emplace_back(a, a, 1.0);
      b.row(a).setZero();
    }
  Eigen::SparseMatrix<Complex> a(n, n);
  a.setFromTriplets(tr.begin(), tr.end());
  p.assemble = since(t);
  t = Clock::now();
  Eigen::SparseLU<Eigen::SparseMatrix<Complex>> lu;
  lu.analyzePattern(a);
  lu.factorize(a);
  CFEBI_NUMERIC_CHECK(lu.info() == Eigen::Success, "sparse LU of the coupled system (" << n << " unknowns) failed at nu = "
                                                                                       << nu << ": " << lu.lastErrorMessage());
  Eigen::MatrixXcd phi = lu.solve(b);
  p.factor = since(t);
  return phi;
}

/// Refuses a mesh with faces tagged symmetry_x / symmetry_y for a solver without that mirror
/// (`x_mirror`, `y_mirror`): solved as it stands, the plane would act as a wall.
template <class E>
void check_symmetry_tags(const mesh::Mesh<E>& mesh, bool x_mirror, bool y_mirror, const char* solver)
{
  for (const auto& f : mesh.boundary_faces) {
    const bool x = f.tag.kind == mesh::BoundaryKind::symmetry_x, y = f.tag.kind == mesh::BoundaryKind::symmetry_y;
    CFEBI_REQUIRE(!(x && !x_mirror) && !(y && !y_mirror),
                  solver << ": face " << f.local_face << " of element " << f.element << " is tagged "
                         << mesh::to_string(f.tag.kind) << ": the mesh is the "
                         << (x ? "x >= 0" : "y >= 0")
                         << " part of a symmetric problem, which this solver would treat as a wall; solve it "
                            "with a symmetry group that has the plane "
                         << (x ? "x = 0" : "y = 0")
                         << " (hydro::SymmetricCoupledSystem, or CoupledSolver's Symmetry slot) or solve "
                            "symmetry::mirror_complete(mesh)");
  }
}

}  // namespace detail

template <class E, class VolumeRule = fem::DefaultRule<E>, class FaceRule = fem::DefaultRule<typename E::FaceElement>>
class CoupledSystem {
  static_assert(element::ElementWithFaces<E>,
                "CoupledSystem<E, ...>: E must be an element type with faces (element::ElementWithFaces, e.g. Hex20)");
  static_assert(CompileTimeRule<VolumeRule, E::dim>,
                "CoupledSystem<E, VolumeRule, ...>: VolumeRule must be a compile-time quadrature rule on the element's "
                "reference cell (dim == E::dim, static n_points, points, weights), e.g. "
                "quadrature::TensorRule<quadrature::GaussLegendre<4>, 3>");
  static_assert(CompileTimeRule<FaceRule, E::dim - 1>,
                "CoupledSystem<E, VolumeRule, FaceRule>: FaceRule must be a compile-time quadrature rule on the face's "
                "reference cell (dim == E::dim - 1), e.g. quadrature::TensorRule<quadrature::GaussLegendre<3>, 2>");

 public:
  using Element = E;
  using VolumeQuadrature = VolumeRule;  ///< the rule of K_s (and of the frontal condensation)
  using FaceQuadrature = FaceRule;      ///< the rule of M_F and of load()
  using Face = typename E::FaceElement;
  using Complex = std::complex<double>;

  /// `model` describes the singular part of the Green's functions that `solve` will be given
  /// (bie::singular_model(g) of any of them: it does not depend on the frequency). With the
  /// frontal strategy the real condensation of K_s happens here, once. The mesh must cover the
  /// whole fluid region: faces tagged symmetry_x / symmetry_y are refused (SymmetricCoupledSystem).
  /// `factor_memory_cap` > 0 keeps the frontal factors out of core, at most that many bytes of
  /// front in memory (solver::FrontalOptions::memory_cap; the same results, bit for bit).
  CoupledSystem(const mesh::Mesh<E>& mesh, const bie::SingularModel& model,
                SolveStrategy strategy = SolveStrategy::frontal, std::size_t factor_memory_cap = 0)
      : CoupledSystem(mesh, bie::extract_surface(checked(mesh)), model, strategy, factor_memory_cap)
  {
  }

  /// The same with the S_J surface given (its mesh_node must map every potential node to a node
  /// of `mesh`): e.g. the mirror completion of a fundamental surface, whose collocation set is
  /// mirror-symmetric (symmetry::mirror_complete).
  CoupledSystem(const mesh::Mesh<E>& mesh, bie::BoundarySurface<Face> surface, const bie::SingularModel& model,
                SolveStrategy strategy = SolveStrategy::frontal, std::size_t factor_memory_cap = 0)
      : mesh_(checked(mesh)),
        stiffness_(fem::assemble_stiffness<E, VolumeRule>(mesh)),
        surface_mass_(fem::assemble_face_mass<E, FaceRule>(mesh, mesh::BoundaryKind::free_surface)),
        surface_(std::move(surface)),
        static_(bie::static_operators(surface_, model)),
        strategy_(strategy),
        factor_memory_cap_(factor_memory_cap),
        stage_(std::make_shared<Stage>())
  {
    for (int j = 0; j < surface_.n_potential(); ++j)
      CFEBI_REQUIRE(surface_.mesh_node[static_cast<std::size_t>(j)] >= 0 &&
                        surface_.mesh_node[static_cast<std::size_t>(j)] < mesh.n_nodes(),
                    "CoupledSystem: surface node " << j << " has mesh node " << surface_.mesh_node[static_cast<std::size_t>(j)]
                                                   << ", not a node of the mesh (" << mesh.n_nodes() << " nodes)");
    if (strategy_ == SolveStrategy::frontal) frontal_stage();
  }

  const mesh::Mesh<E>& mesh() const { return mesh_; }
  const bie::BoundarySurface<Face>& surface() const { return surface_; }
  const Eigen::SparseMatrix<double>& stiffness() const { return stiffness_; }
  const Eigen::SparseMatrix<double>& free_surface_mass() const { return surface_mass_; }
  SolveStrategy strategy() const { return strategy_; }

  /// The frontal condensation's statistics (condenses now if it has not been done yet).
  CondensationInfo condensation_info() const { return frontal_stage().info(); }

  /// The weak form's load ∫_S g w dS on the faces of `kind` for a complex flux g(x, n) (n the
  /// unit normal out of V1).
  template <class G>
  Eigen::VectorXcd load(mesh::BoundaryKind kind, G&& g) const
  {
    const Eigen::VectorXd re = fem::assemble_neumann_load<E, FaceRule>(mesh_, kind, [&](const auto& x, const auto& n) {
      return std::real(g(x, n));
    });
    const Eigen::VectorXd im = fem::assemble_neumann_load<E, FaceRule>(mesh_, kind, [&](const auto& x, const auto& n) {
      return std::imag(g(x, n));
    });
    return re.cast<Complex>() + Complex(0, 1) * im.cast<Complex>();
  }

  /// K2 at frequency ν for the Green's function g (its singular model must be the one given to
  /// the constructor), in surface-node numbering (surface().mesh_node maps to mesh nodes).
  template <class Green>
  Eigen::MatrixXcd coupling_block(const Green& g, double nu) const
  {
    return bie::coupling_block(static_, bie::frequency_operators(surface_, static_, g, nu));
  }

  /// φ at every mesh node for each column of `loads` (n_nodes × n_rhs), with the strategy given
  /// to the constructor.
  template <class Green>
  Eigen::MatrixXcd solve(const Green& g, double nu, const Eigen::MatrixXcd& loads) const
  {
    check_arguments(nu, loads);
    return solve_with_coupling(coupling_block(g, nu), nu, loads, strategy_);
  }

  /// solve() that also gives the flux of each solution on S_J, q = V⁻¹ U φ_J (n_flux × n_rhs;
  /// ∂φ/∂n with n out of the boxes, into V2; face-wise, numbered by surface().element_flux):
  /// the data of the representation formula outside the boxes (hydro/field.hpp). The map
  /// D = V⁻¹ U is the one K2 = −W D is built from, so the flux costs one product D φ_J more
  /// than solve (docs/field-output.md "The flux on S_J"); K2 and φ are formed as in solve.
  template <class Green>
  Eigen::MatrixXcd solve_with_flux(const Green& g, double nu, const Eigen::MatrixXcd& loads, Eigen::MatrixXcd& flux) const
  {
    check_arguments(nu, loads);
    const Eigen::MatrixXcd dtn = bie::dirichlet_to_neumann(bie::frequency_operators(surface_, static_, g, nu));
    Eigen::MatrixXcd phi = solve_with_coupling(bie::coupling_block(static_, dtn), nu, loads, strategy_);
    flux = dtn * surface_potentials(phi);
    return phi;
  }

  /// The S_J flux q = V⁻¹ U φ_J of given mesh-node potentials (n_nodes × m) at frequency ν,
  /// recomputed: U and V at ν and one LU of V (for potentials that did not come from
  /// solve_with_flux; the cost of coupling_block without its product W V⁻¹ U).
  template <class Green>
  Eigen::MatrixXcd jump_flux(const Green& g, double nu, const Eigen::MatrixXcd& phi) const
  {
    check_arguments(nu, phi, "the potentials");
    const bie::FrequencyOperators f = bie::frequency_operators(surface_, static_, g, nu);
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(f.V);
    return lu.solve(f.U * surface_potentials(phi));
  }

  /// The rows of mesh-node values (n_nodes × m) at the S_J surface nodes (n_potential × m).
  Eigen::MatrixXcd surface_potentials(const Eigen::MatrixXcd& phi) const
  {
    CFEBI_REQUIRE(phi.rows() == mesh_.n_nodes(),
                  "the potentials have " << phi.rows() << " rows, the mesh " << mesh_.n_nodes() << " nodes");
    return bie::surface_values(surface_, phi);
  }

  /// The same with K2 already computed (coupling_block(g, nu)) and the strategy chosen here.
  Eigen::MatrixXcd solve_with_coupling(const Eigen::MatrixXcd& k2, double nu, const Eigen::MatrixXcd& loads,
                                       SolveStrategy strategy, SolveProfile* profile = nullptr) const
  {
    check_arguments(nu, loads);
    CFEBI_REQUIRE(k2.rows() == surface_.n_potential() && k2.cols() == surface_.n_potential(),
                  "K2 is " << k2.rows() << "×" << k2.cols() << ", the surface has " << surface_.n_potential()
                           << " potential nodes");
    SolveProfile local;
    SolveProfile& p = profile ? *profile : local;
    p = {};
    if (strategy == SolveStrategy::frontal) return frontal_stage().solve(k2, nu, loads, p);
    return detail::solve_sparse(stiffness_, surface_mass_, surface_.mesh_node, {}, k2, nu, loads, p);
  }

 private:
  using Condensation = detail::FrontalCondensation<E, VolumeRule>;
  struct Stage {
    std::once_flag once;
    std::unique_ptr<Condensation> condensation;
  };

  /// The mesh, refused if tagged with symmetry planes (before any assembly).
  static const mesh::Mesh<E>& checked(const mesh::Mesh<E>& mesh)
  {
    detail::check_symmetry_tags(mesh, false, false, "CoupledSystem");
    return mesh;
  }

  void check_arguments(double nu, const Eigen::MatrixXcd& values, const char* what = "loads") const
  {
    CFEBI_REQUIRE(std::isfinite(nu) && nu > 0, "frequency nu = " << nu << " must be positive");
    CFEBI_REQUIRE(values.rows() == mesh_.n_nodes(),
                  what << " have " << values.rows() << " rows, the mesh " << mesh_.n_nodes() << " nodes");
  }

  const Condensation& frontal_stage() const
  {
    std::call_once(stage_->once, [this] {
      stage_->condensation =
          std::make_unique<Condensation>(mesh_, surface_mass_, surface_.mesh_node, std::vector<int>{}, factor_memory_cap_);
    });
    return *stage_->condensation;
  }

  const mesh::Mesh<E>& mesh_;
  Eigen::SparseMatrix<double> stiffness_;
  Eigen::SparseMatrix<double> surface_mass_;
  bie::BoundarySurface<Face> surface_;
  bie::StaticOperators<Face> static_;
  SolveStrategy strategy_;
  std::size_t factor_memory_cap_ = 0;
  std::shared_ptr<Stage> stage_;  // shared by copies: the condensation is of the geometry
};

}  // namespace cfebi::hydro
