// Batch special functions: every lane against the scalar function on dense sweeps (regions
// mixed inside batches), against the mpmath tables, and NaN / ±∞ / domain lanes.
// Compiled twice: for the native instruction set and for AVX2+FMA (CFEBI_SIMD_LABEL names it).
#include <cfebi/core/constants.hpp>
#include <cfebi/simd/batch.hpp>
#include <cfebi/special/arrays.hpp>
#include <cfebi/special/bessel.hpp>
#include <cfebi/special/bessel_batch.hpp>
#include <cfebi/special/expint.hpp>
#include <cfebi/special/expint_batch.hpp>
#include <cfebi/special/struve.hpp>
#include <cfebi/special/struve_batch.hpp>

#include "support/read_table.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <limits>
#include <random>
#include <vector>

#ifndef CFEBI_SIMD_LABEL
#define CFEBI_SIMD_LABEL "native"
#define CFEBI_SIMD_TAG "[native]"
#endif

using namespace cfebi::special;
namespace simd = cfebi::simd;
using Batch = simd::Batch<>;
constexpr std::size_t W = simd::width<>;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

/// Batch against scalar, relative (J/Y on their envelopes). The two share kernels and
/// coefficients and differ only in xsimd's exp/log/sin/cos/sqrt against glibc's (each ≤ 1 ulp
/// here, measured) and in where the compiler contracts a·b + c into an FMA, amplified by the
/// cancellation of the fitted forms: ≤ 2.1e-15 (9.4 ε) measured in Release, so 16 ε. A sanitizer
/// build (-O1 and instrumentation) contracts other expressions: 3.9e-15 (18 ε) measured there, at
/// J0 just below x = 8 where its rational form cancels, so 32 ε. Accuracy itself is the separate
/// test against the mpmath tables (1e-14 = 45 ε), in every build.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_UNDEFINED__)
constexpr double lane_tolerance = 32 * eps;
#else
constexpr double lane_tolerance = 16 * eps;
#endif

bool lanes_agree(double batch, double scalar)
{
  return batch == scalar || std::abs(batch - scalar) <= lane_tolerance * std::abs(scalar);
}

/// x values: log sweep 1e-300..1e6, linear sweeps with fine steps over every switch region,
/// then the same values in a random order so that batches mix regions.
std::vector<double> sweep(bool with_negative)
{
  std::vector<double> xs;
  for (int i = 0; i <= 6000; ++i) xs.push_back(std::pow(10.0, -300.0 + 306.0 * i / 6000.0));
  for (int i = 1; i <= 40 * 512; ++i) xs.push_back(i / 512.0);
  for (double b : {0.25, 0.5, 1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 24.0})
    for (int k = 1; k <= 52; ++k) {
      xs.push_back(std::ldexp(b, 0) * (1 + std::ldexp(1.0, -k)));
      xs.push_back(std::ldexp(b, 0) * (1 - std::ldexp(1.0, -k)));
      xs.push_back(b);
    }
  std::vector<double> shuffled = xs;
  std::mt19937_64 rng(20261213);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  xs.insert(xs.end(), shuffled.begin(), shuffled.end());
  if (with_negative) {
    const std::size_t n = xs.size();
    for (std::size_t i = 0; i < n; i += 3) xs.push_back(-xs[i]);
    std::shuffle(xs.begin() + static_cast<long>(n), xs.end(), rng);
  }
  while (xs.size() % W) xs.push_back(1.0);
  return xs;
}

/// Envelope for the functions with zeros (J, Y, H0): √(J_n² + Y_n²) from the scalar functions
/// past 0.95 × the first zero, else 0 (pure relative).
double envelope(int order, double first_zero, double x)
{
  const double ax = std::abs(x);
  if (!(ax > first_zero)) return 0.0;
  double j = 0, y = 0;
  if (order == 0) bessel_j0_y0(ax, j, y); else bessel_j1_y1(ax, j, y);
  return std::hypot(j, y);
}

