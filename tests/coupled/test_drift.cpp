// Mean drift forces (hydro/drift.hpp) against references and each other: the fixed bottom-mounted
// cylinder against the closed form of the MacCamy & Fuchs potential (tests/reference/
// maccamy_fuchs_drift.py → tests/data/maccamy_fuchs_drift.csv), both methods; the freely
// floating hemisphere, near field against far field; two floating hemispheres side by side; the
// fixed truncated cylinder in finite depth against eigenfunction matching (tests/reference/
// truncated_cylinder_drift.py → tests/data/truncated_cylinder_drift.csv).
#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/hydro/drift.hpp>
#include <cfebi/hydro/study.hpp>
#include <cfebi/mesh/shapes.hpp>

#include "support/read_table.hpp"
#include "support/tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <vector>

using namespace cfebi;
using element::Hex20;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();

struct CylinderDrift {
  double ka, reference, near, far, near_sway, far_sway, near_yaw, far_yaw;
};

// The cylinder of radius 1 standing in depth d (ρ = g = 1), default level, heading 0: the
// drift per unit amplitude squared is F / (ρ g a A²).
std::vector<CylinderDrift> cylinder_drift(double depth, const std::vector<double>& kas)
{
  const auto table = test::read_table("maccamy_fuchs_drift.csv");
  mesh::ShapeOptions options;
  options.water_depth = depth;
  const auto body = mesh::bottom_mounted_cylinder<Hex20>(1.0, options);
  const bie::Box box{0.0, 0.0, 0.5 * (body.box.x_max - body.box.x_min), 0.5 * (body.box.y_max - body.box.y_min), depth, true};
  const hydro::WaveConditions water{1.0, 1.0, depth};
  std::unique_ptr<hydro::CoupledSystem<Hex20>> system;
  std::vector<CylinderDrift> out;
  for (const auto& row : table.rows) {
    const double ka = row[table.column("ka")];
    if (row[table.column("d_over_a")] != depth || std::find(kas.begin(), kas.end(), ka) == kas.end()) continue;
    const double nu = row[table.column("nu_a")];
    REQUIRE(bie::near_irregular_frequencies(box, nu, 0.05).empty());
    const auto f = hydro::Frequency::from_nu(nu, water);
    const auto g = hydro::make_green<green::FiniteDepthGreen>(f);
    if (!system) system = std::make_unique<hydro::CoupledSystem<Hex20>>(body.mesh, bie::singular_model(g));
    const auto r = hydro::solve_frequency(*system, g, f, {0.0}, hydro::ModeSet({{0, 0, 0}}));
    const hydro::DriftForces d = hydro::drift_forces(system->mesh(), system->surface(), r);
    REQUIRE(d.far_field.cols() == 3);
    REQUIRE(d.box_bodies == std::vector<std::vector<int>>{{0}});
    out.push_back({ka, row[table.column("drift_x")], d.near_field(0, 0), d.far_field(0, 0), d.near_field(0, 1), d.far_field(0, 1),
                   d.near_field(0, 5), d.far_field(0, 2)});
  }
  REQUIRE(out.size() == kas.size());
  return out;
}

void check_cylinder(double depth, const std::vector<CylinderDrift>& rows, double limit)
{
  for (const auto& r : rows) {
    const double e_near = std::abs(r.near / r.reference - 1), e_far = std::abs(r.far / r.reference - 1);
    INFO("d/a " << depth << " | ka " << r.ka << " | reference " << r.reference << " | near " << r.near << " (" << e_near
                << ") | far " << r.far << " (" << e_far << ") | sway " << r.near_sway << ", " << r.far_sway << " | yaw "
                << r.near_yaw << ", " << r.far_yaw);
    CHECK(e_near < limit);
    CHECK(e_far < limit);
    // symmetric about y = 0 and axisymmetric: no sway force, no yaw moment (the discrete values
    // measured ≤ 6e-6 and ≤ 6e-5 of the surge drift: the mesh's own asymmetry)
    CHECK(std::abs(r.near_sway) < 2e-4 * r.reference);
    CHECK(std::abs(r.far_sway) < 2e-4 * r.reference);
    CHECK(std::abs(r.near_yaw) < 2e-4 * r.reference);
    CHECK(std::abs(r.far_yaw) < 2e-4 * r.reference);
  }
}
}  // namespace

