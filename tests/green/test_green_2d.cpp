// InfiniteDepthGreen2D: reference table, identities, switches, argument checks.
#include <cfebi/green/green_2d.hpp>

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
using cfebi::green::FiniteDepthGreen2D;
using cfebi::green::InfiniteDepthGreen2D;
using C = std::complex<double>;

namespace {

std::vector<std::vector<double>> table_2d(const std::string& name, std::size_t n_columns = 8)
{
  const auto t = cfebi::test::read_table(name);
  REQUIRE(t.columns.size() == n_columns);
  return t.rows;
}

// Measured error below 1e-15 (docs/accuracy.md); 1e-13 leaves room for libm differences and is
// 10⁴ below the project's bar 1e-9.
constexpr double table_tolerance = 1e-13;

double gradient_norm(const GreenValue<double>& v) { return std::hypot(std::abs(v.d_dR), std::abs(v.d_dz), std::abs(v.d_dzeta)); }

}  // namespace

TEST_CASE("InfiniteDepthGreen2D matches the mpmath table over nu|x - xi| in [0, 1e4], nu(z + zeta) in [-50, 0]",
          "[green][reference]")
{
  const auto rows = table_2d("green_2d_deep.csv");
  REQUIRE(rows.size() >= 2000);
  // ν = 1/4 and 4 scale the inputs exactly; 2D G − S is scale free, its gradient scales as ν.
  for (const double nu : {1.0, 0.25, 4.0}) {
    const InfiniteDepthGreen2D g(nu);
    double worst_value = 0.0, worst_gradient = 0.0;
    for (const auto& row : rows) {
      const C gs(row[2], row[3]), gx(row[4], row[5]), gy(row[6], row[7]);
      for (const double sign : {1.0, -1.0}) {  // G is even in x − ξ, ∂G/∂x odd
        const double R = sign * row[0] / nu, z = row[1] / nu, zeta = 0.0;
        const GreenValue<double> v = g.smooth(R, z, zeta);
        const double e_value = std::abs(v.value - gs) / std::max(std::abs(gs), 1.0);
        const double scale = nu * std::max(std::hypot(std::abs(gx), std::abs(gy)), 1.0);
        const double e_gradient =
            std::max({std::abs(v.d_dR - sign * nu * gx), std::abs(v.d_dz - nu * gy), std::abs(v.d_dzeta - nu * gy)}) / scale;
        worst_value = std::max(worst_value, e_value);
        worst_gradient = std::max(worst_gradient, e_gradient);
        if (e_value > table_tolerance || e_gradient > table_tolerance) {
          INFO("nu = " << nu << " X = " << sign * row[0] << " Y = " << row[1] << " value error " << e_value
                       << " gradient error " << e_gradient);
          CHECK(false);
        }
      }
    }
    INFO("nu = " << nu << ": worst value error " << worst_value << ", worst gradient error " << worst_gradient);
    CHECK(worst_value <= table_tolerance);
    CHECK(worst_gradient <= table_tolerance);
  }
}

TEST_CASE("InfiniteDepthGreen2D: evaluate = singular + smooth with S = -ln(nu r) - ln(nu r1)", "[green][property]")
{
  const double nu = 0.6;
  const InfiniteDepthGreen2D g(nu);
  const double R = -1.3, z = -0.4, zeta = -1.1;
  const double r = std::hypot(R, z - zeta), r1 = std::hypot(R, z + zeta);
  CFEBI_CHECK_CLOSE(g.singular(R, z, zeta).value.real(), -std::log(nu * r) - std::log(nu * r1), 1e-14, 0.0);
  const GreenValue<double> full = g.evaluate(R, z, zeta), s = g.singular(R, z, zeta), sm = g.smooth(R, z, zeta);
  // the same sum, up to the compiler's contraction into fused multiply-adds: 2 ulp
  CFEBI_CHECK_CLOSE(full.value, s.value + sm.value, 1e-15, 0.0);
  // the same sum, up to the compiler's contraction into fused multiply-adds: 2 ulp
  CFEBI_CHECK_CLOSE(full.d_dz, s.d_dz + sm.d_dz, 1e-15, 0.0);
  // G itself: −ln r + ln r1 + (wave part); the singular gradient by central differences (h = 1e-5)
  const double h = 1e-5;
  auto S = [&](double a, double b, double c) { return g.singular(a, b, c).value.real(); };
  CFEBI_CHECK_CLOSE(s.d_dR.real(), (S(R + h, z, zeta) - S(R - h, z, zeta)) / (2 * h), 1e-8, 0.0);
  CFEBI_CHECK_CLOSE(s.d_dz.real(), (S(R, z + h, zeta) - S(R, z - h, zeta)) / (2 * h), 1e-8, 0.0);
  CFEBI_CHECK_CLOSE(s.d_dzeta.real(), (S(R, z, zeta + h) - S(R, z, zeta - h)) / (2 * h), 1e-8, 0.0);
}

