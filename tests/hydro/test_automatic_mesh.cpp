// The automatic box and mesh of a body (hydro/automatic_mesh.hpp): the box keeps its irregular
// frequencies 5 % from every requested frequency where a box can (and says when none can), stays
// at least half a body size from the body, a
// body on the seabed gets a box to the seabed, and the mesh meets the level's element size for
// the shortest wave with the coarsest generator level that does.
#include <cfebi/element/hex20.hpp>
#include <cfebi/hydro/automatic_mesh.hpp>
#include <cfebi/mesh/shapes.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

using namespace cfebi;
using element::Hex20;

TEST_CASE("Automatic box: clear of the irregular frequencies, half a body size from the body", "[hydro][mesh]")
{
  // A truncated cylinder a = T = 1 in depth 3. At ka = 0.5, 1, 1.5 a box clears every
  // frequency; at ka = 0.2, 0.3, …, 2 (19 frequencies, their ±5 % bands covering most of the
  // range) none does, and the flag says so.
  const bie::BodyExtent body{0, 0, 1, 1, 1};
  auto nus_of = [](const std::vector<double>& ka) {
    std::vector<double> nus;
    for (double k : ka) nus.push_back(k * std::tanh(3 * k));
    return nus;
  };
  auto clears = [](const bie::Box& box, const std::vector<double>& nus) {
    bool ok = true;
    for (const auto& f : bie::irregular_frequencies(box, 1.2 * nus.back()))
      for (double nu : nus) ok = ok && std::abs(nu - f.nu) > 0.05 * f.nu;  // relative to nu_mn
    return ok;
  };
  const std::vector<double> few = nus_of({0.5, 1.0, 1.5});
  const hydro::AutomaticBox b = hydro::automatic_box(body, 3.0, few);
  CHECK(b.clear);
  CHECK(clears(b.box, few));
  CHECK(b.box.half_x >= 1.5 - 1e-12);
  CHECK(b.box.half_y >= 1.5 - 1e-12);
  CHECK((b.box.to_seabed || b.box.depth >= 1.5 - 1e-12));
  std::vector<double> ka;
  for (int i = 0; i <= 18; ++i) ka.push_back(0.2 + 0.1 * i);
  const std::vector<double> many = nus_of(ka);
  const hydro::AutomaticBox d = hydro::automatic_box(body, 3.0, many);
  CHECK(d.clear == clears(d.box, many));
  CHECK_FALSE(d.clear);

  // A body standing on the seabed gets a box to the seabed; in deep water it cannot stand.
  const hydro::AutomaticBox s = hydro::automatic_box({0, 0, 1, 1, 1.5}, 3.0, few, true);
  CHECK(s.box.to_seabed);
  CHECK(s.box.depth == 3.0);
  CHECK_THROWS_WITH(hydro::automatic_box(body, std::numeric_limits<double>::infinity(), few, true),
                    Catch::Contains("needs a finite water depth"));
}

TEST_CASE("Mesh for the shortest wave: the coarsest generator level whose longest edge is lambda_min / n", "[hydro][mesh]")
{
  mesh::ShapeOptions o;
  o.box = {1.6, 1.6, 1.6};
  auto cylinder = [&](int level) {
    o.level = level;
    return mesh::truncated_cylinder<Hex20>(1.0, 1.0, o);
  };
  const double lambda_min = 2.0;
  const hydro::WavelengthRule rule = hydro::mesh_level_rule(2);  // 6 per wavelength, 6 per quarter arc
  const auto m = hydro::mesh_for_wavelength<Hex20>(cylinder, true, rule, lambda_min);
  CHECK(m.target_edge == Approx(lambda_min / 6));
  CHECK(m.max_edge <= m.target_edge * (1 + 1e-9));
  CHECK(m.max_edge == Approx(mesh::max_edge(m.mesh.mesh)));
  if (m.generator_level > 1) CHECK(mesh::max_edge(cylinder(m.generator_level - 1).mesh) > m.target_edge);
  // Level 3 asks for 10 elements per quarter circumference: 2 (2 level + 1) >= 10, level >= 2.
  CHECK(hydro::mesh_for_wavelength<Hex20>(cylinder, true, hydro::mesh_level_rule(3), 100.0).generator_level == 2);
  CHECK_THROWS_WITH(hydro::mesh_for_wavelength<Hex20>(cylinder, true, rule, 0.01, 3), Catch::Contains("above 3"));
  CHECK_THROWS_WITH(hydro::mesh_level_rule(6), Catch::Contains("must be 1, 2, 3, 4 or 5"));
}
