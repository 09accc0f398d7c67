#include <cfebi/core/constants.hpp>
#include <cfebi/special/bessel.hpp>
#include <cfebi/special/expint.hpp>
#include <cfebi/special/struve.hpp>

#include "accuracy.hpp"
#include "support/tolerance.hpp"
#include "support/read_table.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>

using namespace cfebi::special;
using cfebi::test::ErrorStats;

namespace {

// The project's bar: max relative error 1e-14 (absolute on the amplitude scale near zeros).
constexpr double bar = 1e-14;
constexpr double smallest_normal = std::numeric_limits<double>::min();
const std::vector<double> edges{0.0, 1e-3, 2.0, 8.0, 10.0, 100.0, 1e4, 1e7};

/// Relative error, or relative to max(|f|, envelope) once x is near or past the function's first
/// zero ("absolute near zeros", on the scale of the local amplitude M = √(J² + Y²)).
double error_measure(double got, double expected, double envelope)
{
  if (std::isinf(expected)) return got == expected ? 0.0 : std::numeric_limits<double>::infinity();
  return std::abs(got - expected) / std::max(std::abs(expected), envelope);
}

void check_column(const cfebi::test::Table& table, const char* name, const std::function<double(double)>& f,
                  double first_zero = std::numeric_limits<double>::infinity(), const char* envelope_column = nullptr,
                  bool envelope_from_asymptotics = false)
{
  const std::size_t col = table.column(name);
  const std::size_t env = envelope_column ? table.column(envelope_column) : 0;
  ErrorStats stats(name, edges);
  for (const auto& row : table.rows) {
    const double x = row[0];
    const double expected = row[col];
    const double got = f(x);
    if (std::abs(expected) < smallest_normal) {
      // Subnormal or underflowed reference: relative accuracy is not defined; the result must be
      // as tiny (within the subnormal range).
      INFO(name << "(" << x << ") = " << got << ", expected " << expected);
      CHECK(std::abs(got) < 4 * smallest_normal);
      continue;
    }
    double envelope = 0.0;
    if (x > first_zero) {
      envelope = envelope_column ? row[env] : 0.0;
      if (envelope_from_asymptotics) envelope = std::sqrt(2.0 / (cfebi::pi * x));
    }
    const double error = error_measure(got, expected, envelope);
    stats.add(x, error);
    if (!(error <= bar)) {
      INFO(name << "(" << std::setprecision(17) << x << ") = " << got << ", expected " << expected
                << ", error " << error);
      CHECK(error <= bar);
    }
  }
  stats.print(first_zero < 1e300 ? "rel. to max(|f|, M) past 1st zero" : "relative");
  INFO(name << ": max error " << stats.overall_max());
  CHECK(stats.overall_max() <= bar);
}

}  // namespace

TEST_CASE("J0, J1, Y0, Y1 match mpmath to 1e-14 from 1e-300 to 1e6", "[special][reference]")
{
  const auto table = cfebi::test::read_table("special_bessel_jy.csv");
    // J0, J1 keep their relative accuracy through their first zero (it is divided out of the
  // fit); Y0, Y1 are measured on the amplitude from 0.95 × their first zero (0.8936, 2.1971).
  check_column(table, "j0", [](double x) { return bessel_j0(x); }, 2.4048, "m0");
  check_column(table, "j1", [](double x) { return bessel_j1(x); }, 3.8317, "m1");
  check_column(table, "y0", [](double x) { return bessel_y0(x); }, 0.95 * 0.8936, "m0");
  check_column(table, "y1", [](double x) { return bessel_y1(x); }, 0.95 * 2.1971, "m1");
  // H0⁽¹⁾ = J0 + iY0 and the parity of J
  for (const auto& row : table.rows) {
    const auto h = hankel_h0(row[0]);
    CHECK(h.real() == bessel_j0(row[0]));
    CHECK(h.imag() == bessel_y0(row[0]));
    CHECK(bessel_j0(-row[0]) == bessel_j0(row[0]));
    CHECK(bessel_j1(-row[0]) == -bessel_j1(row[0]));
    const auto h1 = hankel_h1(row[0]);
    CHECK(h1.real() == bessel_j1(row[0]));
    CHECK(h1.imag() == bessel_y1(row[0]));
  }
}

