#pragma once
/// \file
/// FrontalSolver<Scalar>: Irons' frontal method for element systems, with threshold pivoting,
/// delayed pivots, condensation onto retained variables and out-of-core factor storage.
///
/// The system A x = b is the sum of element contributions: element e couples the variables
/// v_e (ElementTopology) through a dense matrix A_e and right-hand sides b_e (several columns).
/// Elements are assembled one at a time, in a chosen order, into a dense "front"; a variable
/// becomes *fully summed* after the last element containing it, and is then eligible for
/// elimination. Fully summed variables are eliminated in blocks (at least `block_size` at a
/// time, default 32) so that the update of the rest of the front is one matrix-matrix product.
///
/// Pivoting (docs/theory.md, "Frontal solver"): only fully summed variables may be pivots.
/// - symmetric (LDLᵀ with the plain transpose, also for complex symmetric matrices): a 1×1
///   pivot a_jj is accepted if |a_jj| ≥ u · max_{i≠j} |a_ij| over the whole front column; else
///   a 2×2 pivot (j, r) with r the largest fully summed entry of column j, accepted by the
///   Duff–Reid test |D⁻¹| (γ_j, γ_r)ᵀ ≤ (1/u, 1/u)ᵀ. Rejected variables are *delayed*: they stay
///   in the front and are tried again at the next block. When nothing is left to assemble and
///   every front variable is fully summed, Bunch–Kaufman partial pivoting finishes.
/// - unsymmetric (LU): threshold partial pivoting, pivot (r, j) with r, j fully summed and
///   |a_rj| ≥ u · max_i |a_ij|.
/// A fully summed column whose entries are all below 16·n·ε·‖A‖ (n the front size, ε the unit
/// round-off, ‖A‖ the largest element-matrix entry) makes the system singular: cfebi::numerical_error naming the
/// variable and the element of its last appearance.
///
/// Retained variables are never eliminated: after the last element the front holds exactly
/// them (plus any pivot still delayed) and `factorize` returns their Schur complement and
/// condensed right-hand sides (Condensation). The caller may add a dense block (e.g. the
/// boundary-integral matrix), solve in another scalar type, and call back_substitute().
/// After factorize() the factors are read only: condense_rhs(rhs, workspace) and
/// back_substitute(workspace, x) are const and may run concurrently, each caller with its own
/// workspace (out of core, each pass reads the scratch file through a stream of its own).
///
/// Memory: the front (≤ max_front² scalars) plus the eliminated blocks. With
/// FrontalOptions::memory_cap > 0 the blocks go to a binary scratch file; the cap must hold
/// the front predicted by the symbolic pre-pass, checked before any element is assembled.

#include <cfebi/core/concepts.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/solver/detail/pivot_block.hpp>
#include <cfebi/solver/element_topology.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <numeric>
#include <span>
#include <string>
#include <vector>

namespace cfebi::solver {

template <class Scalar>
using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

enum class Symmetry { symmetric, unsymmetric };

struct FrontalOptions {
  Symmetry symmetry = Symmetry::symmetric;
  /// Threshold u of the pivot tests: 0 < u ≤ 0.5 (symmetric), 0 < u ≤ 1 (unsymmetric).
  /// Larger is more stable, smaller delays fewer pivots.
  double pivot_threshold = 0.1;
  /// Eliminate only when at least this many variables are newly fully summed (BLAS-3 updates).
  int block_size = 32;
  /// 0: factors in memory. > 0: bytes allowed in memory (front and one block); factors go to
  /// `scratch_file` (a unique file in the temporary directory if empty).
  std::size_t memory_cap = 0;
  std::filesystem::path scratch_file;
};

/// What a factorisation did. Front sizes are measured after each element's assembly.
struct FrontalStatistics {
  int n_variables = 0;
  int n_elements = 0;
  int max_front = 0;        ///< largest front (variables)
  double rms_front = 0;     ///< root mean square front over the element steps
  double flops = 0;         ///< floating-point operations of the elimination (real: ×1, complex: counted as complex ops)
  std::size_t bytes_stored = 0;  ///< bytes of the eliminated blocks (memory or file)
  int n_blocks = 0;         ///< elimination blocks
  int n_eliminated = 0;     ///< variables eliminated
  int n_remaining = 0;      ///< variables left in the front (retained and still-delayed)
  int n_delayed = 0;        ///< times a fully summed variable was passed over (counted per block)
  int n_two_by_two = 0;     ///< 2×2 pivots
  bool out_of_core = false;
};

/// The element matrix and right-hand sides a fill callable writes for one element.
template <class Scalar>
struct ElementMatrices {
  Matrix<Scalar> matrix;  ///< n_e × n_e, rows and columns in ElementTopology::variables(e) order
  Matrix<Scalar> rhs;     ///< n_e × n_rhs (may be left empty when the element adds no load)
};

/// Schur complement on the variables left after the elimination and condensed right-hand
/// sides: S x_c = rhs, with x_c on col_variables and the equations on row_variables.
/// row_variables == col_variables in the symmetric case (and in the unsymmetric case unless a
/// delayed off-diagonal pivot was left over).
template <class Scalar>
struct Condensation {
  std::vector<int> row_variables;
  std::vector<int> col_variables;
  Matrix<Scalar> matrix;
  Matrix<Scalar> rhs;

  int size() const { return static_cast<int>(row_variables.size()); }

  /// Index of global variable v in col_variables (and row_variables), or −1.
  int position(int v) const
  {
    const auto it = std::find(col_variables.begin(), col_variables.end(), v);
    return it == col_variables.end() ? -1 : static_cast<int>(it - col_variables.begin());
  }