TEST_CASE("Fixed bottom-mounted cylinder, d/a = 1: near- and far-field drift against the MacCamy-Fuchs closed form",
          "[coupled][hydro][reference][drift]")
{
  const auto rows = cylinder_drift(1.0, {0.4, 1.0, 2.0});
  check_cylinder(1.0, rows, 1e-2);
  // the sign: the drift pushes the cylinder down-wave (+x for heading 0)
  for (const auto& r : rows) CHECK(r.near > 0);
}

TEST_CASE("Fixed bottom-mounted cylinder, d/a = 5: near- and far-field drift against the MacCamy-Fuchs closed form",
          "[coupled][hydro][reference][drift]")
{
  check_cylinder(5.0, cylinder_drift(5.0, {0.6, 1.4}), 1e-2);
}

TEST_CASE("Fixed bottom-mounted cylinder, d/a = 1, 5, 10, ka = 0.2 ... 2.5: drift sweep against the closed form (slow)",
          "[coupled][hydro][reference][drift][slow]")
{
  const auto table = test::read_table("maccamy_fuchs_drift.csv");
  for (double depth : {1.0, 5.0, 10.0}) {
    mesh::ShapeOptions options;
    options.water_depth = depth;
    const auto body = mesh::bottom_mounted_cylinder<Hex20>(1.0, options);
    const bie::Box box{0.0, 0.0, 0.5 * (body.box.x_max - body.box.x_min), 0.5 * (body.box.y_max - body.box.y_min), depth, true};
    std::vector<double> kas;  // all but those within 5 % of an irregular frequency of the box
    for (const auto& row : table.rows)
      if (row[table.column("d_over_a")] == depth && bie::near_irregular_frequencies(box, row[table.column("nu_a")], 0.05).empty())
        kas.push_back(row[table.column("ka")]);
    CHECK(kas.size() >= 20);
    const auto rows = cylinder_drift(depth, kas);
    check_cylinder(depth, rows, 1e-2);
    double worst_near = 0, worst_far = 0;
    for (const auto& r : rows) {
      worst_near = std::max(worst_near, std::abs(r.near / r.reference - 1));
      worst_far = std::max(worst_far, std::abs(r.far / r.reference - 1));
    }
    WARN("d/a " << depth << ": " << rows.size() << " frequencies, largest error near field " << worst_near << ", far field " << worst_far);
  }
}

namespace {
// The fixed truncated cylinder (radius 1, draft 1, depth 3) at level 1 with the cell at the
// bottom edge `grading` times smaller; the drift of heading 0 at ν a = nu.
hydro::DriftForces truncated_cylinder_drift(double grading, double nu, std::unique_ptr<hydro::CoupledSystem<Hex20>>& system)
{
  mesh::ShapeOptions o;
  o.water_depth = 3.0;
  o.edge_grading = grading;
  const auto body = mesh::truncated_cylinder<Hex20>(1.0, 1.0, o);
  const auto& b = body.box;
  const bie::Box box{0.0, 0.0, 0.5 * (b.x_max - b.x_min), 0.5 * (b.y_max - b.y_min), -b.bottom, b.on_seabed};
  REQUIRE(bie::near_irregular_frequencies(box, nu, 0.05).empty());
  const hydro::WaveConditions water{1.0, 1.0, 3.0};
  const auto f = hydro::Frequency::from_nu(nu, water);
  const auto g = hydro::make_green<green::FiniteDepthGreen>(f);
  if (!system) system = std::make_unique<hydro::CoupledSystem<Hex20>>(body.mesh, bie::singular_model(g));
  const auto r = hydro::solve_frequency(*system, g, f, {0.0}, hydro::ModeSet({{0, 0, 0}}));
  return hydro::drift_forces(system->mesh(), system->surface(), r);
}
}  // namespace

