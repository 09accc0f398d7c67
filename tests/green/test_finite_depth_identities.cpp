// FiniteDepthGreen: identities that hold whatever the form (reciprocity, the boundary
// conditions, the far field, continuity across the switch between forms) and argument checks.
#include <cfebi/green/finite_depth.hpp>

#include <support/tolerance.hpp>

#include <cmath>
#include <complex>
#include <string>

using cfebi::green::FiniteDepthGreen;
using cfebi::green::GreenValue;
using C = std::complex<double>;

namespace {

// νd from 1e-3 to 1e3, two depths.
struct Case {
  double nu, depth;
};
const Case cases[] = {{1e-3, 1.0}, {0.05, 2.0}, {1.0, 1.0}, {0.7, 5.0}, {10.0, 1.0}, {40.0, 3.0}, {1e3, 1.0}};

double scale_value(const FiniteDepthGreen& g, const GreenValue<double>& v)
{
  return std::max({std::abs(v.value), g.nu(), 1.0 / g.depth()});
}

}  // namespace

TEST_CASE("FiniteDepthGreen is reciprocal: G(R, z, zeta) = G(R, zeta, z)", "[green][property]")
{
  for (const Case& c : cases) {
    const FiniteDepthGreen g(c.nu, c.depth);
    const double d = c.depth;
    for (double R : {0.0, 1e-3 * d, 0.05 * d, 0.3 * d, 2.0 * d, 40.0 * d}) {
      for (auto [z, zeta] : {std::pair{0.0, -0.3 * d}, {-0.1 * d, -d}, {-0.45 * d, -0.7 * d}, {0.0, -d}}) {
        const GreenValue<double> a = g.evaluate(R, z, zeta);
        const GreenValue<double> b = g.evaluate(R, zeta, z);
        INFO("nu = " << c.nu << " d = " << d << " R = " << R << " z = " << z << " zeta = " << zeta);
        // Each evaluation is within 1e-9 of the truth (reference test), and the forms are
        // symmetric in (z, ζ) term by term: 1e-12 is the round-off of the sums.
        CFEBI_CHECK_CLOSE(a.value, b.value, 1e-12, 1e-12 * scale_value(g, a));
        CFEBI_CHECK_CLOSE(a.d_dR, b.d_dR, 1e-12, 1e-12 * std::max(c.nu * c.nu, 1 / (d * d)));
        CFEBI_CHECK_CLOSE(a.d_dz, b.d_dzeta, 1e-12, 1e-12 * std::max(c.nu * c.nu, 1 / (d * d)));
      }
    }
  }
}

TEST_CASE("FiniteDepthGreen satisfies dG/dz = nu G on z = 0 and dG/dz = 0 on z = -d", "[green][property]")
{
  for (const Case& c : cases) {
    // The analytic gradient of the default object (tables for R ≤ d when νd ≤ 16) below; the
    // finite differences check the gradient formulas of the integral form and the series
    // (untabulated object): a difference quotient of tabulated values carries the derivative
    // of the interpolation error (≈ N² · 1e-11 / cell width), not only round-off. The tables'
    // gradients are separate fits, checked against mpmath in test_finite_depth.cpp.
    const FiniteDepthGreen g(c.nu, c.depth);
    const FiniteDepthGreen g_forms(c.nu, c.depth, FiniteDepthGreen::Tabulation::none);
    const double d = c.depth;
    for (double R : {1e-3 * d, 0.05 * d, 0.2 * d, 0.6 * d, 3.0 * d, 50.0 * d}) {
      for (double zeta : {0.0, -0.2 * d, -0.8 * d, -d}) {
        INFO("nu = " << c.nu << " d = " << d << " R = " << R << " zeta = " << zeta);
        // analytic gradient: the bar is 1e-9 on G and on ∇G (reference test)
        const GreenValue<double> top = g.evaluate(R, 0.0, zeta);
        const double sg = std::max({std::abs(top.d_dz), c.nu * std::abs(top.value), c.nu * c.nu, 1 / (d * d)});
        CHECK(std::abs(top.d_dz - c.nu * top.value) <= 2e-9 * sg);
        const GreenValue<double> bottom = g.evaluate(R, -d, zeta);
        const double sb = std::max({std::abs(bottom.d_dR), std::abs(bottom.d_dzeta), c.nu * c.nu, 1 / (d * d)});
        CHECK(std::abs(bottom.d_dz) <= 2e-9 * sb);
        // finite differences, one-sided 4th order: f'(0) ≈ (−25f0 + 48f1 − 36f2 + 16f3 − 3f4)/(12h),
        // h small against the distance ρ to the nearest singularity (the source or its image,
        // or the scales 1/ν and d): truncation ≈ (h/ρ)^4, round-off ≈ 1e-16 |G| ρ/h.
        auto fd = [&](double z0, double dir, double h) {
          C f[5];
          for (int i = 0; i < 5; ++i) f[i] = g_forms.evaluate(R, z0 + dir * i * h, zeta).value;
          return dir * (-25.0 * f[0] + 48.0 * f[1] - 36.0 * f[2] + 16.0 * f[3] - 3.0 * f[4]) / (12.0 * h);
        };
        const double rho_top = std::min({std::hypot(R, zeta), 1.0 / c.nu, d});
        const double rho_bottom = std::min({std::hypot(R, d + zeta), 1.0 / c.nu, d});
        const C fd_top = fd(0.0, -1.0, 2e-3 * rho_top);
        const GreenValue<double> top_forms = g_forms.evaluate(R, 0.0, zeta);
        // (h/ρ)^4 = 1.6e-11 plus round-off 5e-14/2e-3: 1e-7 relative to |G|/ρ covers both
        const double tol = 1e-7 * std::max(std::abs(top.value), 1 / d) / rho_top;
        CHECK(std::abs(fd_top - top_forms.d_dz) <= tol);
        CHECK(std::abs(fd_top - c.nu * top_forms.value) <= tol + 2e-9 * sg);
        const C fd_bottom = fd(-d, 1.0, 2e-3 * rho_bottom);
        CHECK(std::abs(fd_bottom) <= 1e-7 * std::max(std::abs(bottom.value), 1 / d) / rho_bottom);
      }
    }
  }
}

