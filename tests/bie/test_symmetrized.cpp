// The integral equation of a symmetric problem, irrep by irrep (bie/symmetrized.hpp): the
// image-combined operators U_χ, V_χ on a fundamental surface against the full operators of its
// mirror completion, and the DtN map of each irrep on exact outgoing solutions of its parity.
#include <cfebi/bie/green_models.hpp>
#include <cfebi/bie/operators.hpp>
#include <cfebi/bie/symmetrized.hpp>
#include <cfebi/bie/verification.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/element/quad8.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/mesh/shapes.hpp>
#include <cfebi/symmetry.hpp>

#include "support/tolerance.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <random>
#include <vector>

using namespace cfebi;
using bie::Point3;
using element::Quad8;

namespace {

template <class G>
bie::SymmetryPlanes planes_of()
{
  return {symmetry::has_mirror<G>(0), symmetry::has_mirror<G>(1)};
}

double max_abs(const Eigen::VectorXcd& v)
{
  return v.cwiseAbs().maxCoeff();
}

// Random complex values on the active unknowns, zero on the others.
Eigen::VectorXcd random_on(const std::vector<int>& active, int n, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXcd x = Eigen::VectorXcd::Zero(n);
  for (int j : active) x(j) = {u(rng), u(rng)};
  return x;
}

struct Differences {
  double U = 0, V = 0, dtn = 0, inactive_flux = 0;
};

// For every irrep: random φ, q of its type on the fundamental surface, extended to the mirror
// completion; the full operators' rows at the fundamental collocation points against U_χ, V_χ
// (relative, max norm), and the same for the DtN maps.
template <class G, class Green>
Differences compare_with_full(const bie::BoundarySurface<Quad8>& s, const Green& green, double nu,
                              const symmetry::BodyPermutation<G>& boxes = {})
{
  const auto model = bie::singular_model(green);
  const auto reduced_static = bie::symmetrized_static_operators<G>(s, model);
  const auto reduced = bie::symmetrized_frequency_operators(s, reduced_static, green, nu);
  const auto completion = bie::mirror_completion<G>(s, boxes);
  const auto& full = completion.surface;
  const auto full_static = bie::static_operators(full, model);
  const auto f = bie::frequency_operators(full, full_static, green, nu);
  const Eigen::MatrixXcd full_dtn = bie::dirichlet_to_neumann(f);
  std::mt19937 rng(5);
  Differences d;
  for (int chi = 0; chi < G::order; ++chi) {
    INFO("irrep " << G::irrep_names[chi]);
    const auto active = bie::active_unknowns<G>(s, chi);
    const Eigen::VectorXcd phi = random_on(active.potential, s.n_potential(), rng);
    const Eigen::VectorXcd q = random_on(active.flux, s.n_flux(), rng);
    const Eigen::VectorXcd phi_full =
        bie::extend<G>(completion.potential, full.n_potential(), chi, phi);
    const Eigen::VectorXcd q_full = bie::extend<G>(completion.flux, full.n_flux(), chi, q);
    // the fundamental rows are the first n_flux of the completion
    const Eigen::VectorXcd u_full = (f.U * phi_full).head(s.n_flux()),
                           v_full = (f.V * q_full).head(s.n_flux());
    const Eigen::VectorXcd u_red = reduced[chi].U * phi, v_red = reduced[chi].V * q;
    d.U = std::max(d.U, max_abs(u_full - u_red) / max_abs(u_full));
    d.V = std::max(d.V, max_abs(v_full - v_red) / max_abs(v_full));
    const Eigen::VectorXcd dtn_full = full_dtn * phi_full;
    const Eigen::VectorXcd dtn_red =
        bie::symmetrized_dirichlet_to_neumann<G>(s, reduced[chi], chi) * phi;
    d.dtn = std::max(d.dtn, max_abs(dtn_full.head(s.n_flux()) - dtn_red) / max_abs(dtn_full));
    // the full DtN map keeps the type: the flux unknowns that vanish by parity come out zero
    std::vector<bool> is_active(static_cast<std::size_t>(s.n_flux()), false);
    for (int i : active.flux) is_active[static_cast<std::size_t>(i)] = true;
    for (int i = 0; i < s.n_flux(); ++i)
      if (!is_active[static_cast<std::size_t>(i)])
        d.inactive_flux = std::max(d.inactive_flux, std::abs(dtn_full(i)) / max_abs(dtn_full));
    // and the image of a type-χ flux is χ(g) times it
    const Eigen::VectorXcd back = bie::project<G>(completion.flux, chi, dtn_full);
    d.dtn = std::max(d.dtn, max_abs(back - dtn_full.head(s.n_flux())) / max_abs(dtn_full));
  }
  return d;
}

template <class G, class Green>
Differences compare_with_full(const bie::Box& box, double h, const Green& green, double nu)
{
  return compare_with_full<G>(bie::box_surface<Quad8>(box, h, {.fundamental = planes_of<G>()}),
                              green, nu);
}

// Σ_g χ(g) G(x; g x_s): an exact outgoing solution of type χ with its sources inside the box.
template <class G, class Green>
struct SymmetricSources {
  const Green& green;
  Point3 source;
  int irrep;
  std::complex<double> value(const Point3& p) const
  {
    std::complex<double> v{};
    for (int g = 0; g < G::order; ++g)
      v += static_cast<double>(symmetry::character<G>(irrep, g)) *
           bie::PointSourceField<Green>{green, G::elements[g].apply(source)}.value(p);
    return v;
  }
  std::array<std::complex<double>, 3> gradient(const Point3& p) const
  {
    std::array<std::complex<double>, 3> v{};
    for (int g = 0; g < G::order; ++g) {
      const auto d = bie::PointSourceField<Green>{green, G::elements[g].apply(source)}.gradient(p);
      for (int k = 0; k < 3; ++k)
        v[k] += static_cast<double>(symmetry::character<G>(irrep, g)) * d[k];
    }
    return v;
  }
};

// Flux error of irrep χ's DtN map on the fundamental surface, and of the full DtN map on the mirror
// completion (the same discrete problem: equal to round-off).
template <class G, class Green>
std::pair<double, double> dtn_error(const bie::Box& box, double h, const Green& green, double nu,
                                    const Point3& source, int chi, bool with_full)
{
  const auto s = bie::box_surface<Quad8>(box, h, {.fundamental = planes_of<G>()});
  const auto model = bie::singular_model(green);
  const auto op = bie::symmetrized_static_operators<G>(s, model);
  const auto f = bie::symmetrized_frequency_operators(s, op, green, nu);
  const SymmetricSources<G, Green> exact{green, source, chi};
  Eigen::VectorXcd phi(s.n_potential());
  for (int j = 0; j < s.n_potential(); ++j) phi(j) = exact.value(s.nodes[j]);
  const Eigen::VectorXcd q = bie::symmetrized_dirichlet_to_neumann<G>(s, f[chi], chi) * phi;
  const double reduced = bie::flux_relative_error(s, op.direct, q, exact);
  double full_error = -1;
  if (with_full) {
    const auto completion = bie::mirror_completion<G>(s);
    const auto& full = completion.surface;
    const auto full_static = bie::static_operators(full, model);
    Eigen::VectorXcd phi_full(full.n_potential());
    for (int j = 0; j < full.n_potential(); ++j) phi_full(j) = exact.value(full.nodes[j]);
    const Eigen::VectorXcd q_full =
        bie::dirichlet_to_neumann(bie::frequency_operators(full, full_static, green, nu)) *
        phi_full;
    full_error = bie::flux_relative_error(full, full_static, q_full, exact);
  }
  return {reduced, full_error};
}

}  // namespace

