// The two-dimensional coupled method in finite depth: a floating rectangle against eigenfunction
// matching (tests/reference/rectangle_emm.py → tests/data/rectangle_emm.csv), sway, heave and roll.
#include <cfebi/element/quad9.hpp>
#include <cfebi/fem/element_matrices.hpp>
#include <cfebi/hydro/section.hpp>
#include <cfebi/mesh/section_mesh.hpp>

#include <support/read_table.hpp>
#include <support/tolerance.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace cfebi;
using element::Quad9;

namespace {

// the reference's section: c = 1, T = 1, d = 2.5; the box |x| <= 2 on the seabed (or lifted to h =
// 2)
constexpr double c = 1, draft = 1, depth = 2.5, box_half_width = 2;

mesh::Mesh<Quad9> rectangle_mesh(int n, double box_depth = depth)
{
  return mesh::rectangle_in_rectangle<Quad9>({.half_breadth = c,
                                              .draft = draft,
                                              .half_width = box_half_width,
                                              .depth = box_depth,
                                              .n = n,
                                              .grading = 16,
                                              .on_seabed = box_depth == depth});
}

// the table's columns A11 A13 A33 A22 B11 B13 B33 B22 (1 sway, 2 heave, 3 roll) from a result with
// rho = g = 1, c = 1; the solver's modes are 0 sway, 1 heave, 2 roll
std::array<double, 8> columns(const hydro::SectionResult& r)
{
  const auto& a = r.added_mass;
  const Eigen::Matrix3d b = r.damping / r.omega;
  return {a(0, 0), a(0, 2), a(2, 2), a(1, 1), b(0, 0), b(0, 2), b(2, 2), b(1, 1)};
}

bool near_irregular(double nu, bool even_in_x, double box_depth)
{
  for (const auto& f :
       hydro::section_irregular_frequencies(box_half_width, box_depth, box_depth == depth, 10.0))
    if (f.even_in_x == even_in_x && std::abs(nu - f.nu) <= 0.05 * f.nu) return true;
  return false;
}

// worst relative error against the table over the columns whose class is clear of irregular
// frequencies (heave: column 3 and 7; sway and roll: the others)
double worst_error(const std::array<double, 8>& got, const std::vector<double>& row, double nu,
                   double box_depth)
{
  double worst = 0;
  for (int q = 0; q < 8; ++q) {
    const bool heave = q == 3 || q == 7;
    if (near_irregular(nu, heave, box_depth)) continue;
    worst = std::max(
        worst,
        std::abs(got[static_cast<std::size_t>(q)] / row[static_cast<std::size_t>(q) + 1] - 1));
  }
  return worst;
}

}  // namespace

TEST_CASE(
    "The rectangle-in-rectangle section mesh has the fluid's area and the body's wetted length",
    "[section][property]")
{
  for (double box_depth : {depth, 2.0}) {
    const auto m = rectangle_mesh(3, box_depth);
    using Rule = fem::DefaultRule<Quad9>;
    double area = 0;
    for (int e = 0; e < m.n_elements(); ++e)
      for (int q = 0; q < Rule::n_points; ++q)
        area += Rule::weights[q] *
                element::volume_map<Quad9>(mesh::cell_coordinates(m, e), Rule::points[q], e)
                    .det_jacobian;
    CHECK(std::abs(area - (2 * box_half_width * box_depth - 2 * c * draft)) < 1e-12);
    double body = 0, sj = 0, seabed = 0;
    for (const auto& f : m.boundary_faces) {
      const auto x =
          element::face_coordinates<Quad9>(mesh::cell_coordinates(m, f.element), f.local_face);
      const double length = std::hypot(x[1][0] - x[0][0], x[1][1] - x[0][1]);
      if (f.tag.kind == mesh::BoundaryKind::body) body += length;
      if (f.tag.kind == mesh::BoundaryKind::box_face) sj += length;
      if (f.tag.kind == mesh::BoundaryKind::seabed) seabed += length;
    }
    CHECK(std::abs(body - (2 * draft + 2 * c)) < 1e-12);
    if (box_depth == depth) {
      CHECK(std::abs(sj - 2 * depth) < 1e-12);
      CHECK(std::abs(seabed - 2 * box_half_width) < 1e-12);
    } else {
      CHECK(std::abs(sj - (2 * box_depth + 2 * box_half_width)) < 1e-12);
    }
  }
}