TEST_CASE("FiniteDepthGreen radiates: far away G -> 2 pi i C0 cosh cosh H0(1)(kR), outgoing", "[green][property]")
{
  for (const Case& c : cases) {
    const FiniteDepthGreen g(c.nu, c.depth);
    const double d = c.depth, k = g.wavenumber();
    for (double zeta : {0.0, -0.5 * d, -d}) {
      for (double z : {0.0, -0.3 * d, -d}) {
        const double R = 14.0 * d;  // evanescent terms ≤ 4/d e^{−π 14}/... ≈ 1e-19
        const auto f = cfebi::green::detail::propagating_factor(k, d, z, zeta);
        const C H0(std::cyl_bessel_j(0.0, k * R), std::cyl_neumann(0.0, k * R));
        const C H1(std::cyl_bessel_j(1.0, k * R), std::cyl_neumann(1.0, k * R));
        const C expected = C(0.0, cfebi::two_pi) * f.value * H0;
        const GreenValue<double> v = g.evaluate(R, z, zeta);
        INFO("nu = " << c.nu << " d = " << d << " z = " << z << " zeta = " << zeta);
        // e^{−k1 R} with k1 ≥ π/(2d): the first evanescent mode is ≤ e^{−22} ≈ 3e-10 of 1/d there
        CHECK(std::abs(v.value - expected) <= 1e-9 * std::max({std::abs(expected), c.nu, 1 / d}));
        const C expected_dR = -C(0.0, cfebi::two_pi) * f.value * k * H1;
        CHECK(std::abs(v.d_dR - expected_dR) <= 1e-9 * std::max({std::abs(expected_dR), c.nu * c.nu, 1 / (d * d)}));
        // outgoing for e^{−iωt}: ∂G/∂R → (ik − 1/(2R)) G (H0⁽¹⁾ ~ e^{ikR}/√R); an incoming wave
        // would give −ik. Checked where G is well above its error floor 1e-9 max(ν, 1/d).
        if (std::abs(v.value) > 1e-3 * std::max(c.nu, 1 / d)) {
          const C ratio = v.d_dR / v.value;
          // next term of the Hankel asymptotics: O(1/(kR²)) relative to k
          CHECK(std::abs(ratio - C(-1.0 / (2.0 * R), k)) <= 1.0 / (k * R * R) + 1e-5 * k);
        }
      }
    }
  }
}

TEST_CASE("FiniteDepthGreen is continuous across the switch between integral form and series", "[green][property]")
{
  for (const Case& c : cases) {
    const FiniteDepthGreen g(c.nu, c.depth);
    const double d = c.depth, Rs = g.switch_distance();
    for (auto [z, zeta] : {std::pair{0.0, 0.0}, {-d, -d}, {0.0, -d}, {-0.3 * d, -0.31 * d}, {-0.01 * d, 0.0}}) {
      const GreenValue<double> below = g.evaluate(std::nextafter(Rs, 0.0), z, zeta);
      const GreenValue<double> at = g.evaluate(Rs, z, zeta);
      const GreenValue<double> series = g.series_form(Rs, z, zeta);
      const GreenValue<double> integral = g.integral_form(Rs, z, zeta);
      INFO("nu = " << c.nu << " d = " << d << " R_s = " << Rs << " z = " << z << " zeta = " << zeta);
      // jump ≤ 1e-9 relative, measured on G and each gradient component
      const double sv = std::max({std::abs(at.value), c.nu, 1 / d});
      const double sg = std::max({std::abs(at.d_dR), std::abs(at.d_dz), std::abs(at.d_dzeta), c.nu * c.nu, 1 / (d * d)});
      CHECK(std::abs(below.value - at.value) <= 1e-9 * sv);
      CHECK(std::abs(series.value - integral.value) <= 1e-9 * sv);
      CHECK(std::abs(series.d_dR - integral.d_dR) <= 1e-9 * sg);
      CHECK(std::abs(series.d_dz - integral.d_dz) <= 1e-9 * sg);
      CHECK(std::abs(series.d_dzeta - integral.d_dzeta) <= 1e-9 * sg);
    }
  }
}