TEST_CASE(
    "Fundamental box surfaces: mirror nodes keep their collocation points on the mirror; the "
    "completion is symmetric",
    "[bie][property]")
{
  const bie::Box box{0.0, 0.0, 0.5, 0.75, 0.5, false};
  const double h = 0.25;
  const auto half = bie::box_surface<Quad8>(box, h, {.fundamental = {true, false}});
  const auto quarter = bie::box_surface<Quad8>(box, h, {.fundamental = {true, true}});
  const auto whole = bie::box_surface<Quad8>(box, h);
  for (const auto* s : {&half, &quarter}) {
    for (int e = 0; e < s->n_elements(); ++e)
      for (int a = 0; a < Quad8::n_nodes; ++a) {
        const auto& node = s->nodes[s->elements[e][a]];
        const auto& c = s->collocation[s->element_flux[e][a]];
        if (node[0] == 0.0) CHECK(c.x[0] == 0.0);
        if (s == &quarter && node[1] == 0.0) CHECK(c.x[1] == 0.0);
        CHECK(c.x[2] < 0);  // never on the waterline
      }
  }
  // The completions have the full surface's elements, nodes and flux unknowns.
  const auto full_half = bie::mirror_completion<symmetry::ReflectionX>(half);
  const auto full_quarter = bie::mirror_completion<symmetry::TwoPlanes>(quarter);
  for (const auto* full : {&full_half.surface, &full_quarter.surface}) {
    const auto& group =
        full == &full_half.surface
            ? std::vector<symmetry::Operation>{symmetry::identity, {-1, 1}}
            : std::vector<symmetry::Operation>(symmetry::TwoPlanes::elements.begin(),
                                               symmetry::TwoPlanes::elements.end());
    CHECK(full->n_elements() == whole.n_elements());
    CHECK(full->n_potential() == whole.n_potential());
    CHECK(full->n_flux() == whole.n_flux());
    bie::check_planar_axis_aligned(*full);
    // every mirror image of a collocation point is a collocation point, on the image element
    for (const auto& c : full->collocation)
      for (const auto& op : group) {
        const Point3 y = op.apply(c.x);
        int found = 0;
        for (const auto& d : full->collocation)
          found +=
              std::abs(d.x[0] - y[0]) + std::abs(d.x[1] - y[1]) + std::abs(d.x[2] - y[2]) < 1e-12;
        CHECK(found == 1);
      }
    // collocation points lie on their elements
    for (const auto& c : full->collocation) {
      const Point3 y = element::map<Quad8, 3>(full->element_nodes(c.element), c.reference);
      CHECK(std::abs(y[0] - c.x[0]) + std::abs(y[1] - c.x[1]) + std::abs(y[2] - c.x[2]) < 1e-14);
    }
  }
  // W sums to the area: the completion's orientation and Jacobians are right.
  const auto op = bie::static_operators(full_quarter.surface, bie::SingularModel{});
  CHECK(op.W.sum() == Approx(2 * (1.5 * 0.5) + 2 * (1.0 * 0.5) + 1.0 * 1.5).epsilon(1e-13));
  CHECK(full_quarter.flux[0][7] == 7);
  CHECK(full_quarter.potential[3].size() == static_cast<std::size_t>(quarter.n_potential()));
}

