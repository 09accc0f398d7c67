// The two-dimensional coupled method (docs/theory.md, "The two-dimensional method"): the section
// mesh, the 2D finite-element region, and the coupled solve against Ursell's multipole solution
// (tests/reference/ursell_circle.py → tests/data/ursell_circle.csv).
#include <cfebi/element/quad8.hpp>
#include <cfebi/element/quad9.hpp>
#include <cfebi/fem/assembly.hpp>
#include <cfebi/hydro/section.hpp>
#include <cfebi/mesh/section_mesh.hpp>

#include <support/read_table.hpp>
#include <support/tolerance.hpp>

#include <catch2/catch.hpp>

#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace cfebi;
using element::Quad8;
using element::Quad9;

namespace {

constexpr double a = 1.0, box_half_width = 1.5, box_depth = 1.5;

template <class E>
mesh::Mesh<E> circle_mesh(int n)
{
  return mesh::circle_in_rectangle<E>(
      {.radius = a, .half_width = box_half_width, .depth = box_depth, .n = n});
}

template <class E>
double fluid_area(const mesh::Mesh<E>& m)
{
  using Rule = fem::DefaultRule<E>;
  double area = 0;
  for (int e = 0; e < m.n_elements(); ++e)
    for (int q = 0; q < Rule::n_points; ++q)
      area += Rule::weights[q] *
              element::volume_map<E>(mesh::cell_coordinates(m, e), Rule::points[q], e).det_jacobian;
  return area;
}

// non-dimensional coefficients of the table: A/(ρπa²/2), B/(ρωπa²/2); index 0 sway, 1 heave
struct Coefficients {
  double a11, b11, a33, b33;
};

Coefficients coefficients(const hydro::SectionResult& r, double rho)
{
  const double s = rho * pi * a * a / 2;
  return {r.added_mass(0, 0) / s, r.damping(0, 0) / (s * r.omega), r.added_mass(1, 1) / s,
          r.damping(1, 1) / (s * r.omega)};
}

bool near_irregular(double nu, bool even_in_x)
{
  for (const auto& f : hydro::section_irregular_frequencies(box_half_width, box_depth, false, 10.0))
    if (f.even_in_x == even_in_x && std::abs(nu - f.nu) <= 0.05 * f.nu) return true;
  return false;
}

}  // namespace

TEMPLATE_TEST_CASE(
    "The circle-in-rectangle section mesh has the fluid's area and outward normals on S_J",
    "[section][property]", Quad8, Quad9)
{
  const auto m = circle_mesh<TestType>(4);
  CHECK(m.n_elements() == 48);
  // quadratic arcs: the area converges like h^4 (nodes on the circle)
  const double exact = 4 * box_half_width * box_depth / 2 - pi * a * a / 2;
  const double e4 = std::abs(fluid_area(m) - exact),
               e8 = std::abs(fluid_area(circle_mesh<TestType>(8)) - exact);
  CHECK(e4 < 1e-4 * exact);
  CHECK(std::log2(e4 / e8) > 3.5);
  // every S_J face: unit normal out of V1 is +x, −x or −z, and the lengths add up
  double length = 0, free_surface = 0, body = 0;
  for (const auto& f : m.boundary_faces) {
    const auto x =
        element::face_coordinates<TestType>(mesh::cell_coordinates(m, f.element), f.local_face);
    using Rule = fem::DefaultRule<element::Line3>;
    for (int q = 0; q < Rule::n_points; ++q) {
      const auto s = element::surface_map<element::Line3>(x, Rule::points[q]);
      const double ds = Rule::weights[q] * s.area_element;
      if (f.tag.kind == mesh::BoundaryKind::box_face) {
        length += ds;
        const std::array<double, 2> expected =
            f.tag.box_face == mesh::BoxFace::x_max   ? std::array<double, 2>{1, 0}
            : f.tag.box_face == mesh::BoxFace::x_min ? std::array<double, 2>{-1, 0}
                                                     : std::array<double, 2>{0, -1};
        CHECK(std::abs(s.unit_normal[0] - expected[0]) < 1e-14);
        CHECK(std::abs(s.unit_normal[1] - expected[1]) < 1e-14);
      } else if (f.tag.kind == mesh::BoundaryKind::free_surface) {
        free_surface += ds;
        CHECK(std::abs(s.unit_normal[1] - 1) < 1e-14);
      } else if (f.tag.kind == mesh::BoundaryKind::body) {
        body += ds;
        // out of V1 is into the body: towards the centre
        CHECK(std::abs(s.unit_normal[0] * s.x[1] - s.unit_normal[1] * s.x[0]) < 1e-3);
        CHECK(s.unit_normal[0] * s.x[0] + s.unit_normal[1] * s.x[1] < 0);
      }
    }
  }
  CHECK(std::abs(length - (2 * box_depth + 2 * box_half_width)) < 1e-13);
  CHECK(std::abs(free_surface - 2 * (box_half_width - a)) < 1e-13);
  CHECK(std::abs(body - pi * a) < 1e-4);
}

