// The manufactured free-surface problem, solved with Hex20 and Hex27 on
// uniform, smoothly curved and trapezoidal (non-affine) meshes: observed L2 and H1 rates.
// Default cases use n = 2, 4 cells per direction (a fraction of a second); [slow] cases go to
// n = 8 and n = 16. examples/01-laplace prints the full table (docs/examples/01-laplace.md).
#include <cfebi/element/hex20.hpp>
#include <cfebi/element/hex27.hpp>
#include <cfebi/fem/laplace.hpp>
#include <cfebi/mesh/box_mesh.hpp>

#include "fem/manufactured.hpp"
#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace cfebi;
using element::Hex20;
using element::Hex27;
using test::Manufactured;

namespace {

enum class Kind { uniform, curved, trapezoidal };

template <class E>
mesh::Mesh<E> make_mesh(Kind kind, int n)
{
  const mesh::Point3 lo{0, 0, -1}, hi{1, 1, 0};
  switch (kind) {
    case Kind::uniform: return mesh::box_mesh<E>(lo, hi, {n, n, n});
    case Kind::curved: return mesh::box_mesh<E>(lo, hi, {n, n, n}, test::SmoothMap{});
    default: return mesh::box_mesh_trapezoidal<E>(lo, hi, {n, n, n}, 0.25);
  }
}

template <class E>
fem::ErrorNorms solve(Kind kind, int n)
{
  const auto m = make_mesh<E>(kind, n);
  const auto phi = fem::solve_free_surface_laplace(
      m, Manufactured::nu(), [](const auto& x, const auto& normal, const mesh::BoundaryFace&) {
        return Manufactured::flux(x, normal);
      });
  return fem::error_norms(m, phi, Manufactured::value, Manufactured::gradient);
}

struct Rates {
  double l2, h1;
};

template <class E>
Rates observed_rates(Kind kind, int n_coarse)
{
  const auto coarse = solve<E>(kind, n_coarse);
  const auto fine = solve<E>(kind, 2 * n_coarse);
  return {std::log2(coarse.l2 / fine.l2), std::log2(coarse.h1 / fine.h1)};
}

}  // namespace

TEMPLATE_TEST_CASE("The manufactured problem converges at L2 rate 3 and H1 rate 2 on uniform and curved meshes",
                   "[fem][accuracy]", Hex20, Hex27)
{
  using E = TestType;
  for (const Kind kind : {Kind::uniform, Kind::curved}) {
    const auto r = observed_rates<E>(kind, 2);
    INFO("mesh kind " << static_cast<int>(kind) << ": L2 rate " << r.l2 << ", H1 rate " << r.h1);
    // quadratic elements: ‖e‖_L2 = O(h³), |e|_H1 = O(h²); the project's bounds 2.8 and 1.8 leave
    // room for the pre-asymptotic range (measured n = 2 → 4: ≥ 2.93 and ≥ 1.93)
    CHECK(r.l2 >= 2.8);
    CHECK(r.h1 >= 1.8);
  }
}

TEST_CASE("On non-affine trapezoidal meshes Hex27 keeps the full rates, Hex20 loses an order",
          "[fem][accuracy]")
{
  const auto r27 = observed_rates<Hex27>(Kind::trapezoidal, 2);
  INFO("Hex27: L2 rate " << r27.l2 << ", H1 rate " << r27.h1);
  CHECK(r27.l2 >= 2.8);
  CHECK(r27.h1 >= 1.8);
  // Arnold, Boffi & Falk (2002): serendipity elements on meshes that stay non-affine lose
  // approximation order; reported, not required. Measured n = 2 → 4: L2 2.3, H1 1.0
  const auto r20 = observed_rates<Hex20>(Kind::trapezoidal, 2);
  WARN("Hex20 on trapezoidal meshes: L2 rate " << r20.l2 << ", H1 rate " << r20.h1);
  CHECK(r20.h1 < 1.5);  // the order loss is real (a regression to full rate would mean a broken mesh)
}

TEMPLATE_TEST_CASE("The manufactured problem converges at full rate up to n = 16 (slow)", "[fem][accuracy][slow]",
                   Hex20, Hex27)
{
  using E = TestType;
  std::vector<Kind> kinds{Kind::uniform, Kind::curved};
  if (std::is_same_v<E, Hex27>) kinds.push_back(Kind::trapezoidal);
  for (const Kind kind : kinds) {
    std::vector<fem::ErrorNorms> e;
    for (const int n : {2, 4, 8, 16}) e.push_back(solve<E>(kind, n));
    for (std::size_t i = 1; i < e.size(); ++i) {
      const double l2 = std::log2(e[i - 1].l2 / e[i].l2), h1 = std::log2(e[i - 1].h1 / e[i].h1);
      INFO("mesh kind " << static_cast<int>(kind) << ", level " << i << ": L2 rate " << l2 << ", H1 rate " << h1);
      CHECK(l2 >= 2.8);  // same bounds as the fast case
      CHECK(h1 >= 1.8);
    }
  }
}
