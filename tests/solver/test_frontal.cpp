// Frontal solver against Eigen's dense and sparse solvers on random element systems, in all
// four scalar types; pivoting, delayed pivots, singular systems, out-of-core storage, bad input.
#include <cfebi/solver.hpp>

#include "element_systems.hpp"
#include "support/tolerance.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <complex>
#include <string>
#include <thread>
#include <vector>

using cfebi::solver::FrontalOptions;
using cfebi::solver::FrontalSolver;
using cfebi::solver::Matrix;
using cfebi::solver::Symmetry;
using cfebi::test::SystemKind;

namespace {

template <class Scalar>
Matrix<Scalar> eigen_dense_solution(const Matrix<Scalar>& a, const Matrix<Scalar>& b)
{
  return a.fullPivLu().solve(b);
}

// Relative ∞-norm difference of two solutions, against κ∞(A)·u: a backward-stable solution
// differs from another by at most about κ·(backward error).
template <class Scalar>
void check_against_eigen(const Matrix<Scalar>& a, const Matrix<Scalar>& b, const Matrix<Scalar>& x)
{
  using R = cfebi::real_type_t<Scalar>;
  const Matrix<Scalar> xe = eigen_dense_solution(a, b);
  const double kappa = static_cast<double>(a.cwiseAbs().rowwise().sum().maxCoeff()) *
                       static_cast<double>(a.inverse().cwiseAbs().rowwise().sum().maxCoeff());
  const double diff = static_cast<double>((x - xe).cwiseAbs().maxCoeff()) / static_cast<double>(xe.cwiseAbs().maxCoeff());
  INFO("kappa = " << kappa << ", relative difference to Eigen FullPivLU = " << diff);
  // 100 unit round-offs times κ: the forward-error bound of two backward-stable solvers.
  CHECK(diff <= 100.0 * std::numeric_limits<R>::epsilon() * kappa);
}

template <class Scalar>
void solve_and_check(const cfebi::test::ElementSystem<Scalar>& s, FrontalOptions options)
{
  FrontalSolver<Scalar> solver(s.topology, options);
  const Matrix<Scalar> x = solver.solve(s.fill(), s.n_rhs);
  const Matrix<Scalar> a = s.dense_matrix(), b = s.dense_rhs();
  const double be = cfebi::test::backward_error(a, x, b);
  INFO("backward error " << be << ", max front " << solver.statistics().max_front << ", delayed "
                         << solver.statistics().n_delayed << ", 2x2 " << solver.statistics().n_two_by_two);
  CHECK(be <= cfebi::test::backward_tolerance<Scalar>());
  CHECK(solver.statistics().n_eliminated == s.topology.n_variables());
  check_against_eigen(a, b, x);
}

}  // namespace

TEMPLATE_TEST_CASE("frontal LDLt solves a random SPD element system as accurately as Eigen", "[solver][accuracy]",
                   float, double, std::complex<float>, std::complex<double>)
{
  const auto s = cfebi::test::random_system<TestType>(cfebi::test::grid_topology(12, 7, 1), SystemKind::spd, 3, 11);
  FrontalOptions o;
  solve_and_check(s, o);
  o.block_size = 1;  // one variable at a time, the classical frontal method
  solve_and_check(s, o);
}

TEMPLATE_TEST_CASE("frontal LDLt with 1x1/2x2 threshold pivoting solves a random symmetric indefinite system",
                   "[solver][accuracy]", float, double, std::complex<float>, std::complex<double>)
{
  const auto s = cfebi::test::random_system<TestType>(cfebi::test::grid_topology(10, 9, 2),
                                                      SystemKind::symmetric_indefinite, 2, 12);
  FrontalOptions o;
  solve_and_check(s, o);
  o.block_size = 4;
  solve_and_check(s, o);
}

TEMPLATE_TEST_CASE("frontal LU with threshold partial pivoting solves a random unsymmetric system",
                   "[solver][accuracy]", float, double, std::complex<float>, std::complex<double>)
{
  const auto s = cfebi::test::random_system<TestType>(cfebi::test::grid_topology(11, 8, 3), SystemKind::unsymmetric, 2, 13);
  FrontalOptions o;
  o.symmetry = Symmetry::unsymmetric;
  solve_and_check(s, o);
  o.block_size = 3;
  o.pivot_threshold = 1.0;  // plain partial pivoting among fully summed rows
  solve_and_check(s, o);
}

