// The wave field at arbitrary points (hydro/field.hpp): finite-element interpolation inside the
// boxes, the representation formula outside them.
// - The coupled manufactured solution φ = G(x; x_s), x_s inside the body (test_manufactured.cpp):
//   φ and ∇φ at points between body and box (V1) and outside the box, near it and a few box
//   sizes away (V2), against the exact G and ∇G; continuity across S_J; convergence [slow].
// - The incident wave: η0 = (iω/g) φ0(z = 0) = e^{ik(x cos β + y sin β)} and ∇φ0 in closed form.
// - Energy: the heave damping of the floating hemisphere from the far-field wave amplitude,
//   B33 = 2ρg³|c|²/ω⁵ with η3 → c H0⁽¹⁾(kR) (deep water; docs/field-output.md derives it),
//   against the B33 of the same solve (near-field pressure integral).
// - Bad points throw naming the point.
#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/hydro/field.hpp>
#include <cfebi/mesh/shapes.hpp>

#include "support/tolerance.hpp"
#include "support/unit_hemisphere.hpp"

#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace cfebi;
using C = std::complex<double>;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// φ = G(x; x_s) with x_s inside the unit hemisphere: its flux prescribed on the body, solved
/// with the S_J flux kept.
const mesh::Point3 hemisphere_source{0.1, 0.05, -0.4};

template <class Green>
green::GreenValue<double> exact(const Green& g, const mesh::Point3& x, const mesh::Point3& source = hemisphere_source)
{
  return g.evaluate(std::hypot(x[0] - source[0], x[1] - source[1]), x[2], source[2]);
}

template <class Green>
std::array<C, 3> exact_gradient(const Green& g, const mesh::Point3& x, const mesh::Point3& source = hemisphere_source)
{
  const double dx = x[0] - source[0], dy = x[1] - source[1], R = std::hypot(dx, dy);
  const auto v = exact(g, x, source);
  return {v.d_dR * dx / R, v.d_dR * dy / R, v.d_dz};
}

struct Manufactured {
  Eigen::MatrixXcd phi, flux;
  double solve_seconds = 0;
};

template <class System, class Green>
Manufactured manufactured(const System& system, const Green& g, double nu, const mesh::Point3& source = hemisphere_source)
{
  const Eigen::VectorXcd p = system.load(mesh::BoundaryKind::body, [&](const auto& x, const auto& n) {
    const auto d = exact_gradient(g, mesh::Point3{x[0], x[1], x[2]}, source);
    return d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
  });
  Manufactured m;
  const auto t0 = std::chrono::steady_clock::now();
  m.phi = system.solve_with_flux(g, nu, p, m.flux);
  m.solve_seconds = seconds_since(t0);
  return m;
}

/// Max over points of |φ − G| / |G| and |∇φ − ∇G| / |∇G|.
struct PointErrors {
  double potential = 0, velocity = 0;
};

template <class Green>
PointErrors point_errors(const hydro::FieldValues& f, const Green& g, const mesh::Point3& source = hemisphere_source)
{
  PointErrors e;
  for (int p = 0; p < f.n_points(); ++p) {
    const auto& x = f.points[static_cast<std::size_t>(p)];
    const C v = exact(g, x, source).value;
    e.potential = std::max(e.potential, std::abs(f.potential(p, 0) - v) / std::abs(v));
    const auto d = exact_gradient(g, x, source);
    double num = 0, den = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      num += std::norm(f.velocity[i](p, 0) - d[i]);
      den += std::norm(d[i]);
    }
    e.velocity = std::max(e.velocity, std::sqrt(num / den));
  }
  return e;
}

// The unit hemisphere in the box 2.5 × 2.5 × 1.25: points between body and box (V1), outside
// the box near it (0.05–0.1 from S_J) and far (2–4 box half-widths, one on the free surface).
const bie::Box box{0.0, 0.0, 1.25, 1.25, 1.25, false};
const std::vector<mesh::Point3> inner_points{{1.1, 0.2, -0.3}, {-0.8, 0.8, -0.1}, {0.3, -1.0, -0.6}, {0.0, 0.0, -1.15}};
const std::vector<mesh::Point3> near_points{{1.3, 0.2, -0.3}, {0.3, -1.35, -0.5}, {0.2, 0.1, -1.35}, {-1.32, -1.31, -0.05}};
const std::vector<mesh::Point3> far_points{{3.5, 1.0, -0.5}, {-2.5, 3.0, -1.2}, {5.0, 0.0, 0.0}};