TEST_CASE("FiniteDepthGreen smooth part is continuous into the source point", "[green][property]")
{
  const FiniteDepthGreen g(0.8, 2.0);
  for (double z : {-0.3, -1.2, -2.0}) {
    const GreenValue<double> at = g.smooth(0.0, z, z);
    const GreenValue<double> near = g.smooth(1e-7, z, z);
    // G − S is smooth in R² there: the change over R = 1e-7 is O(R²), far below 1e-12
    CFEBI_CHECK_CLOSE(at.value, near.value, 1e-12, 1e-12);
    CHECK(std::isfinite(at.d_dz.real()));
  }
}

TEST_CASE("FiniteDepthGreen singular + smooth = evaluate", "[green][property]")
{
  const FiniteDepthGreen g(0.8, 2.0);
  for (double R : {0.0, 0.01, 0.3, 1.5, 9.0}) {
    const GreenValue<double> s = g.singular(R, -0.2, -1.1);
    const GreenValue<double> h = g.smooth(R, -0.2, -1.1);
    const GreenValue<double> v = g.evaluate(R, -0.2, -1.1);
    // one rounding of the sum
    CFEBI_CHECK_CLOSE((s + h).value, v.value, 1e-14, 1e-14);
    CFEBI_CHECK_CLOSE((s + h).d_dz, v.d_dz, 1e-14, 1e-14);
  }
}

TEST_CASE("FiniteDepthGreen rejects bad arguments with a message naming them", "[green][errors]")
{
  using Catch::Matchers::Contains;
  const double nan = std::nan("");
  CHECK_THROWS_WITH(FiniteDepthGreen(0.0, 1.0), Contains("nu"));
  CHECK_THROWS_WITH(FiniteDepthGreen(-1.0, 1.0), Contains("nu"));
  CHECK_THROWS_WITH(FiniteDepthGreen(nan, 1.0), Contains("nu"));
  CHECK_THROWS_WITH(FiniteDepthGreen(1.0, 0.0), Contains("depth"));
  CHECK_THROWS_WITH(FiniteDepthGreen(1.0, -2.0), Contains("depth"));
  CHECK_THROWS_WITH(FiniteDepthGreen(1.0, nan), Contains("depth"));
  CHECK_THROWS_WITH(FiniteDepthGreen(1.0, INFINITY), Contains("depth"));
  CHECK_THROWS_WITH(FiniteDepthGreen::from_omega(0.0, 1.0, 9.81), Contains("omega"));
  CHECK_THROWS_WITH(FiniteDepthGreen::from_omega(1.0, 1.0, -9.81), Contains("gravity"));
  CHECK_THROWS_AS(FiniteDepthGreen(1.0, 0.0), cfebi::invalid_argument);
  const FiniteDepthGreen g(1.0, 2.0);
  CHECK_THROWS_WITH(g.evaluate(-1.0, -0.5, -0.5), Contains("R"));
  CHECK_THROWS_WITH(g.evaluate(nan, -0.5, -0.5), Contains("R"));
  CHECK_THROWS_WITH(g.evaluate(1.0, 0.1, -0.5), Contains("z = 0.1"));
  CHECK_THROWS_WITH(g.evaluate(1.0, -2.5, -0.5), Contains("z = -2.5"));
  CHECK_THROWS_WITH(g.evaluate(1.0, -0.5, 1e-9), Contains("zeta"));
  CHECK_THROWS_WITH(g.smooth(1.0, -0.5, -2.01), Contains("zeta"));
  CHECK_THROWS_WITH(g.singular(1.0, nan, -0.5), Contains("z"));
  CHECK_THROWS_WITH(g.evaluate(0.0, -0.5, -0.5), Contains("source point"));
  CHECK_THROWS_WITH(g.evaluate(0.0, 0.0, 0.0), Contains("source point"));
  CHECK_THROWS_WITH(g.evaluate(0.0, -2.0, -2.0), Contains("source point"));
  CHECK_THROWS_AS(g.evaluate(0.0, -0.5, -0.5), cfebi::invalid_argument);
  CHECK_NOTHROW(g.evaluate(0.0, 0.0, -2.0));
  // G − S is finite at the source point below the free surface (self-element integrals need it)
  CHECK_NOTHROW(g.smooth(0.0, -0.5, -0.5));
  CHECK_NOTHROW(g.smooth(0.0, -2.0, -2.0));
  CHECK_THROWS_WITH(g.smooth(0.0, 0.0, 0.0), Contains("R = 0"));
  CHECK_NOTHROW(FiniteDepthGreen::from_omega(1.0, 1.0, 9.81));
}