  /// matrix(variables, variables) += block. Every variable must be in the condensation, and
  /// rows and columns must be the same variable set.
  template <class Derived>
  void add_block(std::span<const int> variables, const Eigen::MatrixBase<Derived>& block)
  {
    CFEBI_REQUIRE(row_variables == col_variables,
                  "the condensation's equations and unknowns differ (a delayed off-diagonal pivot); add_block needs them equal");
    CFEBI_REQUIRE(block.rows() == static_cast<Eigen::Index>(variables.size()) && block.cols() == block.rows(),
                  "block is " << block.rows() << "×" << block.cols() << " for " << variables.size() << " variables");
    std::vector<int> pos(variables.size());
    for (std::size_t a = 0; a < variables.size(); ++a) {
      pos[a] = position(variables[a]);
      CFEBI_REQUIRE(pos[a] >= 0, "variable " << variables[a] << " is not in the condensation");
    }
    for (std::size_t b = 0; b < variables.size(); ++b)
      for (std::size_t a = 0; a < variables.size(); ++a)
        matrix(pos[a], pos[b]) += block(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b));
  }

  /// The same condensation in another scalar type (e.g. double → complex<double>).
  template <class Other>
  Condensation<Other> cast() const
  {
    return {row_variables, col_variables, matrix.template cast<Other>(), rhs.template cast<Other>()};
  }
};

template <Field Scalar>
class FrontalSolver {
public:
  using Real = real_type_t<Scalar>;
  using MatrixType = Matrix<Scalar>;

  explicit FrontalSolver(ElementTopology topology, FrontalOptions options = {})
      : topology_(std::move(topology)), options_(std::move(options))
  {
    const double u = options_.pivot_threshold;
    const double u_max = options_.symmetry == Symmetry::symmetric ? 0.5 : 1.0;
    CFEBI_REQUIRE(u > 0 && u <= u_max, "pivot threshold " << u << " outside (0, " << u_max << "]");
    CFEBI_REQUIRE(options_.block_size >= 1, "block size " << options_.block_size << " must be ≥ 1");
    CFEBI_REQUIRE(topology_.n_elements() > 0, "the element system has no elements");
    topology_.require_every_variable_used();
    order_.resize(static_cast<std::size_t>(topology_.n_elements()));
    std::iota(order_.begin(), order_.end(), 0);
    retained_.assign(static_cast<std::size_t>(topology_.n_variables()), 0);
  }

  const ElementTopology& topology() const { return topology_; }
  const FrontalOptions& options() const { return options_; }
  const std::vector<int>& element_order() const { return order_; }
  const FrontalStatistics& statistics() const { return stats_; }

  /// The order in which elements are assembled: a permutation of 0 … n_elements − 1.
  void set_element_order(std::vector<int> order)
  {
    const int ne = topology_.n_elements();
    CFEBI_REQUIRE(static_cast<int>(order.size()) == ne,
                  "element order has " << order.size() << " entries for " << ne << " elements");
    std::vector<char> seen(static_cast<std::size_t>(ne), 0);
    for (int e : order) {
      CFEBI_REQUIRE(e >= 0 && e < ne, "element index " << e << " out of range [0, " << ne << ")");
      CFEBI_REQUIRE(!seen[static_cast<std::size_t>(e)], "element " << e << " appears twice in the order");
      seen[static_cast<std::size_t>(e)] = 1;
    }
    order_ = std::move(order);
  }

  /// Variables never eliminated: they form the Condensation returned by factorize().
  void set_retained(std::span<const int> variables)
  {
    retained_.assign(static_cast<std::size_t>(topology_.n_variables()), 0);
    for (int v : variables) {
      CFEBI_REQUIRE(v >= 0 && v < topology_.n_variables(),
                    "retained variable " << v << " out of range [0, " << topology_.n_variables() << ")");
      retained_[static_cast<std::size_t>(v)] = 1;
    }
  }

  /// Front size predicted by the symbolic pre-pass (no delayed pivots), and the bytes the
  /// in-memory part needs: the front and the largest block.
  int predicted_max_front() const { return symbolic().first; }
  std::size_t required_memory() const
  {
    const auto [front, block] = symbolic();
    return static_cast<std::size_t>(front) * static_cast<std::size_t>(front) * sizeof(Scalar) +
           static_cast<std::size_t>(front) * static_cast<std::size_t>(block) * 2 * sizeof(Scalar);
  }

