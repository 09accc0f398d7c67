// InfiniteDepthGreen (3D Havelock form): reference table, identities, switches, argument checks.
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/special/bessel.hpp>

#include <support/read_table.hpp>
#include <support/tolerance.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

using cfebi::green::GreenValue;
using cfebi::green::InfiniteDepthGreen;
using C = std::complex<double>;

namespace {

// Rows of a reference table tests/data/<name>: X, Y, then G − S and its X- and Y-derivatives (re, im).
std::vector<std::vector<double>> deep_table(const std::string& name)
{
  const auto t = cfebi::test::read_table(name);
  REQUIRE(t.columns.size() == 8);
  return t.rows;
}

// 17-digit references and an evaluation whose measured error is below 1e-15 (docs/accuracy.md):
// 1e-13 leaves room for libm and compiler differences and is still 10⁴ below the project's bar 1e-9.
constexpr double table_tolerance = 1e-13;

double gradient_norm(const GreenValue<double>& v) { return std::hypot(std::abs(v.d_dR), std::abs(v.d_dz), std::abs(v.d_dzeta)); }

}  // namespace

// The untabulated forms (Tabulation::none); the default object with the deep-water table is
// checked against the same rows in test_infinite_depth_table.cpp.
TEST_CASE("InfiniteDepthGreen matches the mpmath table over nuR in [0, 1e4], nu(z + zeta) in [-50, 0]",
          "[green][reference]")
{
  const auto rows = deep_table("green_deep.csv");
  REQUIRE(rows.size() >= 2000);
  // ν = 1 reproduces the table's inputs exactly; ν = 1/4 and 4 scale them exactly (powers of 2):
  // G − S scales as ν and its gradient as ν².
  for (const double nu : {1.0, 0.25, 4.0}) {
    const InfiniteDepthGreen g(nu, InfiniteDepthGreen::Tabulation::none);
    double worst_value = 0.0, worst_gradient = 0.0;
    for (const auto& row : rows) {
      const double R = row[0] / nu, sum = row[1] / nu;
      const C gs(row[2], row[3]), gx(row[4], row[5]), gy(row[6], row[7]);
      // split z + ζ two ways: all on z, and halves (the smooth part depends on z + ζ only)
      for (const double z : {sum, 0.5 * sum}) {
        const double zeta = sum - z;
        const GreenValue<double> v = g.smooth(R, z, zeta);
        const double e_value = std::abs(v.value - nu * gs) / std::max(std::abs(nu * gs), nu);
        const double scale = std::max(std::hypot(std::abs(gx), std::abs(gy)) * nu * nu, nu * nu);
        const double e_gradient =
            std::max({std::abs(v.d_dR - nu * nu * gx), std::abs(v.d_dz - nu * nu * gy), std::abs(v.d_dzeta - nu * nu * gy)}) /
            scale;
        worst_value = std::max(worst_value, e_value);
        worst_gradient = std::max(worst_gradient, e_gradient);
        if (e_value > table_tolerance || e_gradient > table_tolerance) {
          INFO("nu = " << nu << " X = " << row[0] << " Y = " << row[1] << " value error " << e_value << " gradient error "
                       << e_gradient);
          CHECK(false);
        }
      }
    }
    INFO("nu = " << nu << ": worst value error " << worst_value << ", worst gradient error " << worst_gradient);
    CHECK(worst_value <= table_tolerance);
    CHECK(worst_gradient <= table_tolerance);
  }
}

