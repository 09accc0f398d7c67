// Hydrostatics from the wetted faces: convergence to the exact values, exactness on the barge,
// the divergence theorem against the element volumes, symmetry, several bodies, errors.
#include <cfebi/element/hex20.hpp>
#include <cfebi/element/hex27.hpp>
#include <cfebi/hydro/hydrostatics.hpp>
#include <cfebi/mesh/shapes.hpp>

#include <support/tolerance.hpp>

#include <cmath>
#include <string>

using namespace cfebi::mesh;
using cfebi::hydro::hydrostatics;
using cfebi::element::Hex20;
using cfebi::element::Hex27;
using cfebi::pi;

namespace {
constexpr double rho = 1025.0, g = 9.81;

struct Exact {
  double volume, area, zb, ixx;  // ixx = ∫ x'² dA about the centre
};

template <class E>
BodyMesh<E> make(const std::string& shape, int level, Domain d = Domain::full,
                 SurfaceFit fit = SurfaceFit::mean_preserving)
{
  ShapeOptions o;
  o.level = level;
  o.domain = d;
  o.surface_fit = fit;
  if (shape == "truncated_cylinder") return truncated_cylinder<E>(1.0, 0.5, o);
  if (shape == "hemisphere") return hemisphere<E>(1.0, o);
  if (shape == "barge") return barge<E>(3.0, 1.0, 0.4, o);
  return horizontal_cylinder<E>(1.0, 3.0, o);
}
Exact exact(const std::string& shape)
{
  if (shape == "truncated_cylinder") return {0.5 * pi, pi, -0.25, 0.25 * pi};
  if (shape == "hemisphere") return {2.0 / 3.0 * pi, pi, -0.375, 0.25 * pi};
  if (shape == "barge") return {1.2, 3.0, -0.2, 27.0 / 12.0};
  return {1.5 * pi, 6.0, -4.0 / (3.0 * pi), 3.0 * 2.0 / 3.0};
}

struct Errors {
  double volume, area, zb, ixx;
  double worst() const { return std::max({volume, area, zb, ixx}); }
};
template <class E>
Errors errors(const std::string& shape, int level, SurfaceFit fit = SurfaceFit::mean_preserving)
{
  const auto b = make<E>(shape, level, Domain::full, fit);
  const auto h = hydrostatics(b.mesh, rho, g);
  REQUIRE(h.size() == 1u);
  const Exact x = exact(shape);
  using cfebi::test::relative_error;
  return {relative_error(h[0].volume, x.volume), relative_error(h[0].waterplane_area, x.area),
          relative_error(h[0].centre_of_buoyancy[2], x.zb), relative_error(h[0].second_moment_xx, x.ixx)};
}
}  // namespace

TEMPLATE_TEST_CASE("hydrostatics of curved bodies converge at fourth order to the exact values", "[hydro][accuracy]",
                   Hex20, Hex27)
{
  const std::string shape = GENERATE(as<std::string>{}, "truncated_cylinder", "horizontal_cylinder", "hemisphere");
  INFO(shape);
  const Errors e1 = errors<TestType>(shape, 1), e3 = errors<TestType>(shape, 3);
  const auto arcs1 = make<TestType>(shape, 1).cells_per_quarter_arc;
  const auto arcs3 = make<TestType>(shape, 3).cells_per_quarter_arc;
  REQUIRE(arcs1 >= 4);
  REQUIRE(arcs3 >= 12);
  INFO("level 1: V " << e1.volume << " A " << e1.area << " zB " << e1.zb << " Ixx " << e1.ixx);
  INFO("level 3: V " << e3.volume << " A " << e3.area << " zB " << e3.zb << " Ixx " << e3.ixx);
  const double order = std::log(e1.volume / e3.volume) / std::log(double(arcs3) / arcs1);
  INFO("observed order of the volume " << order);
  CHECK(order >= 3.5);  // quadratic geometry, O(h^4) measured
  CHECK(e1.worst() <= 1e-4);  // the project's targets; the Hex20 hemisphere with the default
  CHECK(e3.worst() <= 1e-6);  // mean-preserving fit: V 2.47e-5 and 8.16e-7 measured
}