  /// Assembles and eliminates every element. `fill(e, ElementMatrices<Scalar>&)` writes element
  /// e's matrix and right-hand sides (n_rhs columns). Returns the condensation on the retained
  /// (and any still-delayed) variables; it is empty when nothing was retained.
  template <class Fill>
  Condensation<Scalar> factorize(Fill&& fill, int n_rhs)
  {
    CFEBI_REQUIRE(n_rhs >= 0, "number of right-hand sides " << n_rhs << " is negative");
    const int nv = topology_.n_variables();
    const bool symmetric = options_.symmetry == Symmetry::symmetric;
    const auto [predicted_front, predicted_block] = symbolic();
    if (options_.memory_cap > 0) {
      const std::size_t need = required_memory();
      CFEBI_REQUIRE(options_.memory_cap >= need,
                    "memory cap " << options_.memory_cap << " bytes is smaller than the "
                                  << need << " bytes the front of " << predicted_front
                                  << " variables and its largest block of " << predicted_block
                                  << " pivots need");
    }
    store_.open(options_.memory_cap > 0 ? scratch_path() : std::filesystem::path{});

    stats_ = {};
    stats_.n_variables = nv;
    stats_.n_elements = topology_.n_elements();
    stats_.out_of_core = store_.out_of_core();
    const std::vector<int> last = last_appearance();
    y_ = MatrixType::Zero(nv, n_rhs);
    n_rhs_ = n_rhs;
    row_pos_.assign(static_cast<std::size_t>(nv), -1);
    col_pos_.assign(static_cast<std::size_t>(nv), -1);
    row_var_.clear();
    col_var_.clear();
    fully_summed_.assign(static_cast<std::size_t>(nv), 0);
    last_element_.assign(static_cast<std::size_t>(nv), -1);
    n_ = 0;
    reserve_front(predicted_front, predicted_front + 8);
    anorm_ = 0;
    int pending = 0;  // fully summed variables not yet tried
    double sum_square_front = 0;
    ElementMatrices<Scalar> em;

    for (int step = 0; step < topology_.n_elements(); ++step) {
      const int e = order_[static_cast<std::size_t>(step)];
      const auto vars = topology_.variables(e);
      const int ne = static_cast<int>(vars.size());
      em.matrix.resize(0, 0);
      em.rhs.resize(0, 0);
      fill(e, em);
      CFEBI_REQUIRE(em.matrix.rows() == ne && em.matrix.cols() == ne,
                    "element " << e << " has " << ne << " variables but a " << em.matrix.rows() << "×"
                               << em.matrix.cols() << " matrix");
      CFEBI_REQUIRE((em.rhs.size() == 0) || (em.rhs.rows() == ne && em.rhs.cols() == n_rhs),
                    "element " << e << " right-hand side is " << em.rhs.rows() << "×" << em.rhs.cols()
                               << ", expected " << ne << "×" << n_rhs);
      assemble(vars, em, e);
      for (int v : vars) {
        last_element_[static_cast<std::size_t>(v)] = e;
        if (last[static_cast<std::size_t>(v)] == step && !retained_[static_cast<std::size_t>(v)]) {
          fully_summed_[static_cast<std::size_t>(v)] = 1;
          ++pending;
        }
      }
      stats_.max_front = std::max(stats_.max_front, n_);
      sum_square_front += static_cast<double>(n_) * n_;
      const bool final_step = step + 1 == topology_.n_elements();
      if (pending >= options_.block_size || (final_step && pending > 0)) {
        eliminate(symmetric, final_step);
        pending = 0;
      }
    }
    stats_.rms_front = std::sqrt(sum_square_front / topology_.n_elements());
    store_.flush();
    stats_.bytes_stored = store_.bytes();
    stats_.n_blocks = store_.size();
    stats_.n_remaining = n_;

    Condensation<Scalar> out;
    out.row_variables.assign(row_var_.begin(), row_var_.begin() + n_);
    out.col_variables.assign(col_var_.begin(), col_var_.begin() + n_);
    out.matrix = front_.topLeftCorner(n_, n_);
    if (symmetric)  // the front keeps the lower triangle; the upper one is its plain transpose
      for (int j = 0; j < n_; ++j)
        for (int i = 0; i < j; ++i) out.matrix(i, j) = out.matrix(j, i);
    out.rhs = detail::gather(y_, out.row_variables);
    remaining_rows_ = out.row_variables;
    remaining_cols_ = out.col_variables;
    factorized_ = true;
    // The front is no longer needed.
    front_.resize(0, 0);
    return out;
  }

  /// factorize() and back substitution for a system without retained variables.
  template <class Fill>
  MatrixType solve(Fill&& fill, int n_rhs)
  {
    const Condensation<Scalar> rest = factorize(std::forward<Fill>(fill), n_rhs);
    CFEBI_REQUIRE(rest.size() == 0, rest.size() << " variables are retained: use factorize() and back_substitute()");
    return back_substitute(MatrixType(0, n_rhs));
  }

  /// The full solution (n_variables × n_rhs) from the solution on the condensation's
  /// col_variables (in that order), using the right-hand sides eliminated last.
  MatrixType back_substitute(const MatrixType& remaining_solution) { return back_substitute(y_, remaining_solution); }

  /// Back substitution with a complex remaining solution after a real factorisation (the
  /// real → complex hand-over). The real right-hand sides eliminated last are either n_rhs
  /// real columns (imaginary part zero) or 2·n_rhs columns [Re | Im] (see split_complex()).
  Matrix<std::complex<Real>> back_substitute(const Matrix<std::complex<Real>>& remaining_solution)
    requires cfebi::Real<Scalar>
  {
    return back_substitute(y_, remaining_solution);
  }

  /// New right-hand sides (assembled, n_variables × r) through the stored factors: forward
  /// elimination; returns the condensed right-hand sides on the condensation's row_variables.
  /// Use it to reuse a factorisation (e.g. a condensation of frequency-independent elements).
  MatrixType condense_rhs(const MatrixType& rhs) { return condense_rhs(rhs, y_); }

  // -- The same substitutions as const operations on a caller-owned workspace: the eliminated
  // right-hand sides live in `workspace` (n_variables × r, written by condense_rhs, read by
  // back_substitute), so that threads may share one factorisation, each with its workspace.

  /// Forward elimination of `rhs` (n_variables × r) into `workspace`; returns the condensed
  /// right-hand sides on the condensation's row_variables.
  MatrixType condense_rhs(const MatrixType& rhs, MatrixType& workspace) const
  {
    require_factorized();
    CFEBI_REQUIRE(rhs.rows() == topology_.n_variables(),
                  "right-hand side has " << rhs.rows() << " rows for " << topology_.n_variables() << " variables");
    workspace = rhs;
    detail::PivotBlock<Scalar> buffer;
    std::ifstream in = store_.reader();
    for (int i = 0; i < store_.size(); ++i) detail::forward(store_.get(i, buffer, in), workspace);
    return detail::gather(workspace, remaining_rows_);
  }