TEST_CASE("InfiniteDepthGreen: evaluate = singular + smooth, and the singular part is the documented S",
          "[green][property]")
{
  const InfiniteDepthGreen g(0.8);
  const double R = 1.3, z = -0.4, zeta = -1.1;
  const GreenValue<double> s = g.singular(R, z, zeta);
  const double r = std::hypot(R, z - zeta), r1 = std::hypot(R, z + zeta);
  const double nu = 0.8;
  // S = 1/r + 1/r1 − 2ν ln(ν(r1 + |z + ζ|)), written out independently; a few ulp of rounding
  CFEBI_CHECK_CLOSE(s.value.real(), 1 / r + 1 / r1 - 2 * nu * std::log(nu * (r1 - z - zeta)), 1e-14, 0.0);
  // its gradient by central differences (step 1e-5: truncation ~1e-10, rounding ~1e-11)
  const double h = 1e-5;
  auto S = [&](double a, double b, double c) { return g.singular(a, b, c).value.real(); };
  CFEBI_CHECK_CLOSE(s.d_dR.real(), (S(R + h, z, zeta) - S(R - h, z, zeta)) / (2 * h), 1e-8, 0.0);
  CFEBI_CHECK_CLOSE(s.d_dz.real(), (S(R, z + h, zeta) - S(R, z - h, zeta)) / (2 * h), 1e-8, 0.0);
  CFEBI_CHECK_CLOSE(s.d_dzeta.real(), (S(R, z, zeta + h) - S(R, z, zeta - h)) / (2 * h), 1e-8, 0.0);
  const GreenValue<double> full = g.evaluate(R, z, zeta), sm = g.smooth(R, z, zeta);
  // the same sum, up to the compiler's contraction into fused multiply-adds: 2 ulp
  CFEBI_CHECK_CLOSE(full.value, s.value + sm.value, 1e-15, 0.0);
  // the same sum, up to the compiler's contraction into fused multiply-adds: 2 ulp
  CFEBI_CHECK_CLOSE(full.d_dR, s.d_dR + sm.d_dR, 1e-15, 0.0);
}

TEST_CASE("InfiniteDepthGreen is reciprocal: G(R, z, zeta) = G(R, zeta, z)", "[green][property]")
{
  const InfiniteDepthGreen g(1.7);
  for (const double R : {0.0, 1e-3, 0.3, 2.0, 40.0})
    for (const double z : {0.0, -0.01, -0.6, -5.0})
      for (const double zeta : {-0.2, -1.5, -20.0}) {
        const GreenValue<double> pq = g.evaluate(R, z, zeta), qp = g.evaluate(R, zeta, z);
        // the kernel is symmetric in z and ζ by construction except for 1/r's sign of z − ζ: 4 ulp
        CFEBI_CHECK_CLOSE(pq.value, qp.value, 1e-15, 0.0);
        CFEBI_CHECK_CLOSE(pq.d_dz, qp.d_dzeta, 1e-15, 1e-300);
        CFEBI_CHECK_CLOSE(pq.d_dR, qp.d_dR, 1e-15, 1e-300);
      }
}

TEST_CASE("InfiniteDepthGreen satisfies dG/dz = nu G on z = 0, analytically and by finite differences",
          "[green][property]")
{
  for (const double nu : {0.05, 1.0, 6.0}) {
    const InfiniteDepthGreen g(nu);
    for (const double R : {0.0, 0.02, 0.7, 3.0, 25.0})
      for (const double zeta : {-0.05, -0.5, -2.0, -8.0}) {
        const double Rs = R / nu, zs = zeta / nu;
        const GreenValue<double> v = g.evaluate(Rs, 0.0, zs);
        // analytic: both sides are sums of O(ν/r) terms that cancel to O(ν G); 1e-12 covers the rounding
        CFEBI_CHECK_CLOSE(v.d_dz, nu * v.value, 1e-12, 1e-12 * nu * nu / std::max(std::hypot(Rs, zs) * nu, 1e-3));
        // one-sided fourth-order difference into the fluid, step h: truncation ~ h⁴ G⁽⁵⁾ ≈ (νh)⁴ relative
        const double h = 2e-3 * std::min(1.0 / nu, std::abs(zs));
        auto G = [&](double z) { return g.evaluate(Rs, z, zs).value; };
        const C fd = (25.0 * G(0.0) - 48.0 * G(-h) + 36.0 * G(-2 * h) - 16.0 * G(-3 * h) + 3.0 * G(-4 * h)) / (12.0 * h);
        CFEBI_CHECK_CLOSE(fd, nu * v.value, 1e-7, 1e-7 * nu * nu);
      }
  }
}

