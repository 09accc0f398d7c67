// Arrays of bottom-mounted vertical cylinders, each in its own box, one coupled solve
// (hydro::solve_frequency on mesh::combine of placed bottom_mounted_cylinder meshes), against the
// exact multiple-scattering solution (Spring & Monkmeyer 1974, Linton & Evans 1990):
// tests/reference/linton_evans.py → tests/data/linton_evans.csv (surge, sway, roll and pitch of
// every cylinder, moments about its seabed point; a = ρ = g = 1). Also the Haskind relation of
// the array's 6N × 6N solve and, as teeth, that the interaction is far larger than the error.
#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/mesh/shapes.hpp>

#include "support/read_table.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <memory>
#include <vector>

using namespace cfebi;
using C = std::complex<double>;

namespace {

/// The four nonzero exciting forces of a bottom-mounted cylinder: their column in a body's six
/// modes and in the table.
struct Component {
  int mode;
  const char* name;
  bool moment;
};
constexpr std::array<Component, 4> components{
    {{0, "surge", false}, {1, "sway", false}, {3, "roll", true}, {4, "pitch", true}}};

struct ArrayCase {
  int config;          ///< the script's configuration id (1: pair, 2: square)
  double depth;        ///< d/a
  std::vector<double> kas;
  double limit;        ///< on every relative error: about twice the largest measured
  int level = 1;
};

/// Errors of one configuration over its ka set: per component the largest and the RMS of
/// |X − X_ref| / max(|X_ref|, 1 % of the largest |X_ref| of its kind, forces or moments, in the
/// whole table for this configuration and depth), over cylinders, headings and ka.
struct ArrayErrors {
  std::array<double, 4> max{}, rms{};
  double haskind = 0;      ///< largest hydro::haskind_error of the solves
  double interaction = 0;  ///< largest |X_ref − X_alone| / max |X_ref| over surge, sway (the array effect)
  double yaw = 0;          ///< largest |X_yaw| / max(|X_surge|, |X_sway|) (zero for a circle)
  int n_solved = 0, n_nodes = 0;
  double first_seconds = 0, seconds_per_frequency = 0;  ///< the first includes the setup
};

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

ArrayErrors run_array(const ArrayCase& c)
{
  const auto table = test::read_table("linton_evans.csv");
  const auto col = [&](const char* name) { return table.column(name); };
  std::vector<const std::vector<double>*> rows;
  for (const auto& row : table.rows)
    if (row[col("config")] == c.config && row[col("d_over_a")] == c.depth) rows.push_back(&row);
  REQUIRE(!rows.empty());
  const int n_cyl = static_cast<int>((*rows.front())[col("n_cyl")]);
  std::vector<std::array<double, 2>> centres(static_cast<std::size_t>(n_cyl));
  double force_max = 0, moment_max = 0;
  std::vector<double> headings;
  for (const auto* row : rows) {
    centres[static_cast<std::size_t>((*row)[col("cyl")])] = {(*row)[col("x")], (*row)[col("y")]};
    for (const auto& comp : components) {
      const std::string n = comp.name;
      const double m = std::abs(C((*row)[col((n + "_re").c_str())], (*row)[col((n + "_im").c_str())]));
      (comp.moment ? moment_max : force_max) = std::max(comp.moment ? moment_max : force_max, m);
    }
    if (std::find(headings.begin(), headings.end(), (*row)[col("heading")]) == headings.end())
      headings.push_back((*row)[col("heading")]);
  }

  mesh::ShapeOptions options;
  options.level = c.level;
  options.water_depth = c.depth;
  std::vector<mesh::BodyMesh<element::Hex20>> parts;
  std::vector<mesh::Point3> reference_points;
  std::vector<bie::Box> boxes;
  for (int j = 0; j < n_cyl; ++j) {
    const auto [x, y] = centres[static_cast<std::size_t>(j)];
    options.placement = {x, y, 0.0, j};
    parts.push_back(mesh::bottom_mounted_cylinder<element::Hex20>(1.0, options));
    const auto& b = parts.back().box;
    boxes.push_back({0.5 * (b.x_min + b.x_max), 0.5 * (b.y_min + b.y_max), 0.5 * (b.x_max - b.x_min),
                     0.5 * (b.y_max - b.y_min), c.depth, true});
    reference_points.push_back({x, y, -c.depth});
  }
  const auto m = mesh::combine(parts);
  const hydro::WaveConditions water{1.0, 1.0, c.depth};

  ArrayErrors e;
  e.n_nodes = m.n_nodes();
  std::array<double, 4> sum_sq{};
  int n_terms = 0;
  double total_seconds = 0;
  std::unique_ptr<hydro::CoupledSystem<element::Hex20>> system;
  for (double ka : c.kas) {
    std::vector<const std::vector<double>*> at;
    for (const auto* row : rows)
      if ((*row)[col("ka")] == ka) at.push_back(row);
    REQUIRE(at.size() == headings.size() * static_cast<std::size_t>(n_cyl));
    const double nu = (*at.front())[col("nu_a")];
    // No symmetry of the array about any box's planes: every class of every box counts.
    bool near = false;
    for (const auto& box : boxes) near = near || !bie::near_irregular_frequencies(box, nu, 0.05).empty();
    if (near) continue;

    const auto t0 = std::chrono::steady_clock::now();
    const green::FiniteDepthGreen g(nu, c.depth);
    if (!system) system = std::make_unique<hydro::CoupledSystem<element::Hex20>>(m, bie::singular_model(g));
    const auto r = hydro::solve_frequency(*system, g, hydro::Frequency::from_nu(nu, water), headings, hydro::ModeSet(reference_points));
    const double seconds = seconds_since(t0);
    if (e.n_solved == 0) e.first_seconds = seconds;
    else total_seconds += seconds;
    ++e.n_solved;
    REQUIRE(r.n_bodies() == n_cyl);
    e.haskind = std::max(e.haskind, hydro::haskind_error(r, 1.0));

    for (const auto* row : at) {
      const auto it = std::find(headings.begin(), headings.end(), (*row)[col("heading")]);
      const int h = static_cast<int>(it - headings.begin());
      const int j = static_cast<int>((*row)[col("cyl")]);
      const double beta = headings[static_cast<std::size_t>(h)];  // for the messages
      for (std::size_t k = 0; k < components.size(); ++k) {
        const auto& comp = components[k];
        const std::string n = comp.name;
        const C ref((*row)[col((n + "_re").c_str())], (*row)[col((n + "_im").c_str())]);
        const C x = r.excitation(h, 6 * j + comp.mode);
        const double floor = 0.01 * (comp.moment ? moment_max : force_max);
        const double err = std::abs(x - ref) / std::max(std::abs(ref), floor);
        e.max[k] = std::max(e.max[k], err);
        sum_sq[k] += err * err;
        INFO("config " << c.config << " | d/a " << c.depth << " | level " << c.level << " | ka " << ka << " | nu a "
                       << nu << " | heading " << beta << " | cylinder " << j << " | " << comp.name << " " << x
                       << " | ref " << ref << " | err " << err << " | " << seconds << " s");
        CHECK(err < c.limit);
      }
      ++n_terms;
      // the same cylinder without the others (the script's MacCamy & Fuchs with the incident phase)
      for (const std::string n : {"surge", "sway"}) {
        const C with((*row)[col((n + "_re").c_str())], (*row)[col((n + "_im").c_str())]);
        const C alone((*row)[col(("alone_" + n + "_re").c_str())], (*row)[col(("alone_" + n + "_im").c_str())]);
        e.interaction = std::max(e.interaction, std::abs(with - alone) / force_max);
      }
      double force_here = 0;
      for (int i : {0, 1}) force_here = std::max(force_here, std::abs(r.excitation(h, 6 * j + i)));
      e.yaw = std::max(e.yaw, std::abs(r.excitation(h, 6 * j + 5)) / force_here);
    }
  }
  for (std::size_t k = 0; k < components.size(); ++k) e.rms[k] = std::sqrt(sum_sq[k] / std::max(n_terms, 1));
  if (e.n_solved > 1) e.seconds_per_frequency = total_seconds / (e.n_solved - 1);
  return e;
}

void report(const ArrayCase& c, const ArrayErrors& e)
{
  INFO("config " << c.config << ", d/a " << c.depth << ", level " << c.level << ", " << e.n_nodes << " nodes, "
                 << e.n_solved << " frequencies; max err surge " << e.max[0] << ", sway " << e.max[1] << ", roll "
                 << e.max[2] << ", pitch " << e.max[3] << "; rms " << e.rms[0] << ", " << e.rms[1] << ", "
                 << e.rms[2] << ", " << e.rms[3] << "; Haskind " << e.haskind << "; interaction " << e.interaction
                 << "; yaw/force " << e.yaw << "; first solve " << e.first_seconds << " s, then "
                 << e.seconds_per_frequency << " s per frequency");
  // Haskind vs direct X: the limit of the other identity checks (measured ≤ 1.8e-3 at level 1,
  // 3.0e-4 at level 2: the asymmetry of the discrete system, docs/theory.md)
  CHECK(e.haskind < 1e-2);
  // yaw vanishes for a circle (its normal passes through the axis); the mesh's wall normals
  // keep that: measured ≤ 9e-16 of the horizontal force
  CHECK(e.yaw < 1e-9);
  // teeth: the array differs from isolated cylinders by far more than the error
  const double worst = *std::max_element(e.max.begin(), e.max.end());
  CHECK(e.interaction > 10 * worst);
}

}  // namespace