TEST_CASE("frontal LDLt agrees with Eigen SimplicialLDLT and SparseLU on an SPD system", "[solver][accuracy]")
{
  const auto s = cfebi::test::random_system<double>(cfebi::test::grid_topology(20, 6, 4), SystemKind::spd, 1, 14);
  const Matrix<double> a = s.dense_matrix(), b = s.dense_rhs();
  Eigen::SparseMatrix<double> sa = a.sparseView();
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(sa);
  REQUIRE(ldlt.info() == Eigen::Success);
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(sa);
  REQUIRE(lu.info() == Eigen::Success);
  const Eigen::VectorXd x_ldlt = ldlt.solve(b.col(0)), x_lu = lu.solve(b.col(0));
  FrontalSolver<double> solver(s.topology);
  const Matrix<double> x = solver.solve(s.fill(), 1);
  // SPD, κ small (diagonally shifted Gram matrices): 1e-12 is a few hundred round-offs.
  CHECK((x.col(0) - x_ldlt).cwiseAbs().maxCoeff() <= 1e-12 * x_ldlt.cwiseAbs().maxCoeff());
  CHECK((x.col(0) - x_lu).cwiseAbs().maxCoeff() <= 1e-12 * x_lu.cwiseAbs().maxCoeff());
}

TEMPLATE_TEST_CASE("a small but nonzero pivot is delayed, not fatal", "[solver][property]", float, double,
                   std::complex<float>, std::complex<double>)
{
  using S = TestType;
  // Variable 0 is fully summed after element 0 with pivot δ = 1e-6·(scale) against an
  // off-diagonal 1; it must wait for variable 1 (element 1). The whole matrix
  // [δ 1 0; 1 1 1; 0 1 2] is regular (det = δ − 2... ≠ 0).
  const S delta = S(static_cast<float>(1e-6));
  cfebi::solver::ElementTopology t(3);
  t.add_element({0, 1});
  t.add_element({1, 2});
  std::vector<Matrix<S>> m(2, Matrix<S>(2, 2));
  m[0] << delta, S(1), S(1), S(0);
  m[1] << S(1), S(1), S(1), S(2);
  for (Symmetry sym : {Symmetry::symmetric, Symmetry::unsymmetric}) {
    FrontalOptions o;
    o.symmetry = sym;
    o.block_size = 1;
    FrontalSolver<S> solver(t, o);
    const Matrix<S> x = solver.solve(
        [&](int e, cfebi::solver::ElementMatrices<S>& em) {
          em.matrix = m[static_cast<std::size_t>(e)];
          em.rhs = Matrix<S>::Ones(2, 1);
        },
        1);
    Matrix<S> a(3, 3);
    a << delta, S(1), S(0), S(1), S(1), S(1), S(0), S(1), S(2);
    Matrix<S> b(3, 1);
    b << S(1), S(2), S(1);
    CHECK(solver.statistics().n_delayed >= 1);
    CHECK(cfebi::test::backward_error(a, x, b) <= cfebi::test::backward_tolerance<S>());
  }
  // The same on a larger system: a grid whose first element has a tiny pivot everywhere.
  auto s = cfebi::test::random_system<S>(cfebi::test::grid_topology(8, 6, 5), SystemKind::symmetric_indefinite, 1, 15);
  for (auto& me : s.matrices) me.diagonal() *= S(static_cast<float>(1e-7));
  FrontalOptions o;
  solve_and_check(s, o);
}