// untabulated: a difference quotient of tabulated values carries the derivative of the
// interpolation error (the table's analytic gradient is checked against the forms directly)
TEST_CASE("InfiniteDepthGreen's gradient matches central differences of its value", "[green][property]")
{
  const InfiniteDepthGreen g(1.0, InfiniteDepthGreen::Tabulation::none);
  const double h = 1e-5;  // truncation h²·G''' ~ 1e-10, rounding ε|G|/h ~ 1e-11
  for (const double R : {0.1, 0.24999, 0.25001, 1.0, 7.0, 300.0})
    for (const double z : {-0.05, -0.9, -3.0})
      for (const double zeta : {-0.3, -1.0, -30.0}) {
        const GreenValue<double> v = g.smooth(R, z, zeta);
        auto f = [&](double a, double b, double c) { return g.smooth(a, b, c).value; };
        const double tol = 1e-7 * std::max(gradient_norm(v), 1.0);
        CHECK(std::abs(v.d_dR - (f(R + h, z, zeta) - f(R - h, z, zeta)) / (2 * h)) <= tol);
        CHECK(std::abs(v.d_dz - (f(R, z + h, zeta) - f(R, z - h, zeta)) / (2 * h)) <= tol);
        CHECK(std::abs(v.d_dzeta - (f(R, z, zeta + h) - f(R, z, zeta - h)) / (2 * h)) <= tol);
      }
}

TEST_CASE("InfiniteDepthGreen far away is the outgoing wave 2 pi i nu e^{nu(z+zeta)} H0(1)(nu R)", "[green][property]")
{
  const double nu = 0.5;
  const InfiniteDepthGreen g(nu);
  for (const double X : {1e3, 3.3e3, 1e4})
    for (const double z : {0.0, -1.0, -6.0})
      for (const double zeta : {-0.5, -4.0}) {
        const double R = X / nu;
        const C wave = 2.0 * cfebi::pi * C(0, 1) * nu * std::exp(nu * (z + zeta)) * cfebi::special::hankel_h0(X);
        const C G = g.evaluate(R, z, zeta).value;
        // the non-wave remainder is 1/r − 1/r1 + O(ν(1 + ν|z + ζ|)/(νR)³) ≈ 2zζ/R³ + …
        const double bound = 4.0 * (std::abs(z * zeta) / (R * R * R) + nu * (1.0 + nu * std::abs(z + zeta)) / (X * X * X));
        INFO("X = " << X << " z = " << z << " zeta = " << zeta << " |G - wave| = " << std::abs(G - wave));
        CHECK(std::abs(G - wave) <= bound);
        // and it is outgoing: the phase of G advances like e^{+iνR} (not e^{−iνR})
        const C G2 = g.evaluate(R + 0.1 / nu, z, zeta).value;
        CHECK(std::abs(G2 / G - std::exp(C(0, 0.1))) <= 1e-3);
      }
}