  /// The full solution from the solution on the col_variables and the `workspace` of
  /// condense_rhs (or of factorize: the right-hand sides eliminated with the factors).
  MatrixType back_substitute(const MatrixType& workspace, const MatrixType& remaining_solution) const
  {
    require_factorized();
    CFEBI_REQUIRE(remaining_solution.rows() == static_cast<Eigen::Index>(remaining_cols_.size()) &&
                      remaining_solution.cols() == workspace.cols(),
                  "remaining solution is " << remaining_solution.rows() << "×" << remaining_solution.cols()
                                           << ", expected " << remaining_cols_.size() << "×" << workspace.cols());
    return back_substitute_with(workspace, remaining_solution);
  }

  /// The real → complex hand-over of back_substitute(remaining) with a caller's workspace of
  /// n_rhs or 2·n_rhs [Re | Im] real columns.
  Matrix<std::complex<Real>> back_substitute(const MatrixType& workspace,
                                             const Matrix<std::complex<Real>>& remaining_solution) const
    requires cfebi::Real<Scalar>
  {
    require_factorized();
    const Eigen::Index r = remaining_solution.cols();
    CFEBI_REQUIRE(remaining_solution.rows() == static_cast<Eigen::Index>(remaining_cols_.size()) &&
                      (workspace.cols() == r || workspace.cols() == 2 * r),
                  "complex remaining solution is " << remaining_solution.rows() << "×" << r << ", expected "
                                                   << remaining_cols_.size() << "×" << workspace.cols() << " or ×"
                                                   << workspace.cols() / 2);
    MatrixType y(workspace.rows(), 2 * r);
    if (workspace.cols() == 2 * r) {
      y = workspace;
    } else {
      y.leftCols(r) = workspace;
      y.rightCols(r).setZero();
    }
    MatrixType xr(remaining_solution.rows(), 2 * r);
    xr.leftCols(r) = remaining_solution.real();
    xr.rightCols(r) = remaining_solution.imag();
    const MatrixType x = back_substitute_with(y, xr);
    Matrix<std::complex<Real>> out(x.rows(), r);
    out.real() = x.leftCols(r);
    out.imag() = x.rightCols(r);
    return out;
  }

  /// Solves with new assembled right-hand sides (no retained variables).
  MatrixType solve_rhs(const MatrixType& rhs)
  {
    condense_rhs(rhs);
    CFEBI_REQUIRE(remaining_cols_.empty(), remaining_cols_.size() << " variables are retained");
    return back_substitute_with(y_, MatrixType(0, rhs.cols()));
  }

private:
  // ---------------------------------------------------------------------------------------
  // Symbolic pass: front sizes and block sizes without delays.
  std::vector<int> last_appearance() const
  {
    std::vector<int> last(static_cast<std::size_t>(topology_.n_variables()), -1);
    for (int step = 0; step < topology_.n_elements(); ++step)
      for (int v : topology_.variables(order_[static_cast<std::size_t>(step)])) last[static_cast<std::size_t>(v)] = step;
    return last;
  }

  std::pair<int, int> symbolic() const
  {
    const std::vector<int> last = last_appearance();
    std::vector<char> in(static_cast<std::size_t>(topology_.n_variables()), 0);
    int front = 0, max_front = 0, pending = 0, max_block = 0;
    for (int step = 0; step < topology_.n_elements(); ++step) {
      for (int v : topology_.variables(order_[static_cast<std::size_t>(step)])) {
        if (!in[static_cast<std::size_t>(v)]) {
          in[static_cast<std::size_t>(v)] = 1;
          ++front;
        }
        if (last[static_cast<std::size_t>(v)] == step && !retained_[static_cast<std::size_t>(v)]) ++pending;
      }
      max_front = std::max(max_front, front);
      if (pending >= options_.block_size || (step + 1 == topology_.n_elements() && pending > 0)) {
        max_block = std::max(max_block, pending);
        front -= pending;
        pending = 0;
      }
    }
    return {max_front, max_block};
  }

  std::filesystem::path scratch_path() const
  {
    if (!options_.scratch_file.empty()) return options_.scratch_file;
    static std::atomic<unsigned> counter{0};
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    return std::filesystem::temp_directory_path() /
           ("cfebi_frontal_" + std::to_string(stamp) + "_" + std::to_string(counter++) + ".bin");
  }

  void require_factorized() const { CFEBI_REQUIRE(factorized_, "factorize() has not been called"); }

  // ---------------------------------------------------------------------------------------
  // The front.
  /// Room for at least `needed` front variables (`wanted` if the memory cap allows).
  void reserve_front(int needed, int wanted)
  {
    if (needed <= front_.rows()) return;
    int capacity = std::max(needed, wanted);
    if (options_.memory_cap > 0) {
      const auto fit = static_cast<int>(std::sqrt(static_cast<double>(options_.memory_cap) / sizeof(Scalar)));
      capacity = std::max(needed, std::min(capacity, fit));
      const std::size_t need = static_cast<std::size_t>(needed) * static_cast<std::size_t>(needed) * sizeof(Scalar);
      CFEBI_NUMERIC_CHECK(need <= options_.memory_cap,
                          "delayed pivots grew the front to " << needed << " variables (" << need
                                                              << " bytes), beyond the memory cap of "
                                                              << options_.memory_cap << " bytes");
    }
    MatrixType grown(capacity, capacity);
    if (n_ > 0) grown.topLeftCorner(n_, n_) = front_.topLeftCorner(n_, n_);
    front_.swap(grown);
    row_var_.resize(static_cast<std::size_t>(capacity), -1);
    col_var_.resize(static_cast<std::size_t>(capacity), -1);
  }