TEST_CASE("Hex20 on the sphere: the interpolating fit misses the targets, the mean-preserving one meets them",
          "[hydro][accuracy]")
{
  // Quad8 faces with every node on the sphere miss the ξ²η² term of its map: the volume error is
  // 8× Hex27's (docs/validation.md). Measured: 1.956e-4 (level 1), 2.548e-5 (2), 6.641e-6 (3).
  const Errors i1 = errors<Hex20>("hemisphere", 1, SurfaceFit::interpolate);
  const Errors i3 = errors<Hex20>("hemisphere", 3, SurfaceFit::interpolate);
  INFO("interpolate: V " << i1.volume << ", " << i3.volume);
  CHECK(i1.volume >= 1.9e-4);  // the old geometry is still there, and still misses 1e-4
  CHECK(i1.volume <= 2.0e-4);
  CHECK(i3.volume >= 6.5e-6);
  CHECK(i3.volume <= 6.8e-6);
  // mean-preserving mid-edge nodes bring it to Hex27's error (2.388e-5, 8.103e-7), within 4 %
  for (int level : {1, 3}) {
    const Errors m = errors<Hex20>("hemisphere", level);
    const Errors q = errors<Hex27>("hemisphere", level);
    INFO("level " << level << ": Hex20 mean-preserving V " << m.volume << ", Hex27 V " << q.volume);
    CHECK(m.volume <= 1.05 * q.volume);
    CHECK(m.volume >= 0.95 * q.volume);
    // the waterline is not moved, so the waterplane (−∫ f n_z over the closed body surface) is
    // the same to round-off: area and second moment as with the interpolating fit
    const Errors i = errors<Hex20>("hemisphere", level, SurfaceFit::interpolate);
    CHECK(std::abs(m.area - i.area) <= 1e-13);
    CHECK(std::abs(m.ixx - i.ixx) <= 1e-13);
  }
}

TEMPLATE_TEST_CASE("the barge's hydrostatics and restoring matrix are exact", "[hydro][accuracy]", Hex20, Hex27)
{
  ShapeOptions o;
  o.placement = {2.0, -1.0, 0.0, 4};
  o.level = GENERATE(1, 2);
  const auto b = barge<TestType>(3.0, 1.0, 0.4, o);
  cfebi::hydro::MassProperties mp;
  mp.mass = 1000.0;
  mp.centre_of_gravity = Point3{2.1, -0.9, 0.3};
  const auto h = hydrostatics(b.mesh, rho, g, {{4, mp}});
  REQUIRE(h.size() == 1u);
  CHECK(h[0].body == 4);
  // exact polynomial integrals on planar faces: round-off of a few thousand terms
  constexpr double tol = 1e-12;
  CFEBI_CHECK_CLOSE(h[0].volume, 1.2, tol, 0);
  CFEBI_CHECK_CLOSE(h[0].centre_of_buoyancy[0], 2.0, tol, 0);
  CFEBI_CHECK_CLOSE(h[0].centre_of_buoyancy[1], -1.0, tol, 0);
  CFEBI_CHECK_CLOSE(h[0].centre_of_buoyancy[2], -0.2, tol, 0);
  CFEBI_CHECK_CLOSE(h[0].waterplane_area, 3.0, tol, 0);
  const double rg = rho * g, mg = 1000.0 * g, V = 1.2, zb = -0.2;
  const auto& c = h[0].restoring;
  const double scale = rg * 3.0;  // C33, the largest entry
  CFEBI_CHECK_CLOSE(c[2][2], rg * 3.0, tol, 0);
  CFEBI_CHECK_CLOSE(c[3][3], rg * (0.25 + V * zb) - mg * 0.3, 0, tol * scale);
  CFEBI_CHECK_CLOSE(c[4][4], rg * (27.0 / 12.0 + V * zb) - mg * 0.3, 0, tol * scale);
  CFEBI_CHECK_CLOSE(c[3][5], mg * 0.1, 0, tol * scale);
  CFEBI_CHECK_CLOSE(c[4][5], mg * 0.1, 0, tol * scale);
  for (auto [i, j] : {std::pair{2, 3}, {3, 2}, {2, 4}, {4, 2}, {3, 4}, {4, 3}, {5, 3}, {5, 4}, {0, 0}, {5, 5}})
    CHECK(std::abs(c[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)]) <= tol * scale);
}