TEST_CASE(
    "Floating rectangle in finite depth: sway heave and roll A and B within 0.5 % of eigenfunction "
    "matching and the identities within 0.1 %",
    "[section][reference]")
{
  const auto table = test::read_table("rectangle_emm.csv");
  const auto m = rectangle_mesh(6);  // the default level for the rectangle
  hydro::SectionSolver<Quad9> solver(m, {.rho = 1, .gravity = 1, .depth = depth});
  double worst = 0, worst_identity = 0;
  for (const auto& row : table.rows) {
    const double nu = row[0];
    const auto r = solver.solve(std::sqrt(nu));
    worst = std::max(worst, worst_error(columns(r), row, nu, depth));
    const Eigen::Matrix3d be = hydro::section_energy_damping(r, 1, 1);
    const double b_scale = r.damping.cwiseAbs().maxCoeff();
    worst_identity = std::max(worst_identity, (be - r.damping).cwiseAbs().maxCoeff() / b_scale);
    worst_identity = std::max(worst_identity, (r.haskind - r.exciting).cwiseAbs().maxCoeff() /
                                                  r.exciting.cwiseAbs().maxCoeff());
    // A and B symmetric (sway-roll coupling), heave uncoupled from both
    worst_identity = std::max(worst_identity, std::abs(r.added_mass(0, 2) - r.added_mass(2, 0)) /
                                                  r.added_mass.cwiseAbs().maxCoeff());
    CHECK(std::abs(r.added_mass(0, 1)) < 1e-9 * r.added_mass.cwiseAbs().maxCoeff());
    CHECK(std::abs(r.damping(1, 2)) < 1e-9 * b_scale);
  }
  INFO("worst relative error " << worst << ", identities " << worst_identity);
  CHECK(worst < 5e-3);
  CHECK(worst_identity < 1e-3);
}

TEST_CASE(
    "Floating rectangle: a box lifted off the seabed gives the same A and B as one on the seabed",
    "[section][property]")
{
  // the bottom of the lifted box is part of S_J and meets the finite-depth kernel's seabed image
  const auto on_seabed = rectangle_mesh(4), lifted = rectangle_mesh(4, 2.0);
  hydro::SectionSolver<Quad9> s0(on_seabed, {.rho = 1, .gravity = 1, .depth = depth});
  hydro::SectionSolver<Quad9> s1(lifted, {.rho = 1, .gravity = 1, .depth = depth});
  for (double nu : {0.3, 1.2}) {
    const auto a = columns(s0.solve(std::sqrt(nu))), b = columns(s1.solve(std::sqrt(nu)));
    for (int q = 0; q < 8; ++q)
      CHECK(std::abs(a[static_cast<std::size_t>(q)] / b[static_cast<std::size_t>(q)] - 1) < 1e-3);
  }
}

TEST_CASE(
    "Floating rectangle: the coupled solve converges to eigenfunction matching with the observed "
    "order",
    "[section][accuracy]")
{
  const auto table = test::read_table("rectangle_emm.csv");
  const auto& row = table.rows[9];  // nu c = 1.0
  std::vector<double> e;
  for (int n : {3, 6, 12}) {
    const auto m = rectangle_mesh(n);
    hydro::SectionSolver<Quad9> solver(m, {.rho = 1, .gravity = 1, .depth = depth});
    e.push_back(worst_error(columns(solver.solve(std::sqrt(row[0]))), row, row[0], depth));
  }
  INFO("errors " << e[0] << " " << e[1] << " " << e[2] << ", orders " << std::log2(e[0] / e[1])
                 << " " << std::log2(e[1] / e[2]));
  CHECK(std::log2(e[1] / e[2]) > 1.0);
  CHECK(e[2] < 1e-3);
}
