// FiniteDepthGreen against the mpmath reference table (tests/reference/green_finite_depth.py):
// series and integral forms evaluated independently at 30 digits.
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/green/detail/exp_ei.hpp>

#include "support/read_table.hpp"
#include <support/tolerance.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <string>

using cfebi::green::FiniteDepthGreen;
using cfebi::green::GreenValue;
using C = std::complex<double>;

namespace {

struct Stats {
  double max = 0.0, sum2 = 0.0;
  int n = 0;
  void add(double e)
  {
    max = std::max(max, e);
    sum2 += e * e;
    ++n;
  }
};

}  // namespace

TEST_CASE("exp_ei_minus_log matches mpmath on a polar grid of the right half plane", "[green][reference]")
{
  const auto t = cfebi::test::read_table("green_exp_ei.csv");
  double worst = 0.0;
  for (const auto& row : t.rows) {
    const C s(row[0], row[1]);
    const C ref(row[2], row[3]);
    const C v = cfebi::green::detail::exp_ei_minus_log(s);
    const double err = std::abs(v - ref) / std::max(std::abs(ref), 1.0);
    worst = std::max(worst, err);
    INFO("s = " << s << " v = " << v << " ref = " << ref);
    // 5e-15: the regions are chosen so that cancellation costs at most a factor ≈ 30 over
    // ulp (exp_ei.hpp); measured 4.4e-16.
    CHECK(err <= 5e-15);
  }
  if (std::getenv("CFEBI_PRINT_ACCURACY")) std::cout << "exp_ei max error " << worst << "\n";
}