TEST_CASE(
    "The S_J surface of a half or quarter mesh is a fundamental surface whose completion is the "
    "full mesh's",
    "[bie][property]")
{
  mesh::ShapeOptions o;
  o.level = 1;
  const auto whole = bie::extract_surface(mesh::barge<element::Hex20>(1.0, 0.6, 0.2, o).mesh);
  auto check = [&](const auto& fundamental, const auto& completion, bool cut_y) {
    for (int e = 0; e < fundamental.n_elements(); ++e)
      for (int a = 0; a < Quad8::n_nodes; ++a) {
        const auto& node = fundamental.nodes[fundamental.elements[e][a]];
        const auto& c = fundamental.collocation[fundamental.element_flux[e][a]];
        if (node[0] == 0.0) CHECK(c.x[0] == 0.0);
        if (cut_y && node[1] == 0.0) CHECK(c.x[1] == 0.0);
      }
    CHECK(completion.surface.n_elements() == whole.n_elements());
    CHECK(completion.surface.n_potential() == whole.n_potential());
    CHECK(completion.surface.n_flux() == whole.n_flux());
    // every full mesh node is a node of the completion
    for (const auto& p : whole.nodes) {
      int found = 0;
      for (const auto& q : completion.surface.nodes)
        found += std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) < 1e-12;
      CHECK(found == 1);
    }
  };
  o.domain = mesh::Domain::half_x;
  const auto half = bie::extract_surface(mesh::barge<element::Hex20>(1.0, 0.6, 0.2, o).mesh);
  check(half, bie::mirror_completion<symmetry::ReflectionX>(half), false);
  o.domain = mesh::Domain::quarter;
  const auto quarter = bie::extract_surface(mesh::barge<element::Hex20>(1.0, 0.6, 0.2, o).mesh);
  check(quarter, bie::mirror_completion<symmetry::TwoPlanes>(quarter), true);
}

