// Duffy rules for 1/r singularities on quadrilaterals: closed forms on flat rectangles, an
// mpmath reference on a curved (paraboloid) Quad8/Quad9 face, and convergence in N.
#include <cfebi/element/quad8.hpp>
#include <cfebi/element/quad9.hpp>
#include <cfebi/quadrature/singular/duffy.hpp>

#include "support/tolerance.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using cfebi::quadrature::Duffy;

namespace {

// ∫_0^a ∫_0^b dx dy / √(x² + y²) = a asinh(b/a) + b asinh(a/b)  (polar coordinates about the
// corner: ∫_0^{atan(b/a)} a/cos θ dθ + ∫_{atan(b/a)}^{π/2} b/sin θ dθ).
double corner_integral(double a, double b) { return a * std::asinh(b / a) + b * std::asinh(a / b); }

// ∫ over [0, a] × [0, b] of 1/|x − p| for p in the closed rectangle: the four corner pieces.
double rectangle_integral(double a, double b, double px, double py)
{
  double s = 0;
  for (const double x : {px, a - px})
    for (const double y : {py, b - py})
      if (x > 0 && y > 0) s += corner_integral(x, y);
  return s;
}

// The Duffy rule of the reference square, mapped affinely onto [0, a] × [0, b].
template <int NR, int NA>
double duffy_rectangle(double a, double b, double px, double py)
{
  const Duffy<NR, NA> rule({2 * px / a - 1, 2 * py / b - 1});
  double s = 0;
  for (int q = 0; q < rule.n_points(); ++q) {
    const double x = 0.5 * a * (rule.points[q][0] + 1), y = 0.5 * b * (rule.points[q][1] + 1);
    s += rule.weights[q] * 0.25 * a * b / std::hypot(x - px, y - py);
  }
  return s;
}

}  // namespace

TEST_CASE("Duffy rules integrate 1/r over a rectangle from a corner, an edge and an interior point to 1e-12",
          "[quadrature][accuracy]")
{
  const double a = 2.0, b = 0.75;  // aspect ratio 8/3
  const auto point = GENERATE(std::array<double, 2>{0.0, 0.0}, std::array<double, 2>{2.0, 0.75},
                              std::array<double, 2>{0.5, 0.0}, std::array<double, 2>{0.0, 0.25},
                              std::array<double, 2>{0.5, 0.25}, std::array<double, 2>{1.875, 0.625},
                              std::array<double, 2>{1.0, 0.0078125});  // close to an edge
  const double exact = rectangle_integral(a, b, point[0], point[1]);
  INFO("p = (" << point[0] << ", " << point[1] << ")");
  // 1/r needs one radial point (the transformed integrand does not depend on u); 16 angular
  // points leave ≤ 4e-14 (measured), 1e-12 is the project's requirement
  CHECK(cfebi::test::relative_error(duffy_rectangle<1, 16>(a, b, point[0], point[1]), exact) <= 1e-12);
  CHECK(cfebi::test::relative_error(duffy_rectangle<4, 20>(a, b, point[0], point[1]), exact) <= 1e-13);
}

TEST_CASE("Duffy rule errors fall exponentially with the number of angular points", "[quadrature][accuracy]")
{
  const double exact = rectangle_integral(2.0, 0.75, 0.5, 0.25);
  const double e4 = cfebi::test::relative_error(duffy_rectangle<1, 4>(2.0, 0.75, 0.5, 0.25), exact);
  const double e8 = cfebi::test::relative_error(duffy_rectangle<1, 8>(2.0, 0.75, 0.5, 0.25), exact);
  const double e12 = cfebi::test::relative_error(duffy_rectangle<1, 12>(2.0, 0.75, 0.5, 0.25), exact);
  INFO("errors " << e4 << " " << e8 << " " << e12);
  // each 4 more points gain at least 2.5 digits (measured about 3.3)
  CHECK(e8 < e4 * 3e-3);
  CHECK(e12 < e8 * 3e-3);
}