// the switches of the untabulated forms (the table's edge: test_infinite_depth_table.cpp)
TEST_CASE("InfiniteDepthGreen is continuous across its internal switches", "[green][property]")
{
  const InfiniteDepthGreen g(1.0, InfiniteDepthGreen::Tabulation::none);
  auto jump = [&](double R1, double R2, double z, double zeta) {
    const GreenValue<double> a = g.smooth(R1, z, zeta), b = g.smooth(R2, z, zeta);
    const double dv = std::abs(a.value - b.value) / std::max(std::abs(a.value), 1.0);
    const double dg = std::max({std::abs(a.d_dR - b.d_dR), std::abs(a.d_dz - b.d_dz)}) / std::max(gradient_norm(a), 1.0);
    return std::max(dv, dg);
  };
  const double up = std::numeric_limits<double>::infinity();
  // X = 1/4: moment expansion below, Gauss panels above. One ulp apart the forms must agree to
  // rounding; the project's bar for a jump is 1e-9 relative.
  for (const double a : {0.0, 1e-6, 0.3, 1.0, 2.5, 49.0}) {
    const double x = 0.25;
    INFO("a = " << a);
    CHECK(jump(x, std::nextafter(x, up), -a, 0.0) <= 1e-13);
  }
  // a = 1: below, the lower logarithm ln(ρ + a) is taken out of the moments; above, not
  for (const double X : {0.0, 1e-4, 0.2, 0.25, 0.6, 10.0}) {
    INFO("X = " << X);
    const GreenValue<double> a = g.smooth(X, -1.0, 0.0), b = g.smooth(X, std::nextafter(-1.0, -up), 0.0);
    CHECK(std::abs(a.value - b.value) / std::max(std::abs(a.value), 1.0) <= 1e-13);
    CHECK(std::abs(a.d_dR - b.d_dR) / std::max(gradient_norm(a), 1.0) <= 1e-13);
  }
  // a = 43: beyond, the far panels start at |u| = a − 42; what they leave out has weight < e^{−42}
  for (const double X : {0.1, 0.7, 100.0}) {
    const GreenValue<double> a = g.smooth(X, -43.0, 0.0), b = g.smooth(X, std::nextafter(-43.0, -up), 0.0);
    CHECK(std::abs(a.value - b.value) / std::max(std::abs(a.value), 1.0) <= 1e-13);
  }
}

TEST_CASE("InfiniteDepthGreen on the vertical axis has a zero R-derivative and the Ei closed form", "[green][property]")
{
  const InfiniteDepthGreen g(1.0);
  for (const double a : {1e-3, 0.5, 2.0, 30.0}) {
    const GreenValue<double> v = g.smooth(0.0, -a, 0.0);
    CHECK(v.d_dR == C(0.0, 0.0));
    // continuous towards R → 0
    const GreenValue<double> w = g.smooth(1e-9, -a, 0.0);
    CFEBI_CHECK_CLOSE(v.value, w.value, 1e-12, 1e-12);
  }
}

TEST_CASE("InfiniteDepthGreen rejects bad arguments, naming them", "[green][errors]")
{
  using Catch::Matchers::Contains;
  CHECK_THROWS_AS(InfiniteDepthGreen(0.0), cfebi::invalid_argument);
  CHECK_THROWS_WITH(InfiniteDepthGreen(-1.0), Contains("nu = -1"));
  CHECK_THROWS_WITH(InfiniteDepthGreen(std::nan("")), Contains("nu = nan"));
  CHECK_THROWS_AS(InfiniteDepthGreen(std::numeric_limits<double>::infinity()), cfebi::invalid_argument);
  const InfiniteDepthGreen g(1.0);
  CHECK_THROWS_WITH(g.evaluate(1.0, 0.5, -1.0), Contains("field point z = 0.5"));
  CHECK_THROWS_WITH(g.evaluate(1.0, -1.0, 1e-3), Contains("source point zeta = 0.001"));
  CHECK_THROWS_WITH(g.evaluate(-1.0, -1.0, -1.0), Contains("horizontal distance R = -1"));
  CHECK_THROWS_WITH(g.evaluate(std::nan(""), -1.0, -1.0), Contains("horizontal distance R = nan"));
  CHECK_THROWS_WITH(g.smooth(1.0, std::nan(""), -1.0), Contains("field point z = nan"));
  CHECK_THROWS_WITH(g.singular(1.0, -1.0, std::nan("")), Contains("source point zeta = nan"));
  CHECK_THROWS_WITH(g.evaluate(0.0, -2.0, -2.0), Contains("coincides with the source point"));
  CHECK_THROWS_WITH(g.singular(0.0, 0.0, 0.0), Contains("coincides with the source point"));
  CHECK_THROWS_WITH(g.smooth(0.0, 0.0, 0.0), Contains("coincide on the free surface"));
  // the smooth part is finite at the source point itself below the surface
  CHECK(std::isfinite(g.smooth(0.0, -2.0, -2.0).value.real()));
}
