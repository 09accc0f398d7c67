// The exterior Dirichlet-to-Neumann map with the wave Green's functions:
// impose an exact outgoing solution on S_J, compute its flux through V⁻¹U, compare with the
// exact flux. References are closed forms evaluated with the C++ standard library's Bessel
// functions, independent of cfebi::special.
#include <cfebi/bie/operators.hpp>
#include <cfebi/element/quad8.hpp>
#include <cfebi/bie/green_models.hpp>
#include <cfebi/bie/verification.hpp>
#include <cfebi/core/constants.hpp>
#include <cfebi/special/dispersion.hpp>

#include "support/tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

using namespace cfebi;
using cfebi::bie::Point3;
using C = std::complex<double>;

TEST_CASE("Deep water, lifted boxes: the DtN map reproduces point sources at order >= 2",
          "[bie][accuracy]")
{
  struct Case {
    const char* name;
    bie::Box box;
    double nu;
    Point3 source;
  };
  // Cube-like, flat and tall boxes; sources centred and off-centre; ν away from every ν_mn.
  const Case c = GENERATE(Case{"cube", {0.0, 0.0, 0.5, 0.5, 0.5, false}, 1.0, {0.1, -0.05, -0.25}},
                          Case{"flat", {0.3, -0.2, 0.75, 0.5, 0.25, false}, 0.6, {0.5, -0.1, -0.12}},
                          Case{"tall", {0.0, 0.0, 0.3, 0.3, 0.75, false}, 2.0, {0.0, 0.05, -0.5}});
  INFO(c.name);
  REQUIRE(bie::near_irregular_frequencies(c.box, c.nu, 0.05).empty());
  const green::InfiniteDepthGreen g(c.nu);
  const bie::PointSourceField<green::InfiniteDepthGreen> exact{g, c.source};
  const double h0 = std::max({c.box.half_x, c.box.half_y, c.box.depth}) / 2;
  const double e0 = bie::dtn_error<element::Quad8>(c.box, h0, g, c.nu, exact).relative_error;
  const double e1 = bie::dtn_error<element::Quad8>(c.box, h0 / 2, g, c.nu, exact).relative_error;
  INFO("errors " << e0 << " " << e1 << ", rate " << std::log2(e0 / e1));
  CHECK(std::log2(e0 / e1) >= 2.0);
  CHECK(e1 < 0.1);  // guards against O(1) failures (a sign error gives errors near 1 or above)
}

TEST_CASE("Finite depth, box on the seabed: the DtN map reproduces cylindrical waves, order >= 2",
          "[bie][accuracy]")
{
  const double depth = 1.0, nu = 1.0;
  const bie::Box box{0.0, 0.0, 0.5, 0.5, depth, true};
  REQUIRE(bie::near_irregular_frequencies(box, nu, 0.05).empty());
  const green::FiniteDepthGreen g(nu, depth);
  const int n = GENERATE(0, 1, 2);
  const int mode = GENERATE(0, 1, 2);  // 0: propagating, m ≥ 1: evanescent k_m
  const double kappa = mode == 0 ? special::wavenumber(nu, depth)
                                 : special::evanescent_wavenumbers(nu, depth, mode).back();
  // Axis off-centre, 0.3 box widths... at least 0.25 of the box width from every face.
  const bie::CylindricalWave wave{mode == 0, kappa, depth, n, 0.1, -0.05};
  INFO("n = " << n << ", mode " << mode << ", kappa = " << kappa);
  const double e0 = bie::dtn_error<element::Quad8>(box, 0.5, g, nu, wave).relative_error;
  const double e1 = bie::dtn_error<element::Quad8>(box, 0.25, g, nu, wave).relative_error;
  INFO("errors " << e0 << " " << e1 << ", rate " << std::log2(e0 / e1));
  CHECK(std::log2(e0 / e1) >= 2.0);
  CHECK(e1 < 0.1);  // guards against O(1) failures (a sign error gives errors near 1 or above)
}