TEST_CASE("Duffy rules integrate smooth functions exactly like Gauss rules and cover the square",
          "[quadrature][property]")
{
  const Duffy<3, 5> rule({0.25, -0.5});
  double area = 0, moment = 0;
  for (int q = 0; q < rule.n_points(); ++q) {
    area += rule.weights[q];
    moment += rule.weights[q] * rule.points[q][0] * rule.points[q][0] * rule.points[q][1];
    CHECK(std::abs(rule.points[q][0]) <= 1.0);
    CHECK(std::abs(rule.points[q][1]) <= 1.0);
    CHECK(rule.weights[q] > 0);
  }
  CFEBI_CHECK_CLOSE(area, 4.0, 1e-14, 0.0);  // sum of ~200 positive weights: rounding only
  // ∫∫ x² y = 0; polynomial of degree 3 is integrated exactly on every piece
  CFEBI_CHECK_CLOSE(moment, 0.0, 0.0, 1e-14);
}

TEST_CASE("Duffy rules reject a singular point outside the reference square", "[quadrature][errors]")
{
  CHECK_THROWS_AS(Duffy<2>({1.5, 0.0}), cfebi::invalid_argument);
  CHECK_THROWS_AS(Duffy<2>({0.0, std::nan("")}), cfebi::invalid_argument);
}

namespace {
struct SurfaceCase {
  double px, py;
  std::string g;
  double integral;
};
std::vector<SurfaceCase> read_surface_table()
{
  std::ifstream in(std::string(CFEBI_TEST_DATA_DIR) + "/gauss_legendre_singular_surface.csv");
  REQUIRE(in.good());
  std::vector<SurfaceCase> out;
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string px, py, g, v;
    std::getline(s, px, ',');
    std::getline(s, py, ',');
    std::getline(s, g, ',');
    std::getline(s, v, ',');
    out.push_back({std::stod(px), std::stod(py), g, std::stod(v)});
  }
  return out;
}
}  // namespace

TEMPLATE_TEST_CASE("Duffy rules on a curved face integrate g/r against the mpmath reference to 1e-12",
                   "[quadrature][reference]", cfebi::element::Quad8, cfebi::element::Quad9)
{
  using F = TestType;
  // the paraboloid z = x²/4 − y²/8 + 3xy/8 over [−1, 1]², exact for a quadratic face element
  auto surface = [](double x, double y) -> std::array<double, 3> {
    return {x, y, 0.25 * x * x - 0.125 * y * y + 0.375 * x * y};
  };
  cfebi::element::NodeCoordinates<F, 3> nodes{};
  for (int a = 0; a < F::n_nodes; ++a) nodes[a] = surface(F::reference_nodes[a][0], F::reference_nodes[a][1]);
  const auto table = read_surface_table();
  REQUIRE(table.size() == 8);
  for (const auto& c : table) {
    const auto xp = surface(c.px, c.py);
    const auto pts = cfebi::quadrature::singular_surface_points<F, 16, 20>(nodes, {c.px, c.py});
    double s = 0;
    for (const auto& q : pts) {
      const double r = std::hypot(q.x[0] - xp[0], q.x[1] - xp[1], q.x[2] - xp[2]);
      const double g = c.g == "one" ? 1.0 : 0.25 * (1 + q.reference[0]) * (1 - q.reference[1]);
      s += q.weight * g / r;
    }
    INFO("p = (" << c.px << ", " << c.py << "), g = " << c.g << ": " << std::setprecision(17) << s << " vs "
                 << c.integral);
    // on a curved face r/u = |x(p + u d) − x(p)|/u depends on u (curvature), so the radial
    // direction needs points too: at the corner 4 / 8 / 16 radial points leave 5e-6 / 4e-10 /
    // 3e-16 (measured, 20 angular); 1e-12 is the requirement
    CHECK(cfebi::test::relative_error(s, c.integral) <= 1e-12);
  }
}