// The convergence study: the truncated cylinder (radius 0.5, draft 0.4) in the box 2 × 2 × 0.8 of
// test_manufactured.cpp (the hemisphere's mesh in this box stalled until its cube-sphere shell
// got more than one cell at the cube corners; docs/mesh.md, "The hemisphere's shell").
const mesh::Point3 cylinder_source{0.1, 0.05, -0.2};
// V1: four points below z = −0.2, and one near the free surface at the box corner, whose error
// (2.5e-5 at level 1, 4.6e-5 at level 2) sits at a floor below the others' level-1 errors and is
// reported apart.
const std::vector<mesh::Point3> cylinder_inner{{0.75, 0.1, -0.3}, {0.2, -0.8, -0.6}, {0.0, 0.0, -0.7}, {0.3, 0.3, -0.5}};
const std::vector<mesh::Point3> cylinder_surface{{-0.6, 0.6, -0.1}};
const std::vector<mesh::Point3> cylinder_near{{1.05, 0.2, -0.3}, {0.3, -1.1, -0.5}, {0.2, 0.1, -0.9}, {-1.07, -1.06, -0.05}};

struct LevelErrors {
  PointErrors inner, surface, near, far;
  int n_nodes = 0;
  double solve_seconds = 0, field_seconds = 0;
};

template <class Green>
LevelErrors cylinder_errors(int level, const Green& g, double nu, const std::vector<mesh::Point3>& far)
{
  mesh::ShapeOptions options;
  options.level = level;
  options.box = {1.0, 1.0, 0.8};
  const auto body = mesh::truncated_cylinder<element::Hex20>(0.5, 0.4, options);
  const hydro::CoupledSystem<element::Hex20> system(body.mesh, bie::singular_model(g));
  const Manufactured m = manufactured(system, g, nu, cylinder_source);
  const hydro::FluidField field(system);
  LevelErrors out;
  const auto t0 = std::chrono::steady_clock::now();
  out.inner = point_errors(field.evaluate(m.phi, m.flux, g, cylinder_inner), g, cylinder_source);
  out.surface = point_errors(field.evaluate(m.phi, m.flux, g, cylinder_surface), g, cylinder_source);
  out.near = point_errors(field.evaluate(m.phi, m.flux, g, cylinder_near), g, cylinder_source);
  out.far = point_errors(field.evaluate(m.phi, m.flux, g, far), g, cylinder_source);
  out.field_seconds = seconds_since(t0);
  out.solve_seconds = m.solve_seconds;
  out.n_nodes = body.mesh.n_nodes();
  return out;
}

}  // namespace

