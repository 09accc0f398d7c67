// Finite-depth Green's function: ns per evaluation of G with its gradient, scalar vs SIMD.
//
//  (a) the box mix: every 4×4 Gauss point of every submerged face of a box of
//      half-width 1.5 and draught 1.5 in water of depth 5, faces cut into 0.25 × 0.25 quadratic
//      elements, against the element nodes (collocation points), νd = 5. The full mix has
//      6912 Gauss points × 1417 nodes ≈ 9.8e6 pairs; the benchmark uses every 101st node (all
//      Gauss points against each), whose R distribution is that of the whole mix to a few percent
//      (the fraction of pairs in each form is printed as a counter).
//  (b) each form alone on the pairs of the mix that use it: the series (scalar and SIMD over
//      points) and the integral form (scalar, and with its quadrature-node sum on SIMD batches),
//      both without tables (FiniteDepthGreen::Tabulation::none);
//  (c) the per-frequency tables (detail/fd_table.hpp, R ≤ d, the default for νd ≤ 16): the box mix
//      through evaluate / evaluate_many, against (a) without tables in the same process, and the
//      setup per frequency.
// Counters: ns_per_eval (the cost of one G + ∇G), frac_integral (share of pairs with R < R_s).
#include <cfebi/simd/batch.hpp>  // first: see its note on GCC 12 intrinsic warnings
#include <cfebi/green/finite_depth_batch.hpp>
#include <cfebi/quadrature/gauss_legendre.hpp>

#include <benchmark/benchmark.h>

#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <span>
#include <vector>

namespace {

using cfebi::green::FiniteDepthGreen;
using cfebi::green::GreenValue;
using P3 = std::array<double, 3>;

constexpr double half_width = 1.5, draught = 1.5, water_depth = 5.0, element = 0.25, nu = 5.0 / water_depth;

struct BoxMix {
  std::vector<P3> gauss;   // quadrature points
  std::vector<P3> nodes;   // collocation points (Quad8 nodes, unique)
};

// A face is an origin and two edge vectors; n1 × n2 elements of size `element`.
BoxMix make_box()
{
  BoxMix box;
  std::map<std::array<long, 3>, P3> unique_nodes;
  using GL = cfebi::quadrature::GaussLegendre<4>;
  auto face = [&](P3 o, P3 u, P3 v) {
    const double lu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    const double lv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const int nu_ = static_cast<int>(std::lround(lu / element)), nv = static_cast<int>(std::lround(lv / element));
    auto at = [&](double s, double t) {
      return P3{o[0] + s * u[0] + t * v[0], o[1] + s * u[1] + t * v[1], o[2] + s * u[2] + t * v[2]};
    };
    for (int i = 0; i < nu_; ++i)
      for (int j = 0; j < nv; ++j) {
        for (int a = 0; a < 4; ++a)
          for (int b = 0; b < 4; ++b)
            box.gauss.push_back(at((i + 0.5 + 0.5 * GL::nodes[a]) / nu_, (j + 0.5 + 0.5 * GL::nodes[b]) / nv));
        // Quad8 nodes: corners and mid-sides
        for (auto [s, t] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}, {0.5, 0.0}, {1.0, 0.5}, {0.5, 1.0}, {0.0, 0.5}}) {
          const P3 x = at((i + s) / nu_, (j + t) / nv);
          unique_nodes[{std::lround(x[0] * 1e6), std::lround(x[1] * 1e6), std::lround(x[2] * 1e6)}] = x;
        }
      }
  };
  const double h = half_width, dr = draught;
  face({-h, -h, 0.0}, {2 * h, 0, 0}, {0, 0, -dr});   // y = −h
  face({-h, h, 0.0}, {2 * h, 0, 0}, {0, 0, -dr});    // y = +h
  face({-h, -h, 0.0}, {0, 2 * h, 0}, {0, 0, -dr});   // x = −h
  face({h, -h, 0.0}, {0, 2 * h, 0}, {0, 0, -dr});    // x = +h
  face({-h, -h, -dr}, {2 * h, 0, 0}, {0, 2 * h, 0}); // bottom
  for (const auto& [key, x] : unique_nodes) box.nodes.push_back(x);
  return box;
}

struct Pairs {
  std::vector<double> R, z, zeta;
};