TEST_CASE("Two bottom-mounted cylinders, d/a = 1, headings 0 and 30 deg: forces and moments against Linton & Evans",
          "[coupled][hydro][reference]")
{
  // Cylinders a = 1 at (±2, 0), boxes 3a × 3a to the seabed (1a apart). The array has no
  // symmetry about a box's planes, so every class counts: (1, 1) at ka = 1.481, (1, 2) and
  // (2, 1) at 2.342; ka = 0.5, 1, 2 are ≥ 15 % away. Measured at level 1 (2496 nodes): largest
  // error 9.3e-4 (pitch and surge at ka = 2), limit 2e-3.
  const ArrayCase c{1, 1.0, {0.5, 1.0, 2.0}, 2e-3};
  const auto e = run_array(c);
  REQUIRE(e.n_solved == 3);
  report(c, e);
}

TEST_CASE("Cylinder arrays, ka = 0.2 ... 2: two cylinders at d/a = 1 and 2, four in a square at d/a = 1 (slow)",
          "[coupled][hydro][reference][slow]")
{
  std::vector<double> kas;
  for (int j = 2; j <= 20; ++j) kas.push_back(j / 10.0);
  // Measured largest errors (level 1): pair d/a = 1: 9.3e-4, pair d/a = 2: 9.7e-4 (both at
  // ka = 2), square: 1.7e-3 (ka = 1.8; 1.4e-3 at ka = 1.4, 7 % below the boxes' (1, 1)
  // frequency, which the square's asymmetric field sees and a lone cylinder does not). Above
  // ka = 1.7 the error grows like 1/(ν_21 − ν) (the (1, 2) and (2, 1) frequencies of the
  // boxes, ν a = 2.299 at d/a = 1): the table goes on to ka = 2.2, where it is 2.2e-3 (pair)
  // and 2.6e-3 (square) and the Haskind error 7e-3; the sweep stops at 2 (docs/validation.md §5).
  const std::vector<ArrayCase> cases{{1, 1.0, kas, 2e-3}, {1, 2.0, kas, 2e-3}, {2, 1.0, kas, 3.5e-3}};
  for (const ArrayCase& c : cases) {
    const auto e = run_array(c);
    // ka = 1.5 lies in the ±5 % band of the boxes' (1, 1) frequency (ν a = 1.339 at d/a = 1,
    // 1.474 at d/a = 2)
    CHECK(e.n_solved == 18);
    report(c, e);
  }
}

TEST_CASE("Two bottom-mounted cylinders, d/a = 1: level 2 against level 1 (slow)", "[coupled][hydro][reference][slow]")
{
  // The default case's frequencies at level 2 (9280 nodes, 18 s per frequency): measured largest
  // error 1.7e-4 (roll, ka = 2; 2.3e-5 surge at ka = 1), 2.9 to 6.2 times below level 1 per
  // component: the level-1 error is the discretisation's, not a property of the array solve.
  const std::vector<double> kas{0.5, 1.0, 2.0};
  const auto e1 = run_array(ArrayCase{1, 1.0, kas, 2e-3, 1});
  const ArrayCase c2{1, 1.0, kas, 4e-4, 2};
  const auto e2 = run_array(c2);
  report(c2, e2);
  for (std::size_t k = 0; k < components.size(); ++k) {
    INFO(components[k].name << ": level 1 " << e1.max[k] << ", level 2 " << e2.max[k]);
    CHECK(e2.max[k] < 0.5 * e1.max[k]);
  }
}
