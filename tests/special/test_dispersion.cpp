#include <cfebi/special/dispersion.hpp>

#include "support/read_table.hpp"
#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace cfebi::special;

namespace {
constexpr double eps = std::numeric_limits<double>::epsilon();
}

TEST_CASE("wavenumber and evanescent wavenumbers match mpmath for nu*d from 1e-6 to 1e4",
          "[special][reference]")
{
  const auto table = cfebi::test::read_table("special_dispersion.csv");
  double worst_k = 0.0, worst_km = 0.0;
  for (const auto& row : table.rows) {
    const double a = row[0];
    const int m = static_cast<int>(row[1]);
    const double x = row[2];
    // Same a at two depths: the root scales as x/d; depth 1 is exact, depth 3 adds a rounding.
    for (const double depth : {1.0, 3.0}) {
      const double nu = a / depth;
      const double expected = x / depth;
      const double got = m == 0 ? wavenumber(nu, depth) : evanescent_wavenumber(nu, depth, m);
      const double error = std::abs(got - expected) / expected;
      (m == 0 ? worst_k : worst_km) = std::max(m == 0 ? worst_k : worst_km, error);
      INFO("a = " << a << ", m = " << m << ", depth = " << depth);
      // The project's bar, 1e-15 relative (4.5 ulp): the roots are well conditioned (file comment
      // of dispersion.hpp) and ν = a/d itself carries up to ½ ulp.
      CFEBI_CHECK_CLOSE(got, expected, 1e-15, 0.0);
    }
  }
  WARN("max relative error: k " << worst_k << ", k_m " << worst_km);
}

TEST_CASE("the roots satisfy the dispersion relation and lie in their brackets",
          "[special][property]")
{
  for (double a = 1e-300; a < 1e300; a *= 7.3) {
    const double k = wavenumber(a, 1.0);
    CHECK(k > 0.0);
    CHECK(std::isfinite(k));
    if (a > 1e-250 && a < 1e250) CFEBI_CHECK_CLOSE(k * std::tanh(k), a, 8 * eps, 0.0);
    const auto km = evanescent_wavenumbers(a, 1.0, 20);
    for (int m = 1; m <= 20; ++m) {
      const double x = km[m - 1];
      INFO("a = " << a << ", m = " << m);
      // Open interval in exact arithmetic; at the extremes the root rounds onto its end.
      CHECK(x >= (m - 0.5) * cfebi::pi * (1 - eps));
      CHECK(x <= m * cfebi::pi * (1 + eps));
    }
  }
}

TEST_CASE("extremes: shallow water k d ~ sqrt(nu d), deep water k = nu", "[special][property]")
{
  // x tanh x = a, x = √a (1 + a/6 + O(a²)) for small a: relative error of the two-term form a²
  const double a = 1e-10;
  CFEBI_CHECK_CLOSE(wavenumber(a, 1.0), std::sqrt(a) * (1.0 + a / 6.0), 2 * eps, 0.0);
  CFEBI_CHECK_CLOSE(wavenumber(1e3, 10.0), 1e3, eps, 0.0);
  CHECK(wavenumber(2.5, std::numeric_limits<double>::infinity()) == 2.5);
  // k_m d = mπ − a/(mπ) + O(a²) for small a
  CFEBI_CHECK_CLOSE(evanescent_wavenumber(1e-12, 1.0, 3), 3 * cfebi::pi - 1e-12 / (3 * cfebi::pi),
                    eps, 0.0);
  // k_m d → (m − ½)π + (m − ½)π/a for large a
  const double big = 1e12;
  CFEBI_CHECK_CLOSE(evanescent_wavenumber(big, 1.0, 2),
                    1.5 * cfebi::pi * (1.0 + 1.0 / big), 2 * eps, 0.0);
}

TEST_CASE("group velocity: shallow sqrt(g d), deep g/(2 omega)", "[special][property]")
{
  const double g = 9.81;
  CFEBI_CHECK_CLOSE(group_velocity(1.0, std::numeric_limits<double>::infinity(), g), g / 2.0,
                    eps, 0.0);
  // kd = 1e-4: C_g = √(g d)(1 − O((kd)²)); relative (kd)² = 1e-8 → tolerance 1e-7
  const double d = 1.0;
  const double omega = 1e-4 * std::sqrt(g / d);
  CFEBI_CHECK_CLOSE(group_velocity(omega, d, g), std::sqrt(g * d), 1e-7, 0.0);
  // Deep-water limit at finite depth: kd = 100, 2kd/sinh 2kd ~ 1e-85
  CFEBI_CHECK_CLOSE(group_velocity(std::sqrt(100.0 * g), 1.0, g),
                    0.5 * std::sqrt(g / 100.0), 2 * eps, 0.0);
  // C_g = dω/dk: centred difference of ω(k) = √(g k tanh kd); step 1e-5 → error ~1e-10
  const double k = 0.7, h = 1e-5;
  auto w = [&](double kk) { return std::sqrt(g * kk * std::tanh(kk * 2.0)); };
  CFEBI_CHECK_CLOSE(group_velocity(w(k), 2.0, g), (w(k + h) - w(k - h)) / (2 * h), 1e-9, 0.0);
  CFEBI_CHECK_CLOSE(phase_velocity(w(k), 2.0, g), w(k) / k, 4 * eps, 0.0);
}

TEST_CASE("dispersion rejects bad input with a message naming the argument", "[special][errors]")
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(wavenumber(0.0, 1.0), Contains("nu"));
  CHECK_THROWS_WITH(wavenumber(-1.0, 1.0), Contains("nu"));
  CHECK_THROWS_WITH(wavenumber(nan, 1.0), Contains("nu"));
  CHECK_THROWS_WITH(wavenumber(inf, 1.0), Contains("nu"));
  CHECK_THROWS_WITH(wavenumber(1.0, 0.0), Contains("depth"));
  CHECK_THROWS_WITH(wavenumber(1.0, -2.0), Contains("depth"));
  CHECK_THROWS_WITH(wavenumber(1.0, nan), Contains("depth"));
  CHECK_THROWS_AS(evanescent_wavenumber(1.0, 1.0, 0), cfebi::invalid_argument);
  CHECK_THROWS_WITH(evanescent_wavenumbers(1.0, inf, 3), Contains("deep water"));
  CHECK(evanescent_wavenumbers(1.0, inf, 0).empty());
  CHECK_THROWS_AS(evanescent_wavenumbers(1.0, 1.0, -1), cfebi::invalid_argument);
  CHECK_THROWS_WITH(evanescent_wavenumber(nan, 1.0, 1), Contains("wavenumber"));
  CHECK_THROWS_AS(group_velocity(-1.0, 1.0), cfebi::invalid_argument);
}
