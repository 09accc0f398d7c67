// The coupled FE/BIE solve (hydro::CoupledSystem): setup, and the per-frequency work split into
// the Green's-function integrals (K2 = −W V⁻¹ U) and the solve, frontal condensation (default:
// K_s condensed once onto S_F ∪ S_J, a dense complex LU there per frequency) against the
// reference sparse LU of the whole complex system; and a sweep of N frequencies.
//
// Cases: the floating hemisphere (a = 1, deep water) at level 1 in the box 1.25 (≤ 0.43 % from
// Hulme) and at level 2 in the box 1.6 (≤ 0.075 %), docs/validation.md §6; the truncated
// cylinder (a = 1, draft 1, depth 3, automatic box; tests/coupled/test_truncated_cylinder.cpp)
// at level 1 with edge grading 4 (≤ 0.36 %: the 1 % mesh), level 1 with edge grading 16
// (≤ 0.071 %: the 0.1 % mesh) and level 2 with edge grading 4. Loads: the 6 rigid-mode
// radiation loads plus 2 more columns (as for 2 headings).
//
//   ./bench_coupled --benchmark_filter='_l1'            (level 2 takes minutes: K2 is slow)
//
// Every benchmark runs one iteration (seconds each); counters: nodes, retained (size of the
// dense complex system), and for the solves the split assemble / condense / factor / back
// (seconds, hydro::SolveProfile). Tables in docs/performance.md ("Coupled solve").
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/radiation.hpp>
#include <cfebi/mesh/shapes.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/LU>

#include <map>
#include <memory>
#include <iterator>
#include <string>

