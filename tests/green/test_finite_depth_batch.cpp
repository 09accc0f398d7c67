// The SIMD series (detail/fd_series_batch.hpp, evaluate_many) against the scalar series, lane by
// lane, on a dense sweep of points.
#include <cfebi/simd/batch.hpp>  // first: see its note on GCC 12 intrinsic warnings
#include <cfebi/green/finite_depth_batch.hpp>

#include <support/tolerance.hpp>

#include <algorithm>
#include <array>
#include <complex>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

using cfebi::green::FiniteDepthGreen;
using cfebi::green::GreenValue;

// Built twice (tests/green/CMakeLists.txt): for the build's instruction set and for AVX2+FMA.
#ifndef CFEBI_SIMD_LABEL
#define CFEBI_SIMD_LABEL "native"
#define CFEBI_SIMD_TAG "[native]"
#endif

namespace {

// evaluate_many against evaluate point by point: 1e-13 of the bar's scale of G − S, plus the
// rounding of adding S (|S| may be ≫ |G − S|), 8 ulp of |S|.
void check_many_equals_scalar(const FiniteDepthGreen& g, double nu, double d, const std::vector<double>& R,
                              const std::vector<double>& z, const std::vector<double>& zeta)
{
  std::vector<GreenValue<double>> out(R.size());
  cfebi::green::evaluate_many(g, R, z, zeta, out);
  for (std::size_t p = 0; p < R.size(); ++p) {
    const GreenValue<double> ref = g.evaluate(R[p], z[p], zeta[p]);
    const GreenValue<double> s = g.singular(R[p], z[p], zeta[p]);
    INFO("nu = " << nu << " d = " << d << " R = " << R[p] << " z = " << z[p] << " zeta = " << zeta[p]);
    const double sv = std::max({std::abs(ref.value - s.value), nu, 1.0 / d});
    const double sg = std::max({std::abs(ref.d_dR - s.d_dR), std::abs(ref.d_dz - s.d_dz),
                                std::abs(ref.d_dzeta - s.d_dzeta), nu * nu, 1.0 / (d * d)});
    const double ulp = 8.0 * 2.2e-16;
    CHECK(std::abs(out[p].value - ref.value) <= 1e-13 * sv + ulp * std::abs(s.value));
    CHECK(std::abs(out[p].d_dR - ref.d_dR) <= 1e-13 * sg + ulp * std::abs(s.d_dR));
    CHECK(std::abs(out[p].d_dz - ref.d_dz) <= 1e-13 * sg + ulp * std::abs(s.d_dz));
    CHECK(std::abs(out[p].d_dzeta - ref.d_dzeta) <= 1e-13 * sg + ulp * std::abs(s.d_dzeta));
  }
}

}  // namespace

TEST_CASE("FiniteDepthGreen SIMD series equals the scalar series lane by lane (" CFEBI_SIMD_LABEL ")",
          "[green][accuracy]" CFEBI_SIMD_TAG)
{
  for (auto [nu, d] : {std::pair{1e-3, 1.0}, {0.2, 5.0}, {1.0, 1.0}, {5.0 / 5.0, 5.0}, {30.0, 2.0}, {1e3, 1.0}}) {
    const FiniteDepthGreen g(nu, d);
    std::vector<double> R, z, zeta;
    // dense sweep: R from the switch distance to 1000 d, heights including both boundaries
    const double Rs = g.switch_distance();
    for (int i = 0; i < 97; ++i) {
      const double r = Rs * std::pow(1000.0 * d / Rs, i / 96.0);
      for (int j = 0; j < 7; ++j) {
        R.push_back(r);
        z.push_back(-d * j / 6.0);
        zeta.push_back(-d * ((j * 5) % 7) / 6.0);
      }
    }
    // one point below the switch (integral form, scalar) in the middle of the batches
    R.insert(R.begin() + 13, 0.5 * Rs);
    z.insert(z.begin() + 13, -0.2 * d);
    zeta.insert(zeta.begin() + 13, -0.4 * d);
    std::vector<GreenValue<double>> out(R.size());
    cfebi::green::evaluate_many(g, R, z, zeta, out);
    for (std::size_t p = 0; p < R.size(); ++p) {
      const GreenValue<double> ref = g.evaluate(R[p], z[p], zeta[p]);
      INFO("nu = " << nu << " d = " << d << " R = " << R[p] << " z = " << z[p] << " zeta = " << zeta[p]);
      // Same terms in another order, batch vs scalar Bessel functions (both ≤ 3e-15 relative) and the
      // batch's few extra terms below 1e-17 · 4/d: 1e-13 of the bar's scale max(|G|, ν, 1/d).
      const double sv = std::max({std::abs(ref.value), nu, 1.0 / d});
      const double sg = std::max({std::abs(ref.d_dR), std::abs(ref.d_dz), std::abs(ref.d_dzeta), nu * nu, 1.0 / (d * d)});
      CHECK(std::abs(out[p].value - ref.value) <= 1e-13 * sv);
      CHECK(std::abs(out[p].d_dR - ref.d_dR) <= 1e-13 * sg);
      CHECK(std::abs(out[p].d_dz - ref.d_dz) <= 1e-13 * sg);
      CHECK(std::abs(out[p].d_dzeta - ref.d_dzeta) <= 1e-13 * sg);
    }
  }
}

