// Deep-water 3D (Havelock) and 2D wave sources, and the 2D finite-depth source: ns per evaluation
// of G with its gradient. Each benchmark names the form it measures and reports evaluations/s
// (items per second). 3D deep water: the untabulated forms (Tabulation::none), the default
// (tabulated for νR ≤ 16, ν|z + ζ| ≤ 32; the table built before timing) point by point, and
// evaluate_many on the same points (one call for the whole set), in one process for ratios.
//
// Points: νR log-spaced over [1e-3, 2e3] (48 values) × ν(z + ζ) ∈ {0, −0.05, −0.7, −3, −20}, field
// point just below the surface. Run: ./bench_green_infinite_depth
#include <cfebi/green/green_2d.hpp>
#include <cfebi/green/infinite_depth.hpp>

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <vector>

namespace {

struct Point {
  double R, z, zeta;
};

std::vector<Point> sweep(double r_max, double depth_limit)
{
  std::vector<Point> p;
  for (int i = 0; i < 48; ++i) {
    const double R = 1e-3 * std::pow(2e3 / 1e-3, i / 47.0);
    if (R > r_max) continue;
    for (const double a : {0.0, 0.05, 0.7, 3.0, 20.0}) p.push_back({R, -std::min(a, depth_limit), -0.01});
  }
  return p;
}

template <class G>
void run(benchmark::State& state, const G& g, const std::vector<Point>& points)
{
  for (auto _ : state)
    for (const Point& q : points) {
      auto v = g.evaluate(q.R, q.z, q.zeta);
      benchmark::DoNotOptimize(v);
    }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points.size()));
}

template <class G>
void run_many(benchmark::State& state, const G& g, const std::vector<Point>& points)
{
  std::vector<double> R, z, zeta;
  for (const Point& q : points) R.push_back(q.R), z.push_back(q.z), zeta.push_back(q.zeta);
  std::vector<cfebi::green::GreenValue<double>> out(points.size());
  for (auto _ : state) {
    evaluate_many(g, R, z, zeta, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points.size()));
}

using Tab = cfebi::green::InfiniteDepthGreen::Tabulation;

cfebi::green::InfiniteDepthGreen warmed(const std::vector<Point>& points)  // table patches fitted before timing
{
  cfebi::green::InfiniteDepthGreen g(1.0);
  for (const Point& q : points) benchmark::DoNotOptimize(g.evaluate(q.R, q.z, q.zeta));
  return g;
}

// the table's range only (νR ≤ 16: 36 of the 48 R values)
std::vector<Point> in_table() { return sweep(16.0, 1e9); }

void BM_deep3d_evaluate_scalar(benchmark::State& state)
{
  run(state, cfebi::green::InfiniteDepthGreen(1.0, Tab::none), sweep(1e9, 1e9));
}
void BM_deep3d_evaluate_scalar_small_R(benchmark::State& state)  // the moment branch, νR ≤ 1/4
{
  run(state, cfebi::green::InfiniteDepthGreen(1.0, Tab::none), sweep(0.25, 1e9));
}
void BM_deep3d_evaluate_scalar_in_table(benchmark::State& state)  // untabulated, νR ≤ 16
{
  run(state, cfebi::green::InfiniteDepthGreen(1.0, Tab::none), in_table());
}
void BM_deep3d_evaluate_tabulated(benchmark::State& state)  // default, all points (νR > 16: forms)
{
  run(state, warmed(sweep(1e9, 1e9)), sweep(1e9, 1e9));
}
void BM_deep3d_evaluate_tabulated_in_table(benchmark::State& state)
{
  run(state, warmed(in_table()), in_table());
}
void BM_deep3d_evaluate_many_tabulated(benchmark::State& state)
{
  run_many(state, warmed(sweep(1e9, 1e9)), sweep(1e9, 1e9));
}
void BM_deep3d_evaluate_many_tabulated_in_table(benchmark::State& state)
{
  run_many(state, warmed(in_table()), in_table());
}
void BM_deep2d_evaluate_scalar(benchmark::State& state)
{
  run(state, cfebi::green::InfiniteDepthGreen2D(1.0), sweep(1e9, 1e9));
}
void BM_finite2d_evaluate_series(benchmark::State& state)  // |x − ξ| ≥ d/2 (d = 5, νd = 5)
{
  std::vector<Point> p;
  for (const Point& q : sweep(1e9, 4.9))
    if (q.R >= 2.5) p.push_back(q);
  run(state, cfebi::green::FiniteDepthGreen2D(1.0, 5.0), p);
}
void BM_finite2d_evaluate_integral(benchmark::State& state)  // |x − ξ| < d/2: deep 2D + Δ
{
  run(state, cfebi::green::FiniteDepthGreen2D(1.0, 5.0), sweep(2.49, 4.9));
}

}  // namespace

BENCHMARK(BM_deep3d_evaluate_scalar);
BENCHMARK(BM_deep3d_evaluate_scalar_small_R);
BENCHMARK(BM_deep3d_evaluate_scalar_in_table);
BENCHMARK(BM_deep3d_evaluate_tabulated);
BENCHMARK(BM_deep3d_evaluate_tabulated_in_table);
BENCHMARK(BM_deep3d_evaluate_many_tabulated);
BENCHMARK(BM_deep3d_evaluate_many_tabulated_in_table);
BENCHMARK(BM_deep2d_evaluate_scalar);
BENCHMARK(BM_finite2d_evaluate_series);
BENCHMARK(BM_finite2d_evaluate_integral);
BENCHMARK_MAIN();