TEST_CASE("J0, J1 keep their relative accuracy through their zeros below 8", "[special][reference]")
{
  // Their zeros j01, j02, j11, j12 are divided out of the fit and multiplied back as
  // double-double factors: pure relative error, also at the doubles nearest the zeros.
  const auto table = cfebi::test::read_table("special_bessel_jy.csv");
  double worst0 = 0.0, worst1 = 0.0;
  for (const auto& row : table.rows) {
    if (row[0] > 8.0) continue;
    worst0 = std::max(worst0, std::abs(bessel_j0(row[0]) - row[1]) / std::abs(row[1]));
    worst1 = std::max(worst1, std::abs(bessel_j1(row[0]) - row[2]) / std::abs(row[2]));
  }
  INFO("max relative error on (0, 8]: J0 " << worst0 << ", J1 " << worst1);
  CHECK(worst0 <= bar);
  CHECK(worst1 <= bar);
}

TEST_CASE("I0, I1, K0, K1 and their scaled forms match mpmath to 1e-14", "[special][reference]")
{
  const auto table = cfebi::test::read_table("special_bessel_ik.csv");
  check_column(table, "i0", [](double x) { return bessel_i0(x); });
  check_column(table, "i1", [](double x) { return bessel_i1(x); });
  check_column(table, "i0e", [](double x) { return bessel_i0e(x); });
  check_column(table, "i1e", [](double x) { return bessel_i1e(x); });
  check_column(table, "k0", [](double x) { return bessel_k0(x); });
  check_column(table, "k1", [](double x) { return bessel_k1(x); });
  check_column(table, "k0e", [](double x) { return bessel_k0e(x); });
  check_column(table, "k1e", [](double x) { return bessel_k1e(x); });
  for (const auto& row : table.rows) {
    CHECK(bessel_i0(-row[0]) == bessel_i0(row[0]));
    CHECK(bessel_i1(-row[0]) == -bessel_i1(row[0]));
    CHECK(bessel_i1e(-row[0]) == -bessel_i1e(row[0]));
  }
}

TEST_CASE("Struve H0, H1 match mpmath to 1e-14", "[special][reference]")
{
  const auto table = cfebi::test::read_table("special_struve.csv");
  // H0 has zeros from x = 4.3332 on (it follows Y0): measured on the amplitude √(2/πx) from
  // 0.95 × its first zero
  check_column(table, "h0", [](double x) { return struve_h0(x); }, 0.95 * 4.3332, nullptr, true);
  check_column(table, "h1", [](double x) { return struve_h1(x); });
  // H_n − Y_n without cancellation (positive, smooth): relative
  check_column(table, "h0my0", [](double x) { return struve_h0_minus_y0(x); });
  check_column(table, "h1my1", [](double x) { return struve_h1_minus_y1(x); });
  for (const auto& row : table.rows) {
    CHECK(struve_h0(-row[0]) == -struve_h0(row[0]));
    CHECK(struve_h1(-row[0]) == struve_h1(row[0]));
  }
}

TEST_CASE("exponential integrals E1, Ei match mpmath to 1e-14", "[special][reference]")
{
  const auto table = cfebi::test::read_table("special_expint.csv");
  check_column(table, "e1", [](double x) { return expint_e1(x); });
  check_column(table, "e1e", [](double x) { return expint_e1_scaled(x); });
  check_column(table, "ei", [](double x) { return expint_ei(x); });
  check_column(table, "eim", [](double x) { return expint_ei(-x); });
}

TEST_CASE("scalar pairs K0_K1, J0_Y0, J1_Y1 equal the single functions", "[special][property]")
{
  for (double x = 1e-300; x < 1e6; x *= 1.07) {
    double k0 = 0, k1 = 0, j0 = 0, y0 = 0, j1 = 0, y1 = 0;
    bessel_k0_k1(x, k0, k1);
    bessel_j0_y0(x, j0, y0);
    bessel_j1_y1(x, j1, y1);
    INFO("x = " << x);
    // the same kernels in the same order: bitwise equal
    CHECK(k0 == bessel_k0(x));
    CHECK(k1 == bessel_k1(x));
    CHECK(j0 == bessel_j0(x));
    CHECK(y0 == bessel_y0(x));
    CHECK(j1 == bessel_j1(x));
    CHECK(y1 == bessel_y1(x));
  }
  double k0 = 0, k1 = 0;
  bessel_k0_k1(0.0, k0, k1);
  CHECK((std::isinf(k0) && std::isinf(k1)));
  CHECK_THROWS_AS(bessel_k0_k1(-1.0, k0, k1), cfebi::invalid_argument);
}