// The sampled mix: nodes 0, 101, 202, … against every Gauss point; pairs grouped by node.
struct Mix {
  FiniteDepthGreen g{nu, water_depth};                                        // tabulated
  FiniteDepthGreen g_old{nu, water_depth, FiniteDepthGreen::Tabulation::none};  // series + integral form
  double first_table_seconds = 0.0;  // the first table of the process: universal patches included
  BoxMix box = make_box();
  std::vector<Pairs> by_node;
  Pairs series, integral, all;
  std::size_t n_full_pairs = 0;
  Mix()
  {
    const auto t0 = std::chrono::steady_clock::now();
    g.table();
    first_table_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    n_full_pairs = box.gauss.size() * box.nodes.size();
    for (std::size_t n = 0; n < box.nodes.size(); n += 101) {
      Pairs p;
      const P3& x = box.nodes[n];
      for (const P3& q : box.gauss) {
        const double R = std::hypot(x[0] - q[0], x[1] - q[1]);
        p.R.push_back(R);
        p.z.push_back(x[2]);
        p.zeta.push_back(q[2]);
        Pairs& form = R < g.switch_distance() ? integral : series;
        form.R.push_back(R), form.z.push_back(x[2]), form.zeta.push_back(q[2]);
        all.R.push_back(R), all.z.push_back(x[2]), all.zeta.push_back(q[2]);
      }
      by_node.push_back(std::move(p));
    }
  }
};

const Mix& mix()
{
  static const Mix m;
  return m;
}

void counters(benchmark::State& state, std::size_t n)
{
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
  state.counters["ns_per_eval"] =
      benchmark::Counter(static_cast<double>(state.iterations() * n) * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void box_mix_scalar(benchmark::State& state, const FiniteDepthGreen& g)
{
  const Mix& m = mix();
  for (auto _ : state)
    for (std::size_t i = 0; i < m.all.R.size(); ++i) benchmark::DoNotOptimize(g.evaluate(m.all.R[i], m.all.z[i], m.all.zeta[i]));
  counters(state, m.all.R.size());
  state.counters["frac_integral"] = static_cast<double>(m.integral.R.size()) / m.all.R.size();
  state.counters["pairs_full_mix"] = static_cast<double>(m.n_full_pairs);
}

void box_mix_many(benchmark::State& state, const FiniteDepthGreen& g)
{
  const Mix& m = mix();
  std::vector<GreenValue<double>> out(m.box.gauss.size());
  for (auto _ : state)
    for (const Pairs& p : m.by_node) {
      cfebi::green::evaluate_many(g, p.R, p.z, p.zeta, out);
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
  counters(state, m.all.R.size());
}

void BM_box_mix_scalar(benchmark::State& state) { box_mix_scalar(state, mix().g_old); }
void BM_box_mix_simd(benchmark::State& state) { box_mix_many(state, mix().g_old); }
void BM_box_mix_table_scalar(benchmark::State& state) { box_mix_scalar(state, mix().g); }
void BM_box_mix_table_many(benchmark::State& state) { box_mix_many(state, mix().g); }

void BM_table_setup(benchmark::State& state)
{
  const double first = mix().first_table_seconds;
  for (auto _ : state) {
    FiniteDepthGreen g(nu, water_depth);
    benchmark::DoNotOptimize(g.table());
  }
  counters(state, 1);
  state.counters["first_table_in_process_ms"] = first * 1e3;
}

void BM_series_scalar(benchmark::State& state)
{
  const Mix& m = mix();
  for (auto _ : state)
    for (std::size_t i = 0; i < m.series.R.size(); ++i)
      benchmark::DoNotOptimize(m.g_old.series_form(m.series.R[i], m.series.z[i], m.series.zeta[i]));
  counters(state, m.series.R.size());
}

void BM_series_simd(benchmark::State& state)
{
  const Mix& m = mix();
  std::vector<GreenValue<double>> out(m.series.R.size());
  for (auto _ : state) {
    cfebi::green::evaluate_many(m.g_old, m.series.R, m.series.z, m.series.zeta, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  counters(state, m.series.R.size());
  state.counters["lanes"] = static_cast<double>(cfebi::simd::width<>);
}

void BM_integral_scalar(benchmark::State& state)
{
  const Mix& m = mix();
  const std::size_t n = std::min<std::size_t>(m.integral.R.size(), 2000);  // a sample: ~100 µs each
  for (auto _ : state)
    for (std::size_t i = 0; i < n; ++i)
      benchmark::DoNotOptimize(m.g_old.integral_form(m.integral.R[i], m.integral.z[i], m.integral.zeta[i]));
  counters(state, n);
}

void BM_integral_simd(benchmark::State& state)
{
  const Mix& m = mix();
  const std::size_t n = std::min<std::size_t>(m.integral.R.size(), 2000);  // the same sample
  std::span<const double> R(m.integral.R.data(), n), z(m.integral.z.data(), n), zeta(m.integral.zeta.data(), n);
  std::vector<GreenValue<double>> out(n);
  for (auto _ : state) {
    cfebi::green::evaluate_many(m.g_old, R, z, zeta, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  counters(state, n);
}

void BM_setup(benchmark::State& state)
{
  for (auto _ : state) benchmark::DoNotOptimize(FiniteDepthGreen(nu, water_depth, FiniteDepthGreen::Tabulation::none));
  counters(state, 1);
}

}  // namespace

BENCHMARK(BM_setup)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_series_scalar)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_series_simd)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_integral_scalar)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_integral_simd)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_box_mix_scalar)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_box_mix_simd)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_box_mix_table_scalar)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_box_mix_table_many)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_table_setup)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