TEST_CASE("The lean multi-solution DtN check equals the full operators and the one-solution check",
          "[bie][accuracy]")
{
  // apply_dirichlet_to_neumann (no U, W or V⁻¹ U; one LU for all columns) against
  // static_operators + frequency_operators + dirichlet_to_neumann, and dtn_errors for several
  // solutions against dtn_error one by one, on coarse surfaces: finite depth on the seabed
  // (cylindrical waves of all three kinds) and deep water, lifted (point sources).
  const double depth = 1.0, nu = 1.0;
  const bie::Box seabed{0.0, 0.0, 0.5, 0.5, depth, true};
  const green::FiniteDepthGreen g(nu, depth);
  std::vector<bie::CylindricalWave> waves;
  for (int mode = 0; mode <= 2; ++mode) {
    const double kappa = mode == 0 ? special::wavenumber(nu, depth) : special::evanescent_wavenumbers(nu, depth, mode).back();
    waves.push_back({mode == 0, kappa, depth, mode == 1 ? 2 : 1, 0.1, -0.05});
  }
  const double h = 0.5;
  const auto s = bie::box_surface<element::Quad8>(seabed, h);
  Eigen::MatrixXcd phi(s.n_potential(), static_cast<Eigen::Index>(waves.size()));
  for (std::size_t c = 0; c < waves.size(); ++c)
    for (int j = 0; j < s.n_potential(); ++j) phi(j, static_cast<Eigen::Index>(c)) = waves[c].value(s.nodes[j]);
  const auto op = bie::static_operators(s, bie::singular_model(g));
  const Eigen::MatrixXcd q_full = bie::dirichlet_to_neumann(bie::frequency_operators(s, op, g, nu)) * phi;
  const Eigen::MatrixXcd q_lean = bie::apply_dirichlet_to_neumann(s, bie::singular_model(g), g, nu, phi);
  INFO("max |q_lean - q_full| / max |q_full| = " << (q_lean - q_full).cwiseAbs().maxCoeff() / q_full.cwiseAbs().maxCoeff());
  CHECK((q_lean - q_full).cwiseAbs().maxCoeff() <= 1e-12 * q_full.cwiseAbs().maxCoeff());

  const auto many = bie::dtn_errors<element::Quad8>(seabed, h, g, nu, waves);
  REQUIRE(many.size() == waves.size());
  for (std::size_t c = 0; c < waves.size(); ++c) {
    const auto one = bie::dtn_error<element::Quad8>(seabed, h, g, nu, waves[c]);
    const double full = bie::flux_relative_error(s, op, Eigen::VectorXcd(q_full.col(static_cast<Eigen::Index>(c))), waves[c]);
    INFO("wave " << c << ": many " << many[c].relative_error << ", one " << one.relative_error << ", full " << full);
    CHECK(many[c].n_flux == s.n_flux());
    CHECK(many[c].n_potential == s.n_potential());
    CHECK(test::close(many[c].relative_error, one.relative_error, 1e-12));
    CHECK(test::close(many[c].relative_error, full, 1e-12));
    CHECK(many[c].relative_error > 1e-3);  // a real error at this coarse level, not a round-off zero
  }

  // Deep water, lifted box, two point sources.
  const bie::Box lifted{0.0, 0.0, 0.5, 0.5, 0.5, false};
  const green::InfiniteDepthGreen deep(nu);
  const std::vector<bie::PointSourceField<green::InfiniteDepthGreen>> sources{{deep, {0.1, -0.05, -0.25}},
                                                                            {deep, {-0.2, 0.1, -0.3}}};
  const auto deep_many = bie::dtn_errors<element::Quad8>(lifted, 0.25, deep, nu, sources);
  const auto sd = bie::box_surface<element::Quad8>(lifted, 0.25);
  const auto opd = bie::static_operators(sd, bie::singular_model(deep));
  const Eigen::MatrixXcd dtn = bie::dirichlet_to_neumann(bie::frequency_operators(sd, opd, deep, nu));
  for (std::size_t c = 0; c < sources.size(); ++c) {
    Eigen::VectorXcd phi_c(sd.n_potential());
    for (int j = 0; j < sd.n_potential(); ++j) phi_c(j) = sources[c].value(sd.nodes[j]);
    const double full = bie::flux_relative_error(sd, opd, Eigen::VectorXcd(dtn * phi_c), sources[c]);
    INFO("source " << c << ": many " << deep_many[c].relative_error << ", full " << full);
    CHECK(test::close(deep_many[c].relative_error, full, 1e-12));
  }

  CHECK_THROWS_WITH(bie::apply_dirichlet_to_neumann(s, bie::singular_model(g), g, nu, Eigen::MatrixXcd(3, 1)),
                    Catch::Contains("potential unknowns"));
  CHECK_THROWS_WITH(bie::dtn_errors<element::Quad8>(seabed, h, g, nu, std::vector<bie::CylindricalWave>{}),
                    Catch::Contains("no exact solutions"));
}