TEST_CASE("derivative identities K0 to K1, J0 to J1, Y0 to Y1, I0 to I1 by centred differences",
          "[special][property]")
{
  // Fourth-order centred difference, h = 1e-3: truncation (h⁴/30)|f⁽⁵⁾| ≲ 1e-13, rounding
  // 1.5 ε |f| / h ≈ 3e-13 |f|; tolerance 1e-9 relative (absolute 1e-10 for J, Y, whose
  // derivatives vanish at the zeros of J1, Y1).
  auto d = [](double (*f)(double), double x) {
    const double h = 1e-3;
    return (f(x - 2 * h) - 8 * f(x - h) + 8 * f(x + h) - f(x + 2 * h)) / (12 * h);
  };
  for (double x : {0.3, 1.0, 1.9, 2.1, 5.0, 7.9, 8.1, 20.0, 60.0}) {
    INFO("x = " << x);
    CFEBI_CHECK_CLOSE(d(bessel_k0, x), -bessel_k1(x), 1e-9, 0.0);
    CFEBI_CHECK_CLOSE(d(bessel_j0, x), -bessel_j1(x), 1e-9, 1e-10);
    CFEBI_CHECK_CLOSE(d(bessel_y0, x), -bessel_y1(x), 1e-9, 1e-10);
    CFEBI_CHECK_CLOSE(d(bessel_i0, x), bessel_i1(x), 1e-9, 0.0);
  }
}

TEST_CASE("special functions: limits at 0 and infinity", "[special][property]")
{
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(bessel_j0(0.0) == 1.0);
  CHECK(bessel_j1(0.0) == 0.0);
  CHECK(bessel_y0(0.0) == -inf);
  CHECK(bessel_y1(0.0) == -inf);
  CHECK(bessel_k0(0.0) == inf);
  CHECK(bessel_k1(0.0) == inf);
  CHECK(bessel_i0(0.0) == 1.0);
  CHECK(bessel_j0(inf) == 0.0);
  CHECK(bessel_y1(inf) == 0.0);
  CHECK(bessel_k0(inf) == 0.0);
  CHECK(bessel_k1e(inf) == 0.0);
  CHECK(bessel_i0(inf) == inf);
  CHECK(bessel_i1(-inf) == -inf);
  CHECK(bessel_i0e(inf) == 0.0);
  CHECK(struve_h0(inf) == 0.0);
  CHECK(struve_h1(inf) == 2.0 / cfebi::pi);
  CHECK(expint_e1(0.0) == inf);
  CHECK(expint_e1(inf) == 0.0);
  CHECK(expint_ei(0.0) == -inf);
  CHECK(expint_ei(inf) == inf);
  CHECK(expint_ei(-inf) == 0.0);
}

TEST_CASE("special functions reject NaN and arguments outside their domain", "[special][errors]")
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(bessel_j0(nan), Contains("bessel_j0") && Contains("NaN"));
  CHECK_THROWS_AS(bessel_j1(nan), cfebi::invalid_argument);
  CHECK_THROWS_WITH(bessel_y0(-1.0), Contains("bessel_y0") && Contains("-1"));
  CHECK_THROWS_AS(bessel_y1(nan), cfebi::invalid_argument);
  CHECK_THROWS_AS(bessel_k0(-0.5), cfebi::invalid_argument);
  CHECK_THROWS_AS(bessel_k1(nan), cfebi::invalid_argument);
  CHECK_THROWS_AS(bessel_k0e(-0.5), cfebi::invalid_argument);
  CHECK_THROWS_AS(bessel_i0(nan), cfebi::invalid_argument);
  CHECK_THROWS_AS(hankel_h0(0.0), cfebi::invalid_argument);
  CHECK_THROWS_AS(struve_h0(nan), cfebi::invalid_argument);
  CHECK_THROWS_AS(struve_h1(nan), cfebi::invalid_argument);
  CHECK_THROWS_WITH(expint_e1(-2.0), Contains("expint_e1"));
  CHECK_THROWS_AS(expint_ei(nan), cfebi::invalid_argument);
}