struct Case {
  const char* name;
  std::function<double(double)> scalar;
  std::function<Batch(const Batch&)> batch;
  bool negative_allowed;
  int order = -1;  // ≥ 0: measured on the envelope of order `order` past first_zero
  double first_zero = 0.0;
};

void compare_lanes(const Case& c, double tolerance)
{
  const auto xs = sweep(c.negative_allowed);
  double worst = 0.0, worst_x = 0.0;
  long failures = 0;
  for (std::size_t i = 0; i < xs.size(); i += W) {
    const Batch got = c.batch(simd::load(&xs[i]));
    for (std::size_t l = 0; l < W; ++l) {
      const double x = xs[i + l];
      const double expected = c.scalar(x);
      const double value = simd::lane(got, l);
      double error;
      if (std::isinf(expected) || expected == 0.0) {
        error = value == expected ? 0.0 : std::numeric_limits<double>::infinity();
      } else if (std::abs(expected) < std::numeric_limits<double>::min()) {
        error = std::abs(value - expected) <= std::numeric_limits<double>::min() ? 0.0 : 1.0;
      } else {
        const double env = c.order >= 0 ? envelope(c.order, c.first_zero, x) : 0.0;
        error = std::abs(value - expected) / std::max(std::abs(expected), env);
      }
      if (!(error <= worst)) {
        worst = error;
        worst_x = x;
      }
      if (!(error <= tolerance) && failures++ < 5) {
        INFO(c.name << "(" << std::setprecision(17) << x << "): batch " << value << ", scalar " << expected);
        CHECK(error <= tolerance);
      }
    }
  }
  INFO(c.name << " [" << simd::arch_name() << "]: max batch-vs-scalar error " << worst << " at x = "
              << std::setprecision(17) << worst_x << " over " << xs.size() << " lanes");
  CHECK(failures == 0);
  CHECK(worst <= tolerance);
  if (std::getenv("CFEBI_PRINT_ACCURACY"))
    std::printf("| %s | %s | %zu | %.2e |\n", c.name, simd::arch_name(), xs.size(), worst);
}

std::vector<Case> cases()
{
  auto pos = [](double (*f)(double)) { return [f](double x) { return f(x); }; };
  return {
      {"J0", pos(bessel_j0), [](const Batch& x) { return bessel_j0(x); }, true, 0, 2.4048},
      {"J1", pos(bessel_j1), [](const Batch& x) { return bessel_j1(x); }, true, 1, 3.8317},
      {"Y0", pos(bessel_y0), [](const Batch& x) { return bessel_y0(x); }, false, 0, 0.95 * 0.8936},
      {"Y1", pos(bessel_y1), [](const Batch& x) { return bessel_y1(x); }, false, 1, 0.95 * 2.1971},
      {"I0", pos(bessel_i0), [](const Batch& x) { return bessel_i0(x); }, true},
      {"I1", pos(bessel_i1), [](const Batch& x) { return bessel_i1(x); }, true},
      {"I0e", pos(bessel_i0e), [](const Batch& x) { return bessel_i0e(x); }, true},
      {"I1e", pos(bessel_i1e), [](const Batch& x) { return bessel_i1e(x); }, true},
      {"K0", pos(bessel_k0), [](const Batch& x) { return bessel_k0(x); }, false},
      {"K1", pos(bessel_k1), [](const Batch& x) { return bessel_k1(x); }, false},
      {"K0e", pos(bessel_k0e), [](const Batch& x) { return bessel_k0e(x); }, false},
      {"K1e", pos(bessel_k1e), [](const Batch& x) { return bessel_k1e(x); }, false},
      {"H0 (Struve)", pos(struve_h0), [](const Batch& x) { return struve_h0(x); }, true, 0, 0.95 * 4.3332},
      {"H1 (Struve)", pos(struve_h1), [](const Batch& x) { return struve_h1(x); }, true},
      {"H0 - Y0", pos(struve_h0_minus_y0), [](const Batch& x) { return struve_h0_minus_y0(x); }, false},
      {"H1 - Y1", pos(struve_h1_minus_y1), [](const Batch& x) { return struve_h1_minus_y1(x); }, false},
      {"E1", pos(expint_e1), [](const Batch& x) { return expint_e1(x); }, false},
      {"E1 scaled", pos(expint_e1_scaled), [](const Batch& x) { return expint_e1_scaled(x); }, false},
      {"Ei", pos(expint_ei), [](const Batch& x) { return expint_ei(x); }, true},
  };
}

}  // namespace

