// Truncated floating vertical cylinder in water of finite depth (docs/validation.md §7): heave and surge
// added mass, damping and exciting forces from the coupled FE/BIE system with the finite-depth
// Green's function, against the eigenfunction-matching solution of
// tests/reference/truncated_cylinder_emm.py (Yeung 1981; converged to 5–6 digits in the number of
// modes, tests/data/truncated_cylinder_emm.csv). The mesh is graded toward the sharp bottom edge
// (ShapeOptions::edge_grading), where the velocity is singular.
//
// Errors are relative to max(|ref|, 1 % of the largest |value| of that quantity over the sweep
// of its geometry; for the couplings A15, B15 also √|A11 A55|, √|B11 B55|); X is compared as a
// complex number (amplitude and phase). Frequencies within
// ±5 % of a predicted irregular frequency of the box for the quantity's symmetry class are
// skipped (heave: even-x/even-y, surge and pitch: odd-x/even-y; bie::irregular_frequencies).
#include <cfebi/bie/green_models.hpp>
#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/mesh/shapes.hpp>

#include "support/read_table.hpp"
#include "support/tolerance.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace cfebi;
using Cx = std::complex<double>;

namespace {

// ------------------------------------------------------------------ the reference table
struct Reference {
  double ka = 0, nua = 0;
  std::map<std::string, double> real;    // A11, B11, A33, B33, A15, B15, A55, B55
  std::map<std::string, Cx> force;  // X1, X3, X5
};

struct Geometry {
  double radius = 1, draft = 1, depth = 3;
};

// Rows of tests/data/truncated_cylinder_emm.csv for one geometry.
std::vector<Reference> reference_table(const Geometry& geo)
{
  std::vector<Reference> out;
  for (const auto& v : test::read_commented_rows("truncated_cylinder_emm.csv")) {
    if (v.at("a") != geo.radius || v.at("T") != geo.draft || v.at("d") != geo.depth) continue;
    Reference r;
    r.ka = v.at("ka");
    r.nua = v.at("nua");
    for (const char* q : {"A11", "B11", "A33", "B33", "A15", "B15", "A55", "B55"}) r.real[q] = v.at(q);
    for (const char* x : {"X1", "X3", "X5"})
      r.force[x] = {v.at(std::string(x) + "_re"), v.at(std::string(x) + "_im")};
    out.push_back(r);
  }
  if (out.empty()) throw std::runtime_error("no rows for the geometry in truncated_cylinder_emm.csv");
  return out;
}

// ------------------------------------------------------------------ the FE/BIE side
struct Computed {
  std::map<std::string, double> real;
  std::map<std::string, Cx> force;
  std::map<std::string, Cx> haskind;
};

// The mesh of a cylinder (radius 1) in its automatic box: half-lengths 1.5, depth draft + 0.5.
struct Model {
  Geometry geo;
  mesh::BodyMesh<element::Hex20> body;
  bie::Box box;
};

Model make_model(const Geometry& geo, int level, double edge_grading)
{
  mesh::ShapeOptions o;
  o.level = level;
  o.water_depth = geo.depth;
  o.edge_grading = edge_grading;
  Model m{geo, mesh::truncated_cylinder<element::Hex20>(geo.radius, geo.draft, o), {}};
  const auto& b = m.body.box;
  m.box = {0.0, 0.0, 0.5 * (b.x_max - b.x_min), 0.5 * (b.y_max - b.y_min), -b.bottom, b.on_seabed};
  return m;
}

// Non-dimensional as the table: A/(ρa^p), B/(ρωa^p), X/(ρgAa^q) with ρ = g = 1, a = 1.
Computed compute(const Model& m, double nua)
{
  const double nu = nua / m.geo.radius;
  const green::FiniteDepthGreen g(nu, m.geo.depth);
  const hydro::CoupledSystem<element::Hex20> system(m.body.mesh, bie::singular_model(g));
  hydro::WaveConditions water;
  water.depth = m.geo.depth;
  const auto r = hydro::solve_frequency(system, g, hydro::Frequency::from_nu(nu, water), {0.0}, hydro::ModeSet({{0, 0, 0}}));
  Computed c;
  const double w = r.omega();
  c.real["A11"] = r.added_mass(0, 0);
  c.real["B11"] = r.damping(0, 0) / w;
  c.real["A33"] = r.added_mass(2, 2);
  c.real["B33"] = r.damping(2, 2) / w;
  c.real["A15"] = r.added_mass(0, 4);
  c.real["B15"] = r.damping(0, 4) / w;
  c.real["A55"] = r.added_mass(4, 4);
  c.real["B55"] = r.damping(4, 4) / w;
  for (auto [name, i] : {std::pair<const char*, int>{"X1", 0}, {"X3", 2}, {"X5", 4}}) {
    c.force[name] = r.excitation(0, i);
    c.haskind[name] = r.excitation_haskind(0, i);
  }
  return c;
}

// ------------------------------------------------------------------ comparison
const std::vector<std::string> compared_real{"A11", "B11", "A33", "B33", "A15", "B15", "A55", "B55"};
const std::vector<std::string> compared_force{"X1", "X3", "X5"};

bool is_heave(const std::string& q) { return q.find('3') != std::string::npos; }
bool is_pitch(const std::string& q) { return q.find('5') != std::string::npos; }

// max over the sweep of |value|: the floor of the relative error is 1 % of it.
std::map<std::string, double> sweep_maxima(const std::vector<Reference>& table)
{
  std::map<std::string, double> mx;
  for (const auto& r : table) {
    for (const auto& q : compared_real) mx[q] = std::max(mx[q], std::abs(r.real.at(q)));
    for (const auto& q : compared_force) mx[q] = std::max(mx[q], std::abs(r.force.at(q)));
  }
  return mx;
}

// Heave (axisymmetric, even in x and y) and surge/pitch (odd in x, even in y) classes.
const bie::SymmetryClass heave_class{bie::Parity::even, bie::Parity::even};
const bie::SymmetryClass surge_class{bie::Parity::odd, bie::Parity::even};

bool near_irregular(const bie::Box& box, double nu, const std::string& q)
{
  return !bie::near_irregular_frequencies(box, nu, 0.05, {is_heave(q) ? heave_class : surge_class}).empty();
}

struct Errors {
  std::map<std::string, double> e;  // quantity → relative error (absent when skipped)
  double max_error() const
  {
    double m = 0;
    for (const auto& [q, v] : e) m = std::max(m, v);
    return m;
  }
};

Errors compare(const Model& m, const Reference& ref, const Computed& c, const std::map<std::string, double>& mx)
{
  Errors out;
  const double nu = ref.nua / m.geo.radius;
  for (const auto& q : compared_real) {
    if (near_irregular(m.box, nu, q)) continue;
    double floor = 0.01 * mx.at(q);
    // The surge–pitch coupling nearly cancels between wall and bottom in shallow water
    // (A15 = −0.008 at ka = 0.2, d/a = 1.5, beside A11 = 0.73, A55 = 0.21): it is measured on
    // the scale of its matrix, √|X11 X55| (|X15| ≤ √(X11 X55) for a positive matrix).
    if (q == "A15" || q == "B15") {
      const std::string k(1, q[0]);
      floor = std::max(floor, std::sqrt(std::abs(ref.real.at(k + "11") * ref.real.at(k + "55"))));
    }
    out.e[q] = test::relative_error(c.real.at(q), ref.real.at(q), floor);
  }
  for (const auto& q : compared_force)
    if (!near_irregular(m.box, nu, q))
      out.e[q] = test::relative_error(c.force.at(q), ref.force.at(q), 0.01 * mx.at(q));
  return out;
}

std::string describe(const Reference& ref, const Computed& c, const Errors& err)
{
  std::ostringstream s;
  s << "ka " << ref.ka << ":";
  for (const auto& q : compared_real)
    s << " " << q << " " << c.real.at(q) << " (" << ref.real.at(q) << ", "
      << (err.e.count(q) ? std::to_string(err.e.at(q)) : std::string("skipped")) << ")";
  for (const auto& q : compared_force)
    s << " " << q << " " << c.force.at(q) << " (" << ref.force.at(q) << ", "
      << (err.e.count(q) ? std::to_string(err.e.at(q)) : std::string("skipped")) << ")";
  return s.str();
}

const Geometry deep_geometry{1.0, 1.0, 3.0};     // d/a = 3, T/a = 1
const Geometry shallow_geometry{1.0, 0.5, 1.5};  // d/a = 1.5, T/a = 0.5

// The default mesh: level 1 with the cell at the bottom edge edge_grading times smaller.
constexpr int default_level = 1;
constexpr double edge_grading = 4.0;

const Reference& row(const std::vector<Reference>& table, double ka)
{
  for (const auto& r : table)
    if (std::abs(r.ka - ka) < 1e-9) return r;
  throw std::runtime_error("no reference row at ka = " + std::to_string(ka));
}

}  // namespace