TEST_CASE("a singular system raises numerical_error naming the variable and the element", "[solver][errors]")
{
  // A chain of 1D Laplacian elements without a boundary condition: the constant is a null
  // vector, and the last pivot is exactly zero.
  const int n = 40;
  cfebi::solver::ElementTopology t(n);
  for (int e = 0; e + 1 < n; ++e) t.add_element({e, e + 1});
  for (Symmetry sym : {Symmetry::symmetric, Symmetry::unsymmetric}) {
    FrontalOptions o;
    o.symmetry = sym;
    FrontalSolver<double> solver(t, o);
    try {
      solver.solve(
          [](int, cfebi::solver::ElementMatrices<double>& em) {
            em.matrix.resize(2, 2);
            em.matrix << 1, -1, -1, 1;
          },
          1);
      FAIL("no exception");
    } catch (const cfebi::numerical_error& e) {
      const std::string what = e.what();
      INFO(what);
      CHECK(what.find("singular") != std::string::npos);
      CHECK(what.find("variable ") != std::string::npos);
      CHECK(what.find("element ") != std::string::npos);
    }
  }
  // A variable whose row and column are zero: named exactly.
  cfebi::solver::ElementTopology t2(3);
  t2.add_element({0, 1});
  t2.add_element({1, 2});
  FrontalOptions o;
  o.block_size = 1;
  FrontalSolver<double> solver(t2, o);
  try {
    solver.solve(
        [](int e, cfebi::solver::ElementMatrices<double>& em) {
          em.matrix.resize(2, 2);
          if (e == 0) em.matrix << 0, 0, 0, 1;
          else em.matrix << 1, 0.5, 0.5, 1;
        },
        0);
    FAIL("no exception");
  } catch (const cfebi::numerical_error& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("variable 0 (last in element 0)") != std::string::npos);
  }
}

TEMPLATE_TEST_CASE("out-of-core factors give results identical to in-core", "[solver][property]", float, double,
                   std::complex<float>, std::complex<double>)
{
  const auto s = cfebi::test::random_system<TestType>(cfebi::test::grid_topology(9, 9, 6),
                                                      SystemKind::symmetric_indefinite, 2, 16);
  for (Symmetry sym : {Symmetry::symmetric, Symmetry::unsymmetric}) {
    FrontalOptions o;
    o.symmetry = sym;
    FrontalSolver<TestType> in_core(s.topology, o);
    const Matrix<TestType> x1 = in_core.solve(s.fill(), s.n_rhs);
    o.memory_cap = in_core.required_memory();
    FrontalSolver<TestType> out_of_core(s.topology, o);
    const Matrix<TestType> x2 = out_of_core.solve(s.fill(), s.n_rhs);
    CHECK(out_of_core.statistics().out_of_core);
    CHECK(!in_core.statistics().out_of_core);
    CHECK(out_of_core.statistics().bytes_stored == in_core.statistics().bytes_stored);
    CHECK(x1 == x2);  // same arithmetic, bit for bit
    // Reuse of the stored factors with new right-hand sides, also from the file.
    const Matrix<TestType> b = s.dense_rhs() * TestType(2);
    CHECK(out_of_core.solve_rhs(b) == in_core.solve_rhs(b));
    const double be = cfebi::test::backward_error(s.dense_matrix(), in_core.solve_rhs(b), b);
    CHECK(be <= cfebi::test::backward_tolerance<TestType>());
  }
}

TEST_CASE("after factorize the substitutions are const on caller-owned workspaces and run concurrently, in and "
          "out of core",
          "[solver][property][threads]")
{
  // Retained variables make the substitutions the caller's: condense_rhs(rhs, workspace),
  // the condensed system solved densely, back_substitute(workspace, x). Four right-hand sides
  // on four threads against the same calls one after the other: the same bits.
  const auto s = cfebi::test::random_system<double>(cfebi::test::grid_topology(9, 9, 6), SystemKind::spd, 1, 17);
  std::vector<int> retained;
  for (int v = 0; v < s.topology.n_variables(); v += 7) retained.push_back(v);
  for (bool out_of_core : {false, true}) {
    FrontalOptions o;
    FrontalSolver<double> probe(s.topology, o);
    probe.set_retained(retained);
    if (out_of_core) o.memory_cap = probe.required_memory();
    FrontalSolver<double> solver(s.topology, o);
    solver.set_retained(retained);
    const auto c = solver.factorize(s.fill(), s.n_rhs);
    CHECK(solver.statistics().out_of_core == out_of_core);
    const Eigen::PartialPivLU<Matrix<double>> lu(c.matrix);
    const FrontalSolver<double>& shared = solver;
    auto solve = [&](const Matrix<double>& rhs) {
      Matrix<double> workspace;
      const Matrix<double> y = shared.condense_rhs(rhs, workspace);
      return shared.back_substitute(workspace, Matrix<double>(lu.solve(y)));
    };
    std::vector<Matrix<double>> rhs, serial, parallel(4);
    for (int k = 0; k < 4; ++k) {
      rhs.push_back(s.dense_rhs() * (1.0 + k) + Matrix<double>::Constant(s.dense_rhs().rows(), s.dense_rhs().cols(), k));
      serial.push_back(solve(rhs.back()));
    }
    {
      std::vector<std::jthread> pool;
      for (std::size_t k = 0; k < 4; ++k) pool.emplace_back([&, k] { parallel[k] = solve(rhs[k]); });
    }
    for (std::size_t k = 0; k < 4; ++k) {
      INFO("right-hand side " << k << (out_of_core ? ", out of core" : ", in core"));
      CHECK(parallel[k] == serial[k]);
      CHECK(cfebi::test::backward_error(s.dense_matrix(), serial[k], rhs[k]) <= cfebi::test::backward_tolerance<double>());
    }
  }
}