TEST_CASE("batch special functions equal the scalar ones lane by lane (" CFEBI_SIMD_LABEL ")",
          "[special][simd]" CFEBI_SIMD_TAG)
{
  for (const auto& c : cases()) {
    SECTION(c.name) { compare_lanes(c, lane_tolerance); }
  }
}

TEST_CASE("batch K0/K1 and J/Y pairs equal the single functions (" CFEBI_SIMD_LABEL ")", "[special][simd]" CFEBI_SIMD_TAG)
{
  const auto xs = sweep(false);
  for (std::size_t i = 0; i < xs.size(); i += W) {
    const Batch x = simd::load(&xs[i]);
    Batch k0, k1, j0, y0, j1, y1;
    bessel_k0_k1(x, k0, k1);
    bessel_j0_y0(x, j0, y0);
    bessel_j1_y1(x, j1, y1);
    // the same expressions evaluated in the same order: bitwise equal
    CHECK(xsimd::all(k0 == bessel_k0(x)));
    CHECK(xsimd::all(k1 == bessel_k1(x)));
    CHECK(xsimd::all(j0 == bessel_j0(x)));
    CHECK(xsimd::all(y0 == bessel_y0(x)));
    CHECK(xsimd::all(j1 == bessel_j1(x)));
    CHECK(xsimd::all(y1 == bessel_y1(x)));
  }
}

TEST_CASE("batch special functions: NaN propagates lane-wise, limits at 0 and infinity ("
          CFEBI_SIMD_LABEL ")", "[special][simd]" CFEBI_SIMD_TAG)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> in(W, 3.0);
  in[0] = nan;
  if (W > 2) in[2] = 0.5;
  const Batch x = simd::load(in.data());
  for (const auto& c : cases()) {
    const Batch r = c.batch(x);
    INFO(c.name);
    CHECK(std::isnan(simd::lane(r, 0)));
    for (std::size_t l = 1; l < W; ++l) CHECK(lanes_agree(simd::lane(r, l), c.scalar(in[l])));
  }
  auto at = [](const Batch& b) { return simd::lane(b, 0); };
  const Batch zero(0.0), infinity(inf), minus(-1.0);
  CHECK(at(bessel_j0(zero)) == 1.0);
  CHECK(at(bessel_y0(zero)) == -inf);
  CHECK(at(bessel_y1(zero)) == -inf);
  CHECK(at(bessel_k0(zero)) == inf);
  CHECK(at(bessel_k1(zero)) == inf);
  CHECK(at(bessel_k1e(zero)) == inf);
  CHECK(at(bessel_j0(infinity)) == 0.0);
  CHECK(at(bessel_y1(infinity)) == 0.0);
  CHECK(at(bessel_k0(infinity)) == 0.0);
  CHECK(at(bessel_i0(infinity)) == inf);
  CHECK(at(bessel_i1(-infinity)) == -inf);
  CHECK(at(struve_h0(infinity)) == 0.0);
  CHECK(at(struve_h1(infinity)) == 2.0 / cfebi::pi);
  CHECK(at(expint_e1(zero)) == inf);
  CHECK(at(expint_e1(infinity)) == 0.0);
  CHECK(at(expint_ei(zero)) == -inf);
  CHECK(at(expint_ei(infinity)) == inf);
  // outside the domain: NaN where the scalar function throws
  CHECK(std::isnan(at(bessel_y0(minus))));
  CHECK(std::isnan(at(bessel_y1(minus))));
  CHECK(std::isnan(at(bessel_k0(minus))));
  CHECK(std::isnan(at(bessel_k1(minus))));
  CHECK(std::isnan(at(expint_e1(minus))));
}