TEST_CASE("FiniteDepthGreen batched integral-form node sum equals the scalar sum (" CFEBI_SIMD_LABEL ")",
          "[green][accuracy]" CFEBI_SIMD_TAG)
{
  for (auto [nu, d] : {std::pair{1e-3, 1.0}, {1.0, 5.0}, {3.0, 1.0}, {30.0, 2.0}, {1e3, 1.0}}) {
    const FiniteDepthGreen g(nu, d);
    const double Rs = g.switch_distance();
    std::vector<double> R, z, zeta;
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 6; ++j) {
        const double zj = -d * j / 5.0, zetaj = -d * ((j * 3) % 6) / 5.0;
        const double r = i == 0 ? 0.0 : Rs * std::pow(1e-4, (39.0 - i) / 39.0) * (1.0 - 1e-12);
        if (r == 0.0 && zj == zetaj) continue;
        R.push_back(r);
        z.push_back(zj);
        zeta.push_back(zetaj);
      }
    // the same terms summed in another order, batch vs scalar J0/J1/exp (≤ 3e-15 relative each)
    check_many_equals_scalar(g, nu, d, R, z, zeta);
  }
}

TEST_CASE("FiniteDepthGreen evaluate_many on the tables equals evaluate point by point (" CFEBI_SIMD_LABEL ")",
          "[green][accuracy]" CFEBI_SIMD_TAG)
{
  // evaluate_many sums a table on all lanes of a batch at once, once for each of at most three
  // distinct cells among the lanes, and point by point otherwise; all kinds of batch occur here:
  // runs of close points (one cell), runs in two or three cells, and a scattered sweep (many
  // cells, rings of the F, m table around X = Y = 0 included), with points beyond the tables
  // (series, integral form) in between and a partial last batch.
  constexpr std::size_t W = cfebi::simd::width<>;
  for (auto [nu, d] : {std::pair{1e-3, 1.0}, {1.0, 5.0}, {3.0, 0.25}, {16.0, 1.0}}) {
    const FiniteDepthGreen g(nu, d);
    REQUIRE(g.tabulated_distance() == d);
    std::vector<double> R, z, zeta;
    for (int run = 0; run < 12; ++run)  // 12 runs of 2W close points
      for (std::size_t i = 0; i < 2 * W; ++i) {
        R.push_back(d * (0.07 * run + 0.001 * i));
        z.push_back(-d * (0.05 + 0.07 * run));
        zeta.push_back(-d * (0.3 + 0.0007 * i));
      }
    for (int run = 0; run < 6; ++run)  // runs of 2W points in two or three cells of each table
      for (std::size_t i = 0; i < 2 * W; ++i) {
        R.push_back(d * (0.05 + 0.12 * run + 0.25 * (i % 3 == 2)));  // R < d: all tabulated
        z.push_back(-d * 0.1 * run);
        zeta.push_back(-d * (i % 2 == 0 ? 0.2 : 0.7));
      }
    for (int i = 0; i < 300; ++i) {  // scattered, with both boundaries and R = 0
      const double r = i % 7 == 0 ? 0.0 : d * std::pow(10.0, -6.0 + 6.0 * ((i * 37) % 101) / 100.0);
      const double zi = -d * ((i * 13) % 9) / 8.0, zetai = -d * ((i * 5) % 9) / 8.0;
      if (r == 0.0 && zi == zetai) continue;
      R.push_back(i % 11 == 5 ? 1.5 * d : r);  // some beyond the tables
      z.push_back(zi);
      zeta.push_back(zetai);
    }
    R.push_back(0.99 * d), z.push_back(-0.5 * d), zeta.push_back(0.0);  // a partial last batch
    // the table sums in another order, batch vs scalar log/exp (a few ulp), the same S
    check_many_equals_scalar(g, nu, d, R, z, zeta);
    const auto n_tabulated = static_cast<std::size_t>(std::count_if(R.begin(), R.end(), [&](double r) { return r <= d; }));
    CHECK(n_tabulated > R.size() / 2);
    // the smooth part G − S on lanes (detail API) against FiniteDepthGreen::smooth
    const cfebi::green::detail::FiniteDepthTable& table = *g.table();
    for (std::size_t p0 = 0; p0 + W <= 2 * W * 18; p0 += W) {
      std::array<std::array<double, W>, 8> res{};
      const cfebi::green::detail::GreenArrays arrays{res[0].data(), res[1].data(), res[2].data(), res[3].data(),
                                                     res[4].data(), res[5].data(), res[6].data(), res[7].data()};
      table.evaluate_lanes<cfebi::simd::DefaultArch, false>(R.data() + p0, z.data() + p0, zeta.data() + p0, arrays);
      for (std::size_t i = 0; i < W; ++i) {
        const GreenValue<double> ref = g.smooth(R[p0 + i], z[p0 + i], zeta[p0 + i]);
        const double sv = std::max({std::abs(ref.value), nu, 1.0 / d});
        const double sg = std::max({std::abs(ref.d_dR), std::abs(ref.d_dz), std::abs(ref.d_dzeta), nu * nu, 1.0 / (d * d)});
        INFO("smooth: nu = " << nu << " R = " << R[p0 + i] << " z = " << z[p0 + i] << " zeta = " << zeta[p0 + i]);
        CHECK(std::abs(std::complex<double>(res[0][i], res[1][i]) - ref.value) <= 1e-13 * sv);
        CHECK(std::abs(std::complex<double>(res[2][i], res[3][i]) - ref.d_dR) <= 1e-13 * sg);
        CHECK(std::abs(std::complex<double>(res[4][i], res[5][i]) - ref.d_dz) <= 1e-13 * sg);
        CHECK(std::abs(std::complex<double>(res[6][i], res[7][i]) - ref.d_dzeta) <= 1e-13 * sg);
      }
    }
  }
}

