// Arrays of floating truncated vertical cylinders in finite depth, each in its own box, one coupled
// solve (hydro::solve_frequency on mesh::combine of placed truncated_cylinder meshes), against the
// exact interaction theory of Kagemoto & Yue (1986) on Yeung's (1981) eigenfunction matching:
// tests/reference/truncated_cylinder_array_ky.py → tests/data/truncated_cylinder_array_ky.csv
// (a = 1, T = 1, d = 3, ρ = g = 1; converged to ~1e-5, docs/validation.md "Arrays of truncated
// cylinders"). Compared: the full added-mass and damping matrices of all bodies' surge, sway,
// heave, roll and pitch (rotations about each cylinder's (x_b, y_b, 0)), and the exciting forces
// and moments on every cylinder for headings 0°, 30° and 90°.
//
// Error of an entry: |value − ref| / max(|ref|, 1 % of the largest |ref| of that matrix (A or B
// at that frequency) or of that problem (X at that heading, all cylinders and modes)). Frequencies
// within ±5 % of an irregular frequency of any class of the boxes are skipped
// (bie::near_irregular_frequencies). The arrays are solved on their fundamental parts (two planes
// for the pair, one for the triangle; make_solver).
#include <cfebi/bie/green_models.hpp>
#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/hydro/symmetric_system.hpp>
#include <cfebi/mesh/shapes.hpp>
#include <cfebi/symmetry.hpp>

#include "support/read_table.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

using namespace cfebi;
using Cx = std::complex<double>;