TEST_CASE("batch K0, K1, I0, J0, J1, Y0, Y1 match the mpmath tables to 1e-14 (" CFEBI_SIMD_LABEL ")",
          "[special][simd][reference]" CFEBI_SIMD_TAG)
{
  // Same bar and measure as the scalar reference test (1e-14).
  const auto ik = cfebi::test::read_table("special_bessel_ik.csv");
  const auto jy = cfebi::test::read_table("special_bessel_jy.csv");
  auto run = [](const cfebi::test::Table& t, const char* column, auto f, const char* env_column, double first_zero) {
    const std::size_t col = t.column(column);
    const std::size_t env = env_column ? t.column(env_column) : 0;
    double worst = 0.0;
    for (std::size_t i = 0; i + W <= t.rows.size(); i += W) {
      std::vector<double> xs(W);
      for (std::size_t l = 0; l < W; ++l) xs[l] = t.rows[i + l][0];
      const Batch r = f(simd::load(xs.data()));
      for (std::size_t l = 0; l < W; ++l) {
        const auto& row = t.rows[i + l];
        const double expected = row[col];
        if (std::abs(expected) < std::numeric_limits<double>::min()) continue;
        const double scale = std::max(std::abs(expected), row[0] > first_zero && env_column ? row[env] : 0.0);
        worst = std::max(worst, std::abs(simd::lane(r, l) - expected) / scale);
      }
    }
    INFO(column << " batch vs mpmath: " << worst);
    CHECK(worst <= 1e-14);
  };
  run(ik, "k0", [](const Batch& x) { return bessel_k0(x); }, nullptr, 0.0);
  run(ik, "k1", [](const Batch& x) { return bessel_k1(x); }, nullptr, 0.0);
  run(ik, "i0", [](const Batch& x) { return bessel_i0(x); }, nullptr, 0.0);
  run(jy, "j0", [](const Batch& x) { return bessel_j0(x); }, "m0", 2.4048);
  run(jy, "y0", [](const Batch& x) { return bessel_y0(x); }, "m0", 0.95 * 0.8936);
  run(jy, "j1", [](const Batch& x) { return bessel_j1(x); }, "m1", 3.8317);
  run(jy, "y1", [](const Batch& x) { return bessel_y1(x); }, "m1", 0.95 * 2.1971);
}

TEST_CASE("array front ends: any length, tail padded, equal to the scalar functions (" CFEBI_SIMD_LABEL ")",
          "[special][simd]" CFEBI_SIMD_TAG)
{
  for (std::size_t n : {std::size_t{0}, std::size_t{1}, W - 1, W, W + 1, 3 * W + 2, std::size_t{1000}}) {
    std::vector<double> x(n), k0(n), k1(n), j0(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = 0.01 + 0.37 * static_cast<double>(i);
    bessel_k0_k1(x, k0, k1);
    evaluate(x, j0, [](const auto& v) { return bessel_j0(v); });
    for (std::size_t i = 0; i < n; ++i) {
      INFO("n = " << n << ", i = " << i);
      // tolerance as in the lane-by-lane test (J0 on its envelope: no zero here below 2.4)
      CHECK(std::abs(k0[i] - bessel_k0(x[i])) <= lane_tolerance * bessel_k0(x[i]));
      CHECK(std::abs(k1[i] - bessel_k1(x[i])) <= lane_tolerance * bessel_k1(x[i]));
      CHECK(std::abs(j0[i] - bessel_j0(x[i])) <= lane_tolerance * std::max(std::abs(bessel_j0(x[i])), envelope(0, 2.4048, x[i])));
    }
  }
  std::vector<double> x(5), out(4);
  CHECK_THROWS_AS(evaluate(x, out, [](const auto& v) { return bessel_k0(v); }), cfebi::invalid_argument);
  CHECK_THROWS_AS(bessel_k0_k1(x, out, out), cfebi::invalid_argument);
}