TEST_CASE("restoring moments follow the reference point and the yaw", "[hydro][property]")
{
  ShapeOptions o;
  o.placement = {1.5, 0.5, 0.5 * pi, 0};
  const auto b = barge<Hex20>(3.0, 1.0, 0.4, o);  // turned: 1 along x, 3 along y
  cfebi::hydro::MassProperties mp;
  mp.reference_point = Point3{0.0, 0.0, 0.0};
  const auto h = hydrostatics(b.mesh, rho, g, {{0, mp}});
  const double rg = rho * g, A = 3.0;
  constexpr double tol = 1e-12;  // exact integrals, round-off only
  CFEBI_CHECK_CLOSE(h[0].first_moment_x, 1.5 * A, tol, 0);
  CFEBI_CHECK_CLOSE(h[0].first_moment_y, 0.5 * A, tol, 0);
  CFEBI_CHECK_CLOSE(h[0].restoring[2][3], rg * 0.5 * A, tol, 0);
  CFEBI_CHECK_CLOSE(h[0].restoring[2][4], -rg * 1.5 * A, tol, 0);
  // about the origin: ∫y'² dA = ∫y² dA about the centre + y_c² A, with the long side along y
  CFEBI_CHECK_CLOSE(h[0].second_moment_yy, 27.0 / 12.0 + 0.25 * A, tol, 0);
  CFEBI_CHECK_CLOSE(h[0].second_moment_xx, 0.25 + 2.25 * A, tol, 0);
  CFEBI_CHECK_CLOSE(h[0].second_moment_xy, 1.5 * 0.5 * A, tol, 0);
  // defaults: m = ρV, G = B, so the gravitational and buoyancy moments cancel
  CFEBI_CHECK_CLOSE(h[0].mass, rho * 1.2, tol, 0);
  CFEBI_CHECK_CLOSE(h[0].restoring[3][3], rg * h[0].second_moment_yy, tol, 0);
  CHECK(std::abs(h[0].restoring[3][5]) <= tol * rg * A);
}

TEMPLATE_TEST_CASE("the divergence-theorem volume equals the element volume integral", "[hydro][property]", Hex20, Hex27)
{
  const std::string shape = GENERATE(as<std::string>{}, "truncated_cylinder", "horizontal_cylinder", "hemisphere", "barge");
  const Domain d = GENERATE(Domain::full, Domain::quarter);
  const int level = GENERATE(1, 3);
  INFO(shape << " level " << level << (d == Domain::full ? " full" : " quarter"));
  const auto b = make<TestType>(shape, level, d);
  const auto h = hydrostatics(b.mesh, rho, g);
  const double images = d == Domain::full ? 1.0 : 4.0;
  const double box = (b.box.x_max - b.box.x_min) * (b.box.y_max - b.box.y_min) * (-b.box.bottom) / images;
  const double fluid = cfebi::hydro::element_volume(b.mesh);
  // both integrals are exact on the discrete geometry (Gauss 3³ for det J, 4² for z n_z):
  // they agree to the round-off of summing ~10⁵ terms of the fluid volume
  CFEBI_CHECK_CLOSE(box - h[0].volume / images, fluid, 1e-12, 0);
  const auto vf = cfebi::hydro::volume_and_waterplane_from_fluid(b.mesh, 0);
  CFEBI_CHECK_CLOSE(vf[1], h[0].waterplane_area, 1e-12, 0);
}