namespace {

constexpr double radius = 1.0, draft = 1.0, depth = 3.0;
constexpr int n_modes = 5;  // surge, sway, heave, roll, pitch (yaw vanishes for a circle)

// ------------------------------------------------------------------ the reference table
struct ReferenceFrequency {
  double ka = 0, nua = 0;
  int n_bodies = 0;
  Eigen::MatrixXd added_mass, damping;         // (5 n_bodies)², A/(ρa^p), B/(ρωa^p)
  std::map<double, Eigen::VectorXcd> force;    // heading (degrees) → X on (body, mode), 5 n_bodies
};

// Rows of tests/data/truncated_cylinder_array_ky.csv for one configuration ('#' lines are the
// header comment): kind 0 A, 1 B (i ≤ j, mirrored here), 2 X.
std::vector<ReferenceFrequency> reference_table(int config)
{
  std::vector<ReferenceFrequency> out;
  for (const auto& v : test::read_commented_rows("truncated_cylinder_array_ky.csv")) {
    if (static_cast<int>(v.at("config")) != config) continue;
    const double ka = v.at("ka");
    if (out.empty() || out.back().ka != ka) {
      ReferenceFrequency r;
      r.ka = ka;
      r.nua = v.at("nu_a");
      r.n_bodies = static_cast<int>(v.at("n_bodies"));
      const int n = n_modes * r.n_bodies;
      r.added_mass = Eigen::MatrixXd::Zero(n, n);
      r.damping = Eigen::MatrixXd::Zero(n, n);
      out.push_back(r);
    }
    auto& r = out.back();
    const int kind = static_cast<int>(v.at("kind"));
    const int i = n_modes * static_cast<int>(v.at("body")) + static_cast<int>(v.at("mode")) - 1;
    if (kind == 2) {
      auto& x = r.force[v.at("heading_deg")];
      if (x.size() == 0) x = Eigen::VectorXcd::Zero(n_modes * r.n_bodies);
      x(i) = {v.at("re"), v.at("im")};
    } else {
      const int j = n_modes * static_cast<int>(v.at("body2")) + static_cast<int>(v.at("mode2")) - 1;
      auto& m = kind == 0 ? r.added_mass : r.damping;
      m(i, j) = m(j, i) = v.at("re");
    }
  }
  if (out.empty()) throw std::runtime_error("no rows for configuration " + std::to_string(config) + " in truncated_cylinder_array_ky.csv");
  return out;
}

// The script's centres: (1) pair along x, spacing 4; (2) equilateral triangle, side 4, centroid 0.
std::vector<std::array<double, 2>> centres(int config)
{
  const double s = 4.0;
  if (config == 1) return {{-0.5 * s, 0.0}, {0.5 * s, 0.0}};
  const double h = s * std::sqrt(3.0) / 2;
  return {{-0.5 * s, -h / 3}, {0.5 * s, -h / 3}, {0.0, 2 * h / 3}};
}

// ------------------------------------------------------------------ the FE/BIE side
struct Model {
  mesh::Mesh<element::Hex20> mesh;
  std::vector<mesh::Point3> reference_points;
  std::vector<bie::Box> boxes;
  int n_bodies = 0;
};

// Each cylinder in its automatic box (half-lengths 1.5, depth draft + 0.5: boxes 1a apart).
Model make_model(int config, int level, double edge_grading)
{
  mesh::ShapeOptions o;
  o.level = level;
  o.water_depth = depth;
  o.edge_grading = edge_grading;
  std::vector<mesh::BodyMesh<element::Hex20>> parts;
  Model m;
  int b = 0;
  for (const auto& [x, y] : centres(config)) {
    o.placement = {x, y, 0.0, b++};
    parts.push_back(mesh::truncated_cylinder<element::Hex20>(radius, draft, o));
    const auto& box = parts.back().box;
    m.boxes.push_back({0.5 * (box.x_min + box.x_max), 0.5 * (box.y_min + box.y_max), 0.5 * (box.x_max - box.x_min),
                       0.5 * (box.y_max - box.y_min), -box.bottom, box.on_seabed});
    m.reference_points.push_back({x, y, 0.0});
  }
  m.mesh = mesh::combine(parts);
  m.n_bodies = b;
  return m;
}

// The solver of a configuration: the pair has both planes (each cylinder on y = 0, the two mirror
// twins in x = 0), the triangle x = 0 (its apex on the plane, the base cylinders twins); each is
// solved on its fundamental part (hydro::SymmetricCoupledSystem), which equals the unreduced
// solve of the same mesh to round-off (tests/coupled/test_symmetric_system.cpp).
using Solver = std::function<hydro::FrequencyResult(double nu, const std::vector<double>& headings)>;

template <class G>
Solver symmetric_solver(const Model& m)
{
  const hydro::WaveConditions water{1.0, 1.0, depth};
  const auto model = bie::singular_model(green::FiniteDepthGreen(0.5, depth));
  const auto fundamental = std::make_shared<mesh::Mesh<element::Hex20>>(symmetry::fundamental_part<G>(m.mesh));
  const auto system = std::make_shared<hydro::SymmetricCoupledSystem<element::Hex20, G>>(
      *fundamental, model, symmetry::mesh_permutations<G>(m.mesh).bodies);
  const hydro::ModeSet modes(m.reference_points);
  return [fundamental, system, modes, water](double nu, const std::vector<double>& headings) {
    const hydro::Frequency f = hydro::Frequency::from_nu(nu, water);
    return hydro::solve_frequency(*system, hydro::make_green<green::FiniteDepthGreen>(f), f, headings, modes);
  };
}

Solver make_solver(int config, const Model& m)
{
  return config == 1 ? symmetric_solver<symmetry::TwoPlanes>(m) : symmetric_solver<symmetry::ReflectionX>(m);
}

struct Computed {
  Eigen::MatrixXd added_mass, damping;       // (5 n_bodies)², non-dimensional as the table
  std::map<double, Eigen::VectorXcd> force;  // heading (degrees) → X, and by Haskind
  std::map<double, Eigen::VectorXcd> haskind;
  double seconds = 0;
};

const std::vector<double> headings_deg{0.0, 30.0, 90.0};

// One frequency.
Computed compute(const Model& m, const Solver& solver, double nua)
{
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<double> headings;
  for (double h : headings_deg) headings.push_back(h * pi / 180);
  const auto r = solver(nua / radius, headings);
  REQUIRE(r.n_bodies() == m.n_bodies);
  const int n = n_modes * m.n_bodies;
  Computed c;
  c.added_mass.resize(n, n);
  c.damping.resize(n, n);
  auto at = [](int i) { return 6 * (i / n_modes) + i % n_modes; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      c.added_mass(i, j) = r.added_mass(at(i), at(j));
      c.damping(i, j) = r.damping(at(i), at(j)) / r.omega();
    }
  for (std::size_t h = 0; h < headings.size(); ++h) {
    Eigen::VectorXcd x(n), xh(n);
    for (int i = 0; i < n; ++i) {
      x(i) = r.excitation(static_cast<Eigen::Index>(h), at(i));
      xh(i) = r.excitation_haskind(static_cast<Eigen::Index>(h), at(i));
    }
    c.force[headings_deg[h]] = x;
    c.haskind[headings_deg[h]] = xh;
  }
  c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return c;
}

// ------------------------------------------------------------------ comparison
template <class M>
double largest_error(const M& value, const M& ref)
{
  const double floor = 0.01 * ref.cwiseAbs().maxCoeff();
  double e = 0;
  for (Eigen::Index i = 0; i < ref.size(); ++i)
    e = std::max(e, std::abs(value.data()[i] - ref.data()[i]) / std::max(std::abs(ref.data()[i]), floor));
  return e;
}

struct Errors {
  double added_mass = 0, damping = 0, force = 0, haskind = 0;
  double worst() const { return std::max({added_mass, damping, force}); }
};

Errors compare(const ReferenceFrequency& ref, const Computed& c)
{
  Errors e;
  e.added_mass = largest_error(c.added_mass, ref.added_mass);
  e.damping = largest_error(c.damping, ref.damping);
  for (const auto& [h, x] : ref.force) {
    e.force = std::max(e.force, largest_error(c.force.at(h), x));
    e.haskind = std::max(e.haskind, largest_error(c.haskind.at(h), c.force.at(h)));
  }
  return e;
}

bool near_irregular(const Model& m, double nu)
{
  for (const auto& box : m.boxes)
    if (!bie::near_irregular_frequencies(box, nu, 0.05).empty()) return true;
  return false;
}

// Worst entry of one matrix, for the messages: (i, j) as "b0:surge".
std::string where_worst(const Eigen::MatrixXd& value, const Eigen::MatrixXd& ref)
{
  static const char* names[] = {"surge", "sway", "heave", "roll", "pitch"};
  const double floor = 0.01 * ref.cwiseAbs().maxCoeff();
  double e = -1;
  Eigen::Index bi = 0, bj = 0;
  for (Eigen::Index i = 0; i < ref.rows(); ++i)
    for (Eigen::Index j = 0; j < ref.cols(); ++j) {
      const double x = std::abs(value(i, j) - ref(i, j)) / std::max(std::abs(ref(i, j)), floor);
      if (x > e) e = x, bi = i, bj = j;
    }
  std::ostringstream s;
  s << "b" << bi / n_modes << ":" << names[bi % n_modes] << "–b" << bj / n_modes << ":" << names[bj % n_modes] << " "
    << value(bi, bj) << " (ref " << ref(bi, bj) << ")";
  return s.str();
}

struct Sweep {
  Errors worst;
  int n_solved = 0;
  std::vector<double> skipped;
};

Sweep sweep(int config, const std::vector<double>& kas, int level, double edge_grading, double limit)
{
  const auto table = reference_table(config);
  const Model m = make_model(config, level, edge_grading);
  const Solver solver = make_solver(config, m);
  Sweep s;
  for (const double ka : kas) {
    const auto it = std::find_if(table.begin(), table.end(), [&](const auto& r) { return std::abs(r.ka - ka) < 1e-9; });
    REQUIRE(it != table.end());
    const ReferenceFrequency& ref = *it;
    REQUIRE(ref.n_bodies == m.n_bodies);
    if (near_irregular(m, ref.nua / radius)) {
      s.skipped.push_back(ka);
      continue;
    }
    const Computed c = compute(m, solver, ref.nua);
    const Errors e = compare(ref, c);
    ++s.n_solved;
    s.worst.added_mass = std::max(s.worst.added_mass, e.added_mass);
    s.worst.damping = std::max(s.worst.damping, e.damping);
    s.worst.force = std::max(s.worst.force, e.force);
    s.worst.haskind = std::max(s.worst.haskind, e.haskind);
    WARN("config " << config << ", level " << level << ", grading " << edge_grading << ", " << m.mesh.n_nodes()
                   << " nodes, ka " << ka << " (" << c.seconds << " s): A " << e.added_mass << " ["
                   << where_worst(c.added_mass, ref.added_mass) << "], B " << e.damping << " ["
                   << where_worst(c.damping, ref.damping) << "], X " << e.force << ", Haskind " << e.haskind);
    CHECK(e.added_mass < limit);
    CHECK(e.damping < limit);
    CHECK(e.force < limit);
    // Haskind vs direct X of the same solve: the discrete system's asymmetry
    CHECK(e.haskind < limit);
  }
  return s;
}

}  // namespace