TEST_CASE("The 2D finite-element region converges for a manufactured potential on the section mesh",
          "[section][accuracy]")
{
  // φ = cosh k(z + d) cos kx: harmonic, ∂φ/∂z = νφ on z = 0 with ν = k tanh kd; exact flux
  // elsewhere
  const double k = 0.9, d = 3.0, nu = k * std::tanh(k * d);
  auto phi = [&](double x, double z) { return std::cosh(k * (z + d)) * std::cos(k * x); };
  auto flux = [&](const auto& x, const auto& n, const mesh::BoundaryFace&) {
    const double gx = -k * std::cosh(k * (x[1] + d)) * std::sin(k * x[0]);
    const double gz = k * std::sinh(k * (x[1] + d)) * std::cos(k * x[0]);
    return gx * n[0] + gz * n[1];
  };
  std::vector<double> errors;
  for (int n : {2, 4, 8}) {
    const auto m = circle_mesh<Quad9>(n);
    const Eigen::SparseMatrix<double> k1 =
        fem::assemble_stiffness(m) -
        nu * fem::assemble_face_mass(m, mesh::BoundaryKind::free_surface);
    const Eigen::VectorXd p = fem::assemble_face_load(
        m,
        [](const mesh::BoundaryFace& f) { return f.tag.kind != mesh::BoundaryKind::free_surface; },
        flux);
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(k1);
    REQUIRE(lu.info() == Eigen::Success);
    const Eigen::VectorXd u = lu.solve(p);
    double e = 0;
    for (int i = 0; i < m.n_nodes(); ++i)
      e = std::max(e, std::abs(u(i) - phi(m.nodes[i][0], m.nodes[i][2])));
    errors.push_back(e);
  }
  INFO("max nodal errors " << errors[0] << " " << errors[1] << " " << errors[2]);
  CHECK(errors[2] < 1e-3);  // measured 5.2e-4 (n = 8)
  CHECK(std::log2(errors[1] / errors[2]) >
        2.5);  // measured 2.67 (quadratic elements, curved O-grid)
}

TEST_CASE("The section's box irregular frequencies follow nu = K coth(Kh), K = m pi/(2b)",
          "[section][property]")
{
  const auto f = hydro::section_irregular_frequencies(1.5, 1.5, false, 3.0);
  REQUIRE(f.size() == 2);
  CHECK(std::abs(f[0].nu - (pi / 3) / std::tanh(pi / 2)) < 1e-15);
  CHECK(f[0].even_in_x);
  CHECK(!f[1].even_in_x);
  const auto s = hydro::section_irregular_frequencies(1.5, 2.0, true, 3.0);
  CHECK(std::abs(s[0].nu - (pi / 3) * std::tanh(2 * pi / 3)) < 1e-15);
}

