// The symmetric coupled solve (hydro::SymmetricCoupledSystem) against the unreduced solve of the
// same mesh: setup (the constructor) and one frequency (solve_frequency: 6 rigid modes and 2
// headings, radiation and diffraction) for one mirror plane (ReflectionX, the half mesh) and two
// (TwoPlanes, the quarter mesh). "full" is CoupledSystem of the mirror completion of the same
// fundamental mesh and S_J surface (hydro::mirror_completed_problem), which the reduced solve
// equals to round-off (tests/coupled/test_symmetric_system.cpp).
//
// Cases: the truncated cylinder a = 1, draft 1, depth 3 (finite-depth Green's function), level 1
// with edge grading 4 (the 1 % mesh of docs/validation.md), ka = 0.5; the barge 2 × 1 × 0.5 in
// deep water, level 2, ν = 1.
//
//   ./bench_symmetry --benchmark_filter=cylinder
//
// One iteration each (seconds); counters: nodes solved (fundamental or full). Tables in
// docs/performance.md ("Symmetry").
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/hydro/symmetric_system.hpp>
#include <cfebi/mesh/shapes.hpp>
#include <cfebi/symmetry.hpp>

#include <benchmark/benchmark.h>

#include <limits>
#include <map>
#include <memory>
#include <string>

namespace {

using namespace cfebi;
using E = element::Hex20;

enum Body { cylinder, barge };

/// The fundamental mesh of body `b` for group G and the whole problem it stands for.
template <class G>
struct Case {
  hydro::WaveConditions water;
  double nu = 0;
  mesh::BodyMesh<E> body;
  std::unique_ptr<hydro::MirrorCompletedProblem<G, E>> full;
};

template <class G>
const Case<G>& get_case(Body b)
{
  static std::map<int, std::unique_ptr<Case<G>>> cache;
  auto& p = cache[b];
  if (!p) {
    p = std::make_unique<Case<G>>();
    mesh::ShapeOptions o;
    o.domain = G::order == 4 ? mesh::Domain::quarter : mesh::Domain::half_x;
    if (b == cylinder) {
      o.level = 1;
      o.water_depth = 3.0;
      o.edge_grading = 4.0;
      p->water = {1.0, 1.0, 3.0};
      p->nu = 0.5 * std::tanh(0.5 * 3.0);  // ka = 0.5
      p->body = mesh::truncated_cylinder<E>(1.0, 1.0, o);
    } else {
      o.level = 2;
      p->water = {1.0, 1.0, std::numeric_limits<double>::infinity()};
      p->nu = 1.0;
      p->body = mesh::barge<E>(2.0, 1.0, 0.5, o);
    }
    p->full = std::make_unique<hydro::MirrorCompletedProblem<G, E>>(hydro::mirror_completed_problem<G>(p->body.mesh));
  }
  return *p;
}

template <class G, class Green>
bie::SingularModel model_of(const Case<G>& c)
{
  return bie::singular_model(hydro::make_green<Green>(hydro::Frequency::from_nu(c.nu, c.water)));
}

template <class G, class Green>
void solve_one(benchmark::State& state, const auto& system, const Case<G>& c)
{
  const auto f = hydro::Frequency::from_nu(c.nu, c.water);
  const hydro::ModeSet modes({{0, 0, 0}});
  for (auto _ : state) {
    const auto g = hydro::make_green<Green>(f);
    const auto r = hydro::solve_frequency(system, g, f, {0.0, pi / 4}, modes);
    benchmark::DoNotOptimize(r.added_mass.data());
  }
}

template <class G, class Green>
void setup_reduced(benchmark::State& state, Body b)
{
  const auto& c = get_case<G>(b);
  for (auto _ : state) {
    const hydro::SymmetricCoupledSystem<E, G> system(c.body.mesh, model_of<G, Green>(c));
    benchmark::DoNotOptimize(&system);
  }
  state.counters["nodes"] = c.body.mesh.n_nodes();
}

template <class G, class Green>
void setup_full(benchmark::State& state, Body b)
{
  const auto& c = get_case<G>(b);
  for (auto _ : state) {
    const hydro::CoupledSystem<E> system(c.full->mesh(), c.full->surface(), model_of<G, Green>(c));
    benchmark::DoNotOptimize(&system);
  }
  state.counters["nodes"] = c.full->mesh().n_nodes();
}

template <class G, class Green>
void frequency_reduced(benchmark::State& state, Body b)
{
  const auto& c = get_case<G>(b);
  const hydro::SymmetricCoupledSystem<E, G> system(c.body.mesh, model_of<G, Green>(c));
  solve_one<G, Green>(state, system, c);
  state.counters["nodes"] = c.body.mesh.n_nodes();
}

template <class G, class Green>
void frequency_full(benchmark::State& state, Body b)
{
  const auto& c = get_case<G>(b);
  const hydro::CoupledSystem<E> system(c.full->mesh(), c.full->surface(), model_of<G, Green>(c));
  solve_one<G, Green>(state, system, c);
  state.counters["nodes"] = c.full->mesh().n_nodes();
}

using Finite = green::FiniteDepthGreen;
using Deep = green::InfiniteDepthGreen;
using X = symmetry::ReflectionX;
using XY = symmetry::TwoPlanes;

template <class G, class Green>
void register_case(const std::string& name, Body b)
{
  const auto add = [&](const char* what, void (*fn)(benchmark::State&, Body)) {
    benchmark::RegisterBenchmark((name + "/" + what).c_str(), [fn, b](benchmark::State& state) { fn(state, b); })
        ->Iterations(1)
        ->Unit(benchmark::kSecond);
  };
  add("setup_full", setup_full<G, Green>);
  add("setup_reduced", setup_reduced<G, Green>);
  add("frequency_full", frequency_full<G, Green>);
  add("frequency_reduced", frequency_reduced<G, Green>);
}

}  // namespace

int main(int argc, char** argv)
{
  register_case<X, Finite>("cylinder_x", cylinder);
  register_case<XY, Finite>("cylinder_xy", cylinder);
  register_case<X, Deep>("barge_x", barge);
  register_case<XY, Deep>("barge_xy", barge);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