TEST_CASE(
    "Irrep operators U_chi, V_chi equal the full operators on vectors of their type, deep and "
    "finite depth, one and two planes",
    "[bie][accuracy]")
{
  const double nu = 1.2;
  // 1e-10: the quadratures of the image pairs are the images of the full surface's quadratures,
  // so the two differ by summation order only (measured ≤ 1e-13).
  const double tolerance = 1e-10;
  SECTION("x = 0, deep water, lifted box")
  {
    const green::InfiniteDepthGreen g(nu);
    const auto d =
        compare_with_full<symmetry::ReflectionX>({0.0, 0.3, 0.5, 0.4, 0.5, false}, 0.25, g, nu);
    INFO("U " << d.U << ", V " << d.V << ", DtN " << d.dtn << ", inactive flux "
              << d.inactive_flux);
    CHECK(d.U <= tolerance);
    CHECK(d.V <= tolerance);
    CHECK(d.dtn <= tolerance);
    CHECK(d.inactive_flux <= tolerance);
  }
  SECTION("y = 0, finite depth, lifted box")
  {
    const green::FiniteDepthGreen g(nu, 1.0);
    const auto d =
        compare_with_full<symmetry::ReflectionY>({0.2, 0.0, 0.4, 0.5, 0.6, false}, 0.25, g, nu);
    INFO("U " << d.U << ", V " << d.V << ", DtN " << d.dtn << ", inactive flux "
              << d.inactive_flux);
    CHECK(d.U <= tolerance);
    CHECK(d.V <= tolerance);
    CHECK(d.dtn <= tolerance);
    CHECK(d.inactive_flux <= tolerance);
  }
  SECTION("both planes, deep water, lifted box")
  {
    const green::InfiniteDepthGreen g(nu);
    const auto d =
        compare_with_full<symmetry::TwoPlanes>({0.0, 0.0, 0.5, 0.4, 0.5, false}, 0.25, g, nu);
    INFO("U " << d.U << ", V " << d.V << ", DtN " << d.dtn << ", inactive flux "
              << d.inactive_flux);
    CHECK(d.U <= tolerance);
    CHECK(d.V <= tolerance);
    CHECK(d.dtn <= tolerance);
    CHECK(d.inactive_flux <= tolerance);
  }
  SECTION("mirror twins: two boxes exchanged by x = 0, finite depth")
  {
    // The fundamental surface is the box of body 1 (x > 0) alone; σ_x maps it onto body 0's.
    const green::FiniteDepthGreen g(nu, 1.0);
    const auto boxes =
        symmetry::body_permutation<symmetry::ReflectionX>({{-0.7, 0.1, 0.0}, {0.7, 0.1, 0.0}});
    const auto s = bie::box_surface<Quad8>({0.7, 0.1, 0.4, 0.3, 0.5, false}, 0.25, {.box_id = 1});
    const auto d = compare_with_full<symmetry::ReflectionX>(s, g, nu, boxes);
    INFO("U " << d.U << ", V " << d.V << ", DtN " << d.dtn << ", inactive flux "
              << d.inactive_flux);
    CHECK(d.U <= tolerance);
    CHECK(d.V <= tolerance);
    CHECK(d.dtn <= tolerance);
    CHECK(d.inactive_flux == 0.0);  // nothing lies on the mirror
  }
  SECTION("both planes, finite depth, box on the seabed")
  {
    const green::FiniteDepthGreen g(nu, 1.0);
    const auto d =
        compare_with_full<symmetry::TwoPlanes>({0.0, 0.0, 0.5, 0.4, 1.0, true}, 0.25, g, nu);
    INFO("U " << d.U << ", V " << d.V << ", DtN " << d.dtn << ", inactive flux "
              << d.inactive_flux);
    CHECK(d.U <= tolerance);
    CHECK(d.V <= tolerance);
    CHECK(d.dtn <= tolerance);
    CHECK(d.inactive_flux <= tolerance);
  }
}

TEST_CASE(
    "Irrep DtN maps reproduce exact outgoing solutions of each parity at order >= 2, as the full "
    "map does",
    "[bie][accuracy]")
{
  const double nu = 1.0;
  const bie::Box box{0.0, 0.0, 0.5, 0.5, 0.5, false};
  const Point3 source{0.15, 0.1, -0.25};  // its images are inside the box too
  SECTION("x = 0, deep water")
  {
    const green::InfiniteDepthGreen g(nu);
    for (int chi = 0; chi < 2; ++chi) {
      const auto [e0, full0] =
          dtn_error<symmetry::ReflectionX>(box, 0.25, g, nu, source, chi, true);
      const auto [e1, unused] =
          dtn_error<symmetry::ReflectionX>(box, 0.125, g, nu, source, chi, false);
      INFO("irrep " << symmetry::ReflectionX::irrep_names[chi] << ": errors " << e0 << " (full "
                    << full0 << ") " << e1 << ", rate " << std::log2(e0 / e1));
      CHECK(test::close(e0, full0, 1e-9));
      CHECK(std::log2(e0 / e1) >= 2.0);
      CHECK(e1 < 0.05);
    }
  }
  SECTION("both planes, finite depth")
  {
    const green::FiniteDepthGreen g(nu, 1.0);
    for (int chi = 0; chi < 4; ++chi) {
      const auto [e0, full0] = dtn_error<symmetry::TwoPlanes>(box, 0.25, g, nu, source, chi, true);
      const auto [e1, unused] =
          dtn_error<symmetry::TwoPlanes>(box, 0.125, g, nu, source, chi, false);
      INFO("irrep " << symmetry::TwoPlanes::irrep_names[chi] << ": errors " << e0 << " (full "
                    << full0 << ") " << e1 << ", rate " << std::log2(e0 / e1));
      CHECK(test::close(e0, full0, 1e-9));
      CHECK(std::log2(e0 / e1) >= 2.0);
      CHECK(e1 < 0.05);
    }
  }
}