TEST_CASE("At a predicted irregular frequency the DtN map fails; a box of another aspect ratio does not",
          "[bie][accuracy]")
{
  // Deep water, a point source on the box's axis (heave class: even in x and y, so the (1,1)
  // eigenfunction is excited). Box A has ν_11 = 4.44; box B has no ν_mn within 5 % of it.
  const bie::Box a{0.0, 0.0, 0.5, 0.5, 0.6, false};
  const bie::Box b{0.0, 0.0, 0.7, 0.45, 0.6, false};
  const double nu = bie::irregular_nu(a, 1, 1);
  REQUIRE(bie::near_irregular_frequencies(a, nu, 0.05).size() == 1);
  REQUIRE(bie::near_irregular_frequencies(b, nu, 0.05).empty());
  const green::InfiniteDepthGreen g(nu);
  const bie::PointSourceField<green::InfiniteDepthGreen> exact{g, {0.0, 0.0, -0.3}};
  const double h = 0.15;  // ≤ λ/9 at this ν
  const double error_a = bie::dtn_error<element::Quad8>(a, h, g, nu, exact).relative_error;
  const double error_b = bie::dtn_error<element::Quad8>(b, h, g, nu, exact).relative_error;
  const green::InfiniteDepthGreen g_low(0.8 * nu);
  const bie::PointSourceField<green::InfiniteDepthGreen> exact_low{g_low, {0.0, 0.0, -0.3}};
  const double error_a_low = bie::dtn_error<element::Quad8>(a, h, g_low, 0.8 * nu, exact_low).relative_error;
  INFO("box A at nu_11: " << error_a << ", box B: " << error_b << ", box A at 0.8 nu_11: " << error_a_low);
  CHECK(error_a > 10 * error_b);
  CHECK(error_a > 10 * error_a_low);
}

TEST_CASE("Deep water, cube-like lifted box: the DtN flux error reaches 1e-3 at h = lambda/100 (slow)",
          "[bie][accuracy][slow]")
{
  const double nu = 1.0;
  const bie::Box box{0.0, 0.0, 0.5, 0.5, 0.5, false};
  const green::InfiniteDepthGreen g(nu);
  const bie::PointSourceField<green::InfiniteDepthGreen> exact{g, {0.1, -0.05, -0.25}};
  const double e1 = bie::dtn_error<element::Quad8>(box, 0.125, g, nu, exact).relative_error;
  const double e2 = bie::dtn_error<element::Quad8>(box, 0.0625, g, nu, exact).relative_error;
  INFO("errors " << e1 << " " << e2 << ", order " << std::log2(e1 / e2));
  CHECK(std::log2(e1 / e2) >= 2.0);
  CHECK(e2 <= 1e-3);  // the project's bar at the finest level (h ≤ min(λ, d)/8 holds: λ = 6.3)
}