namespace {

using namespace cfebi;
using System = hydro::CoupledSystem<element::Hex20>;
using hydro::SolveStrategy;

// The meshes: name, body, level, and the box half-width (hemisphere) or edge grading (cylinder).
struct Spec {
  const char* name;
  bool hemisphere;
  int level;
  double box_or_grading;
};
constexpr Spec specs[] = {{"hemisphere_l1", true, 1, 1.25},
                          {"hemisphere_l2", true, 2, 1.6},
                          {"cylinder_l1", false, 1, 4.0},
                          {"cylinder_l1_g16", false, 1, 16.0},
                          {"cylinder_l2", false, 2, 4.0}};

struct Case {
  bool hemisphere = true;
  double nu = 1.0;  // ka (a = 1): clear of the box's irregular frequencies in both boxes
  mesh::BodyMesh<element::Hex20> body;
  Eigen::MatrixXcd loads;
};

const Case& get_case(int spec)
{
  static std::map<int, std::unique_ptr<Case>> cache;
  auto& p = cache[spec];
  if (!p) {
    const Spec& m = specs[spec];
    p = std::make_unique<Case>();
    p->hemisphere = m.hemisphere;
    mesh::ShapeOptions o;
    o.level = m.level;
    if (m.hemisphere) {
      const double b = m.box_or_grading;
      o.box = {b, b, b};
      p->body = mesh::hemisphere<element::Hex20>(1.0, o);
    } else {
      o.water_depth = 3.0;
      o.edge_grading = m.box_or_grading;
      p->nu = 0.5;
      p->body = mesh::truncated_cylinder<element::Hex20>(1.0, 1.0, o);
    }
    const Eigen::MatrixXd q = hydro::body_normal_loads(p->body.mesh, {0, 0, 0});
    p->loads.resize(q.rows(), 8);
    p->loads.leftCols(6) = q.cast<std::complex<double>>();
    p->loads.col(6) = std::complex<double>(0, 1) * q.col(0).cast<std::complex<double>>() + q.col(2).cast<std::complex<double>>();
    p->loads.col(7) = q.col(1).cast<std::complex<double>>() - q.col(4).cast<std::complex<double>>();
  }
  return *p;
}

template <class F>
decltype(auto) with_green(const Case& c, double nu, F&& f)
{
  if (c.hemisphere) return f(green::InfiniteDepthGreen(nu));
  return f(green::FiniteDepthGreen(nu, 3.0));
}

const System& get_system(const Case& c)
{
  static std::map<const Case*, std::unique_ptr<System>> cache;
  auto& p = cache[&c];
  if (!p) with_green(c, c.nu, [&](const auto& g) {
      p = std::make_unique<System>(c.body.mesh, bie::singular_model(g));
      return 0;
    });
  return *p;
}

const Eigen::MatrixXcd& get_k2(const Case& c)
{
  static std::map<const Case*, Eigen::MatrixXcd> cache;
  auto it = cache.find(&c);
  if (it == cache.end())
    it = cache.emplace(&c, with_green(c, c.nu, [&](const auto& g) { return get_system(c).coupling_block(g, c.nu); }))
             .first;
  return it->second;
}

void sizes(benchmark::State& state, const Case& c, const System& s)
{
  state.counters["nodes"] = c.body.mesh.n_nodes();
  state.counters["S_J"] = s.surface().n_potential();
}

void setup(benchmark::State& state, int spec, SolveStrategy strategy)
{
  const Case& c = get_case(spec);
  for (auto _ : state) {
    with_green(c, c.nu, [&](const auto& g) {
      const System s(c.body.mesh, bie::singular_model(g), strategy);
      benchmark::DoNotOptimize(s.stiffness().nonZeros());
      sizes(state, c, s);
      if (strategy == SolveStrategy::frontal) {
        const auto info = s.condensation_info();
        state.counters["retained"] = info.retained;
        state.counters["condense_s"] = info.seconds;
        state.counters["front_max"] = info.frontal.max_front;
        state.counters["factor_MB"] = static_cast<double>(info.frontal.bytes_stored) / 1e6;
      }
      return 0;
    });
  }
}

void coupling(benchmark::State& state, int spec)
{
  const Case& c = get_case(spec);
  const System& s = get_system(c);
  for (auto _ : state)
    with_green(c, c.nu, [&](const auto& g) {
      benchmark::DoNotOptimize(s.coupling_block(g, c.nu).data());
      return 0;
    });
  sizes(state, c, s);
}

void solve(benchmark::State& state, int spec, SolveStrategy strategy)
{
  const Case& c = get_case(spec);
  const System& s = get_system(c);
  const Eigen::MatrixXcd& k2 = get_k2(c);
  hydro::SolveProfile p;
  for (auto _ : state) benchmark::DoNotOptimize(s.solve_with_coupling(k2, c.nu, c.loads, strategy, &p).data());
  sizes(state, c, s);
  state.counters["assemble_s"] = p.assemble;
  state.counters["condense_s"] = p.condense;
  state.counters["factor_s"] = p.factor;
  state.counters["back_s"] = p.back;
  if (strategy == SolveStrategy::frontal) state.counters["retained"] = p.retained;
}

// What retaining S_J alone (condensing the free-surface elements at every frequency) could at
// most save: the dense complex LU of |S_J| instead of |S_F ∪ S_J| unknowns (8 right-hand sides).
void dense_lu(benchmark::State& state, int spec, bool jump_only)
{
  const Case& c = get_case(spec);
  const System& s = get_system(c);
  const int n = jump_only ? s.surface().n_potential() : s.condensation_info().retained;
  const Eigen::MatrixXcd a = Eigen::MatrixXcd::Random(n, n) + 2.0 * n * Eigen::MatrixXcd::Identity(n, n);
  const Eigen::MatrixXcd b = Eigen::MatrixXcd::Random(n, 8);
  for (auto _ : state) {
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(a);
    const Eigen::MatrixXcd x = lu.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["n"] = n;
}

// Setup plus N frequencies ν = nu (1 + 0.01 i), each with its K2 and solve.
void sweep(benchmark::State& state, int spec, SolveStrategy strategy)
{
  const Case& c = get_case(spec);
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state)
    with_green(c, c.nu, [&](const auto& g0) {
      const System s(c.body.mesh, bie::singular_model(g0), strategy);
      for (int i = 0; i < n; ++i) {
        const double nu = c.nu * (1 + 0.01 * i);
        with_green(c, nu, [&](const auto& g) {
          benchmark::DoNotOptimize(s.solve(g, nu, c.loads).data());
          return 0;
        });
      }
      return 0;
    });
  state.counters["frequencies"] = n;
}

void register_all()
{
  for (int spec = 0; spec < static_cast<int>(std::size(specs)); ++spec) {
    const std::string name = specs[spec].name;
    auto reg = [&](const std::string& what, auto&& f) {
      benchmark::RegisterBenchmark(("coupled_" + what + "_" + name).c_str(), f)
          ->Iterations(1)
          ->Unit(benchmark::kSecond)
          ->UseRealTime();
    };
    reg("setup_frontal", [=](benchmark::State& s) { setup(s, spec, SolveStrategy::frontal); });
    reg("setup_splu", [=](benchmark::State& s) { setup(s, spec, SolveStrategy::sparse_lu); });
    reg("k2", [=](benchmark::State& s) { coupling(s, spec); });
    reg("solve_frontal", [=](benchmark::State& s) { solve(s, spec, SolveStrategy::frontal); });
    reg("solve_splu", [=](benchmark::State& s) { solve(s, spec, SolveStrategy::sparse_lu); });
    reg("dense_lu_retained", [=](benchmark::State& s) { dense_lu(s, spec, false); });
    reg("dense_lu_sj", [=](benchmark::State& s) { dense_lu(s, spec, true); });
    for (const int n : {1, 4})
      benchmark::RegisterBenchmark(("coupled_sweep_frontal_" + name).c_str(),
                                   [=](benchmark::State& s) { sweep(s, spec, SolveStrategy::frontal); })
          ->Arg(n)
          ->Iterations(1)
          ->Unit(benchmark::kSecond)
          ->UseRealTime();
  }
}

}  // namespace

int main(int argc, char** argv)
{
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