  void assemble(std::span<const int> vars, const ElementMatrices<Scalar>& em, int element)
  {
    const int ne = static_cast<int>(vars.size());
    const int n_old = n_;
    int n_new = 0;
    for (int v : vars)
      if (row_pos_[static_cast<std::size_t>(v)] < 0) ++n_new;
    if (n_old + n_new > front_.rows())
      reserve_front(n_old + n_new, static_cast<int>(front_.rows() + front_.rows() / 2 + 8));
    for (int v : vars) {
      if (row_pos_[static_cast<std::size_t>(v)] >= 0) continue;
      row_pos_[static_cast<std::size_t>(v)] = col_pos_[static_cast<std::size_t>(v)] = n_;
      row_var_[static_cast<std::size_t>(n_)] = col_var_[static_cast<std::size_t>(n_)] = v;
      ++n_;
    }
    if (n_new > 0) {
      front_.block(0, n_old, n_, n_new).setZero();
      front_.block(n_old, 0, n_new, n_).setZero();
    }
    const bool lower_only = options_.symmetry == Symmetry::symmetric;
    for (int b = 0; b < ne; ++b) {
      const int c = col_pos_[static_cast<std::size_t>(vars[static_cast<std::size_t>(b)])];
      for (int a = 0; a < ne; ++a) {
        const Scalar value = em.matrix(a, b);
        anorm_ = std::max(anorm_, static_cast<Real>(std::abs(value)));
        const int r = row_pos_[static_cast<std::size_t>(vars[static_cast<std::size_t>(a)])];
        if (!lower_only || r >= c) front_(r, c) += value;
      }
    }
    CFEBI_NUMERIC_CHECK(std::isfinite(static_cast<double>(anorm_)),
                        "element " << element << " matrix has a non-finite entry");
    if (em.rhs.size() > 0)
      for (int a = 0; a < ne; ++a) y_.row(vars[static_cast<std::size_t>(a)]) += em.rhs.row(a);
  }

  /// Zero-column tolerance: 16 · n_front · ε · ‖A‖, the round-off an elimination through a
  /// front of that size leaves in an exactly zero column (a whole column below it is zero).
  Real tiny() const
  {
    return 16 * std::numeric_limits<Real>::epsilon() * anorm_ * static_cast<Real>(std::max(n_, 1));
  }

  void swap_rows(int a, int b, int col_begin)
  {
    if (a == b) return;
    front_.row(a).segment(col_begin, n_ - col_begin).swap(front_.row(b).segment(col_begin, n_ - col_begin));
    std::swap(row_var_[static_cast<std::size_t>(a)], row_var_[static_cast<std::size_t>(b)]);
    row_pos_[static_cast<std::size_t>(row_var_[static_cast<std::size_t>(a)])] = a;
    row_pos_[static_cast<std::size_t>(row_var_[static_cast<std::size_t>(b)])] = b;
  }
  void swap_cols(int a, int b)
  {
    if (a == b) return;
    front_.col(a).head(n_).swap(front_.col(b).head(n_));
    std::swap(col_var_[static_cast<std::size_t>(a)], col_var_[static_cast<std::size_t>(b)]);
    col_pos_[static_cast<std::size_t>(col_var_[static_cast<std::size_t>(a)])] = a;
    col_pos_[static_cast<std::size_t>(col_var_[static_cast<std::size_t>(b)])] = b;
  }
  void sync_symmetric_labels(int a)
  {
    col_var_[static_cast<std::size_t>(a)] = row_var_[static_cast<std::size_t>(a)];
    col_pos_[static_cast<std::size_t>(row_var_[static_cast<std::size_t>(a)])] = a;
  }

  /// Symmetric interchange of positions i and j when only the lower triangle is kept.
  void swap_lower(int i, int j)
  {
    if (i == j) return;
    if (i > j) std::swap(i, j);
    front_.row(i).head(i).swap(front_.row(j).head(i));
    std::swap(front_(i, i), front_(j, j));
    for (int t = i + 1; t < j; ++t) std::swap(front_(t, i), front_(j, t));
    front_.col(i).segment(j + 1, n_ - j - 1).swap(front_.col(j).segment(j + 1, n_ - j - 1));
    std::swap(row_var_[static_cast<std::size_t>(i)], row_var_[static_cast<std::size_t>(j)]);
    row_pos_[static_cast<std::size_t>(row_var_[static_cast<std::size_t>(i)])] = i;
    row_pos_[static_cast<std::size_t>(row_var_[static_cast<std::size_t>(j)])] = j;
    sync_symmetric_labels(i);
    sync_symmetric_labels(j);
  }

  [[noreturn]] void singular(int variable, Real column_max) const
  {
    CFEBI_THROW(::cfebi::numerical_error,
                "the system is singular: fully summed variable " << variable << " (last in element "
                    << last_element_[static_cast<std::size_t>(variable)] << ") has no usable pivot, its front column's largest entry is "
                    << column_max << " ≤ 16·n_front·ε·‖A‖ = " << tiny());
  }

  /// Moves fully summed rows and columns to the trailing positions; returns their first one.
  int gather_fully_summed()
  {
    auto fs_row = [&](int p) { return fully_summed_[static_cast<std::size_t>(row_var_[static_cast<std::size_t>(p)])] != 0; };
    auto fs_col = [&](int p) { return fully_summed_[static_cast<std::size_t>(col_var_[static_cast<std::size_t>(p)])] != 0; };
    int i = 0, j = n_ - 1;
    while (true) {
      while (i < j && !fs_row(i)) ++i;
      while (i < j && fs_row(j)) --j;
      if (i >= j) break;
      if (options_.symmetry == Symmetry::symmetric) {
        swap_lower(i, j);
      } else {
        swap_rows(i, j, 0);
      }
    }
    if (options_.symmetry == Symmetry::unsymmetric) {
      i = 0, j = n_ - 1;
      while (true) {
        while (i < j && !fs_col(i)) ++i;
        while (i < j && fs_col(j)) --j;
        if (i >= j) break;
        swap_cols(i, j);
      }
    }
    int m = n_;
    while (m > 0 && fs_row(m - 1)) --m;
    CFEBI_ASSERT(options_.symmetry == Symmetry::symmetric || [&] {
      int mc = n_;
      while (mc > 0 && fs_col(mc - 1)) --mc;
      return mc == m;
    }());
    return m;
  }

