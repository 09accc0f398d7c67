// The sweep over frequencies on threads (hydro::Study::threads): a floating hemisphere a = 1 in
// deep water, level 1 in its automatic box (the 1 % mesh of docs/validation.md), 16 frequencies
// Ka = 0.1 … 1.6, one heading, solved by hydro::solve_study on 1 and 2 threads. The setup
// (prepare_study, the frontal condensation) is outside the timed loop; the manual time is the
// result's timing.sweep_s, the wall time of the frequency loop, so the ratio of the two rows is
// the speed-up of the sweep itself. Counters: frequencies, the setup's seconds.
//
//   ./bench_sweep --benchmark_repetitions=3
//
// Results in docs/performance.md ("Threads"), measured on an otherwise idle machine.
#include <cfebi/element/hex20.hpp>
#include <cfebi/hydro/study.hpp>
#include <cfebi/mesh/shapes.hpp>

#include <benchmark/benchmark.h>

#include <limits>
#include <memory>

namespace {

using namespace cfebi;
using E = element::Hex20;

struct Sweep {
  hydro::Study<E> study;
  std::unique_ptr<hydro::StudyModel<E>> model;
};

Sweep& sweep()
{
  static Sweep s = [] {
    Sweep out;
    out.study.water = {1.0, 1.0, std::numeric_limits<double>::infinity()};
    mesh::ShapeOptions o;
    o.level = 1;
    out.study.bodies.push_back({});
    out.study.bodies[0].mesh = mesh::hemisphere<E>(1.0, o);
    for (int i = 1; i <= 16; ++i) out.study.frequencies.push_back(hydro::Frequency::from_nu(0.1 * i, out.study.water));
    out.study.headings = {0.0};
    out.model = std::make_unique<hydro::StudyModel<E>>(hydro::prepare_study(out.study));
    return out;
  }();
  return s;
}

void BM_sweep(benchmark::State& state)
{
  Sweep& s = sweep();
  s.study.threads = static_cast<int>(state.range(0));
  double setup = 0;
  for (auto _ : state) {
    const hydro::StudyResult r = hydro::solve_study(s.study, *s.model);
    state.SetIterationTime(r.timing.sweep_s);
    setup = r.timing.setup_s;
    benchmark::DoNotOptimize(r.results.back().added_mass(2, 2));
  }
  state.counters["frequencies"] = static_cast<double>(s.study.frequencies.size());
  state.counters["setup_s"] = setup;
}

}  // namespace

BENCHMARK(BM_sweep)->ArgName("threads")->Arg(1)->Arg(2)->UseManualTime()->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