TEST_CASE("Field of the floating hemisphere, deep water: manufactured phi and grad phi in V1 and V2, heave energy",
          "[coupled][field][accuracy]")
{
  // ρ = g = a = 1, deep water, ka = 1 (45 % from the box's nearest irregular frequency).
  const double ka = 1.0;
  REQUIRE(bie::near_irregular_frequencies(box, ka, 0.05).empty());
  const auto body = test::unit_hemisphere(box);
  const hydro::WaveConditions water{1.0, 1.0, inf};
  const hydro::CoupledSolver<element::Hex20> solver(body.mesh, water);
  const hydro::Frequency frequency = solver.frequency_from_nu(ka);
  const green::InfiniteDepthGreen g = solver.green(frequency);
  const auto& system = solver.system();
  const Manufactured m = manufactured(system, g, ka);
  const hydro::FluidField field(system);

  auto t0 = std::chrono::steady_clock::now();
  const hydro::FieldValues fi = field.evaluate(m.phi, m.flux, g, inner_points);
  const double t_inner = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const hydro::FieldValues fn = field.evaluate(m.phi, m.flux, g, near_points);
  const double t_near = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const hydro::FieldValues ff = field.evaluate(m.phi, m.flux, g, far_points);
  const double t_far = seconds_since(t0);
  for (auto r : fi.region) CHECK(r == hydro::FieldRegion::inner);
  for (auto r : fn.region) CHECK(r == hydro::FieldRegion::outer);
  for (auto r : ff.region) CHECK(r == hydro::FieldRegion::outer);
  const PointErrors ei = point_errors(fi, g), en = point_errors(fn, g), ef = point_errors(ff, g);
  INFO("level 1, " << body.mesh.n_nodes() << " nodes, " << system.surface().n_elements() << " S_J elements, "
                   << system.surface().n_flux() << " flux unknowns; solve " << m.solve_seconds << " s; field "
                   << t_inner / 4 << " s/point (V1), " << t_near / 4 << " s/point (V2 near), " << t_far / 3
                   << " s/point (V2 far), with velocity");
  INFO("max relative error: V1 phi " << ei.potential << " grad " << ei.velocity << "; V2 near phi " << en.potential
                                     << " grad " << en.velocity << "; V2 far phi " << ef.potential << " grad "
                                     << ef.velocity);
  // Measured (level 1): see docs/field-output.md. A sign error in either layer, a wrong 4π or
  // a flux from the wrong side gives O(1).
  CHECK(ei.potential < 5e-3);
  CHECK(ei.velocity < 5e-2);
  CHECK(en.potential < 1e-3);
  CHECK(en.velocity < 5e-3);
  CHECK(ef.potential < 1e-3);
  CHECK(ef.velocity < 1e-3);

  {
    // Across S_J (the face x = 1.25): the FE just inside, the representation outside at δ.
    std::vector<mesh::Point3> pts{{1.25 - 1e-3, 0.3, -0.45}};
    const std::vector<double> deltas{1e-3, 1e-2, 0.05, 0.2};
    for (double d : deltas) pts.push_back({1.25 + d, 0.3, -0.45});
    const hydro::FieldValues f = field.evaluate(m.phi, m.flux, g, pts);
    REQUIRE(f.region[0] == hydro::FieldRegion::inner);
    std::ostringstream table;
    std::vector<PointErrors> e;
    for (int p = 0; p < f.n_points(); ++p) {
      hydro::FieldValues one = f;
      one.points = {f.points[static_cast<std::size_t>(p)]};
      one.potential = f.potential.row(p);
      for (std::size_t i = 0; i < 3; ++i) one.velocity[i] = f.velocity[i].row(p);
      e.push_back(point_errors(one, g));
      table << (p == 0 ? "inside 1e-3" : "outside " + std::to_string(deltas[static_cast<std::size_t>(p - 1)])) << ": phi "
            << e.back().potential << " grad " << e.back().velocity << "; ";
    }
    const double scale = std::abs(exact(g, f.points[0]).value);
    const double jump = std::abs(f.potential(0, 0) - f.potential(1, 0)) / scale;
    INFO("errors across S_J: " << table.str() << "|phi jump| / |phi| at ±1e-3: " << jump);
    CHECK(jump < 5e-3);
    CHECK(e[0].potential < 2e-3);
    CHECK(e[3].potential < 1e-3);
  }

  {
    // The velocity outside is the p-derivative of the representation's φ (a fourth-order
    // difference of φ over ±h, ±2h, h = 0.01 × the distance to S_J), and on z = 0 it satisfies
    // the free-surface condition ∂φ/∂z = νφ: what the difference along n_q in ∇_p ∂G/∂n_q costs.
    for (const mesh::Point3 x : {mesh::Point3{1.3, 0.2, -0.3}, mesh::Point3{3.5, 1.0, -0.5}}) {
      const double h = 0.01 * (x[0] - 1.25);
      std::vector<mesh::Point3> stencil;
      for (int i = 0; i < 3; ++i)
        for (double t : {h, -h, 2 * h, -2 * h}) {
          mesh::Point3 y = x;
          y[static_cast<std::size_t>(i)] += t;
          stencil.push_back(y);
        }
      const hydro::FieldValues f = field.evaluate(m.phi, m.flux, g, stencil, false);
      const hydro::FieldValues c = field.evaluate(m.phi, m.flux, g, {x});
      double num = 0, den = 0;
      for (int i = 0; i < 3; ++i) {
        const auto v = [&](int k) { return f.potential(4 * i + k, 0); };
        const C d = (8.0 * (v(0) - v(1)) - (v(2) - v(3))) / (12 * h);
        num += std::norm(d - c.velocity[static_cast<std::size_t>(i)](0, 0));
        den += std::norm(d);
      }
      INFO("at (" << x[0] << ", " << x[1] << ", " << x[2] << "): |grad - difference of phi| / |grad| = " << std::sqrt(num / den));
      CHECK(std::sqrt(num / den) < 1e-6);
    }
    const double surface_condition = std::abs(ff.velocity[2](2, 0) - ka * ff.potential(2, 0)) /
                                     std::abs(ff.velocity[0](2, 0));
    INFO("at (5, 0, 0): |dphi/dz - nu phi| / |dphi/dx| = " << surface_condition);
    CHECK(surface_condition < 1e-6);
  }

  {
    // The flux kept from the solve is the one jump_flux recomputes (and what that costs).
    t0 = std::chrono::steady_clock::now();
    const Eigen::MatrixXcd q = system.jump_flux(g, ka, m.phi);
    INFO("jump_flux " << seconds_since(t0) << " s against the solve's " << m.solve_seconds << " s");
    CHECK((q - m.flux).cwiseAbs().maxCoeff() <= 1e-10 * m.flux.cwiseAbs().maxCoeff());
  }

  {
    // Bad points throw naming the point.
    auto message = [&](const mesh::Point3& x) {
      try {
        field.evaluate(m.phi, m.flux, g, {{3.0, 0.0, -0.5}, x});
      } catch (const cfebi::invalid_argument& e) {
        return std::string(e.what());
      }
      return std::string("no exception");
    };
    // classify: the same checks without evaluating (cfebi-run validates its field points so).
    for (auto r : field.classify(inner_points)) CHECK(r == hydro::FieldRegion::inner);
    for (auto r : field.classify(near_points)) CHECK(r == hydro::FieldRegion::outer);
    CHECK_THROWS_WITH(field.classify({{3.0, 0.0, -0.5}, {0.1, 0.0, -0.3}}), Catch::Contains("point 1 (0.1, 0, -0.3)"));
    const std::string in_body = message({0.1, 0.0, -0.3});
    INFO(in_body);
    CHECK(in_body.find("point 1 (0.1, 0, -0.3)") != std::string::npos);
    CHECK(in_body.find("inside a body") != std::string::npos);
    const std::string above = message({2.0, 0.0, 0.1});
    INFO(above);
    CHECK(above.find("point 1 (2, 0, 0.1) is above the mean free surface") != std::string::npos);
    const std::string nan = message({std::nan(""), 0.0, -1.0});
    INFO(nan);
    CHECK(nan.find("point 1 (nan, 0, -1) is not finite") != std::string::npos);
  }

  {
    // Heave radiation: the far-field energy flux gives B33 = 2ρg³|c|²/ω⁵ with η3 → c H0⁽¹⁾(kR)
    // (docs/field-output.md "Energy check"), against the near-field B33 of the same solve.
    const hydro::FrequencyResult r = solver.solve(frequency, {0.0}, hydro::ModeSet({{0, 0, 0}}));
    const double k = r.wavenumber(), omega = r.omega();
    hydro::FieldOptions options;
    options.velocity = false;
    std::vector<mesh::Point3> pts;
    for (double R : {20.0, 40.0})
      for (double theta : {0.0, 0.6}) pts.push_back({R * std::cos(theta), R * std::sin(theta), 0.0});
    const hydro::FieldValues f = field.evaluate(r, g, pts, options);
    const double b33 = r.damping(2, 2);
    std::ostringstream list;
    std::vector<double> errors;
    for (int p = 0; p < f.n_points(); ++p) {
      const double R = std::hypot(pts[static_cast<std::size_t>(p)][0], pts[static_cast<std::size_t>(p)][1]);
      const C h0(std::cyl_bessel_j(0, k * R), std::cyl_neumann(0, k * R));
      const C c = f.elevation(p, 2) / h0;  // heave: η3 → c H0(kR)
      const double b = 2 * water.density * std::pow(water.gravity, 3) * std::norm(c) / std::pow(omega, 5);
      list << "R = " << R << ": " << b << " (" << test::relative_error(b, b33) << "); ";
      errors.push_back(test::relative_error(b, b33));
    }
    INFO("B33 = " << b33 << " (near field, B33/(rho 2/3 pi omega) = " << b33 / (2.0 / 3.0 * pi * omega)
                  << "); far field " << list.str());
    for (double e : errors) CHECK(e < 5e-3);
    // The elevation's sign: the total minus the scattered field on z = 0 is the incident e^{ikx}.
    hydro::FieldOptions scattered = options;
    scattered.total = false;
    const hydro::FieldValues s = field.evaluate(r, g, pts, scattered);
    for (int p = 0; p < f.n_points(); ++p)
      CHECK(test::close(f.elevation(p, 6) - s.elevation(p, 6), std::exp(C(0, k * pts[static_cast<std::size_t>(p)][0])), 1e-12));
  }
}

