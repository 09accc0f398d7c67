// InfiniteDepthGreen with the deep-water table (the default) against the mpmath rows, against the
// untabulated forms on a dense grid over the table's range, evaluate_many against evaluate, and
// the free-surface identity with the tables.
#include <cfebi/green/infinite_depth.hpp>

#include <support/read_table.hpp>
#include <support/tolerance.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

using cfebi::green::GreenValue;
using cfebi::green::InfiniteDepthGreen;
using C = std::complex<double>;

namespace {

using Tab = InfiniteDepthGreen::Tabulation;

// The table's (F, m) fits err by up to 1.5e−10 (value and gradient) of the scale below (measured:
// the grid of the second test case; 1.2e−10 / 9.9e−11 on the mpmath rows; docs/accuracy.md);
// 3e−10 leaves a factor 2 and is under a third of the bar 1e−9.
constexpr double table_tolerance = 3e-10;

// The error measure of docs/accuracy.md on G − S: e_G relative to max(|G − S|, ν), e_∇ to
// max(|∇(G − S)|, ν²).
struct Errors {
  double value, gradient;
};
Errors errors(const GreenValue<double>& v, const GreenValue<double>& ref, double nu)
{
  const double ev = std::abs(v.value - ref.value) / std::max(std::abs(ref.value), nu);
  const double scale = std::max(std::hypot(std::abs(ref.d_dR), std::abs(ref.d_dz), std::abs(ref.d_dzeta)), nu * nu);
  const double eg =
      std::max({std::abs(v.d_dR - ref.d_dR), std::abs(v.d_dz - ref.d_dz), std::abs(v.d_dzeta - ref.d_dzeta)}) / scale;
  return {ev, eg};
}

bool print_accuracy() { return std::getenv("CFEBI_PRINT_ACCURACY") != nullptr; }

bool identical(const GreenValue<double>& a, const GreenValue<double>& b)
{
  return a.value == b.value && a.d_dR == b.d_dR && a.d_dz == b.d_dz && a.d_dzeta == b.d_dzeta;
}

}  // namespace

TEST_CASE("Tabulated InfiniteDepthGreen matches the mpmath table (green_deep.csv)", "[green][reference]")
{
  const auto t = cfebi::test::read_table("green_deep.csv");
  REQUIRE(t.columns.size() == 8);
  REQUIRE(t.rows.size() >= 2000);
  for (const double nu : {1.0, 0.25, 4.0}) {
    const InfiniteDepthGreen g(nu);
    REQUIRE(g.tabulated());
    double worst[2][2] = {{0, 0}, {0, 0}};  // [in table?][value, gradient]
    int n_in = 0;
    for (const auto& row : t.rows) {
      const double R = row[0] / nu, sum = row[1] / nu;
      GreenValue<double> ref;
      ref.value = nu * C(row[2], row[3]);
      ref.d_dR = nu * nu * C(row[4], row[5]);
      ref.d_dz = ref.d_dzeta = nu * nu * C(row[6], row[7]);
      const bool in = row[0] <= InfiniteDepthGreen::tabulated_X && -row[1] <= InfiniteDepthGreen::tabulated_Y;
      n_in += in;
      for (const double z : {sum, 0.5 * sum}) {
        const Errors e = errors(g.smooth(R, z, sum - z), ref, nu);
        worst[in][0] = std::max(worst[in][0], e.value);
        worst[in][1] = std::max(worst[in][1], e.gradient);
        if (e.value > table_tolerance || e.gradient > table_tolerance) {
          INFO("nu = " << nu << " X = " << row[0] << " Y = " << row[1] << " errors " << e.value << " " << e.gradient);
          CHECK(false);
        }
      }
    }
    if (print_accuracy())
      std::printf("deep table vs mpmath, nu = %g: %d rows in the table: max e_G %.2e, e_grad %.2e; outside: %.2e, %.2e\n", nu,
                  n_in, worst[1][0], worst[1][1], worst[0][0], worst[0][1]);
    CHECK(n_in > 1000);
    // outside the table the forms are used as before (their bar: test_infinite_depth.cpp)
    CHECK(worst[0][0] <= 1e-13);
    CHECK(worst[0][1] <= 1e-13);
  }
}