TEST_CASE("a memory cap too small for the front is an error before any work", "[solver][errors]")
{
  const auto s = cfebi::test::random_system<double>(cfebi::test::grid_topology(9, 9, 7), SystemKind::spd, 1, 17);
  FrontalOptions o;
  o.memory_cap = 1000;
  FrontalSolver<double> solver(s.topology, o);
  int calls = 0;
  auto fill = s.fill();
  CHECK_THROWS_AS(solver.factorize([&](int e, cfebi::solver::ElementMatrices<double>& em) { ++calls; fill(e, em); }, 1),
                  cfebi::invalid_argument);
  CHECK(calls == 0);
  try {
    solver.factorize(fill, 1);
  } catch (const cfebi::invalid_argument& e) {
    CHECK(std::string(e.what()).find("memory cap 1000 bytes") != std::string::npos);
  }
}

TEST_CASE("bad input raises invalid_argument with a clear message", "[solver][errors]")
{
  using cfebi::solver::ElementTopology;
  ElementTopology t(4);
  CHECK_THROWS_AS(t.add_element({0, 4}), cfebi::invalid_argument);   // variable out of range
  CHECK_THROWS_AS(t.add_element({1, 1}), cfebi::invalid_argument);   // listed twice
  t.add_element({0, 1});
  t.add_element({1, 2});
  // variable 3 appears in no element
  try {
    FrontalSolver<double> s(t);
    FAIL("no exception");
  } catch (const cfebi::invalid_argument& e) {
    CHECK(std::string(e.what()).find("variable 3 appears in no element") != std::string::npos);
  }
  t.add_element({2, 3});
  FrontalSolver<double> s(t);
  CHECK_THROWS_AS(s.set_element_order({0, 1, 3}), cfebi::invalid_argument);  // element index out of range
  CHECK_THROWS_AS(s.set_element_order({0, 1}), cfebi::invalid_argument);     // wrong length
  CHECK_THROWS_AS(s.set_element_order({0, 1, 1}), cfebi::invalid_argument);  // repeated
  CHECK_THROWS_AS(s.set_retained(std::vector<int>{7}), cfebi::invalid_argument);
  CHECK_THROWS_AS(t.variables(5), cfebi::invalid_argument);
  // element matrix of the wrong size
  try {
    s.solve([](int e, cfebi::solver::ElementMatrices<double>& em) { em.matrix = Matrix<double>::Identity(e == 1 ? 3 : 2, 2); }, 1);
    FAIL("no exception");
  } catch (const cfebi::invalid_argument& e) {
    CHECK(std::string(e.what()).find("element 1 has 2 variables but a 3×2 matrix") != std::string::npos);
  }
  // right-hand side with the wrong number of columns
  CHECK_THROWS_AS(s.solve([](int, cfebi::solver::ElementMatrices<double>& em) {
                    em.matrix = Matrix<double>::Identity(2, 2);
                    em.rhs = Matrix<double>::Ones(2, 3);
                  }, 1),
                  cfebi::invalid_argument);
  FrontalOptions bad;
  bad.pivot_threshold = 0.7;  // > 0.5 is not a valid symmetric threshold
  CHECK_THROWS_AS(FrontalSolver<double>(t, bad), cfebi::invalid_argument);
  CHECK_THROWS_AS(s.back_substitute(Matrix<double>(0, 1)), cfebi::invalid_argument);  // not factorised
}