TEST_CASE("Field of the manufactured solution in finite depth, box lifted off the seabed (slow)",
          "[coupled][field][accuracy][slow]")
{
  const double nu = 1.0, depth = 1.5;
  const green::FiniteDepthGreen g(nu, depth);
  REQUIRE(bie::near_irregular_frequencies({0.0, 0.0, 1.0, 1.0, 0.8, false}, nu, 0.05).empty());
  const auto e = cylinder_errors(1, g, nu, {{3.0, 1.0, -0.5}, {-2.0, 2.5, -1.4}, {4.0, 0.0, 0.0}});
  INFO("truncated cylinder, finite depth 1.5, level 1 (" << e.n_nodes << " nodes): V1 phi " << e.inner.potential << " grad "
                                                         << e.inner.velocity << "; V2 near phi " << e.near.potential
                                                         << " grad " << e.near.velocity << "; far phi " << e.far.potential
                                                         << " grad " << e.far.velocity << "; V1 near z = 0 phi "
                                                         << e.surface.potential << " grad " << e.surface.velocity);
  CHECK(e.inner.potential < 2e-3);
  CHECK(e.surface.potential < 2e-3);
  CHECK(e.inner.velocity < 5e-2);
  CHECK(e.near.potential < 1e-3);
  CHECK(e.near.velocity < 5e-3);
  CHECK(e.far.potential < 1e-3);
  CHECK(e.far.velocity < 1e-3);
}