  void eliminate(bool symmetric, bool final_step)
  {
    const int m = gather_fully_summed();
    if (m == n_) return;
    // At the end, with no retained variable left in the front, every row is fully summed.
    const bool all_fully_summed = final_step && m == 0;
    const int k = symmetric ? panel_symmetric(m, all_fully_summed) : panel_unsymmetric(m);
    stats_.n_delayed += (n_ - m) - k;
    if (k == 0) return;
    finish_block(symmetric, m, k);
  }

  // |F(i, j)| for i in [0, m) ∪ [q, n) except rows x1, x2; also returns the argmax.
  Real column_max(int j, int m, int q, int x1, int x2) const
  {
    Real g = 0;
    for (int i = 0; i < m; ++i) g = std::max(g, static_cast<Real>(std::abs(front_(i, j))));
    for (int i = q; i < n_; ++i)
      if (i != x1 && i != x2) g = std::max(g, static_cast<Real>(std::abs(front_(i, j))));
    return g;
  }
  int fully_summed_argmax(int j, int q, int exclude) const
  {
    int r = -1;
    Real best = -1;
    for (int i = q; i < n_; ++i) {
      if (i == exclude) continue;
      const Real a = std::abs(front_(i, j));
      if (a > best) best = a, r = i;
    }
    return r;
  }

  /// Symmetric pivoting on the fully summed positions [m, n): pivots end at [m, m + k).
  /// Only columns [m, n) are kept up to date (rows [m, n) × columns [0, m) are rebuilt later).
  int panel_symmetric(int m, bool all_fully_summed)
  {
    const Real u = static_cast<Real>(options_.pivot_threshold);
    const Real eps_a = tiny();
    panel_kind_.clear();
    // The front keeps the lower triangle; the panel works on full columns [m, n): fill their
    // upper parts (rows [0, m) and the upper triangle of the fully summed block).
    const int f = n_ - m;
    if (m > 0) front_.block(0, m, m, f) = front_.block(m, 0, f, m).transpose();
    for (int j = m; j < n_; ++j)
      for (int i = m; i < j; ++i) front_(i, j) = front_(j, i);
    int q = m;
    while (q < n_) {
      int first = -1, second = -1;  // chosen pivot position(s)
      for (int j = q; j < n_ && first < 0; ++j) {
        const Real gamma = column_max(j, m, q, j, -1);
        const Real ajj = std::abs(front_(j, j));
        if (std::max(gamma, ajj) <= eps_a) singular(row_var_[static_cast<std::size_t>(j)], std::max(gamma, ajj));
        if (ajj >= u * gamma && ajj > eps_a) {
          first = j;
          break;
        }
        const int r = fully_summed_argmax(j, q, j);
        if (r < 0 || std::abs(front_(r, j)) <= eps_a) continue;
        const Real gj = column_max(j, m, q, j, r), gr = column_max(r, m, q, j, r);
        const Scalar a = front_(j, j), b = front_(r, j), c = front_(r, r);
        const Real det = std::abs(a * c - b * b);
        const Real ab = std::abs(b), aa = std::abs(a), ac = std::abs(c);
        if (det > eps_a * ab && ac * gj + ab * gr <= det / u && ab * gj + aa * gr <= det / u) {
          first = j;
          second = r;
        }
      }
      if (first < 0 && all_fully_summed) bunch_kaufman(q, first, second);
      if (first < 0) break;
      // Bring the pivot(s) to q (and q + 1).
      symmetric_swap(q, first, m);
      if (second >= 0) {
        if (second == q) second = first;  // the swap moved it
        symmetric_swap(q + 1, second, m);
      }
      if (second < 0) {
        eliminate_1x1(q, m);
        panel_kind_.push_back(0);
        q += 1;
      } else {
        eliminate_2x2(q, m);
        panel_kind_.push_back(1);
        panel_kind_.push_back(0);
        ++stats_.n_two_by_two;
        q += 2;
      }
    }
    return q - m;
  }

  /// Bunch–Kaufman choice on column q when all rows are fully summed (always finds a pivot
  /// unless the column is zero).
  void bunch_kaufman(int q, int& first, int& second) const
  {
    const Real alpha = static_cast<Real>((1.0 + std::sqrt(17.0)) / 8.0);
    const int r = fully_summed_argmax(q, q, q);
    const Real aqq = std::abs(front_(q, q));
    const Real lambda = r < 0 ? Real(0) : static_cast<Real>(std::abs(front_(r, q)));
    if (std::max(lambda, aqq) <= tiny()) singular(row_var_[static_cast<std::size_t>(q)], std::max(lambda, aqq));
    if (aqq >= alpha * lambda) {
      first = q;
      return;
    }
    const Real sigma = column_max(r, 0, q, r, -1);
    if (aqq * sigma >= alpha * lambda * lambda) {
      first = q;
    } else if (std::abs(front_(r, r)) >= alpha * sigma) {
      first = r;
    } else {
      first = q;
      second = r;
    }
  }

  void symmetric_swap(int a, int b, int m)
  {
    if (a == b) return;
    swap_cols(a, b);
    front_.row(a).segment(m, n_ - m).swap(front_.row(b).segment(m, n_ - m));
    std::swap(row_var_[static_cast<std::size_t>(a)], row_var_[static_cast<std::size_t>(b)]);
    row_pos_[static_cast<std::size_t>(row_var_[static_cast<std::size_t>(a)])] = a;
    row_pos_[static_cast<std::size_t>(row_var_[static_cast<std::size_t>(b)])] = b;
  }