TEST_CASE("Fixed truncated cylinder, T/a = 1, d/a = 3: far-field drift against eigenfunction matching; the near field "
          "converges only like h^(1/3) at the sharp edge",
          "[coupled][hydro][reference][drift]")
{
  // tests/reference/truncated_cylinder_drift.py: the momentum flux of the EMM's outgoing waves.
  // The default mesh of the truncated-cylinder tests (level 1, edge grading 4).
  const auto table = test::read_table("truncated_cylinder_drift.csv");
  std::unique_ptr<hydro::CoupledSystem<Hex20>> system;
  std::map<double, double> near_error;
  for (const auto& row : table.rows) {
    const double ka = row[table.column("ka")], nu = row[table.column("nu_a")], ref = row[table.column("drift_x")];
    if (ka != 0.6 && ka != 1.2 && ka != 1.8) continue;
    const auto d = truncated_cylinder_drift(4.0, nu, system);
    const double e_near = std::abs(d.near_field(0, 0) / ref - 1), e_far = std::abs(d.far_field(0, 0) / ref - 1);
    INFO("ka " << ka << " | reference " << ref << " | near " << d.near_field(0, 0) << " (" << e_near << ") | far "
               << d.far_field(0, 0) << " (" << e_far << ")");
    CHECK(e_far < 1e-2);  // measured 4e-4, 2.3e-4, 3.0e-4
    // The near field integrates |∇φ|² ~ ρ^{-2/3} at the bottom edge, where the finite-element
    // gradient converges like h^{1/3}: measured 2.6e-2, 1.1e-2, 4.8e-3 (docs/validation.md). This
    // bound is that measurement, not the 1 % target, which the near field misses here.
    CHECK(e_near < 3e-2);
    near_error[ka] = e_near;
  }
  REQUIRE(near_error.size() == 3);
}

TEST_CASE("Fixed truncated cylinder: the near-field drift converges as the bottom edge is refined (slow)",
          "[coupled][hydro][reference][drift][slow]")
{
  const auto table = test::read_table("truncated_cylinder_drift.csv");
  for (const auto& row : table.rows) {
    if (row[table.column("ka")] != 0.6) continue;
    double previous = 1;
    for (double grading : {2.0, 4.0, 8.0}) {
      std::unique_ptr<hydro::CoupledSystem<Hex20>> system;
      const auto d = truncated_cylinder_drift(grading, row[table.column("nu_a")], system);
      const double e = std::abs(d.near_field(0, 0) / row[table.column("drift_x")] - 1);
      const double e_far = std::abs(d.far_field(0, 0) / row[table.column("drift_x")] - 1);
      WARN("ka 0.6, edge grading " << grading << ": near-field error " << e << ", far-field " << e_far);
      CHECK(e < previous);
      CHECK(e_far < 1e-2);
      previous = e;
    }
  }
}

namespace {
// Near field against far field, per body b and heading h: surge and sway against the largest
// horizontal drift of the set, yaw against that × a (a = 1).
double worst_agreement(const hydro::StudyResult& r, int body, double& scale)
{
  scale = 0;
  for (const auto& d : r.drift) scale = std::max({scale, d.far_field.leftCols(2).cwiseAbs().maxCoeff()});
  double worst = 0;
  for (std::size_t f = 0; f < r.drift.size(); ++f) {
    const auto& d = r.drift[f];
    for (int h = 0; h < d.near_field.rows(); ++h)
      for (int c = 0; c < 3; ++c) {
        const double near = d.near_field(h, 6 * body + (c == 2 ? 5 : c)), far = d.far_field(h, 3 * body + c);
        INFO("body " << body << " | omega " << r.results[f].omega() << " | heading " << r.results[f].headings[static_cast<std::size_t>(h)]
                     << " | component " << c << " | near " << near << " | far " << far);
        CHECK(std::isfinite(near));
        worst = std::max(worst, std::abs(near - far) / scale);
        CHECK(std::abs(near - far) < 1e-2 * scale);
      }
  }
  return worst;
}
}  // namespace

