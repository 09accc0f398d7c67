// The coupled manufactured test (docs/validation.md §9): φ = G(x; x_s) with the source x_s inside the
// body is an exact outgoing solution of the whole problem. Prescribe its flux on the body,
// solve the coupled FE/BIE system, and compare φ in V1 and on S_J. A sign or transpose error in
// K2 or W, or a wrong normal on S_B or S_J, gives O(1) errors that do not converge.
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/mesh/shapes.hpp>

#include "support/tolerance.hpp"

#include <cmath>
#include <complex>

using namespace cfebi;
using C = std::complex<double>;

namespace {

struct Errors {
  double volume = 0, surface = 0;
  int n_nodes = 0;
};

template <class Green>
Errors manufactured(int level, const Green& g, double nu, const mesh::Point3& source)
{
  mesh::ShapeOptions options;
  options.level = level;
  options.box = {1.0, 1.0, 0.8};
  const auto body = mesh::truncated_cylinder<element::Hex20>(0.5, 0.4, options);
  const auto& m = body.mesh;
  const hydro::CoupledSystem<element::Hex20> system(m, bie::singular_model(g));
  auto exact = [&](const mesh::Point3& x) {
    return g.evaluate(std::hypot(x[0] - source[0], x[1] - source[1]), x[2], source[2]);
  };
  // ∂φ/∂n with n out of V1 (into the body on S_B).
  const Eigen::VectorXcd p = system.load(mesh::BoundaryKind::body, [&](const auto& x, const auto& n) {
    const auto v = exact(x);
    const double R = std::hypot(x[0] - source[0], x[1] - source[1]);
    return v.d_dR * ((x[0] - source[0]) * n[0] + (x[1] - source[1]) * n[1]) / R + v.d_dz * n[2];
  });
  const Eigen::VectorXcd phi = system.solve(g, nu, p);
  double err_v = 0, ref_v = 0, err_s = 0, ref_s = 0;
  for (int a = 0; a < m.n_nodes(); ++a) {
    const C e = exact(m.nodes[a]).value;
    err_v += std::norm(phi(a) - e);
    ref_v += std::norm(e);
  }
  for (int j = 0; j < system.surface().n_potential(); ++j) {
    const int a = system.surface().mesh_node[j];
    const C e = exact(m.nodes[a]).value;
    err_s += std::norm(phi(a) - e);
    ref_s += std::norm(e);
  }
  return {std::sqrt(err_v / ref_v), std::sqrt(err_s / ref_s), m.n_nodes()};
}

}  // namespace

TEST_CASE("Coupled manufactured solution: a source inside a truncated cylinder, deep water",
          "[coupled][accuracy]")
{
  const double nu = 1.0;
  const bie::Box box{0.0, 0.0, 1.0, 1.0, 0.8, false};
  REQUIRE(bie::near_irregular_frequencies(box, nu, 0.05).empty());
  const green::InfiniteDepthGreen g(nu);
  const auto e = manufactured(1, g, nu, {0.1, 0.05, -0.2});
  INFO("level 1 (" << e.n_nodes << " nodes): relative error in V1 " << e.volume << ", on S_J " << e.surface);
  // Measured 2.5e-4 in V1 and 1.9e-4 on S_J; a sign or transpose error gives O(1).
  CHECK(e.volume < 1e-3);
  CHECK(e.surface < 1e-3);
}

TEST_CASE("Coupled manufactured solution converges at order >= 3 in the arc resolution (slow)",
          "[coupled][accuracy][slow]")
{
  const double nu = 1.0;
  const green::InfiniteDepthGreen g(nu);
  const mesh::Point3 source{0.1, 0.05, -0.2};
  const auto e1 = manufactured(1, g, nu, source);  // 6 elements per quarter arc
  const auto e2 = manufactured(2, g, nu, source);  // 10
  const double order = std::log(e1.volume / e2.volume) / std::log(10.0 / 6.0);
  INFO("V1 errors " << e1.volume << " → " << e2.volume << ", order " << order << "; S_J " << e1.surface << " → "
                    << e2.surface);
  CHECK(order >= 3.0);  // measured 3.7 (quadratic elements: 3 in L2)
}