TEST_CASE("Field of the manufactured solution converges in V1 and V2 (slow)", "[coupled][field][accuracy][slow]")
{
  const double nu = 1.0;
  const green::InfiniteDepthGreen g(nu);
  const std::vector<mesh::Point3> far{{3.0, 1.0, -0.5}, {-2.0, 2.5, -1.0}, {4.0, 0.0, 0.0}};
  const auto e1 = cylinder_errors(1, g, nu, far);  // 6 elements per quarter arc
  const auto e2 = cylinder_errors(2, g, nu, far);  // 10
  auto order = [](double a, double b) { return std::log(a / b) / std::log(10.0 / 6.0); };
  INFO("truncated cylinder, deep water, nodes " << e1.n_nodes << " → " << e2.n_nodes << ", solve " << e1.solve_seconds
                                                << " s → " << e2.solve_seconds << " s, 11 field points "
                                                << e1.field_seconds << " s → " << e2.field_seconds << " s");
  INFO("V1 phi " << e1.inner.potential << " → " << e2.inner.potential << " (order " << order(e1.inner.potential, e2.inner.potential)
                 << "), grad " << e1.inner.velocity << " → " << e2.inner.velocity << " ("
                 << order(e1.inner.velocity, e2.inner.velocity) << ")");
  INFO("V1 near z = 0 phi " << e1.surface.potential << " → " << e2.surface.potential << ", grad " << e1.surface.velocity
                            << " → " << e2.surface.velocity);
  INFO("V2 near phi " << e1.near.potential << " → " << e2.near.potential << " ("
                      << order(e1.near.potential, e2.near.potential) << "), grad " << e1.near.velocity << " → "
                      << e2.near.velocity << " (" << order(e1.near.velocity, e2.near.velocity) << ")");
  INFO("V2 far phi " << e1.far.potential << " → " << e2.far.potential << " (" << order(e1.far.potential, e2.far.potential)
                     << "), grad " << e1.far.velocity << " → " << e2.far.velocity << " ("
                     << order(e1.far.velocity, e2.far.velocity) << ")");
  CHECK(order(e1.inner.potential, e2.inner.potential) >= 2.0);
  CHECK(order(e1.inner.velocity, e2.inner.velocity) >= 1.5);
  CHECK(order(e1.near.potential, e2.near.potential) >= 2.0);
  CHECK(order(e1.near.velocity, e2.near.velocity) >= 1.5);
  CHECK(order(e1.far.potential, e2.far.potential) >= 3.0);
  CHECK(order(e1.far.velocity, e2.far.velocity) >= 3.0);
}