TEST_CASE(
    "Half-immersed circle in deep water: heave and sway A and B within 0.5 % of Ursell's "
    "multipoles "
    "and the energy relation and Haskind within 0.1 %",
    "[section][reference]")
{
  const auto table = test::read_table("ursell_circle.csv");
  const auto m = circle_mesh<Quad9>(4);  // the default level
  const double rho = 1000, g = 9.81;
  hydro::SectionSolver<Quad9> solver(m, {.rho = rho, .gravity = g});
  double worst = 0, worst_identity = 0;
  int n_compared = 0;
  for (const auto& row : table.rows) {
    const double ka = row[0], nu = ka / a;
    const auto r = solver.solve(std::sqrt(nu * g));
    const auto c = coefficients(r, rho);
    if (!near_irregular(nu, false)) {  // sway class: odd in x
      worst = std::max({worst, std::abs(c.a11 / row[3] - 1), std::abs(c.b11 / row[4] - 1)});
      ++n_compared;
    }
    if (!near_irregular(nu, true)) {  // heave class
      worst = std::max({worst, std::abs(c.a33 / row[1] - 1), std::abs(c.b33 / row[2] - 1)});
      ++n_compared;
    }
    // identities (every frequency): the energy relation against B, Haskind against direct X
    const Eigen::Matrix3d be = hydro::section_energy_damping(r, rho, g);
    for (int i : {0, 1})
      worst_identity = std::max(worst_identity, std::abs(be(i, i) / r.damping(i, i) - 1));
    const double x_scale = r.exciting.cwiseAbs().maxCoeff();
    worst_identity =
        std::max(worst_identity, (r.haskind - r.exciting).cwiseAbs().maxCoeff() / x_scale);
  }
  INFO("worst relative error against Ursell "
       << worst << " over " << n_compared << " (mode, Ka) pairs; identities " << worst_identity);
  CHECK(n_compared >= 76);
  CHECK(worst <
        5e-3);  // the requirement at the default level (measured: docs/validation.md)
  CHECK(worst_identity < 1e-3);
}

TEST_CASE(
    "Half-immersed circle: long-wave heave excitation is the hydrostatic rho g 2a in phase with "
    "the crest",
    "[section][property]")
{
  // a sign error in the incident wave, the load or the force flips or rotates X
  const auto m = circle_mesh<Quad9>(4);
  hydro::SectionSolver<Quad9> solver(m, {.rho = 1, .gravity = 1});
  const auto r = solver.solve(std::sqrt(0.01));
  CHECK(std::abs(r.exciting(1, 0) / (2.0 * a) - 1.0) < 0.05);
  CHECK(std::abs(r.froude_krylov(1, 0) / (2.0 * a) - 1.0) < 0.02);
  CHECK(r.damping(1, 1) > 0);
  CHECK(r.damping(0, 0) > 0);
  CHECK(r.added_mass(1, 1) > 0);
}

TEST_CASE(
    "Half-immersed circle: the coupled solve converges to Ursell's values with the observed order",
    "[section][accuracy]")
{
  const auto table = test::read_table("ursell_circle.csv");
  const double rho = 1, g = 1;
  for (std::size_t row_index : {std::size_t{9}, std::size_t{29}}) {  // Ka = 0.5, 1.5
    const auto& row = table.rows[row_index];
    std::vector<double> e;
    for (int n : {2, 4, 8}) {
      const auto m = circle_mesh<Quad9>(n);
      hydro::SectionSolver<Quad9> solver(m, {.rho = rho, .gravity = g});
      const auto c = coefficients(solver.solve(std::sqrt(row[0])), rho);
      e.push_back(std::max({std::abs(c.a11 / row[3] - 1), std::abs(c.b11 / row[4] - 1),
                            std::abs(c.a33 / row[1] - 1), std::abs(c.b33 / row[2] - 1)}));
    }
    const double order = std::log2(e[1] / e[2]);
    INFO("Ka = " << row[0] << ": errors " << e[0] << " " << e[1] << " " << e[2] << ", order "
                 << std::log2(e[0] / e[1]) << " " << order);
    CHECK(e[2] < e[1]);
    CHECK(order > 1.5);
  }
}

namespace {

// two half-immersed circles of radius 1 centred at x = ±2: in boxes of half width 1.5 (apart) or 2
// (touching: join_sections makes them one enclosing box)
mesh::Mesh<Quad9> two_circles(int n, double box_half)
{
  auto m = mesh::circle_in_rectangle<Quad9>(
      {.radius = a, .half_width = box_half, .depth = box_depth, .n = n, .centre = -2, .body = 0});
  mesh::join_sections(m, mesh::circle_in_rectangle<Quad9>({.radius = a,
                                                           .half_width = box_half,
                                                           .depth = box_depth,
                                                           .n = n,
                                                           .centre = 2,
                                                           .body = 1}));
  return m;
}

}  // namespace