TEST_CASE("InfiniteDepthGreen2D is reciprocal and even in x - xi", "[green][property]")
{
  const InfiniteDepthGreen2D g(1.3);
  for (const double R : {0.0, 1e-3, 0.3, 2.0, 40.0})
    for (const double z : {0.0, -0.01, -0.6, -5.0})
      for (const double zeta : {-0.2, -1.5, -20.0}) {
        const GreenValue<double> pq = g.evaluate(R, z, zeta), qp = g.evaluate(-R, zeta, z);
        // swapping the points changes the sign of x − ξ and swaps z, ζ: a few ulp
        CFEBI_CHECK_CLOSE(pq.value, qp.value, 1e-15, 0.0);
        CFEBI_CHECK_CLOSE(pq.d_dz, qp.d_dzeta, 1e-15, 1e-300);
        CFEBI_CHECK_CLOSE(pq.d_dR, -qp.d_dR, 1e-15, 1e-300);
      }
}

TEST_CASE("InfiniteDepthGreen2D satisfies dG/dz = nu G on z = 0, analytically and by finite differences",
          "[green][property]")
{
  for (const double nu : {0.05, 1.0, 6.0}) {
    const InfiniteDepthGreen2D g(nu);
    for (const double R : {0.0, 0.02, -0.7, 3.0, 25.0})
      for (const double zeta : {-0.05, -0.5, -2.0, -8.0}) {
        const double Rs = R / nu, zs = zeta / nu;
        const GreenValue<double> v = g.evaluate(Rs, 0.0, zs);
        // both sides are sums of O(1/r) terms that cancel to O(νG): 1e-12 covers the rounding
        CFEBI_CHECK_CLOSE(v.d_dz, nu * v.value, 1e-12, 1e-12 * nu / std::max(std::hypot(Rs, zs) * nu, 1e-3));
        // one-sided fourth-order difference, step h: truncation ~ (νh)⁴ relative
        const double h = 2e-3 * std::min(1.0 / nu, std::abs(zs));
        auto G = [&](double z) { return g.evaluate(Rs, z, zs).value; };
        const C fd = (25.0 * G(0.0) - 48.0 * G(-h) + 36.0 * G(-2 * h) - 16.0 * G(-3 * h) + 3.0 * G(-4 * h)) / (12.0 * h);
        CFEBI_CHECK_CLOSE(fd, nu * v.value, 1e-7, 1e-7 * nu);
      }
  }
}