TEST_CASE("The incident wave: elevation e^{ik.x} on z = 0 and grad phi0 in closed form", "[coupled][field][property]")
{
  const std::vector<mesh::Point3> points{{0.3, -1.2, 0.0}, {5.0, 2.0, 0.0}, {-1.0, 0.5, -0.7}, {2.0, 2.0, -1.9}};
  const std::vector<double> headings{0.0, 0.7, pi};
  for (double depth : {inf, 2.0}) {
    const hydro::WaveConditions water{1025.0, 9.81, depth};
    const double nu = 0.8, omega = std::sqrt(nu * water.gravity);
    // k tanh kd = ν by bisection (independent of special::wavenumber).
    double k = nu;
    if (std::isfinite(depth)) {
      double lo = 0, hi = 10 * nu + 10 / depth;
      for (int it = 0; it < 200; ++it) (((0.5 * (lo + hi)) * std::tanh(0.5 * (lo + hi) * depth) < nu) ? lo : hi) = 0.5 * (lo + hi);
      k = 0.5 * (lo + hi);
    }
    const hydro::FieldValues f = hydro::incident_field(hydro::Frequency::from_nu(nu, water), headings, points);
    for (int h = 0; h < 3; ++h)
      for (int p = 0; p < 4; ++p) {
        const auto& x = points[static_cast<std::size_t>(p)];
        const double b = headings[static_cast<std::size_t>(h)];
        const C e = std::exp(C(0, k * (x[0] * std::cos(b) + x[1] * std::sin(b))));
        const double ch = std::isfinite(depth) ? std::cosh(k * (x[2] + depth)) / std::cosh(k * depth) : std::exp(k * x[2]);
        const double sh = std::isfinite(depth) ? std::sinh(k * (x[2] + depth)) / std::cosh(k * depth) : std::exp(k * x[2]);
        const C phi0 = C(0, -water.gravity / omega) * ch * e;  // −(igA/ω) cosh k(z+d)/cosh kd e^{ik.x}
        CHECK(test::close(f.potential(p, h), phi0, 1e-12));
        CHECK(test::close(f.velocity[0](p, h), C(0, k * std::cos(b)) * phi0, 1e-12));
        CHECK(test::close(f.velocity[1](p, h), C(0, k * std::sin(b)) * phi0, 1e-12, 1e-12 * std::abs(phi0) * k));
        CHECK(test::close(f.velocity[2](p, h), C(0, -water.gravity / omega) * k * sh * e, 1e-12));
        if (x[2] == 0) {
          CHECK(test::close(f.elevation(p, h), e, 1e-12));  // η0 = A e^{ik.x}, A = 1
        } else {
          CHECK(std::isnan(f.elevation(p, h).real()));
        }
      }
  }
}