  void eliminate_1x1(int q, int m)
  {
    const int nb = n_ - q - 1;
    const Scalar d = front_(q, q);
    auto top = front_.col(q).head(m);
    auto bottom = front_.col(q).segment(q + 1, nb);
    auto row = front_.row(q).segment(q + 1, nb);
    top /= d;
    bottom /= d;
    front_.block(0, q + 1, m, nb).noalias() -= top * row;
    front_.block(q + 1, q + 1, nb, nb).noalias() -= bottom * row;
    stats_.flops += 2.0 * (m + nb) * nb;
  }

  void eliminate_2x2(int q, int m)
  {
    const int nb = n_ - q - 2;
    const Scalar a = front_(q, q), b = front_(q + 1, q), c = front_(q + 1, q + 1);
    const Scalar det = a * c - b * b;
    Eigen::Matrix<Scalar, 2, 2> dinv;
    dinv << c / det, -b / det, -b / det, a / det;
    const Eigen::Matrix<Scalar, Eigen::Dynamic, 2> top = front_.block(0, q, m, 2) * dinv;
    const Eigen::Matrix<Scalar, Eigen::Dynamic, 2> bottom = front_.block(q + 2, q, nb, 2) * dinv;
    const Eigen::Matrix<Scalar, 2, Eigen::Dynamic> rows = front_.block(q, q + 2, 2, nb);
    front_.block(0, q + 2, m, nb).noalias() -= top * rows;
    front_.block(q + 2, q + 2, nb, nb).noalias() -= bottom * rows;
    front_.block(0, q, m, 2) = top;
    front_.block(q + 2, q, nb, 2) = bottom;
    stats_.flops += 4.0 * (m + nb) * nb;
  }

  /// Unsymmetric threshold partial pivoting on [m, n); rows and columns both kept up to date.
  int panel_unsymmetric(int m)
  {
    const Real u = static_cast<Real>(options_.pivot_threshold);
    const Real eps_a = tiny();
    int q = m;
    while (q < n_) {
      int pr = -1, pc = -1;
      for (int j = q; j < n_; ++j) {
        const Real gamma = column_max(j, m, q, -1, -1);
        if (gamma <= eps_a) singular(col_var_[static_cast<std::size_t>(j)], gamma);
        const int r = fully_summed_argmax(j, q, -1);
        if (std::abs(front_(r, j)) >= u * gamma && std::abs(front_(r, j)) > eps_a) {
          pr = r, pc = j;
          break;
        }
      }
      if (pr < 0) break;
      swap_cols(q, pc);
      swap_rows(q, pr, 0);
      const int nb = n_ - q - 1;
      const Scalar p = front_(q, q);
      front_.col(q).head(m) /= p;
      front_.col(q).segment(q + 1, nb) /= p;
      auto lt = front_.col(q).head(m);
      auto lb = front_.col(q).segment(q + 1, nb);
      front_.block(0, q + 1, m, nb).noalias() -= lt * front_.row(q).segment(q + 1, nb);
      front_.block(q + 1, q + 1, nb, nb).noalias() -= lb * front_.row(q).segment(q + 1, nb);
      front_.block(q + 1, 0, nb, m).noalias() -= lb * front_.row(q).head(m);
      stats_.flops += 2.0 * ((m + nb) * nb + nb * m);
      ++q;
    }
    return q - m;
  }