namespace {

// The reference check for one kind of object: `tabulation` none = integral form + series (every
// row); automatic = the per-frequency tables wherever they apply (R ≤ d, νd ≤ 16; every
// `table_stride`-th such row: each row has its own (ν, d), i.e. its own ≈ 15 ms table), the
// other rows as before.
void check_reference(FiniteDepthGreen::Tabulation tabulation, int table_stride)
{
  const auto t = cfebi::test::read_table("green_finite_depth.csv");
  const std::size_t c_nu = t.column("nu"), c_d = t.column("depth"), c_R = t.column("R"), c_z = t.column("z"),
                    c_zeta = t.column("zeta"), c_H = t.column("H_re");
  std::map<std::pair<double, double>, std::unique_ptr<FiniteDepthGreen>> cache;
  std::map<std::string, Stats> value_stats, gradient_stats;
  double worst_value = 0.0, worst_gradient = 0.0, worst_full = 0.0;
  int n_tabulated = 0, table_rows = 0;
  for (const auto& row : t.rows) {
    const double nu = row[c_nu], d = row[c_d], R = row[c_R], z = row[c_z], zeta = row[c_zeta];
    const bool tabulated = tabulation == FiniteDepthGreen::Tabulation::automatic && nu * d <= 16.0 && R <= d;
    if (tabulated && table_rows++ % table_stride != 0) continue;
    auto& g = cache[{nu, d}];
    if (!g) g = std::make_unique<FiniteDepthGreen>(nu, d, tabulation);
    REQUIRE((g->tabulated_distance() >= R) == tabulated);
    n_tabulated += tabulated;
    GreenValue<double> ref;
    ref.value = C(row[c_H], row[c_H + 1]);
    ref.d_dR = C(row[c_H + 2], row[c_H + 3]);
    ref.d_dz = C(row[c_H + 4], row[c_H + 5]);
    ref.d_dzeta = C(row[c_H + 6], row[c_H + 7]);
    const GreenValue<double> h = g->smooth(R, z, zeta);
    // The project's bar: |ΔG| ≤ 1e−9 max(|G − S|, ν, 1/d), |Δ∇G| ≤ 1e−9 max(|∇(G − S)|, ν², 1/d²).
    const double sv = std::max({std::abs(ref.value), nu, 1.0 / d});
    const double sg = std::max({std::abs(ref.d_dR), std::abs(ref.d_dz), std::abs(ref.d_dzeta), nu * nu, 1.0 / (d * d)});
    const double ev = std::abs(h.value - ref.value) / sv;
    const double eg = std::max({std::abs(h.d_dR - ref.d_dR), std::abs(h.d_dz - ref.d_dz), std::abs(h.d_dzeta - ref.d_dzeta)}) / sg;
    INFO("nu = " << nu << " depth = " << d << " R = " << R << " z = " << z << " zeta = " << zeta << " G-S = "
                 << std::setprecision(17) << h.value << " ref " << ref.value << " dR " << h.d_dR << " ref "
                 << ref.d_dR << " dz " << h.d_dz << " ref " << ref.d_dz << " dzeta " << h.d_dzeta << " ref "
                 << ref.d_dzeta);
    CHECK(ev <= 1e-9);
    CHECK(eg <= 1e-9);
    // The full G: S is added in double, so |ΔG| also carries the rounding of S, allowed as
    // 8 ulp of the sum of the magnitudes of its four terms.
    const GreenValue<double> s = g->singular(R, z, zeta);
    const GreenValue<double> full = g->evaluate(R, z, zeta);
    const double r1 = std::hypot(R, z + zeta);
    const double size_S = (R == 0.0 && z == zeta ? 0.0 : 1.0 / std::hypot(R, z - zeta)) + 1.0 / r1 +
                          1.0 / std::hypot(R, z + zeta + 2.0 * d) + std::abs(2.0 * nu * std::log((r1 - z - zeta) / d));
    const double ef = std::abs(full.value - (ref.value + s.value)) / (1e-9 * sv + 8.0 * 2.2e-16 * size_S) * 1e-9;
    CHECK(ef <= 1e-9);
    worst_value = std::max(worst_value, ev);
    worst_gradient = std::max(worst_gradient, eg);
    worst_full = std::max(worst_full, ef);
    // sub-regions for docs/accuracy.md
    std::string region = tabulated                     ? "tables (R <= d, nu d <= 16)"
                         : R < g->switch_distance() ? "integral form (R < R_s)"
                                                    : "series (R >= R_s)";
    value_stats[region].add(ev);
    gradient_stats[region].add(eg);
    if (R / d < 1e-2) value_stats["R/d < 0.01"].add(ev), gradient_stats["R/d < 0.01"].add(eg);
    if (R == 0.0) value_stats["R = 0"].add(ev), gradient_stats["R = 0"].add(eg);
    if (R / d > 10.0) value_stats["R/d > 10"].add(ev), gradient_stats["R/d > 10"].add(eg);
    if (z == 0.0 && zeta == 0.0) value_stats["z = zeta = 0"].add(ev), gradient_stats["z = zeta = 0"].add(eg);
    if (z == -d && zeta == -d) value_stats["z = zeta = -d"].add(ev), gradient_stats["z = zeta = -d"].add(eg);
    if (nu * d >= 100.0) value_stats["nu d >= 100"].add(ev), gradient_stats["nu d >= 100"].add(eg);
    if (nu * d <= 1e-2) value_stats["nu d <= 0.01"].add(ev), gradient_stats["nu d <= 0.01"].add(eg);
    value_stats["all"].add(ev);
    gradient_stats["all"].add(eg);
  }
  if (std::getenv("CFEBI_PRINT_ACCURACY")) {
    std::cout << "| sub-region | points | max err G | RMS err G | max err ∇G | RMS err ∇G |\n|---|---|---|---|---|---|\n";
    for (const auto& [name, st] : value_stats) {
      const Stats& sg = gradient_stats[name];
      std::cout << "| " << name << " | " << st.n << " | " << std::setprecision(2) << st.max << " | "
                << std::sqrt(st.sum2 / st.n) << " | " << sg.max << " | " << std::sqrt(sg.sum2 / sg.n) << " |\n";
    }
    std::cout << "worst full-G error " << worst_full << " (" << n_tabulated << " rows by the tables)\n";
  }
  CHECK(t.rows.size() >= 2000);
  if (tabulation == FiniteDepthGreen::Tabulation::automatic) CHECK(n_tabulated >= 600 / table_stride);
}

}  // namespace

TEST_CASE("FiniteDepthGreen meets the accuracy bar against the mpmath table (integral form and series)",
          "[green][reference]")
{
  check_reference(FiniteDepthGreen::Tabulation::none, 1);
}

TEST_CASE("FiniteDepthGreen with per-frequency tables meets the bar against the mpmath table (every 8th table row)",
          "[green][reference]")
{
  check_reference(FiniteDepthGreen::Tabulation::automatic, 8);
}

TEST_CASE("FiniteDepthGreen with per-frequency tables meets the bar against the mpmath table (all 647 table rows)",
          "[green][reference][slow]")
{
  check_reference(FiniteDepthGreen::Tabulation::automatic, 1);
}