// Finite depth to the finest levels, now affordable with the tabulated
// finite-depth Green's function (green/detail/fd_table.hpp). d = 1, so h ≤ min(λ, d)/8 means
// h ≤ 0.125 at every ν below; the finest level here is below that on every face. Errors and
// orders of each level: docs/validation.md (examples/04-box-dtn prints them).
TEST_CASE("Finite depth, lifted boxes: point sources, DtN flux error <= 1e-3 at the finest level, order >= 2 (slow)",
          "[bie][accuracy][slow]")
{
  struct Case {
    const char* name;
    bie::Box box;
    double nu;
    Point3 source;
    double h_fine;  // the finest level; the coarser one is 2 h_fine
  };
  const double depth = 1.0;
  const Case c = GENERATE(Case{"cube-like, nu d = 1", {0.0, 0.0, 0.5, 0.4, 0.6, false}, 1.0, {0.1, 0.05, -0.3}, 0.075},
                          Case{"cube-like, nu d = 4", {0.0, 0.0, 0.5, 0.4, 0.6, false}, 4.0, {0.1, 0.05, -0.3}, 0.05},
                          Case{"tall, nu d = 2", {0.0, 0.0, 0.3, 0.3, 0.7, false}, 2.0, {0.0, 0.05, -0.45}, 0.0625},
                          // 9569 potential dofs at the finest level: ≈ 3 min CPU, 1.7 GB
                          Case{"flat, nu d = 0.6", {0.3, -0.2, 0.75, 0.5, 0.3, false}, 0.6, {0.5, -0.1, -0.15}, 0.03125});
  INFO(c.name);
  REQUIRE(bie::near_irregular_frequencies(c.box, c.nu, 0.05).empty());
  const green::FiniteDepthGreen g(c.nu, depth);
  const double lambda = two_pi / g.wavenumber();
  REQUIRE(c.h_fine <= std::min(lambda, depth) / 8);
  const bie::PointSourceField<green::FiniteDepthGreen> exact{g, c.source};
  const double e1 = bie::dtn_error<element::Quad8>(c.box, 2 * c.h_fine, g, c.nu, exact).relative_error;
  const double e2 = bie::dtn_error<element::Quad8>(c.box, c.h_fine, g, c.nu, exact).relative_error;
  INFO("errors " << e1 << " " << e2 << ", order " << std::log2(e1 / e2));
  CHECK(std::log2(e1 / e2) >= 2.0);
  CHECK(e2 <= 1e-3);
}

TEST_CASE("Finite depth, box on the seabed: cylindrical waves n = 0, DtN flux error <= 1e-3 at h = d/16, order >= 2 (slow)",
          "[bie][accuracy][slow]")
{
  const double depth = 1.0, nu = 1.0;
  const bie::Box box{0.0, 0.0, 0.5, 0.5, depth, true};
  REQUIRE(bie::near_irregular_frequencies(box, nu, 0.05).empty());
  const green::FiniteDepthGreen g(nu, depth);
  const int mode = GENERATE(0, 1);  // propagating k and the first evanescent k_1
  const double kappa = mode == 0 ? special::wavenumber(nu, depth) : special::evanescent_wavenumbers(nu, depth, mode).back();
  const bie::CylindricalWave wave{mode == 0, kappa, depth, 0, 0.1, -0.05};
  INFO("mode " << mode << ", kappa = " << kappa);
  const double e1 = bie::dtn_error<element::Quad8>(box, 0.125, g, nu, wave).relative_error;
  const double e2 = bie::dtn_error<element::Quad8>(box, 0.0625, g, nu, wave).relative_error;
  INFO("errors " << e1 << " " << e2 << ", order " << std::log2(e1 / e2));
  CHECK(std::log2(e1 / e2) >= 2.0);
  CHECK(e2 <= 1e-3);
}