TEMPLATE_TEST_CASE("a quarter mesh gives the hydrostatics of the whole body", "[hydro][property]", Hex20, Hex27)
{
  const std::string shape = GENERATE(as<std::string>{}, "truncated_cylinder", "hemisphere", "barge", "horizontal_cylinder");
  INFO(shape);
  const auto full = hydrostatics(make<TestType>(shape, 2).mesh, rho, g)[0];
  const auto quarter = hydrostatics(make<TestType>(shape, 2, Domain::quarter).mesh, rho, g)[0];
  const auto half = hydrostatics(make<TestType>(shape, 2, Domain::half_y).mesh, rho, g)[0];
  // the same elements, summed in another order (Hex20 on the sphere: the mean-preserving fit
  // moves the symmetry-plane mid-edge nodes as the full mesh does)
  constexpr double tol = 1e-12;
  for (const auto* h : {&quarter, &half}) {
    CFEBI_CHECK_CLOSE(h->volume, full.volume, tol, 0);
    CFEBI_CHECK_CLOSE(h->waterplane_area, full.waterplane_area, tol, 0);
    CFEBI_CHECK_CLOSE(h->centre_of_buoyancy[2], full.centre_of_buoyancy[2], tol, 0);
    CFEBI_CHECK_CLOSE(h->second_moment_xx, full.second_moment_xx, tol, 0);
    CFEBI_CHECK_CLOSE(h->second_moment_yy, full.second_moment_yy, tol, 0);
    CHECK(std::abs(h->centre_of_buoyancy[0]) <= 1e-14);
    CHECK(std::abs(h->centre_of_buoyancy[1]) <= 1e-14);
  }
}

TEST_CASE("several bodies in one mesh get their own hydrostatics", "[hydro][property]")
{
  ShapeOptions o;
  o.placement = {-3.0, 0.0, 0.0, 0};
  const auto a = truncated_cylinder<Hex20>(1.0, 0.5, o);
  o.placement = {3.0, 1.0, 0.2, 1};
  const auto b = hemisphere<Hex20>(0.8, o);
  const auto both = hydrostatics(combine<Hex20>({a, b}), rho, g);
  const auto ha = hydrostatics(a.mesh, rho, g)[0], hb = hydrostatics(b.mesh, rho, g)[0];
  REQUIRE(both.size() == 2u);
  CHECK(both[0].body == 0);
  CHECK(both[1].body == 1);
  CHECK(both[0].volume == ha.volume);
  CHECK(both[1].volume == hb.volume);
  CFEBI_CHECK_CLOSE(both[1].centre_of_buoyancy[0], 3.0, 1e-12, 0);  // B on the axis, to round-off
  CFEBI_CHECK_CLOSE(both[1].restoring[2][2], rho * g * hb.waterplane_area, 1e-14, 0);
}

TEST_CASE("a body on the seabed is refused; the fluid mesh gives its volume", "[hydro][errors]")
{
  ShapeOptions o;
  o.water_depth = 2.0;
  o.level = 2;
  const auto b = bottom_mounted_cylinder<Hex27>(1.0, o);
  CHECK_THROWS_WITH(hydrostatics(b.mesh, rho, g), Catch::Contains("body 0 stands on the seabed"));
  const auto vf = cfebi::hydro::volume_and_waterplane_from_fluid(b.mesh, 0);
  // level 2, 10 quadratic elements per quarter circle: 1.27e-6 measured (docs/validation.md)
  CFEBI_CHECK_CLOSE(vf[0], 2.0 * pi, 1.5e-6, 0);
  CFEBI_CHECK_CLOSE(vf[1], pi, 1.5e-6, 0);
}

TEST_CASE("hydrostatics refuses bad arguments", "[hydro][errors]")
{
  const auto b = make<Hex20>("barge", 1);
  CHECK_THROWS_WITH(hydrostatics(b.mesh, -1.0, g), Catch::Contains("density -1 must be positive"));
  CHECK_THROWS_WITH(hydrostatics(b.mesh, rho, 0.0), Catch::Contains("gravity 0 must be positive"));
  cfebi::hydro::MassProperties mp;
  CHECK_THROWS_WITH(hydrostatics(b.mesh, rho, g, {{7, mp}}), Catch::Contains("body 7, which has no wetted faces"));
  mp.mass = -2.0;
  CHECK_THROWS_WITH(hydrostatics(b.mesh, rho, g, {{0, mp}}), Catch::Contains("mass -2 must be positive"));
  // faces turned inside out (the normal must point out of the fluid)
  auto m = b.mesh;
  for (auto& x : m.nodes) x[0] = -x[0];  // a mirror turns every face inside out
  CHECK_THROWS_WITH(hydrostatics(m, rho, g), Catch::Contains("non-positive submerged volume"));
}
