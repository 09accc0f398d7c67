// Boundary-integral assembly on a box surface S_J: what each frequency costs.
//
// Geometry: one box of plan 2 × 2 and draught 1.5, lifted off the seabed, in water of depth
// d = 4 (finite depth, ν = 1.25, νd = 5) or deep water (ν = 1.25); Quad8 elements of size
// h = 0.5, 0.25, 0.125, which gives 209, 801 and 3137 potential nodes (the argument is the
// number of halvings, 0, 1, 2). 4 × 4 Gauss points per element for the smooth remainder.
//
// Benchmarks (names say the code path):
//  frequency_operators_fd_batch     frequency_operators(FiniteDepthGreen): gathered Gauss points,
//                                   G by green::evaluate_many (SIMD series), row accumulation
//  frequency_operators_fd_scalar    the same assembly, G by the scalar FiniteDepthGreen::evaluate
//                                   (the Green's function wrapped so that no batch path exists)
//  frequency_operators_fd_legacy    the element-by-element loop of commit 2fc930b (scalar G,
//                                   scatter into the column-major matrices), kept here as "before"
//  frequency_operators_deep         frequency_operators(InfiniteDepthGreen): its tabulated
//                                   evaluate_many (green/infinite_depth.hpp)
//  green_only_fd_scalar / _batch / green_only_deep_scalar
//                                   only G at the same (collocation point, Gauss point) pairs:
//                                   the share of the assembly spent in the Green's function
//  static_operators_fd              the once-per-geometry singular (Rankine + log) integrals
//  dtn_lu_solve                     dirichlet_to_neumann: dense complex LU of V and solve for U
// Counters: n_potential, n_flux (unknowns), pairs (G evaluations per call), evals_per_s.
#include <cfebi/simd/batch.hpp>  // first: see its note on GCC 12 intrinsic warnings
#include <cfebi/green/finite_depth_batch.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/bie/green_models.hpp>
#include <cfebi/bie/operators.hpp>
#include <cfebi/bie/surface.hpp>
#include <cfebi/element/quad8.hpp>

#include <benchmark/benchmark.h>

#include <cmath>
#include <complex>
#include <map>
#include <memory>
#include <vector>