TEST_CASE("Tabulated InfiniteDepthGreen matches the untabulated forms on a dense grid over the table's range",
          "[green][property]")
{
  // νR ∈ {0} ∪ 10^[−9, log10 16] ∪ linear to 16 and beyond the edge; ν|z + ζ| likewise to 32,
  // split as all on z, all on ζ (so z = 0 or ζ = 0) and 0.3 / 0.7
  std::vector<double> Xs{0.0}, Ys{0.0};
  for (int i = 0; i <= 40; ++i) Xs.push_back(16.0 * std::pow(10.0, -10.2 * (40 - i) / 40.0));
  for (int i = 1; i <= 32; ++i) Xs.push_back(0.5 * i + 0.013);
  for (int i = 0; i <= 40; ++i) Ys.push_back(32.0 * std::pow(10.0, -10.5 * (40 - i) / 40.0));
  for (int i = 1; i <= 34; ++i) Ys.push_back(1.0 * i - 0.029);
  for (const double nu : {1.0, 0.37}) {
    const InfiniteDepthGreen g(nu), u(nu, Tab::none);
    double worst_v = 0.0, worst_g = 0.0, full_v = 0.0, full_g = 0.0;
    for (const double X : Xs)
      for (const double Y : Ys) {
        if (X == 0.0 && Y == 0.0) continue;
        const double R = X / nu, s = -Y / nu;
        for (const double w : {1.0, 0.0, 0.3}) {
          const double z = w * s, zeta = s - z;
          const Errors e = errors(g.smooth(R, z, zeta), u.smooth(R, z, zeta), nu);
          worst_v = std::max(worst_v, e.value), worst_g = std::max(worst_g, e.gradient);
          if (e.value > table_tolerance || e.gradient > table_tolerance) {
            INFO("nu = " << nu << " X = " << X << " Y = " << Y << " w = " << w << ": " << e.value << " " << e.gradient);
            CHECK(false);
          }
          if (R == 0.0 && z == zeta) continue;
          // the full G: the difference is that of G − S (S is the same closed form)
          const GreenValue<double> a = g.evaluate(R, z, zeta), b = u.evaluate(R, z, zeta);
          const GreenValue<double> sa = g.singular(R, z, zeta);
          CHECK(identical(sa, u.singular(R, z, zeta)));
          const double dv = std::abs(a.value - b.value) / (std::max(std::abs(b.value - sa.value), nu) + 1e-15 * std::abs(sa.value));
          full_v = std::max(full_v, dv);
          CHECK(dv <= table_tolerance);
          const double dg = std::abs(a.d_dR - b.d_dR) / std::max(std::hypot(std::abs(b.d_dR - sa.d_dR), std::abs(b.d_dz - sa.d_dz)), nu * nu);
          full_g = std::max(full_g, dg);
        }
      }
    if (print_accuracy())
      std::printf("deep table vs forms, nu = %g, %zu x %zu x 3 points: max e_G %.2e, e_grad %.2e; full G %.2e, dG/dR %.2e\n",
                  nu, Xs.size(), Ys.size(), worst_v, worst_g, full_v, full_g);
    CHECK(worst_v <= table_tolerance);
    CHECK(worst_g <= table_tolerance);
  }
}

TEST_CASE("Tabulated InfiniteDepthGreen: at the table's edge it switches to the forms within the table error",
          "[green][property]")
{
  const InfiniteDepthGreen g(1.0), u(1.0, Tab::none);
  const double up = std::numeric_limits<double>::infinity();
  for (const double Y : {0.0, 0.01, 3.0, 31.0}) {
    const double X = InfiniteDepthGreen::tabulated_X;
    // one ulp beyond the edge: the forms exactly; at the edge: within the table error of them
    CHECK(identical(g.smooth(std::nextafter(X, up), -Y, 0.0), u.smooth(std::nextafter(X, up), -Y, 0.0)));
    const Errors e = errors(g.smooth(X, -Y, 0.0), u.smooth(X, -Y, 0.0), 1.0);
    CHECK(e.value <= table_tolerance);
    CHECK(e.gradient <= table_tolerance);
  }
  for (const double X : {0.0, 0.5, 15.0}) {
    const double Y = InfiniteDepthGreen::tabulated_Y;
    CHECK(identical(g.smooth(X, std::nextafter(-Y, -up), 0.0), u.smooth(X, std::nextafter(-Y, -up), 0.0)));
    const Errors e = errors(g.smooth(X, -Y, 0.0), u.smooth(X, -Y, 0.0), 1.0);
    CHECK(e.value <= table_tolerance);
    CHECK(e.gradient <= table_tolerance);
  }
}

TEST_CASE("Tabulated InfiniteDepthGreen satisfies dG/dz = nu G on z = 0", "[green][property]")
{
  for (const double nu : {0.05, 1.0, 6.0}) {
    const InfiniteDepthGreen g(nu);
    for (const double X : {0.0, 1e-6, 0.02, 0.7, 3.0, 15.9})
      for (const double Y : {1e-7, 0.05, 0.5, 2.0, 8.0, 31.0}) {
        const double R = X / nu, zeta = -Y / nu;
        const GreenValue<double> v = g.evaluate(R, 0.0, zeta);
        // exact in the tabulated form (∂z and ν× of the same F − e^{−Y}Λ and J0 terms): rounding only
        CHECK(std::abs(v.d_dz - nu * v.value) <= 1e-12 * std::max(std::abs(nu * v.value), nu * nu));
      }
  }
}