TEST_CASE("Truncated cylinder, finite depth: A, B and X against eigenfunction matching", "[coupled][hydro]")
{
  const auto table = reference_table(deep_geometry);
  const auto mx = sweep_maxima(table);
  const Model m = make_model(deep_geometry, default_level, edge_grading);
  for (const double ka : {0.5, 1.0}) {
    const Reference& ref = row(table, ka);
    const Computed c = compute(m, ref.nua);
    const Errors err = compare(m, ref, c, mx);
    INFO(describe(ref, c, err));
    REQUIRE(err.e.size() == compared_real.size() + compared_force.size());  // none near an irregular frequency
    for (const auto& [q, e] : err.e) {
      INFO(q << " error " << e);
      CHECK(e < (is_pitch(q) ? 0.03 : 0.01));  // pitch: see the sweep below
    }
    // Haskind and direct X agree to the discretisation's asymmetry.
    for (const auto& q : compared_force) CHECK(test::relative_error(c.haskind.at(q), c.force.at(q), 0.01 * mx.at(q)) < 0.01);
  }
}

TEST_CASE("Truncated cylinder mesh: edge grading refines toward the bottom edge, same body", "[coupled][mesh]")
{
  mesh::ShapeOptions o;
  o.level = 1;
  o.water_depth = 3.0;
  const auto uniform = mesh::truncated_cylinder<element::Hex20>(1.0, 1.0, o);
  o.edge_grading = edge_grading;
  const auto graded = mesh::truncated_cylinder<element::Hex20>(1.0, 1.0, o);
  // the smallest element edge touching the bottom edge (r = 1, z = −1)
  auto smallest_at_edge = [](const mesh::Mesh<element::Hex20>& m) {
    double s = std::numeric_limits<double>::infinity();
    for (const auto& e : m.elements)
      for (int i = 0; i < 8; ++i)
        for (int j = i + 1; j < 8; ++j) {
          const auto& p = m.nodes[e[static_cast<std::size_t>(i)]];
          const auto& q = m.nodes[e[static_cast<std::size_t>(j)]];
          if (std::abs(std::hypot(p[0], p[1]) - 1) < 1e-9 && std::abs(p[2] + 1) < 1e-9)
            s = std::min(s, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
        }
    return s;
  };
  const double su = smallest_at_edge(uniform.mesh), sg = smallest_at_edge(graded.mesh);
  INFO("smallest element edge at the bottom edge: uniform " << su << ", graded " << sg);
  // level 1: h = 3 cells per 45° of the unit circle; the edge cells are h/edge_grading or
  // shorter (the inner ring is shortest, 0.29 radially, at 45°); uniform: 0.146 there
  const double h = 0.25 * pi / 3;
  CHECK(sg < 1.01 * h / edge_grading);
  CHECK(sg < su / 2);
  CHECK(graded.mesh.n_nodes() > uniform.mesh.n_nodes());
  CHECK(graded.exact_volume == uniform.exact_volume);
}

namespace {

// One geometry's sweep over every tabulated ka: errors per quantity, the bands skipped.
// assert_pitch: also hold pitch (A55, B55, X5) and the couplings to 3 %.
double sweep(const Geometry& geo, int level, double grading, bool assert_pitch)
{
  const auto table = reference_table(geo);
  const auto mx = sweep_maxima(table);
  const Model m = make_model(geo, level, grading);
  std::ostringstream skipped;
  for (const auto& f : bie::irregular_frequencies(m.box, 1.05 * table.back().nua))
    if (f.symmetry == heave_class || f.symmetry == surge_class)
      skipped << " (" << f.m << "," << f.n << ") " << bie::to_string(f.symmetry) << " nu a " << f.nu * geo.radius
              << " ± 5 %;";
  WARN("d/a " << geo.depth << ", T/a " << geo.draft << ", level " << level << ", edge grading " << grading << ", "
              << m.body.mesh.n_nodes() << " nodes; irregular bands skipped:" << skipped.str());
  double worst = 0;
  for (const auto& ref : table) {
    const auto t0 = std::chrono::steady_clock::now();
    const Computed c = compute(m, ref.nua);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Errors err = compare(m, ref, c, mx);
    std::ostringstream line;
    line << "ka " << ref.ka << " (" << seconds << " s):";
    for (const auto& [q, e] : err.e) line << " " << q << " " << e;
    WARN(line.str());
    INFO(describe(ref, c, err));
    for (const auto& [q, e] : err.e) {
      INFO(q << " error " << e);
      // The project's bar (≤ 1 %) is for heave and surge; pitch and surge–pitch coupling, more
      // sensitive to the edge (their wall datum z n_x and bottom datum x grow toward it), are
      // asserted at 3 % (measured ≤ 1.3 % at level 1, docs/validation.md).
      if (!is_pitch(q)) CHECK(e < 0.01);
      if (is_pitch(q) && assert_pitch) CHECK(e < 0.03);
      if (!is_pitch(q)) worst = std::max(worst, e);
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("Truncated cylinder: heave and surge A, B, X over ka = 0.1 … 2.5, two depths (slow)",
          "[coupled][hydro][slow]")
{
  // In the shallow case pitch hardly radiates near ka = 1.5 (B55 = 5.6e-5 against 2.2e-3 at
  // ka = 0.5) and the pitch errors there are relative to almost nothing: they are reported,
  // not asserted (the project's bar is heave and surge).
  const double deep = sweep(deep_geometry, default_level, edge_grading, true);
  const double shallow = sweep(shallow_geometry, default_level, edge_grading, false);
  WARN("largest heave/surge error: d/a = 3: " << deep << ", d/a = 1.5: " << shallow);
}

TEST_CASE("Truncated cylinder: convergence with the mesh level (slow)", "[coupled][hydro][slow]")
{
  const auto table = reference_table(deep_geometry);
  const auto mx = sweep_maxima(table);
  const Reference& ref = row(table, 0.5);
  std::vector<double> worst;
  for (int level = 1; level <= 2; ++level) {
    const Model m = make_model(deep_geometry, level, edge_grading);
    const Computed c = compute(m, ref.nua);
    const Errors err = compare(m, ref, c, mx);
    std::ostringstream line;
    line << "level " << level << " (" << m.body.mesh.n_nodes() << " nodes):";
    double w = 0;
    for (const auto& [q, e] : err.e) {
      line << " " << q << " " << e;
      if (!is_pitch(q)) w = std::max(w, e);
    }
    WARN(line.str());
    worst.push_back(w);
  }
  // Cells (and the edge cell) 5/3 smaller from level 1 to 2; the edge singularity (velocity
  // ∝ ρ^{−1/3}) limits the forces to order 4/3, a factor (5/3)^{4/3} = 1.98. Measured
  // (7701 → 29033 nodes): largest heave/surge error 3.11e-3 → 1.55e-3 (A33), factor 2.01,
  // order 1.36. The check asks for order ≥ 1.15 (factor 1.8) and the level-2 error ≤ 0.2 %.
  CHECK(worst[1] < worst[0] / 1.8);
  CHECK(worst[1] < 0.002);
}

TEST_CASE("Truncated cylinder: the 0.1 % mesh, level 1 with edge grading 16 (slow)", "[coupled][hydro][slow]")
{
  // The error follows the size of the cell at the bottom edge (docs/validation.md §7b): level 1
  // with that cell h/16 (12635 nodes) holds every heave and surge A, B, X within 0.1 %
  // (measured: largest 0.060 % at ka = 0.5 and 0.071 % at ka = 1, both A33), the mesh of
  // docs/performance.md's 0.1 % timings.
  const auto table = reference_table(deep_geometry);
  const auto mx = sweep_maxima(table);
  const Model m = make_model(deep_geometry, 1, 16.0);
  for (const double ka : {0.5, 1.0}) {
    const Reference& ref = row(table, ka);
    const Computed c = compute(m, ref.nua);
    const Errors err = compare(m, ref, c, mx);
    INFO(describe(ref, c, err));
    REQUIRE(err.e.size() == compared_real.size() + compared_force.size());
    for (const auto& [q, e] : err.e) {
      INFO(q << " error " << e);
      if (!is_pitch(q)) CHECK(e < 0.001);
    }
  }
}