TEST_CASE("InfiniteDepthGreen2D's gradient matches central differences of its value", "[green][property]")
{
  const InfiniteDepthGreen2D g(1.0);
  const double h = 1e-5;  // truncation ~1e-10, rounding ~1e-11
  for (const double R : {-3.0, -0.1, 0.1, 0.24999, 0.25001, 1.0, 7.0, 300.0})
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

TEST_CASE("InfiniteDepthGreen2D far away is the outgoing wave 2 pi i e^{nu(z+zeta)} e^{i nu |x - xi|}",
          "[green][property]")
{
  const double nu = 0.5;
  const InfiniteDepthGreen2D g(nu);
  for (const double X : {1e3, -3.3e3, 1e4})
    for (const double z : {0.0, -1.0, -6.0})
      for (const double zeta : {-0.5, -4.0}) {
        const double R = X / nu;
        const C wave = 2.0 * cfebi::pi * C(0, 1) * std::exp(nu * (z + zeta)) * std::exp(C(0, std::abs(X)));
        const C G = g.evaluate(R, z, zeta).value;
        // remainder: −ln r + ln r1 ≈ −2zζ/R² and the non-wave integral O((1 + ν|z + ζ|)/(νR)²)
        const double bound = 4.0 * (std::abs(z * zeta) / (R * R) + (1.0 + nu * std::abs(z + zeta)) / (X * X));
        INFO("X = " << X << " z = " << z << " zeta = " << zeta << " |G - wave| = " << std::abs(G - wave));
        CHECK(std::abs(G - wave) <= bound);
      }
}

TEST_CASE("InfiniteDepthGreen2D is continuous across its internal switches", "[green][property]")
{
  const InfiniteDepthGreen2D g(1.0);
  const double up = std::numeric_limits<double>::infinity();
  // |X| = 1/4: moments below, Gauss panels above (bar 1e-9; one ulp apart they agree to rounding)
  for (const double a : {0.0, 1e-6, 0.3, 1.0, 2.5, 49.0}) {
    INFO("a = " << a);
    const GreenValue<double> p = g.smooth(0.25, -a, 0.0), q = g.smooth(std::nextafter(0.25, up), -a, 0.0);
    CHECK(std::abs(p.value - q.value) / std::max(std::abs(p.value), 1.0) <= 1e-13);
    CHECK(std::abs(p.d_dR - q.d_dR) / std::max(gradient_norm(p), 1.0) <= 1e-13);
    CHECK(std::abs(p.d_dz - q.d_dz) / std::max(gradient_norm(p), 1.0) <= 1e-13);
  }
  // a = 1: the lower logarithm is taken out of the moments below, not above
  for (const double X : {0.0, 1e-4, 0.2, 0.6, 10.0}) {
    INFO("X = " << X);
    const GreenValue<double> p = g.smooth(X, -1.0, 0.0), q = g.smooth(X, std::nextafter(-1.0, -up), 0.0);
    CHECK(std::abs(p.value - q.value) / std::max(std::abs(p.value), 1.0) <= 1e-13);
    CHECK(std::abs(p.d_dR - q.d_dR) / std::max(gradient_norm(p), 1.0) <= 1e-13);
  }
}

TEST_CASE("InfiniteDepthGreen2D rejects bad arguments, naming them", "[green][errors]")
{
  using Catch::Matchers::Contains;
  CHECK_THROWS_AS(InfiniteDepthGreen2D(0.0), cfebi::invalid_argument);
  CHECK_THROWS_WITH(InfiniteDepthGreen2D(-2.0), Contains("nu = -2"));
  CHECK_THROWS_WITH(InfiniteDepthGreen2D(std::nan("")), Contains("nu = nan"));
  const InfiniteDepthGreen2D g(1.0);
  CHECK_THROWS_WITH(g.evaluate(1.0, 0.5, -1.0), Contains("field point z = 0.5"));
  CHECK_THROWS_WITH(g.evaluate(1.0, -1.0, 2.0), Contains("source point zeta = 2"));
  CHECK_THROWS_WITH(g.evaluate(std::nan(""), -1.0, -1.0), Contains("R = x - xi = nan"));
  CHECK_THROWS_WITH(g.smooth(std::numeric_limits<double>::infinity(), -1.0, -1.0), Contains("R = x - xi = inf"));
  CHECK_THROWS_WITH(g.evaluate(0.0, -2.0, -2.0), Contains("coincides with the source point"));
  CHECK_THROWS_WITH(g.smooth(0.0, 0.0, 0.0), Contains("coincide on the free surface"));
  CHECK(std::isfinite(g.smooth(0.0, -2.0, -2.0).value.real()));
}

// ---------------------------------------------------------------------------------------------
// FiniteDepthGreen2D

TEST_CASE("FiniteDepthGreen2D matches the mpmath table (series and integral form)", "[green][reference]")
{
  const auto rows = table_2d("green_2d_finite.csv", 13);
  REQUIRE(rows.size() >= 2000);
  double worst_value = 0.0, worst_gradient = 0.0;
  for (const auto& row : rows) {
    const double nu = row[0], d = row[1], X = row[2], z = row[3], zeta = row[4];
    const FiniteDepthGreen2D g(nu, d);
    const C gs(row[5], row[6]), gx(row[7], row[8]), gz(row[9], row[10]), gzeta(row[11], row[12]);
    const GreenValue<double> v = g.smooth(X, z, zeta);
    // the project's scales: max(|G − S|, ν, 1/d) and max(|∇(G − S)|, ν², 1/d²)
    const double scale_v = std::max({std::abs(gs), nu, 1.0 / d});
    const double scale_g = std::max({std::hypot(std::abs(gx), std::abs(gz), std::abs(gzeta)), nu * nu, 1.0 / (d * d)});
    const double e_value = std::abs(v.value - gs) / scale_v;
    const double e_gradient = std::max({std::abs(v.d_dR - gx), std::abs(v.d_dz - gz), std::abs(v.d_dzeta - gzeta)}) / scale_g;
    worst_value = std::max(worst_value, e_value);
    worst_gradient = std::max(worst_gradient, e_gradient);
    INFO("nu = " << nu << " d = " << d << " X = " << X << " z = " << z << " zeta = " << zeta << ": value error "
                 << e_value << ", gradient error " << e_gradient);
    // the project's bar: 1e-9 of those scales (the measured maximum is in docs/accuracy.md)
    CHECK(e_value <= 1e-9);
    CHECK(e_gradient <= 1e-9);
  }
  INFO("worst value error " << worst_value << ", worst gradient error " << worst_gradient);
  CHECK(worst_value <= 1e-9);
}

namespace {
struct FdCase {
  double nu, depth;
};
const FdCase fd_cases[] = {{1e-3, 1.0}, {0.05, 2.0}, {1.0, 1.0}, {2.5, 2.0}, {30.0, 1.0}, {1e3, 1.0}};
}  // namespace

TEST_CASE("FiniteDepthGreen2D is reciprocal and even in x - xi", "[green][property]")
{
  for (const auto& c : fd_cases) {
    const FiniteDepthGreen2D g(c.nu, c.depth);
    const double d = c.depth;
    for (const double R : {0.0, 0.01 * d, 0.3 * d, 0.5 * d, 2.0 * d})
      for (const double z : {0.0, -0.4 * d, -d})
        for (const double zeta : {-0.1 * d, -0.75 * d, -d}) {
          if (R == 0.0 && z == zeta) continue;
          const GreenValue<double> pq = g.evaluate(R, z, zeta), qp = g.evaluate(-R, zeta, z);
          const double scale = std::max({std::abs(pq.value), c.nu, 1.0 / d});
          INFO("nu = " << c.nu << " R = " << R << " z = " << z << " zeta = " << zeta);
          // symmetric formulas evaluated in a different order: rounding of the O(1) terms
          CHECK(std::abs(pq.value - qp.value) <= 1e-13 * scale);
          CHECK(std::abs(pq.d_dz - qp.d_dzeta) <= 1e-12 * std::max(gradient_norm(pq), c.nu * c.nu));
        }
  }
}

TEST_CASE("FiniteDepthGreen2D satisfies dG/dz = nu G on z = 0 and dG/dz = 0 on z = -d", "[green][property]")
{
  for (const auto& c : fd_cases) {
    const FiniteDepthGreen2D g(c.nu, c.depth);
    const double d = c.depth;
    for (const double R : {0.003 * d, 0.2 * d, -0.49 * d, 0.51 * d, 3.0 * d})
      for (const double zeta : {-0.05 * d, -0.5 * d, -0.95 * d}) {
        INFO("nu = " << c.nu << " d = " << d << " R = " << R << " zeta = " << zeta);
        const GreenValue<double> top = g.evaluate(R, 0.0, zeta);
        // analytic gradient: the O(1/r) terms cancel; 1e-10 of the scale covers the integral form's rounding
        const double scale = std::max({gradient_norm(top), c.nu * std::abs(top.value), c.nu * c.nu, 1.0 / (d * d)});
        CHECK(std::abs(top.d_dz - c.nu * top.value) <= 1e-10 * scale);
        const GreenValue<double> bottom = g.evaluate(R, -d, zeta);
        CHECK(std::abs(bottom.d_dz) <= 1e-10 * std::max({gradient_norm(bottom), c.nu * c.nu, 1.0 / (d * d)}));
        // by one-sided fourth-order differences (h = d/2000: truncation ~ (h/r)⁴ relative)
        const double h = 5e-4 * d * std::min(1.0, 1.0 / (c.nu * d));
        auto G = [&](double z) { return g.evaluate(R, z, zeta).value; };
        const C fd_top = (25.0 * G(0.0) - 48.0 * G(-h) + 36.0 * G(-2 * h) - 16.0 * G(-3 * h) + 3.0 * G(-4 * h)) / (12.0 * h);
        CHECK(std::abs(fd_top - c.nu * top.value) <= 1e-6 * scale);
        const C fd_bottom = (-25.0 * G(-d) + 48.0 * G(-d + h) - 36.0 * G(-d + 2 * h) + 16.0 * G(-d + 3 * h) - 3.0 * G(-d + 4 * h)) /
                            (12.0 * h);
        CHECK(std::abs(fd_bottom) <= 1e-6 * std::max({gradient_norm(bottom), c.nu * c.nu, 1.0 / (d * d)}));
      }
  }
}

TEST_CASE("FiniteDepthGreen2D is continuous across the switch at |x - xi| = d/2", "[green][property]")
{
  for (const auto& c : fd_cases) {
    const FiniteDepthGreen2D g(c.nu, c.depth);
    const double d = c.depth;
    for (const double z : {0.0, -0.3 * d, -d})
      for (const double zeta : {0.0, -0.6 * d, -d})
        for (const double sign : {1.0, -1.0}) {
          const double R = sign * 0.5 * d;
          const GreenValue<double> a = g.smooth(R, z, zeta), b = g.smooth(std::nextafter(R, 0.0), z, zeta);
          const double sv = std::max({std::abs(a.value), c.nu, 1.0 / d});
          const double sg = std::max({gradient_norm(a), c.nu * c.nu, 1.0 / (d * d)});
          INFO("nu = " << c.nu << " d = " << d << " R = " << R << " z = " << z << " zeta = " << zeta << " jumps "
                       << std::abs(a.value - b.value) / sv << " " << std::abs(a.d_dR - b.d_dR) / sg);
          // the project's bar for a jump between forms: 1e-9 relative
          CHECK(std::abs(a.value - b.value) <= 1e-9 * sv);
          CHECK(std::abs(a.d_dR - b.d_dR) <= 1e-9 * sg);
          CHECK(std::abs(a.d_dz - b.d_dz) <= 1e-9 * sg);
          CHECK(std::abs(a.d_dzeta - b.d_dzeta) <= 1e-9 * sg);
        }
  }
}

TEST_CASE("FiniteDepthGreen2D far away is the outgoing propagating mode", "[green][property]")
{
  for (const auto& c : fd_cases) {
    const FiniteDepthGreen2D g(c.nu, c.depth);
    const double d = c.depth, k = g.wavenumber();
    for (const double z : {0.0, -0.5 * d})
      for (const double zeta : {-0.2 * d, -d}) {
        const double R = 30.0 * d;  // evanescent modes e^{−κ1 R} < e^{−47}
        const double C0 = 1.0 / (k * d + std::sinh(k * d) * std::cosh(k * d));
        const C expected = 2.0 * cfebi::pi * C(0, 1) * C0 * std::cosh(k * (z + d)) * std::cosh(k * (zeta + d)) *
                           std::exp(C(0, k * R));
        if (!std::isfinite(std::abs(expected))) continue;  // cosh overflow of this check's naive formula
        const C G = g.evaluate(R, z, zeta).value;
        INFO("nu = " << c.nu << " z = " << z << " zeta = " << zeta);
        // plus the evanescent modes left at R = 30d (2π Σ e^{−κ_m R}/(κ_m d) < 4 e^{−15π} ≈ 1e-20) and the
        // rounding of evaluate = S + (series − S), a few ulp of |S| ≈ ln(R³/d³) ≈ 10: 1e-14
        CHECK(std::abs(G - expected) <= 1e-12 * std::abs(expected) + 1e-14);
      }
  }
}

TEST_CASE("FiniteDepthGreen2D rejects bad arguments, naming them", "[green][errors]")
{
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(FiniteDepthGreen2D(0.0, 1.0), Contains("nu = 0"));
  CHECK_THROWS_WITH(FiniteDepthGreen2D(1.0, -1.0), Contains("water depth = -1"));
  CHECK_THROWS_WITH(FiniteDepthGreen2D(1.0, std::nan("")), Contains("water depth = nan"));
  CHECK_THROWS_WITH(FiniteDepthGreen2D(1.0, std::numeric_limits<double>::infinity()), Contains("water depth = inf"));
  const FiniteDepthGreen2D g(1.0, 2.0);
  CHECK_THROWS_WITH(g.evaluate(1.0, -2.5, -1.0), Contains("field point z = -2.5"));
  CHECK_THROWS_WITH(g.evaluate(1.0, -1.0, 0.1), Contains("source point zeta = 0.1"));
  CHECK_THROWS_WITH(g.evaluate(std::nan(""), -1.0, -1.0), Contains("R = x - xi = nan"));
  CHECK_THROWS_WITH(g.evaluate(0.0, -1.0, -1.0), Contains("coincides with the source point"));
  CHECK_THROWS_WITH(g.smooth(0.0, 0.0, 0.0), Contains("coincide on the free surface"));
  CHECK(std::isfinite(g.smooth(0.0, -2.0, -2.0).value.real()));  // both on the seabed: G − S is finite
}