TEST_CASE("evaluate_many equals evaluate point by point to round-off, across the table's edge", "[green][property]")
{
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (const Tab tab : {Tab::automatic, Tab::none}) {
    const double nu = 0.8;
    const InfiniteDepthGreen g(nu, tab);
    std::vector<double> R, z, zeta;
    double worst_v = 0.0, worst_g = 0.0;
    // first 8 groups of 8 points, each inside one patch of the table (cells and polar rings: the
    // lanes summed at once), then points straddling the edges
    for (const double X0 : {0.3, 4.2, 9.1, 14.5, 1e-3, 0.6, 1.7, 1e-7})
      for (int i = 0; i < 8; ++i) {
        const bool ring = X0 < 0.5 || X0 == 1.7;
        const double X = ring ? X0 * (1.0 + 0.02 * i) : X0 + 0.1 * i, Y = ring ? 0.5 * X : 6.3 + 0.2 * i;
        R.push_back(X / nu), z.push_back(-0.4 * Y / nu), zeta.push_back(-0.6 * Y / nu);
      }
    // points straddling νR = 16 and ν|z + ζ| = 32, with z = 0, ζ = 0, R = 0 and the source point's
    // neighbourhood, in random order (most groups span several patches: point by point)
    for (int i = 0; i < 403; ++i) {
      const double X = i % 7 == 0 ? 0.0 : (i % 3 == 0 ? 16.0 * (0.98 + 0.04 * U(rng)) : 40.0 * U(rng) * U(rng));
      const double Y = i % 5 == 0 ? 32.0 * (0.98 + 0.04 * U(rng)) : 36.0 * U(rng) * U(rng);
      const double w = i % 4 == 0 ? 0.0 : (i % 4 == 1 ? 1.0 : U(rng));
      double zz = -w * Y / nu, zq = -(1.0 - w) * Y / nu;
      if (X == 0.0 && zz == zq) zz -= 0.1;
      R.push_back(X / nu), z.push_back(zz), zeta.push_back(zq);
    }
    for (const std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, R.size()}) {
      std::vector<GreenValue<double>> out(n);
      evaluate_many(g, std::span<const double>(R.data(), n), std::span<const double>(z.data(), n),
                    std::span<const double>(zeta.data(), n), std::span<GreenValue<double>>(out));
      for (std::size_t p = 0; p < n; ++p) {
        INFO("point " << p << " R = " << R[p] << " z = " << z[p] << " zeta = " << zeta[p]);
        const GreenValue<double> v = g.evaluate(R[p], z[p], zeta[p]);
        const bool in = nu * R[p] <= InfiniteDepthGreen::tabulated_X && -nu * (z[p] + zeta[p]) <= InfiniteDepthGreen::tabulated_Y;
        if (tab == Tab::none || !in) {
          CHECK(identical(out[p], v));  // the same scalar code
        } else {
          // the closed forms on batches (xsimd log, exp, the batch J0, J1; S summed in another
          // order): round-off of the terms, ≤ a few ulp of |S| + the scale of G − S
          const GreenValue<double> s = g.singular(R[p], z[p], zeta[p]);
          const double sv = std::max(std::abs(v.value - s.value), nu) + std::abs(s.value);
          const double sg = std::max(std::hypot(std::abs(v.d_dR - s.d_dR), std::abs(v.d_dz - s.d_dz)), nu * nu) +
                            std::hypot(std::abs(s.d_dR), std::abs(s.d_dz));
          worst_v = std::max(worst_v, std::abs(out[p].value - v.value) / sv);
          worst_g = std::max({worst_g, std::abs(out[p].d_dR - v.d_dR) / sg, std::abs(out[p].d_dz - v.d_dz) / sg,
                              std::abs(out[p].d_dzeta - v.d_dzeta) / sg});
        }
      }
    }
    if (print_accuracy()) std::printf("evaluate_many vs evaluate: max %.2e (value), %.2e (gradient)\n", worst_v, worst_g);
    CHECK(worst_v <= 1e-14);
    CHECK(worst_g <= 1e-14);
  }
}

TEST_CASE("evaluate_many rejects bad arguments, naming them", "[green][errors]")
{
  using Catch::Matchers::Contains;
  const InfiniteDepthGreen g(1.0);
  std::vector<double> R{1.0, 2.0, 3.0}, z{-1.0, 0.5, -1.0}, zeta{-1.0, -1.0, -1.0};
  std::vector<GreenValue<double>> out(3), short_out(2);
  CHECK_THROWS_WITH(evaluate_many(g, R, z, zeta, out), Contains("field point z = 0.5"));
  z[1] = -1.0;
  R[2] = std::nan("");
  CHECK_THROWS_WITH(evaluate_many(g, R, z, zeta, out), Contains("horizontal distance R = nan"));
  R[2] = 0.0;
  CHECK_THROWS_WITH(evaluate_many(g, R, z, zeta, out), Contains("coincides with the source point"));
  CHECK_THROWS_WITH(evaluate_many(g, R, z, zeta, short_out), Contains("same length"));
}