  /// Stores the block of k pivots at [m, m + k), updates the non-fully-summed part [0, m)²
  /// with one matrix product, and closes the gap.
  void finish_block(bool symmetric, int m, int k)
  {
    const int d = n_ - m - k;  // still delayed
    detail::PivotBlock<Scalar> block;
    block.symmetric = symmetric;
    block.pivot_rows.assign(row_var_.begin() + m, row_var_.begin() + m + k);
    block.rest_rows.assign(row_var_.begin(), row_var_.begin() + m);
    block.rest_rows.insert(block.rest_rows.end(), row_var_.begin() + m + k, row_var_.begin() + n_);
    block.pivot = front_.block(m, m, k, k);
    block.lower.resize(m + d, k);
    block.lower.topRows(m) = front_.block(0, m, m, k);
    block.lower.bottomRows(d) = front_.block(m + k, m, d, k);
    if (symmetric) {
      block.d_diag.resize(static_cast<std::size_t>(k));
      block.d_sub.assign(static_cast<std::size_t>(k), Scalar(0));
      for (int i = 0; i < k; ++i) block.d_diag[static_cast<std::size_t>(i)] = front_(m + i, m + i);
      mark_two_by_two(block, m, k);
      for (int i = 0; i < k; ++i) block.pivot(i, i) = Scalar(1);
      block.pivot.template triangularView<Eigen::StrictlyUpper>().setZero();
      // Non-fully-summed update: A −= L D Lᵀ (lower triangle only: one GEMMT).
      if (m > 0) {
        MatrixType w(m, k);
        const auto l = front_.block(0, m, m, k);
        for (int i = 0; i < k;) {
          if (block.d_sub[static_cast<std::size_t>(i)] != Scalar(0)) {
            Eigen::Matrix<Scalar, 2, 2> d2;
            d2 << block.d_diag[static_cast<std::size_t>(i)], block.d_sub[static_cast<std::size_t>(i)],
                block.d_sub[static_cast<std::size_t>(i)], block.d_diag[static_cast<std::size_t>(i) + 1];
            w.middleCols(i, 2).noalias() = l.middleCols(i, 2) * d2;
            i += 2;
          } else {
            w.col(i) = l.col(i) * block.d_diag[static_cast<std::size_t>(i)];
            i += 1;
          }
        }
        front_.topLeftCorner(m, m).template triangularView<Eigen::Lower>() -= w * l.transpose();
        stats_.flops += static_cast<double>(m) * (m + 1) * k;
      }
    } else {
      block.pivot_cols.assign(col_var_.begin() + m, col_var_.begin() + m + k);
      block.rest_cols.assign(col_var_.begin(), col_var_.begin() + m);
      block.rest_cols.insert(block.rest_cols.end(), col_var_.begin() + m + k, col_var_.begin() + n_);
      block.upper.resize(k, m + d);
      block.upper.leftCols(m) = front_.block(m, 0, k, m);
      block.upper.rightCols(d) = front_.block(m, m + k, k, d);
      if (m > 0) {
        front_.topLeftCorner(m, m).noalias() -= front_.block(0, m, m, k) * front_.block(m, 0, k, m);
        stats_.flops += 2.0 * m * m * k;
      }
    }
    for (int i = m; i < m + k; ++i) {
      row_pos_[static_cast<std::size_t>(row_var_[static_cast<std::size_t>(i)])] = -1;
      col_pos_[static_cast<std::size_t>(col_var_[static_cast<std::size_t>(i)])] = -1;
    }
    // Close the gap: delayed rows and columns [m + k, n) move to [m, m + d).
    for (int t = 0; t < d; ++t) front_.col(m + t).head(n_) = front_.col(m + k + t).head(n_);
    for (int t = 0; t < d; ++t) {
      if (symmetric)
        front_.row(m + t).segment(m, d) = front_.row(m + k + t).segment(m, d);
      else
        front_.row(m + t).head(m + d) = front_.row(m + k + t).head(m + d);
      row_var_[static_cast<std::size_t>(m + t)] = row_var_[static_cast<std::size_t>(m + k + t)];
      col_var_[static_cast<std::size_t>(m + t)] = col_var_[static_cast<std::size_t>(m + k + t)];
      row_pos_[static_cast<std::size_t>(row_var_[static_cast<std::size_t>(m + t)])] = m + t;
      col_pos_[static_cast<std::size_t>(col_var_[static_cast<std::size_t>(m + t)])] = m + t;
    }
    if (symmetric && d > 0 && m > 0) front_.block(m, 0, d, m) = front_.block(0, m, m, d).transpose();
    n_ = m + d;
    stats_.n_eliminated += k;
    detail::forward(block, y_);
    store_.push(std::move(block));
  }

  void mark_two_by_two(detail::PivotBlock<Scalar>& block, int m, int k) const
  {
    // A 2×2 pivot at (i, i+1) leaves its D off-diagonal in front(m+i+1, m+i), where a 1×1
    // pivot leaves a multiplier of L11: the pivot kinds recorded by the panel tell them apart.
    CFEBI_ASSERT(static_cast<int>(panel_kind_.size()) == k);
    for (int i = 0; i < k;) {
      if (panel_kind_[static_cast<std::size_t>(i)]) {
        block.d_sub[static_cast<std::size_t>(i)] = front_(m + i + 1, m + i);
        block.pivot(i + 1, i) = Scalar(0);
        i += 2;
      } else {
        i += 1;
      }
    }
  }

  MatrixType back_substitute_with(const MatrixType& y, const MatrixType& remaining_solution) const
  {
    MatrixType x = MatrixType::Zero(topology_.n_variables(), y.cols());
    detail::scatter(x, remaining_cols_, remaining_solution);
    detail::PivotBlock<Scalar> buffer;
    std::ifstream in = store_.reader();
    for (int i = store_.size() - 1; i >= 0; --i) detail::backward(store_.get(i, buffer, in), y, x);
    return x;
  }

  ElementTopology topology_;
  FrontalOptions options_;
  std::vector<int> order_;
  std::vector<char> retained_;
  FrontalStatistics stats_;

  MatrixType front_;
  int n_ = 0;
  std::vector<int> row_var_, col_var_, row_pos_, col_pos_;
  std::vector<char> fully_summed_;
  std::vector<int> last_element_;
  std::vector<char> panel_kind_;  // per pivot of the current block: 1 = first of a 2×2
  Real anorm_ = 0;

  MatrixType y_;
  int n_rhs_ = 0;
  std::vector<int> remaining_rows_, remaining_cols_;
  bool factorized_ = false;
  detail::BlockStore<Scalar> store_;
};

/// Solves a condensed (dense) system S x_c = rhs, e.g. after adding the boundary-integral
/// block, with the same pivoting as the front: returns x_c on c.col_variables' order.
template <Field Scalar>
Matrix<Scalar> solve_condensation(const Condensation<Scalar>& c, FrontalOptions options = {})
{
  const int n = c.size();
  CFEBI_REQUIRE(c.matrix.rows() == n && c.matrix.cols() == n && c.rhs.rows() == n,
                "condensation of " << n << " variables has a " << c.matrix.rows() << "×" << c.matrix.cols()
                                   << " matrix and " << c.rhs.rows() << " right-hand-side rows");
  if (n == 0) return Matrix<Scalar>(0, c.rhs.cols());
  ElementTopology one(n);
  std::vector<int> all(static_cast<std::size_t>(n));
  std::iota(all.begin(), all.end(), 0);
  one.add_element(all);
  options.memory_cap = 0;
  FrontalSolver<Scalar> solver(std::move(one), options);
  return solver.solve(
      [&](int, ElementMatrices<Scalar>& em) {
        em.matrix = c.matrix;
        em.rhs = c.rhs;
      },
      static_cast<int>(c.rhs.cols()));
}

}  // namespace cfebi::solver
