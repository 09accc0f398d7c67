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
  /// frontal strategy the real condensation of K_s happens here, once.
  CoupledSystem(const mesh::Mesh<E>& mesh, const bie::SingularModel& model,
                SolveStrategy strategy = SolveStrategy::frontal)
      : mesh_(mesh),
        stiffness_(fem::assemble_stiffness<E, VolumeRule>(mesh)),
        surface_mass_(fem::assemble_face_mass<E, FaceRule>(mesh, mesh::BoundaryKind::free_surface)),
        surface_(bie::extract_surface(mesh)),
        static_(bie::static_operators(surface_, model)),
        strategy_(strategy),
        stage_(std::make_shared<FrontalStage>())
  {
    if (strategy_ == SolveStrategy::frontal) frontal_stage();
  }

  const mesh::Mesh<E>& mesh() const { return mesh_; }
  const bie::BoundarySurface<Face>& surface() const { return surface_; }
  const Eigen::SparseMatrix<double>& stiffness() const { return stiffness_; }
  const Eigen::SparseMatrix<double>& free_surface_mass() const { return surface_mass_; }
  SolveStrategy strategy() const { return strategy_; }

  /// The frontal condensation's statistics (condenses now if it has not been done yet).
  CondensationInfo condensation_info() const { return frontal_stage().info; }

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
    return strategy == SolveStrategy::frontal ? solve_frontal(k2, nu, loads, p) : solve_sparse(k2, nu, loads, p);
  }

 private:
  using Clock = std::chrono::steady_clock;
  static double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

  /// The real condensation of K_s onto R = S_F ∪ S_J (mesh-node variables) and what each
  /// frequency needs to add to it.
  struct FrontalStage {
    std::once_flag once;
    std::mutex mutex;  // the solver's forward and back substitutions keep state
    std::unique_ptr<solver::FrontalSolver<double>> solver;
    Eigen::MatrixXd retained;               // condensed K_s on `variables`
    std::vector<int> variables;             // mesh nodes of the retained block
    std::vector<int> surface_position;      // S_J surface node → position in the block
    std::vector<Eigen::Triplet<double>> mf;  // M_F entries at block positions
    CondensationInfo info;
  };

  void check_arguments(double nu, const Eigen::MatrixXcd& values, const char* what = "loads") const
  {
    CFEBI_REQUIRE(std::isfinite(nu) && nu > 0, "frequency nu = " << nu << " must be positive");
    CFEBI_REQUIRE(values.rows() == mesh_.n_nodes(),
                  what << " have " << values.rows() << " rows, the mesh " << mesh_.n_nodes() << " nodes");
  }

  const FrontalStage& frontal_stage() const
  {
    std::call_once(stage_->once, [this] { condense(*stage_); });
    return *stage_;
  }

  void condense(FrontalStage& s) const
  {
    const auto t0 = Clock::now();
    const int n = mesh_.n_nodes();
    std::vector<char> keep(static_cast<std::size_t>(n), 0);
    for (int j = 0; j < surface_mass_.outerSize(); ++j)
      for (Eigen::SparseMatrix<double>::InnerIterator it(surface_mass_, j); it; ++it) {
        if (!keep[static_cast<std::size_t>(it.row())]) ++s.info.free_surface_nodes;
        keep[static_cast<std::size_t>(it.row())] = 1;
      }
    for (int a : surface_.mesh_node) keep[static_cast<std::size_t>(a)] = 1;
    s.info.jump_nodes = surface_.n_potential();
    std::vector<int> retained;
    for (int a = 0; a < n; ++a)
      if (keep[static_cast<std::size_t>(a)]) retained.push_back(a);

    solver::ElementTopology topology(n);
    for (int e = 0; e < mesh_.n_elements(); ++e) topology.add_element(mesh_.elements[e]);
    solver::OrderingOptions oo;
    oo.retained_last = true;
    std::vector<int> order = solver::order_elements(topology, retained, oo);
    s.solver = std::make_unique<solver::FrontalSolver<double>>(std::move(topology));
    s.solver->set_retained(retained);
    s.solver->set_element_order(std::move(order));
    // K_s on the eliminated nodes is symmetric positive definite (each part of V1 touches R),
    // so threshold pivoting never delays; if it did, the delayed nodes join the block.
    const solver::Condensation<double> c = s.solver->factorize(
        [&](int e, solver::ElementMatrices<double>& em) { em.matrix = fem::element_stiffness<E, VolumeRule>(mesh_.element_nodes(e), e); },
        0);
    CFEBI_NUMERIC_CHECK(c.row_variables == c.col_variables,
                        "the condensation of K_s has different row and column variables");
    s.retained = c.matrix;
    s.variables = c.col_variables;
    std::vector<int> position(static_cast<std::size_t>(n), -1);
    for (std::size_t i = 0; i < s.variables.size(); ++i) position[static_cast<std::size_t>(s.variables[i])] = static_cast<int>(i);
    s.surface_position.clear();
    for (int a : surface_.mesh_node) {
      CFEBI_NUMERIC_CHECK(position[static_cast<std::size_t>(a)] >= 0, "S_J node " << a << " was eliminated");
      s.surface_position.push_back(position[static_cast<std::size_t>(a)]);
    }
    s.mf.clear();
    for (int j = 0; j < surface_mass_.outerSize(); ++j)
      for (Eigen::SparseMatrix<double>::InnerIterator it(surface_mass_, j); it; ++it) {
        const int r = position[static_cast<std::size_t>(it.row())], q = position[static_cast<std::size_t>(it.col())];
        CFEBI_NUMERIC_CHECK(r >= 0 && q >= 0, "free-surface node " << it.row() << " was eliminated");
        s.mf.emplace_back(r, q, it.value());
      }
    s.info.retained = static_cast<int>(s.variables.size());
    s.info.frontal = s.solver->statistics();
    s.info.seconds = since(t0);
  }

  Eigen::MatrixXcd solve_frontal(const Eigen::MatrixXcd& k2, double nu, const Eigen::MatrixXcd& loads,
                                 SolveProfile& p) const
  {
    const FrontalStage& s = frontal_stage();
    auto t = Clock::now();
    Eigen::MatrixXcd a = s.retained.template cast<Complex>();
    for (const auto& m : s.mf) a(m.row(), m.col()) -= nu * m.value();
    const auto& pos = s.surface_position;
    for (Eigen::Index j = 0; j < k2.cols(); ++j)
      for (Eigen::Index i = 0; i < k2.rows(); ++i) a(pos[i], pos[j]) += k2(i, j);
    p.assemble = since(t);
    p.retained = static_cast<int>(a.rows());

    const Eigen::Index r = loads.cols();
    Eigen::MatrixXd split(loads.rows(), 2 * r);
    split.leftCols(r) = loads.real();
    split.rightCols(r) = loads.imag();
    // The solver's forward and back substitutions share its stored right-hand sides: one
    // solve at a time per geometry (the Green's-function integrals above run in parallel).
    const std::lock_guard lock(stage_->mutex);
    t = Clock::now();
    const Eigen::MatrixXd y = s.solver->condense_rhs(split);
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
    Eigen::MatrixXcd phi = s.solver->back_substitute(x);
    p.back = since(t);
    return phi;
  }

  Eigen::MatrixXcd solve_sparse(const Eigen::MatrixXcd& k2, double nu, const Eigen::MatrixXcd& loads,
                                SolveProfile& p) const
  {
    auto t = Clock::now();
    std::vector<Eigen::Triplet<Complex>> tr;
    tr.reserve(static_cast<std::size_t>(stiffness_.nonZeros() + k2.size()));
    const Eigen::SparseMatrix<double> k1 = stiffness_ - nu * surface_mass_;
    for (int c = 0; c < k1.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(k1, c); it; ++it) tr.emplace_back(it.row(), it.col(), it.value());
    const auto& to_mesh = surface_.mesh_node;
    for (int j = 0; j < k2.cols(); ++j)
      for (int i = 0; i < k2.rows(); ++i) tr.emplace_back(to_mesh[i], to_mesh[j], k2(i, j));
    Eigen::SparseMatrix<Complex> a(mesh_.n_nodes(), mesh_.n_nodes());
    a.setFromTriplets(tr.begin(), tr.end());
    p.assemble = since(t);
    t = Clock::now();
    Eigen::SparseLU<Eigen::SparseMatrix<Complex>> lu;
    lu.analyzePattern(a);
    lu.factorize(a);
    CFEBI_NUMERIC_CHECK(lu.info() == Eigen::Success,
                        "sparse LU of the coupled system (" << mesh_.n_nodes() << " unknowns) failed at nu = " << nu
                                                            << ": " << lu.lastErrorMessage());
    Eigen::MatrixXcd phi = lu.solve(loads);
    p.factor = since(t);
    return phi;
  }

  const mesh::Mesh<E>& mesh_;
  Eigen::SparseMatrix<double> stiffness_;
  Eigen::SparseMatrix<double> surface_mass_;
  bie::BoundarySurface<Face> surface_;
  bie::StaticOperators<Face> static_;
  SolveStrategy strategy_;
  std::shared_ptr<FrontalStage> stage_;  // shared by copies: the condensation is of the geometry
};

}  // namespace cfebi::hydro