namespace {

using namespace cfebi;
using F = element::Quad8;

constexpr double water_depth = 4.0, nu = 1.25;
const bie::Box box{0.0, 0.0, 1.0, 1.0, 1.5, false};

double element_size(int level) { return 0.5 / (1 << level); }

/// FiniteDepthGreen with only the scalar interface: no green::evaluate_many applies to it, so
/// frequency_operators takes its generic (one point at a time) path.
struct ScalarOnlyFiniteDepth {
  green::FiniteDepthGreen g;
  green::GreenValue<double> evaluate(double R, double z, double zeta) const { return g.evaluate(R, z, zeta); }
  green::GreenValue<double> singular(double R, double z, double zeta) const { return g.singular(R, z, zeta); }
  green::GreenValue<double> smooth(double R, double z, double zeta) const { return g.smooth(R, z, zeta); }
};
static_assert(green::GreenFunction<ScalarOnlyFiniteDepth>);

/// The assembly of the wave part as it was in commit 2fc930b (before the restructuring).
template <class Green>
bie::FrequencyOperators legacy_frequency_operators(const bie::BoundarySurface<F>& s, const bie::StaticOperators<F>& op,
                                                   const Green& g, double nu_)
{
  const int nq = s.n_flux();
  const double log_coefficient = op.model.logarithm ? -2.0 * nu_ : 0.0;
  bie::FrequencyOperators f;
  f.U = (two_pi * op.collocation_shape - op.U_rankine - log_coefficient * op.U_log).template cast<std::complex<double>>();
  f.V = (-(op.V_rankine + log_coefficient * op.V_log)).template cast<std::complex<double>>();
  for (int i = 0; i < nq; ++i) {
    const bie::Point3 p = s.collocation[i].x;
    for (int e = 0; e < s.n_elements(); ++e)
      for (const auto& q : op.gauss_points[e]) {
        const double dx = p[0] - q.x[0], dy = p[1] - q.x[1];
        const double R = std::sqrt(dx * dx + dy * dy);
        const auto gv = g.evaluate(R, p[2], q.x[2]);
        const auto t = bie::detail::singular_terms(op.model, p, q.x, q.unit_normal, true);
        const std::complex<double> smooth = gv.value - (t.direct + t.images + log_coefficient * t.log);
        const double dR_dn = R > 0 ? -(dx * q.unit_normal[0] + dy * q.unit_normal[1]) / R : 0.0;
        const std::complex<double> smooth_dn = gv.d_dR * dR_dn + gv.d_dzeta * q.unit_normal[2] -
                                               (t.direct_dn + t.images_dn + log_coefficient * t.log_dn);
        for (int a = 0; a < F::n_nodes; ++a) {
          const double w = q.weight * q.shape[a];
          f.U(i, s.elements[e][a]) -= w * smooth_dn;
          f.V(i, s.element_flux[e][a]) -= w * smooth;
        }
      }
  }
  return f;
}

/// Surface, its static operators and the (R, z, ζ) of every (collocation, Gauss) pair, per level.
struct Case {
  bie::BoundarySurface<F> s;
  std::unique_ptr<bie::StaticOperators<F>> op_fd, op_deep;
  std::vector<double> R, z, zeta;  // one row (collocation point) after the other
  std::size_t n_gauss = 0;
  explicit Case(int level) : s(bie::box_surface<F>(box, element_size(level))) {}
  const bie::StaticOperators<F>& fd()
  {
    if (!op_fd) op_fd = std::make_unique<bie::StaticOperators<F>>(bie::static_operators(s, bie::singular_model(green::FiniteDepthGreen(nu, water_depth))));
    return *op_fd;
  }
  const bie::StaticOperators<F>& deep()
  {
    if (!op_deep) op_deep = std::make_unique<bie::StaticOperators<F>>(bie::static_operators(s, bie::singular_model(green::InfiniteDepthGreen(nu))));
    return *op_deep;
  }
  void pairs()
  {
    if (!R.empty()) return;
    const auto& op = fd();
    for (const auto& c : s.collocation)
      for (const auto& pts : op.gauss_points)
        for (const auto& q : pts) {
          R.push_back(std::hypot(c.x[0] - q.x[0], c.x[1] - q.x[1]));
          z.push_back(c.x[2]);
          zeta.push_back(q.x[2]);
        }
    n_gauss = R.size() / s.collocation.size();
  }
};

Case& get(int level)
{
  static std::map<int, std::unique_ptr<Case>> cases;
  auto& c = cases[level];
  if (!c) c = std::make_unique<Case>(level);
  return *c;
}

void counters(benchmark::State& state, const Case& c, double pairs)
{
  state.counters["n_potential"] = c.s.n_potential();
  state.counters["n_flux"] = c.s.n_flux();
  state.counters["pairs"] = pairs;
  state.counters["evals_per_s"] = benchmark::Counter(pairs * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

double n_pairs(Case& c)
{
  std::size_t n = 0;
  for (const auto& pts : c.fd().gauss_points) n += pts.size();
  return static_cast<double>(n) * c.s.n_flux();
}

void BM_frequency_operators_fd_batch(benchmark::State& state)
{
  Case& c = get(static_cast<int>(state.range(0)));
  const auto& op = c.fd();
  const green::FiniteDepthGreen g(nu, water_depth);
  for (auto _ : state) benchmark::DoNotOptimize(bie::frequency_operators(c.s, op, g, nu));
  counters(state, c, n_pairs(c));
}

void BM_frequency_operators_fd_scalar(benchmark::State& state)
{
  Case& c = get(static_cast<int>(state.range(0)));
  const auto& op = c.fd();
  const ScalarOnlyFiniteDepth g{green::FiniteDepthGreen(nu, water_depth)};
  for (auto _ : state) benchmark::DoNotOptimize(bie::frequency_operators(c.s, op, g, nu));
  counters(state, c, n_pairs(c));
}

void BM_frequency_operators_fd_legacy(benchmark::State& state)
{
  Case& c = get(static_cast<int>(state.range(0)));
  const auto& op = c.fd();
  const green::FiniteDepthGreen g(nu, water_depth);
  for (auto _ : state) benchmark::DoNotOptimize(legacy_frequency_operators(c.s, op, g, nu));
  counters(state, c, n_pairs(c));
}

void BM_frequency_operators_deep(benchmark::State& state)
{
  Case& c = get(static_cast<int>(state.range(0)));
  const auto& op = c.deep();
  const green::InfiniteDepthGreen g(nu);
  for (auto _ : state) benchmark::DoNotOptimize(bie::frequency_operators(c.s, op, g, nu));
  counters(state, c, n_pairs(c));
}

void BM_green_only_fd_scalar(benchmark::State& state)
{
  Case& c = get(static_cast<int>(state.range(0)));
  c.pairs();
  const green::FiniteDepthGreen g(nu, water_depth);
  for (auto _ : state)
    for (std::size_t k = 0; k < c.R.size(); ++k) benchmark::DoNotOptimize(g.evaluate(c.R[k], c.z[k], c.zeta[k]));
  counters(state, c, static_cast<double>(c.R.size()));
  std::size_t n_integral = 0;
  for (double r : c.R) n_integral += r < g.switch_distance();
  state.counters["frac_integral"] = static_cast<double>(n_integral) / static_cast<double>(c.R.size());
}

void BM_green_only_fd_batch(benchmark::State& state)
{
  Case& c = get(static_cast<int>(state.range(0)));
  c.pairs();
  const green::FiniteDepthGreen g(nu, water_depth);
  std::vector<green::GreenValue<double>> out(c.n_gauss);
  for (auto _ : state)
    for (std::size_t row = 0; row < c.s.collocation.size(); ++row) {
      const std::size_t o = row * c.n_gauss;
      green::evaluate_many(g, std::span<const double>(c.R).subspan(o, c.n_gauss),
                           std::span<const double>(c.z).subspan(o, c.n_gauss),
                           std::span<const double>(c.zeta).subspan(o, c.n_gauss), std::span(out));
      benchmark::DoNotOptimize(out.data());
      benchmark::ClobberMemory();
    }
  counters(state, c, static_cast<double>(c.R.size()));
}

void BM_green_only_deep_scalar(benchmark::State& state)
{
  Case& c = get(static_cast<int>(state.range(0)));
  c.pairs();
  const green::InfiniteDepthGreen g(nu);
  for (auto _ : state)
    for (std::size_t k = 0; k < c.R.size(); ++k) benchmark::DoNotOptimize(g.evaluate(c.R[k], c.z[k], c.zeta[k]));
  counters(state, c, static_cast<double>(c.R.size()));
}

void BM_static_operators_fd(benchmark::State& state)
{
  Case& c = get(static_cast<int>(state.range(0)));
  const auto model = bie::singular_model(green::FiniteDepthGreen(nu, water_depth));
  for (auto _ : state) benchmark::DoNotOptimize(bie::static_operators(c.s, model));
  state.counters["n_potential"] = c.s.n_potential();
  state.counters["n_flux"] = c.s.n_flux();
}

void BM_dtn_lu_solve(benchmark::State& state)
{
  Case& c = get(static_cast<int>(state.range(0)));
  const auto f = bie::frequency_operators(c.s, c.fd(), green::FiniteDepthGreen(nu, water_depth), nu);
  for (auto _ : state) benchmark::DoNotOptimize(bie::dirichlet_to_neumann(f));
  state.counters["n_potential"] = c.s.n_potential();
  state.counters["n_flux"] = c.s.n_flux();
}

}  // namespace

// Levels 0, 1, 2 (209, 801, 3137 potential nodes). Each call at level 2 takes minutes: one
// iteration; select with --benchmark_filter.
BENCHMARK(BM_static_operators_fd)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_frequency_operators_fd_batch)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_frequency_operators_fd_scalar)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_frequency_operators_fd_legacy)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_frequency_operators_deep)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_green_only_fd_scalar)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_green_only_fd_batch)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_green_only_deep_scalar)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_dtn_lu_solve)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
