#pragma once
/// \file
/// Random element systems for the frontal solver tests: a structured grid of 9-variable
/// (biquadratic-like) elements on a (2 nx + 1) × (2 ny + 1) lattice, with element matrices of
/// a chosen kind, and the dense global matrix for reference solutions.

#include <cfebi/solver/frontal_solver.hpp>

#include <Eigen/Dense>

#include <complex>
#include <random>
#include <vector>

namespace cfebi::test {

enum class SystemKind { spd, symmetric_indefinite, unsymmetric };

template <class Scalar>
struct ElementSystem {
  solver::ElementTopology topology;
  std::vector<solver::Matrix<Scalar>> matrices;
  std::vector<solver::Matrix<Scalar>> rhs;
  int n_rhs = 0;

  /// The callable the solver takes.
  auto fill() const
  {
    return [this](int e, solver::ElementMatrices<Scalar>& out) {
      out.matrix = matrices[static_cast<std::size_t>(e)];
      out.rhs = rhs[static_cast<std::size_t>(e)];
    };
  }

  solver::Matrix<Scalar> dense_matrix() const
  {
    const int n = topology.n_variables();
    solver::Matrix<Scalar> a = solver::Matrix<Scalar>::Zero(n, n);
    for (int e = 0; e < topology.n_elements(); ++e) {
      const auto v = topology.variables(e);
      for (std::size_t j = 0; j < v.size(); ++j)
        for (std::size_t i = 0; i < v.size(); ++i)
          a(v[i], v[j]) += matrices[static_cast<std::size_t>(e)](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    }
    return a;
  }
  solver::Matrix<Scalar> dense_rhs() const
  {
    solver::Matrix<Scalar> b = solver::Matrix<Scalar>::Zero(topology.n_variables(), n_rhs);
    for (int e = 0; e < topology.n_elements(); ++e) {
      const auto v = topology.variables(e);
      for (std::size_t i = 0; i < v.size(); ++i)
        b.row(v[i]) += rhs[static_cast<std::size_t>(e)].row(static_cast<Eigen::Index>(i));
    }
    return b;
  }
};

template <class Scalar>
Scalar random_scalar(std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  if constexpr (cfebi::Complex<Scalar>) {
    const double re = u(rng), im = u(rng);
    return Scalar(static_cast<typename Scalar::value_type>(re), static_cast<typename Scalar::value_type>(im));
  } else {
    return static_cast<Scalar>(u(rng));
  }
}

/// Lattice of nx × ny 9-variable elements; variable numbering is shuffled (the solver must not
/// care about it).
inline solver::ElementTopology grid_topology(int nx, int ny, unsigned seed)
{
  const int px = 2 * nx + 1, py = 2 * ny + 1;
  std::vector<int> label(static_cast<std::size_t>(px * py));
  for (std::size_t i = 0; i < label.size(); ++i) label[i] = static_cast<int>(i);
  std::mt19937 rng(seed);
  std::shuffle(label.begin(), label.end(), rng);
  solver::ElementTopology t(px * py);
  for (int ey = 0; ey < ny; ++ey)
    for (int ex = 0; ex < nx; ++ex) {
      std::vector<int> v;
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) v.push_back(label[static_cast<std::size_t>((2 * ey + j) * px + 2 * ex + i)]);
      t.add_element(v);
    }
  return t;
}

template <class Scalar>
ElementSystem<Scalar> random_system(solver::ElementTopology topology, SystemKind kind, int n_rhs, unsigned seed)
{
  std::mt19937 rng(seed);
  ElementSystem<Scalar> s;
  s.topology = std::move(topology);
  s.n_rhs = n_rhs;
  for (int e = 0; e < s.topology.n_elements(); ++e) {
    const int n = s.topology.n_element_variables(e);
    solver::Matrix<Scalar> a(n, n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) a(i, j) = random_scalar<Scalar>(rng);
    if (kind == SystemKind::spd) {
      // B Bᵀ (plain transpose: complex symmetric, not Hermitian) plus a real diagonal shift,
      // which makes real elements SPD; for complex ones it keeps the system well conditioned.
      solver::Matrix<Scalar> b = a;
      a = b * b.transpose() / Scalar(static_cast<float>(n));
      a.diagonal().array() += Scalar(1);
    } else if (kind == SystemKind::symmetric_indefinite) {
      const solver::Matrix<Scalar> b = a;
      a = (b + b.transpose()) / Scalar(2);
    }
    s.matrices.push_back(a);
    solver::Matrix<Scalar> r(n, n_rhs);
    for (int j = 0; j < n_rhs; ++j)
      for (int i = 0; i < n; ++i) r(i, j) = random_scalar<Scalar>(rng);
    s.rhs.push_back(r);
  }
  return s;
}

/// Normwise backward error ‖b − Ax‖∞ / (‖A‖∞ ‖x‖∞ + ‖b‖∞), column by column, maximum; in
/// long double-free double arithmetic on the given matrices.
template <class Scalar>
double backward_error(const solver::Matrix<Scalar>& a, const solver::Matrix<Scalar>& x, const solver::Matrix<Scalar>& b)
{
  using C = std::conditional_t<cfebi::Complex<Scalar>, std::complex<double>, double>;
  const solver::Matrix<C> ad = a.template cast<C>(), xd = x.template cast<C>(), bd = b.template cast<C>();
  const double anorm = ad.cwiseAbs().rowwise().sum().maxCoeff();
  double worst = 0;
  for (Eigen::Index j = 0; j < b.cols(); ++j) {
    const double r = (bd.col(j) - ad * xd.col(j)).cwiseAbs().maxCoeff();
    const double scale = anorm * xd.col(j).cwiseAbs().maxCoeff() + bd.col(j).cwiseAbs().maxCoeff();
    worst = std::max(worst, r / scale);
  }
  return worst;
}

/// The tolerance on the backward error: 1e-14 in double, 1e-6 in float. Both are
/// about 100 unit round-offs, room for the growth a threshold-pivoted elimination allows.
template <class Scalar>
constexpr double backward_tolerance()
{
  return std::is_same_v<real_type_t<Scalar>, float> ? 1e-6 : 1e-14;
}

}  // namespace cfebi::test