// The mesh: level 1 with the cell at each bottom edge h/8. The lone cylinder's pitch, the mode
// most sensitive to the edge singularity, is 1.1 % off at edge grading 4 and 0.45 % at 8
// (docs/validation.md §7b); the pair at grading 4 gave A roll–roll 1.11 % (ka = 0.5).
constexpr int default_level = 1;
constexpr double edge_grading = 8.0;

TEST_CASE("Two floating truncated cylinders, d/a = 3, spacing 4a, ka = 0.5: A, B, X against Kagemoto & Yue",
          "[coupled][hydro][reference]")
{
  // In the default run since the pair is solved on its quarter (two planes): 8.4 s CPU for the
  // setup and the frequency, against 116 s CPU per frequency for the whole mesh.
  // ka = 0.5 (ν a = 0.453) is 70 % below the boxes' first irregular frequency (ν a = 1.516, the
  // (1, 1) mode of a box 3a × 3a × 1.5a).
  const auto s = sweep(1, {0.5}, default_level, edge_grading, 0.01);
  CHECK(s.n_solved == 1);
}

namespace {

void report_sweep(int config, const Sweep& s)
{
  std::ostringstream skipped;
  for (double ka : s.skipped) skipped << " " << ka;
  WARN("config " << config << ": " << s.n_solved << " frequencies, skipped (irregular):" << skipped.str()
                 << "; largest errors A " << s.worst.added_mass << ", B " << s.worst.damping << ", X "
                 << s.worst.force << ", Haskind " << s.worst.haskind);
}

}  // namespace

TEST_CASE("Two floating truncated cylinders: ka = 0.2, 0.5, ..., 2 (slow)", "[coupled][hydro][reference][slow]")
{
  const auto s = sweep(1, {0.2, 0.5, 0.8, 1.1, 1.4, 1.7, 2.0}, default_level, edge_grading, 0.01);
  report_sweep(1, s);
  CHECK(s.n_solved == 7);  // all ≥ 7 % from ν a = 1.516 (ka = 1.4: ν a = 1.400; 1.7: 1.700)
}

TEST_CASE("Three floating truncated cylinders, equilateral triangle of side 4a: ka = 0.5, 1, 2 (slow)",
          "[coupled][hydro][reference][slow]")
{
  const auto s = sweep(2, {0.5, 1.0, 2.0}, default_level, edge_grading, 0.01);
  report_sweep(2, s);
  CHECK(s.n_solved == 3);
}