TEST_CASE("Two circles side by side: touching boxes join into one enclosing box",
          "[section][property]")
{
  const auto apart = two_circles(4, 1.5), touching = two_circles(4, 2.0);
  CHECK(apart.boundary_faces.size() == 2 * circle_mesh<Quad9>(4).boundary_faces.size());
  CHECK(touching.boundary_faces.size() ==
        apart.boundary_faces.size() - 8);                      // the shared side, 4 faces each
  CHECK(touching.n_nodes() == apart.n_nodes() - (2 * 4 + 1));  // its 9 nodes merged
  for (const auto& f : touching.boundary_faces)
    if (f.tag.kind == mesh::BoundaryKind::box_face) {
      const auto x = mesh::cell_coordinates(touching, f.element);
      const auto& local = Quad9::faces[static_cast<std::size_t>(f.local_face)];
      CHECK(std::abs(x[static_cast<std::size_t>(local[2])][0]) >
            1e-12);  // no S_J face left on x = 0
    }
}

TEST_CASE(
    "Two circles side by side: separate boxes and one enclosing box give the same six-mode A and B "
    "with the energy relation and Haskind",
    "[section][property]")
{
  // two different S_J (and irregular frequencies: apart nu_1 = 1.142, enclosing box 0.742, 0.951 …)
  // for the same physical problem: agreement to the discretisation error (measured 4e-4 at n = 4)
  const auto apart = two_circles(4, 1.5), touching = two_circles(4, 2.0);
  const std::vector<std::array<double, 2>> axes{{-2, 0}, {2, 0}};
  hydro::SectionSolver<Quad9> s0(apart, {.rho = 1, .gravity = 1}, axes),
      s1(touching, {.rho = 1, .gravity = 1}, axes);
  REQUIRE(s0.n_bodies() == 2);
  for (double nu : {0.3, 0.5}) {
    const auto r0 = s0.solve(std::sqrt(nu)), r1 = s1.solve(std::sqrt(nu));
    REQUIRE(r0.added_mass.rows() == 6);
    const double sa = r0.added_mass.cwiseAbs().maxCoeff(), sb = r0.damping.cwiseAbs().maxCoeff();
    CHECK((r0.added_mass - r1.added_mass).cwiseAbs().maxCoeff() < 2e-3 * sa);
    CHECK((r0.damping - r1.damping).cwiseAbs().maxCoeff() < 2e-3 * sb);
    CHECK((r0.added_mass - r0.added_mass.transpose()).cwiseAbs().maxCoeff() < 1e-5 * sa);
    CHECK((hydro::section_energy_damping(r0, 1, 1) - r0.damping).cwiseAbs().maxCoeff() < 1e-3 * sb);
    CHECK((r0.haskind - r0.exciting).cwiseAbs().maxCoeff() <
          1e-3 * r0.exciting.cwiseAbs().maxCoeff());
    // the mirror symmetry x → −x maps body 0's heave onto body 1's
    CHECK(std::abs(r0.added_mass(1, 1) - r0.added_mass(4, 4)) < 1e-6 * sa);
  }
}

TEST_CASE(
    "The predicted irregular frequency of the section's box spoils heave there and only there",
    "[section][property]")
{
  // at the box's first (heave-class) irregular frequency the result depends on the box; a box of
  // another size, whose irregular frequencies lie elsewhere, is the reference. Sway (odd class) is
  // unaffected; 1 % away the two boxes agree on both (measured 7e-3 at nu_1, 4.5e-5 at 0.99 nu_1).
  const auto m15 = circle_mesh<Quad9>(4);
  const auto m125 =
      mesh::circle_in_rectangle<Quad9>({.radius = a, .half_width = 1.25, .depth = 1.25, .n = 4});
  hydro::SectionSolver<Quad9> s15(m15, {.rho = 1, .gravity = 1}),
      s125(m125, {.rho = 1, .gravity = 1});
  const auto irregular =
      hydro::section_irregular_frequencies(box_half_width, box_depth, false, 2.0);
  REQUIRE(irregular.front().even_in_x);
  const double nu1 = irregular.front().nu;
  auto differences = [&](double nu) {
    const auto r0 = s15.solve(std::sqrt(nu)), r1 = s125.solve(std::sqrt(nu));
    return std::array<double, 2>{std::abs(r0.added_mass(1, 1) / r1.added_mass(1, 1) - 1),
                                 std::abs(r0.added_mass(0, 0) / r1.added_mass(0, 0) - 1)};
  };
  const auto at = differences(nu1), near = differences(0.99 * nu1);
  CHECK(at[0] > 1e-3);  // heave spoiled
  CHECK(at[1] < 1e-4);  // sway not
  CHECK(near[0] < 1e-4);
  CHECK(near[1] < 1e-4);
}