TEST_CASE("Freely floating hemisphere, deep water: near-field drift (with the motion terms) equals the far field",
          "[coupled][hydro][property][drift]")
{
  hydro::Study<Hex20> s;
  s.water = {1.0, 1.0, inf};
  hydro::Body<Hex20> body;
  body.mesh = mesh::hemisphere<Hex20>(1.0, {});
  s.bodies.push_back(body);
  for (double nu : {0.4, 0.8, 1.2, 1.6}) s.frequencies.push_back(hydro::Frequency::from_nu(nu, s.water));
  s.headings = {0.0, pi / 6};
  s.drift = true;
  const auto r = hydro::solve_study(s);
  REQUIRE(r.drift.size() == 4);
  double scale = 0;
  const double worst = worst_agreement(r, 0, scale);
  INFO("largest |near - far| / max drift " << worst << ", max drift " << scale);
  CHECK(worst < 1e-2);
  // the motion terms matter: held fixed, the same hemisphere has another drift
  hydro::Study<Hex20> fixed = s;
  fixed.bodies[0].fixed = true;
  const auto rf = hydro::solve_study(fixed);
  CHECK(std::abs(rf.drift[3].near_field(0, 0) - r.drift[3].near_field(0, 0)) > 0.05 * scale);
  double scale_fixed = 0;
  CHECK(worst_agreement(rf, 0, scale_fixed) < 1e-2);
}

TEST_CASE("Two floating hemispheres side by side, oblique waves: near field equals far field on each body, "
          "and the interaction makes their drifts differ",
          "[coupled][hydro][property][drift]")
{
  // Two unit hemispheres at (0, ±1.6), each in a box of half-size 1.25, deep water, heading 30°:
  // the y = 0 symmetry of the pair is broken by the heading.
  mesh::ShapeOptions o;
  o.box = {1.25, 1.25, 1.25};
  hydro::Study<Hex20> s;
  s.water = {1.0, 1.0, inf};
  for (int b = 0; b < 2; ++b) {
    o.placement = {0.0, b == 0 ? -1.6 : 1.6, 0.0, b};
    hydro::Body<Hex20> body;
    body.mesh = mesh::hemisphere<Hex20>(1.0, o);
    s.bodies.push_back(body);
  }
  for (double nu : {0.6, 1.2}) s.frequencies.push_back(hydro::Frequency::from_nu(nu, s.water));
  s.headings = {pi / 6};
  s.drift = true;
  const auto r = hydro::solve_study(s);
  REQUIRE(r.drift.size() == 2);
  REQUIRE(r.drift[0].box_bodies == std::vector<std::vector<int>>{{0}, {1}});
  for (int b = 0; b < 2; ++b) {
    double scale = 0;
    const double worst = worst_agreement(r, b, scale);
    INFO("body " << b << ": largest |near - far| / max drift " << worst);
    CHECK(worst < 1e-2);
  }
  // the interaction: the waves reach body 0 (y < 0) first; the two bodies' drifts differ
  // (a pressure on a sphere acts through its centre: the yaw drift about it is zero on both)
  for (const auto& d : r.drift) {
    INFO("surge drift " << d.near_field(0, 0) << " and " << d.near_field(0, 6) << ", sway " << d.near_field(0, 1) << " and "
                        << d.near_field(0, 7));
    CHECK(std::abs(d.near_field(0, 1) - d.near_field(0, 7)) > 0.05 * std::abs(d.near_field(0, 1)));
  }
}