TEST_CASE("evaluate_many checks its arguments (" CFEBI_SIMD_LABEL ")", "[green][errors]" CFEBI_SIMD_TAG)
{
  using Catch::Matchers::Contains;
  const FiniteDepthGreen g(1.0, 2.0);
  std::vector<double> R{1.0, 2.0}, z{-0.5, 0.5}, zeta{-1.0, -1.0};
  std::vector<GreenValue<double>> out(2);
  CHECK_THROWS_WITH(cfebi::green::evaluate_many(g, R, z, zeta, out), Contains("z = 0.5"));
  std::vector<GreenValue<double>> short_out(1);
  CHECK_THROWS_WITH(cfebi::green::evaluate_many(g, R, z, zeta, short_out), Contains("same length"));
}

TEST_CASE("FiniteDepthGreen per-frequency tables agree with the integral form and the series (" CFEBI_SIMD_LABEL ")",
          "[green][accuracy]" CFEBI_SIMD_TAG)
{
  // The untabulated forms are within 2.3e-13 of the bar's scale of mpmath (test_finite_depth.cpp),
  // so the bar 1e-9 applies to the difference; dense in R (log-spaced to 1e-9 d, and linear up to
  // the table's edge R = d) and z, ζ (both boundaries), νd from 1e-3 to the tables' limit 16.
  for (auto [nu, d] : {std::pair{1e-3, 1.0}, {0.2, 5.0}, {1.0, 5.0}, {3.0, 0.25}, {4.0, 1.0}, {16.0, 1.0}}) {
    const FiniteDepthGreen g(nu, d), forms(nu, d, FiniteDepthGreen::Tabulation::none);
    REQUIRE(g.tabulated_distance() == d);
    REQUIRE(forms.tabulated_distance() < 0.0);
    std::vector<double> Rs{0.0};
    for (int i = 0; i <= 18; ++i) Rs.push_back(d * std::pow(10.0, -9.0 + 0.5 * i));
    for (int i = 1; i <= 40; ++i) Rs.push_back(d * i / 40.0);
    double worst_v = 0.0, worst_g = 0.0;
    for (double R : Rs)
      for (int j = 0; j <= 8; ++j)
        for (int l = 0; l <= 8; ++l) {
          const double z = -d * j / 8.0, zeta = -d * ((l * 5) % 9) / 8.0;
          if (R == 0.0 && z == zeta) continue;
          const GreenValue<double> a = g.smooth(R, z, zeta), b = forms.smooth(R, z, zeta);
          const double sv = std::max({std::abs(b.value), nu, 1.0 / d});
          const double sg = std::max({std::abs(b.d_dR), std::abs(b.d_dz), std::abs(b.d_dzeta), nu * nu, 1.0 / (d * d)});
          const double ev = std::abs(a.value - b.value) / sv;
          const double eg = std::max({std::abs(a.d_dR - b.d_dR), std::abs(a.d_dz - b.d_dz), std::abs(a.d_dzeta - b.d_dzeta)}) / sg;
          INFO("nu = " << nu << " d = " << d << " R = " << R << " z = " << z << " zeta = " << zeta << " G-S = "
                       << a.value << " forms " << b.value << " dR " << a.d_dR << " " << b.d_dR << " dz " << a.d_dz
                       << " " << b.d_dz << " dzeta " << a.d_dzeta << " " << b.d_dzeta);
          CHECK(ev <= 1e-9);
          CHECK(eg <= 1e-9);
          worst_v = std::max(worst_v, ev);
          worst_g = std::max(worst_g, eg);
          // the fused full G (S added inside the table's evaluation) against smooth + S
          const GreenValue<double> full = g.evaluate(R, z, zeta), sum = a + g.singular(R, z, zeta);
          const double size_S = (R == 0.0 && z == zeta ? 0.0 : 1.0 / std::hypot(R, z - zeta)) + 1.0 / std::hypot(R, z + zeta) +
                                1.0 / std::hypot(R, z + zeta + 2.0 * d) + std::abs(2.0 * nu * std::log((std::hypot(R, z + zeta) - z - zeta) / d));
          CHECK(std::abs(full.value - sum.value) <= 1e-13 * sv + 8.0 * 2.2e-16 * size_S);
        }
    // the edge of the tables: continuous into the series
    for (auto [z, zeta] : {std::pair{0.0, 0.0}, {-d, -d}, {0.0, -d}, {-0.3 * d, -0.7 * d}}) {
      const GreenValue<double> in = g.evaluate(d, z, zeta), out = g.evaluate(std::nextafter(d, 2.0 * d), z, zeta);
      const double sv = std::max({std::abs(in.value), nu, 1.0 / d});
      const double sg = std::max({std::abs(in.d_dR), std::abs(in.d_dz), std::abs(in.d_dzeta), nu * nu, 1.0 / (d * d)});
      INFO("edge R = d: nu = " << nu << " d = " << d << " z = " << z << " zeta = " << zeta);
      CHECK(std::abs(in.value - out.value) <= 1e-9 * sv);
      CHECK(std::abs(in.d_dR - out.d_dR) <= 1e-9 * sg);
      CHECK(std::abs(in.d_dz - out.d_dz) <= 1e-9 * sg);
      CHECK(std::abs(in.d_dzeta - out.d_dzeta) <= 1e-9 * sg);
    }
    if (std::getenv("CFEBI_PRINT_ACCURACY"))
      std::cout << "tables vs forms nu d = " << nu * d << ": max value " << worst_v << " gradient " << worst_g << "\n";
  }
}