TEST_CASE("Symmetrized operators reject a surface outside the fundamental domain", "[bie][errors]")
{
  const bie::Box box{0.0, 0.0, 0.5, 0.5, 0.5, false};
  const auto whole = bie::box_surface<Quad8>(box, 0.5);
  CHECK_THROWS_WITH(
      bie::symmetrized_static_operators<symmetry::ReflectionX>(whole, bie::SingularModel{}),
      Catch::Contains("fundamental part"));
  CHECK_THROWS_WITH(bie::box_surface<Quad8>(bie::Box{0.1, 0.0, 0.5, 0.5, 0.5, false}, 0.5,
                                            {.fundamental = {true, false}}),
                    Catch::Contains("centred on x = 0"));
}

TEST_CASE("Irregular frequencies per irrep: near the box's first odd-x/even-y eigenvalue only that irrep's "
          "V_chi becomes singular",
          "[bie][symmetry]")
{
  // Box 1 × 0.75 × 0.5 (half-widths 0.5, 0.375), deep water, quarter surface h = 0.125. The
  // lowest eigenfunctions: (m, n) = (1, 1) even-x/even-y and (2, 1) odd-x/even-y.
  const bie::Box box{0.0, 0.0, 0.5, 0.375, 0.5, false};
  const auto s = bie::box_surface<Quad8>(box, 0.125, {.fundamental = {true, true}});
  using G = symmetry::TwoPlanes;
  const double nu21 = bie::irregular_nu(box, 2, 1);
  const bie::IrregularFrequency f21{2, 1, 0, nu21, bie::symmetry_class_of(2, 1)};
  const auto affected = bie::affected_irreps<G>(box, f21);
  int oe = -1;
  for (int chi = 0; chi < G::order; ++chi)
    if (G::irrep_names[chi] == "oe") oe = chi;
  REQUIRE(oe >= 0);
  for (int chi = 0; chi < G::order; ++chi) CHECK(affected[chi] == (chi == oe));
  // A twin's box (off the mirror x = 0) is affected in both x-parities.
  const bie::Box twin{2.0, 0.0, 0.5, 0.375, 0.5, false};
  const auto affected_twin = bie::affected_irreps<G>(twin, f21);
  CHECK(std::count(affected_twin.begin(), affected_twin.end(), true) == 2);

  // σ_min / σ_max of V_χ across ±3 % of ν21: the discrete eigenvalue lies close to ν21; the
  // affected irrep's ratio dips by orders of magnitude there, the others stay flat (measured:
  // oe from 5.5e-3 down to 5.1e-6, a factor 9.2e-4; ee, eo, oo vary by at most 17 %).
  const auto op = bie::symmetrized_static_operators<G>(s, bie::singular_model(green::InfiniteDepthGreen(1.0)));
  std::array<double, 4> lowest{1, 1, 1, 1}, highest{0, 0, 0, 0};
  for (int k = -6; k <= 6; ++k) {
    const double nu = nu21 * (1 + 0.005 * k);
    const auto fo = bie::symmetrized_frequency_operators(s, op, green::InfiniteDepthGreen(nu), nu);
    for (int chi = 0; chi < G::order; ++chi) {
      const auto a = bie::active_unknowns<G>(s, chi);
      Eigen::MatrixXcd V(a.flux.size(), a.flux.size());
      for (std::size_t r = 0; r < a.flux.size(); ++r)
        for (std::size_t c = 0; c < a.flux.size(); ++c) V(r, c) = fo[chi].V(a.flux[r], a.flux[c]);
      const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(V);
      const double ratio = svd.singularValues().minCoeff() / svd.singularValues().maxCoeff();
      lowest[chi] = std::min(lowest[chi], ratio);
      highest[chi] = std::max(highest[chi], ratio);
    }
  }
  for (int chi = 0; chi < G::order; ++chi) {
    INFO("irrep " << G::irrep_names[chi] << ": sigma_min/sigma_max of V from " << lowest[chi] << " to " << highest[chi]);
    if (chi == oe)
      CHECK(lowest[chi] < 0.01 * highest[chi]);
    else
      CHECK(lowest[chi] > 0.5 * highest[chi]);
  }
}
