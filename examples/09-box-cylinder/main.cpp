// Run:   ./09-box-cylinder                      level 1: coefficients in 2.2 m of water at 8
// frequencies,
//                                               the enclosing-box comparison, responses in 1 m of
//                                               water
//        ./09-box-cylinder --levels 1,2,3       the convergence table: the same frequencies at each
//        level
//        ./09-box-cylinder --omegas 1,2,4       other frequencies of the coefficients (rad/s)
//        ./09-box-cylinder --response-omegas 2,3,4   other frequencies of the responses (rad/s)
//        ./09-box-cylinder --depth 3            other water depth of the coefficients (m; inf:
//        deep)
//        ./09-box-cylinder --response-depth 1.5 other water depth of the responses (m)
//        ./09-box-cylinder --headings 24        equally spaced headings of the coefficients (1:
//        head
//                                               seas only; the energy relation needs ≥ 8)
//        ./09-box-cylinder --symmetry none      solve the whole mesh (default auto: the plane y =
//        0)
//        ./09-box-cylinder --no-enclosing       skip the one-box comparison
//        ./09-box-cylinder --no-responses       skip the responses
//        ./09-box-cylinder --csv                CSV on stdout (the tables go to stderr):
//        level,layout,
//                                               depth,omega,quantity,mode_i,mode_j,heading_deg,re,im,
//                                               nondim_re,nondim_im
//        ./09-box-cylinder --csv-file out.csv   the tables, and the same CSV into out.csv
//        ./09-box-cylinder --check 1e-3         exit code 1 if an identity exceeds 1e-3 (or the
//                                               enclosing box differs by more than --agreement,
//                                               0.1)
//
// What:  the floating box and vertical cylinder side by side of van Oortmerssen (1979, 1981), the
//        paper's Figs 14–18: two bodies oscillating independently in close proximity. The cylinder
//        (body 0, radius 0.4 m, draft 0.3 m) at x = +0.75 m and the box (body 1, 1.0 × 0.8 m,
//        draft 0.3 m) at x = −0.75 m, each in its own box S_J (the paper's separate boundaries);
//        hydro::Study finds the plane of symmetry y = 0 and solves half of the problem irrep by
//        irrep. Waves along +x (heading 0: from the box towards the cylinder). It prints the
//        paper's six modes (surge, heave and pitch of each body, pitch about the body's centre of
//        floatation) of the 12 × 12 added mass and damping, the exciting forces (direct and
//        Haskind), and the free bodies' responses in 1 m of water with the box's pitch resonance,
//        beside the identities every result must pass and a second discretisation: one box
//        around both bodies.
//
// New idea: two free bodies with their interaction — cross-body added mass and damping and the
//        coupling of their motions — checked against one enclosing box built from the two
//        bodies' own cells.
//
// Sections: 1. dimensions and the non-dimensional scheme; 2. the study (separate boxes); 3. the
//        enclosing box; 4. identities; 5. the responses and the pitch resonance; 6. the tables.
//
// Reference: R. Eatock Taylor & J. Zietsman, "Hydrodynamic loading on multi-component bodies",
//        section "Floating box and cylinder", Figs 14–18, Table 1 (meshes 8, 9, 10); G. van
//        Oortmerssen, "Hydrodynamic interaction between two structures floating in waves", BOSS
//        '79, London, paper 26. docs/examples/09-box-cylinder.md gives the dimensions chosen (Fig
//        14 is not legible) and the measured identities, convergence and times.

#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/core/constants.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/hydro/automatic_mesh.hpp>
#include <cfebi/hydro/study.hpp>
#include <cfebi/mesh/block_mesher.hpp>
#include <cfebi/mesh/quality.hpp>
#include <cfebi/mesh/shapes.hpp>
#include <cfebi/symmetry.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace {

using namespace cfebi;
using E = element::Hex20;
using C = std::complex<double>;

// ---------------------------------------------------------------------------------------------
// 1. Dimensions (metres; a choice, docs/examples/09-box-cylinder.md: Fig 14 is not legible) and
// the non-dimensional scheme.
constexpr double box_length = 1.0, box_beam = 0.8, box_draft = 0.3, box_x = -0.75;
constexpr double cylinder_radius = 0.4, cylinder_draft = 0.3, cylinder_x = 0.75;
constexpr double density = 1000.0, gravity = 9.81;
constexpr double coefficient_depth = 2.2, response_depth = 1.0;  // depth/draft 7.33 and 3.33
// The paper's reference lengths L(1) (cylinder) and L(2) (box), from its text.
constexpr std::array<double, 2> reference_length{0.958, 1.014};
constexpr std::array<const char*, 2> body_names{"cylinder", "box"};
constexpr int n_modes = 12;                                   // 6 rigid modes of each body
constexpr std::array<int, 6> paper_modes{0, 2, 4, 6, 8, 10};  // the paper's 1 … 6
constexpr std::array<const char*, 6> rigid_names{"surge", "sway", "heave", "roll", "pitch", "yaw"};
constexpr int box_pitch = 10;  // body 1, rigid mode 4

std::string mode_name(int i)
{
  return std::string(body_names[static_cast<std::size_t>(i / 6)]) + " " +
         rigid_names[static_cast<std::size_t>(i % 6)];
}

/// The submerged volumes V(1), V(2) (exact) and the non-dimensional scheme, for mode i of body
/// b = i / 6 with p_i = 0 for a force mode, 1 for a moment mode:
///   A_ij / (ρ √(V_i V_j) L_i^{p_i} L_j^{p_j}),   B_ij / (ρ ω √(V_i V_j) L_i^{p_i} L_j^{p_j}),
///   X_i / (ρ g V_i L_i^{p_i − 1}),   ξ_i / A for translations, ξ_i / (k A) for rotations.
struct Scheme {
  std::array<double, 2> volume{cylinder_radius * cylinder_radius * pi * cylinder_draft,
                               box_length* box_beam* box_draft};
  double scale(int i) const
  {
    const auto b = static_cast<std::size_t>(i / 6);
    return std::sqrt(volume[b]) * (i % 6 >= 3 ? reference_length[b] : 1.0);
  }
  double added_mass(int i, int j) const { return density * scale(i) * scale(j); }
  double damping(int i, int j, double omega) const { return omega * added_mass(i, j); }
  double force(int i) const
  {
    const auto b = static_cast<std::size_t>(i / 6);
    return density * gravity * volume[b] * (i % 6 >= 3 ? 1.0 : 1.0 / reference_length[b]);
  }
  static double motion(int i, double wavenumber) { return i % 6 >= 3 ? wavenumber : 1.0; }
};
const Scheme scheme;

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
double cpu_seconds_since(std::clock_t c0)
{
  return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
}

/// The irregular frequencies of the boxes within 5 % of ω, as "box (m,n) ω …" (every class:
/// the pair has no symmetry about any box's plane x = const); empty when clear.
std::string near_irregular(const std::vector<bie::Box>& boxes, double omega)
{
  std::string out;
  for (std::size_t b = 0; b < boxes.size(); ++b)
    for (const auto& f : bie::near_irregular_frequencies(boxes[b], omega * omega / gravity, 0.05)) {
      char s[96];
      std::snprintf(s, sizeof s, "%sbox %zu (%d,%d) at omega %.3f", out.empty() ? "" : ", ", b, f.m,
                    f.n, std::sqrt(f.nu * gravity));
      out += s;
    }
  return out;
}

// ---------------------------------------------------------------------------------------------
// 2. The study: each body in its automatic box (the cylinder's 1.2 × 1.2 × 0.5 m, the box's
// 1.4 × 1.2 × 0.5 m; 0.2 m apart), the defaults of hydro::hydrostatics for the mass properties
// (m = ρV, G at the centre of buoyancy, the inertia of the submerged volume as a homogeneous
// solid), reference points (x_b, 0, 0): the centres of floatation.
hydro::Study<E> make_study(int level, double depth, const std::vector<double>& omegas,
                           const std::vector<double>& headings, hydro::SymmetryChoice symmetry)
{
  hydro::Study<E> s;
  s.water = {density, gravity, depth};
  mesh::ShapeOptions o;
  o.level = level;
  o.water_depth = depth;
  hydro::Body<E> cylinder, box;
  cylinder.name = body_names[0];
  o.placement = {cylinder_x, 0.0, 0.0, 0};
  cylinder.mesh = mesh::truncated_cylinder<E>(cylinder_radius, cylinder_draft, o);
  box.name = body_names[1];
  o.placement = {box_x, 0.0, 0.0, 1};
  box.mesh = mesh::barge<E>(box_length, box_beam, box_draft, o);
  s.bodies.push_back(std::move(cylinder));
  s.bodies.push_back(std::move(box));
  for (double w : omegas) s.frequencies.push_back(hydro::Frequency::from_omega(w, s.water));
  s.headings = headings;
  s.symmetry = symmetry;
  return s;
}

// ---------------------------------------------------------------------------------------------
// 3. The enclosing box: one box [−1.5, 1.5] × [−0.6, 0.6] × [−0.5, 0] around both bodies, put
// together from two cells that meet at x = 0 node for node:
//
//     y = 0.6  +-------------------+-------------------+
//              |   box (−0.75, 0)  | cylinder (0.75, 0)|    each body in its own cell, 1.5 × 1.2 m,
//              |      1.0 × 0.8    |     radius 0.4    |    depth 0.5 m; on the common face x = 0
//     y = −0.6 +-------------------+-------------------+    both have 2·level + 1 cells per half
//           x = −1.5               0                  1.5   side in y and the same layers in z.
//
// The cylinder's cell is mesh::truncated_cylinder with its box given; the box's is the barge
// generator's block layout (mesh::detail, as mesh::barge builds it) with the cylinder's counts on
// the common face: 2·level + 1 cells along each half side in y and the cylinder's layers in z
// (the barge generator's own cell size, min(L, B)/2 / (2·level + 1), gives other z counts from
// level 2 on). The two meshes are appended, coincident nodes merged, and the exposed faces
// tagged anew: box id 0, body 0 the cylinder (x > 0), body 1 the box.
constexpr double cell_half_x = 0.75, cell_half_y = 0.6, cell_depth = 0.5;

struct Layout {
  mesh::Mesh<E> mesh;
  std::vector<bie::Box> boxes;
  std::vector<mesh::Point3> reference_points{{cylinder_x, 0.0, 0.0}, {box_x, 0.0, 0.0}};
};

mesh::Mesh<E> box_cell(int level, double water_depth, int n_top, int n_below)
{
  using namespace mesh::detail;
  mesh::ShapeOptions o;
  o.level = level;
  o.water_depth = water_depth;
  o.placement = {box_x, 0.0, 0.0, 1};
  const double bx = 0.5 * box_length, by = 0.5 * box_beam;
  const PlanPlacement at{box_x, 0.0, 1.0, 0.0};
  RingPlan plan = box_plan(at, cell_half_x, cell_half_y);
  for (int k = 0; k <= 8; ++k) {
    const Point2 u = square_point(k);
    plan.body[static_cast<std::size_t>(k)] = plan.core[static_cast<std::size_t>(k)] =
        at.body({bx * u[0], by * u[1]});
  }
  plan.centre = at.body({0, 0});
  const int m = 2 * level + 1;
  const double h = by / m;
  plan.m_a = m;  // along y, as the cylinder's 45° sectors on the face x = 0
  plan.m_b = cells(bx, h);
  plan.n_radial = cells(std::min(cell_half_x - bx, cell_half_y - by), h);
  std::vector<mesh::Block> blocks;
  add_layers(blocks, plan,
             {{-box_draft, 0.0, n_top, true, false, false},
              {-cell_depth, -box_draft, n_below, true, false, true}},
             o.domain);
  return finish<E>(blocks, o, box_extents(o, cell_half_x, cell_half_y, cell_depth)).mesh;
}

struct EnclosingClassifier {
  mesh::BoxClassifier box;
  mesh::BoundaryTag operator()(const std::vector<mesh::Point3>& x) const
  {
    mesh::BoundaryTag tag = box(x);
    if (tag.kind == mesh::BoundaryKind::body) tag.body = x[0][0] > 0 ? 0 : 1;
    return tag;
  }
};

Layout enclosing_box(int level, double water_depth)
{
  Layout l;
  mesh::ShapeOptions o;
  o.level = level;
  o.water_depth = water_depth;
  o.box = {cell_half_x, cell_half_y, cell_depth};
  o.placement = {cylinder_x, 0.0, 0.0, 0};
  l.mesh = mesh::truncated_cylinder<E>(cylinder_radius, cylinder_draft, o).mesh;
  // the cylinder generator's layers (uniform cells, edge grading 1): cells of h = (π/4) a / m
  const double h = 0.25 * pi * cylinder_radius / (2 * level + 1);
  const int n_top = mesh::detail::cells(cylinder_draft, h),
            n_below = mesh::detail::cells(cell_depth - cylinder_draft, h);
  const int n_cylinder_nodes = l.mesh.n_nodes();
  const mesh::Mesh<E> other = box_cell(level, water_depth, n_top, n_below);
  mesh::append_merging(l.mesh, other, 1e-7);
  const int n_merged = n_cylinder_nodes + other.n_nodes() - l.mesh.n_nodes();
  mesh::BoxExtents box;
  box.x_min = -2 * cell_half_x;
  box.x_max = 2 * cell_half_x;
  box.y_min = -cell_half_y;
  box.y_max = cell_half_y;
  box.bottom = -cell_depth;
  box.on_seabed = false;
  mesh::BoxClassifier classify;
  classify.box = box;
  classify.tolerance = 1e-9 * (box.x_max - box.x_min);
  mesh::tag_boundary(l.mesh, EnclosingClassifier{classify});
  // the common face must have merged: no face left exposed at x = 0 (it would pass as a body face)
  for (const auto& f : l.mesh.boundary_faces) {
    bool on_seam = true;
    for (int n : l.mesh.face_nodes(f))
      on_seam = on_seam && std::abs(l.mesh.nodes[static_cast<std::size_t>(n)][0]) < 1e-9;
    if (on_seam)
      throw std::runtime_error("enclosing box: the two cells do not meet node for node at x = 0 (" +
                               std::to_string(n_merged) + " nodes merged)");
  }
  mesh::check_jacobians(l.mesh);
  mesh::check_conforming(l.mesh);
  mesh::check_box_faces(l.mesh);
  mesh::check_boxes_pierce(l.mesh);
  l.boxes.push_back(hydro::box_of(box));
  return l;
}

struct EnclosingRun {
  int n_nodes = 0, n_solved = 0, n_jump = 0;
  double setup_s = 0, per_frequency_s = 0;
  std::vector<hydro::FrequencyResult> results;  // heading 0
};

EnclosingRun solve_enclosing(int level, double depth, const std::vector<double>& omegas,
                             bool symmetric)
{
  using Clock = std::chrono::steady_clock;
  EnclosingRun out;
  const auto t0 = Clock::now();
  const Layout l = enclosing_box(level, depth);
  const hydro::WaveConditions water{density, gravity, depth};
  const hydro::ModeSet modes(l.reference_points);
  out.n_nodes = l.mesh.n_nodes();
  auto sweep = [&]<class Green>(const auto& system) {
    out.n_jump = system.surface().n_potential();
    out.setup_s = seconds_since(t0);
    const auto t1 = Clock::now();
    for (double w : omegas) {
      const hydro::Frequency f = hydro::Frequency::from_omega(w, water);
      out.results.push_back(
          hydro::solve_frequency(system, hydro::make_green<Green>(f), f, {0.0}, modes));
    }
    out.per_frequency_s = seconds_since(t1) / static_cast<double>(omegas.size());
  };
  auto with_green = [&]<class Green>(std::type_identity<Green>) {
    const bie::SingularModel sm = bie::singular_model(
        hydro::make_green<Green>(hydro::Frequency::from_omega(omegas.front(), water)));
    if (symmetric) {
      using Y = symmetry::ReflectionY;
      const mesh::Mesh<E> half = symmetry::fundamental_part<Y>(l.mesh);
      const auto [bodies, boxes] = symmetry::mesh_permutations<Y>(l.mesh);
      const hydro::SymmetricCoupledSystem<E, Y> system(half, sm, bodies,
                                                       hydro::SolveStrategy::frontal, boxes);
      for (int chi = 0; chi < Y::order; ++chi) (void)system.condensation_info(chi);
      out.n_solved = half.n_nodes();
      sweep.template operator()<Green>(system);
    } else {
      const hydro::CoupledSystem<E> system(l.mesh, sm);
      (void)system.condensation_info();
      out.n_solved = l.mesh.n_nodes();
      sweep.template operator()<Green>(system);
    }
  };
  if (std::isfinite(depth))
    with_green(std::type_identity<green::FiniteDepthGreen>{});
  else
    with_green(std::type_identity<green::InfiniteDepthGreen>{});
  return out;
}

/// Relative difference of two matrices (or vectors) entry by entry: |a − b| / max(|b|, 1 % of
/// the largest |b|), the largest over the entries, and where.
template <class M>
double relative_difference(const M& a, const M& b, Eigen::Index* where = nullptr)
{
  const double floor = 0.01 * b.cwiseAbs().maxCoeff();
  double e = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double d = std::abs(a.data()[i] - b.data()[i]) / std::max(std::abs(b.data()[i]), floor);
    if (d > e) {
      e = d;
      if (where) *where = i;
    }
  }
  return e;
}

/// The paper's six modes of a 12 × 12 matrix, or of the heading-0 row of X.
Eigen::MatrixXd paper_block(const Eigen::MatrixXd& m)
{
  Eigen::MatrixXd out(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      out(i, j) =
          m(paper_modes[static_cast<std::size_t>(i)], paper_modes[static_cast<std::size_t>(j)]);
  return out;
}
Eigen::VectorXcd paper_forces(const hydro::FrequencyResult& r, int heading = 0)
{
  Eigen::VectorXcd out(6);
  for (int i = 0; i < 6; ++i)
    out(i) = r.excitation(heading, paper_modes[static_cast<std::size_t>(i)]);
  return out;
}

// ---------------------------------------------------------------------------------------------
// 4. Identities of one frequency (all 12 modes, all headings).
struct Identities {
  double symmetry_a = 0, symmetry_b = 0;  // max |A − Aᵀ| / max |A| (cross-body entries included); B
  double cross_a = 0,
         cross_b = 0;  // the same over the cross-body block only: A_ij vs A_ji, i ∈ 0, j ∈ 1
  double haskind = 0;  // hydro::haskind_error
  double energy = -1;  // hydro::energy_relation_error (≥ 8 equally spaced headings)
};

Identities identities(const hydro::FrequencyResult& r)
{
  Identities id;
  id.symmetry_a = hydro::asymmetry(r.added_mass);
  id.symmetry_b = hydro::asymmetry(r.damping);
  auto cross = [](const Eigen::MatrixXd& m) {
    const Eigen::MatrixXd ab = m.block(0, 6, 6, 6), ba = m.block(6, 0, 6, 6);
    return (ab - ba.transpose()).cwiseAbs().maxCoeff() / m.cwiseAbs().maxCoeff();
  };
  id.cross_a = cross(r.added_mass);
  id.cross_b = cross(r.damping);
  id.haskind = hydro::haskind_error(r);
  if (r.n_headings() >= 8) id.energy = hydro::energy_relation_error(r);
  return id;
}

// ---------------------------------------------------------------------------------------------
// The coefficients at one level (separate boxes), with its sizes and times.
struct LevelRun {
  int level = 1;
  int n_nodes = 0, n_solved = 0, n_jump = 0;
  double setup_s = 0, per_frequency_s = 0, cpu_s = 0;
  std::string symmetry;
  std::vector<bie::Box> boxes;
  std::vector<hydro::FrequencyResult> results;
  std::vector<Identities> ids;
  std::array<double, 2> c33_error{};  // the mesh's C33 against ρ g A_w (exact) per body
  std::vector<hydro::Hydrostatics> hydrostatics;
  std::vector<Eigen::Matrix3d> inertia;
};

LevelRun solve_level(int level, double depth, const std::vector<double>& omegas,
                     const std::vector<double>& headings, hydro::SymmetryChoice symmetry)
{
  const std::clock_t c0 = std::clock();
  const hydro::Study<E> s = make_study(level, depth, omegas, headings, symmetry);
  const hydro::StudyModel<E> model = hydro::prepare_study(s);
  const hydro::StudyResult r = hydro::solve_study(s, model);
  LevelRun out;
  out.level = level;
  out.n_nodes = r.n_nodes;
  out.n_solved = r.n_solved_nodes;
  out.n_jump = r.n_jump_nodes;
  out.setup_s = r.timing.setup_s;
  out.per_frequency_s = r.timing.sweep_s / static_cast<double>(omegas.size());
  out.cpu_s = cpu_seconds_since(c0);
  out.symmetry = std::string(hydro::to_string(r.symmetry));
  for (const auto& b : s.bodies) out.boxes.push_back(hydro::box_of(b.mesh.box));
  out.results = r.results;
  for (const auto& fr : r.results) out.ids.push_back(identities(fr));
  out.hydrostatics = model.hydrostatics;
  out.inertia = model.inertia;
  for (int b = 0; b < 2; ++b) {
    const double exact =
        density * gravity * s.bodies[static_cast<std::size_t>(b)].mesh.exact_waterplane_area;
    out.c33_error[static_cast<std::size_t>(b)] =
        std::abs(model.hydrostatics[static_cast<std::size_t>(b)].restoring[2][2] - exact) / exact;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// 5. The responses (heading 0) and the box's pitch resonance.
struct ResponseRun {
  std::vector<double> omegas;                   // sorted
  std::vector<hydro::FrequencyResult> results;  // per omega
  std::vector<Eigen::VectorXcd> motions;        // per omega: the 12 RAOs, heading 0
  double i55 = 0, c55 = 0;  // the box's pitch inertia and restoring about its reference point
  double cylinder_resonance = -1;     // the same root for the cylinder's pitch (mode 4)
  double surge_pitch_resonance = -1;  // the box's surge-pitch pair with surge free (no restoring)
  double resonance = -1;              // ω with ω² (I55 + A55(ω)) = C55
  double peak_omega = -1, peak = 0;   // the largest |ξ5| / k of the box (interpolated equations)
  double solved_peak_omega = -1, solved_peak = 0;  // the largest among the frequencies solved
  std::vector<bie::Box> boxes;
  double setup_s = 0, per_frequency_s = 0;
  int n_nodes = 0, n_solved = 0;
};

/// The root of ω² (I55 + A55(ω)) − C55 with A55 linear in ω between the frequencies solved (−1 if
/// none inside them), by bisection on the interpolated equation.
double pitch_resonance(const std::vector<double>& w, const std::vector<double>& a55, double i55,
                       double c55)
{
  auto f = [&](double omega, double a) { return omega * omega * (i55 + a) - c55; };
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const double f0 = f(w[i], a55[i]), f1 = f(w[i + 1], a55[i + 1]);
    if (f0 == 0) return w[i];
    if ((f0 > 0) == (f1 > 0)) continue;
    double lo = w[i], hi = w[i + 1];
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (lo + hi), u = (m - w[i]) / (w[i + 1] - w[i]);
      ((f(m, (1 - u) * a55[i] + u * a55[i + 1]) > 0) == (f0 > 0) ? lo : hi) = m;
    }
    return 0.5 * (lo + hi);
  }
  return -1;
}

/// The 12 RAOs at ω from A, B, X interpolated linearly in ω between two results (the equations of
/// motion solved with those), for a dense scan of the peak between frequencies solved.
Eigen::VectorXcd interpolated_motions(const hydro::MotionModel& mm,
                                      const hydro::FrequencyResult& r0,
                                      const hydro::FrequencyResult& r1, double omega)
{
  const double u = (omega - r0.omega()) / (r1.omega() - r0.omega());
  const Eigen::MatrixXd a = (1 - u) * r0.added_mass + u * r1.added_mass;
  const Eigen::MatrixXd b = (1 - u) * r0.damping + u * r1.damping;
  const Eigen::VectorXcd x =
      ((1 - u) * r0.excitation.row(0) + u * r1.excitation.row(0)).transpose();
  const Eigen::MatrixXcd z =
      (-omega * omega * (mm.mass + a) + mm.restoring).cast<C>() - C(0, omega) * b.cast<C>();
  return Eigen::FullPivLU<Eigen::MatrixXcd>(z).solve(x);
}

ResponseRun solve_responses(int level, double depth, std::vector<double> omegas,
                            hydro::SymmetryChoice symmetry, int n_refine)
{
  ResponseRun out;
  std::sort(omegas.begin(), omegas.end());
  hydro::Study<E> s = make_study(level, depth, omegas, {0.0}, symmetry);
  hydro::StudyModel<E> model = hydro::prepare_study(s);
  out.i55 = model.motion_model.mass(box_pitch, box_pitch);
  out.c55 = model.motion_model.restoring(box_pitch, box_pitch);
  for (const auto& b : s.bodies) out.boxes.push_back(hydro::box_of(b.mesh.box));
  hydro::StudyResult r = hydro::solve_study(s, model);
  out.setup_s = r.timing.setup_s;
  out.per_frequency_s = r.timing.sweep_s / static_cast<double>(omegas.size());
  out.n_nodes = r.n_nodes;
  out.n_solved = r.n_solved_nodes;
  std::vector<double> w = omegas;
  std::vector<hydro::FrequencyResult> results = r.results;
  auto a55_of = [&] {
    std::vector<double> a;
    for (const auto& fr : results) a.push_back(fr.added_mass(box_pitch, box_pitch));
    return a;
  };
  out.resonance = pitch_resonance(w, a55_of(), out.i55, out.c55);
  auto scan_peak = [&](const std::vector<double>& ws,
                       const std::vector<hydro::FrequencyResult>& rs) {
    double peak = 0, at = -1;
    for (std::size_t i = 0; i + 1 < ws.size(); ++i)
      for (int k = 0; k <= 200; ++k) {
        const double omega = ws[i] + (ws[i + 1] - ws[i]) * k / 200.0;
        const Eigen::VectorXcd xi =
            interpolated_motions(model.motion_model, rs[i], rs[i + 1], omega);
        const double v =
            std::abs(xi(box_pitch)) / hydro::Frequency::from_omega(omega, s.water).wavenumber();
        if (v > peak) peak = v, at = omega;
      }
    return std::pair{peak, at};
  };
  // a second sweep at n_refine frequencies around the root and around the RAO peak of the first
  // (±1 %, ±3 %, …), then both again from all the frequencies solved
  if (out.resonance > 0 && n_refine > 0) {
    std::vector<double> extra;
    for (const double centre : {out.resonance, scan_peak(w, results).second})
      for (int k = 0; k < n_refine; ++k) {
        const double step = 0.01 * (2 * (k / 2) + 1);
        extra.push_back(centre * (k % 2 == 0 ? 1 - step : 1 + step));
      }
    s.frequencies.clear();
    for (double x : extra) s.frequencies.push_back(hydro::Frequency::from_omega(x, s.water));
    const hydro::StudyResult r2 = hydro::solve_study(s, model);
    w.insert(w.end(), extra.begin(), extra.end());
    results.insert(results.end(), r2.results.begin(), r2.results.end());
    std::vector<std::size_t> order(w.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return w[a] < w[b]; });
    std::vector<double> w2;
    std::vector<hydro::FrequencyResult> r3;
    for (std::size_t i : order) w2.push_back(w[i]), r3.push_back(results[i]);
    w = w2;
    results = r3;
    out.resonance = pitch_resonance(w, a55_of(), out.i55, out.c55);
  }
  {
    std::vector<double> a44;
    for (const auto& fr : results) a44.push_back(fr.added_mass(4, 4));
    out.cylinder_resonance =
        pitch_resonance(w, a44, model.motion_model.mass(4, 4), model.motion_model.restoring(4, 4));
  }
  // with surge free (C11 = 0) the box's surge-pitch pair resonates where
  // ω² [(M11 + A11)(M55 + A55) − (M15 + A15)²] = C55 (M11 + A11): pitch about a point near G
  {
    const hydro::MotionModel& mm = model.motion_model;
    constexpr int su = 6, pi5 = box_pitch;
    std::vector<double>
        effective;  // (M55 + A55) − (M15 + A15)² / (M11 + A11), as an "A55" over I55 = 0
    for (const auto& fr : results) {
      const double m11 = mm.mass(su, su) + fr.added_mass(su, su),
                   m15 = mm.mass(su, pi5) + fr.added_mass(su, pi5);
      effective.push_back(mm.mass(pi5, pi5) + fr.added_mass(pi5, pi5) - m15 * m15 / m11);
    }
    out.surge_pitch_resonance = pitch_resonance(w, effective, 0.0, mm.restoring(pi5, pi5));
  }
  out.omegas = w;
  out.results = results;
  for (const auto& fr : results)
    out.motions.push_back(hydro::solve_motions(model.motion_model, fr).row(0).transpose());
  // the peak of |ξ5| / k of the box: among the frequencies solved, and on a dense scan of the
  // equations of motion with A, B, X linear in ω between them
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double v = std::abs(out.motions[i](box_pitch)) / results[i].wavenumber();
    if (v > out.solved_peak) out.solved_peak = v, out.solved_peak_omega = w[i];
  }
  std::tie(out.peak, out.peak_omega) = scan_peak(w, results);
  return out;
}

std::vector<double> parse_list(const std::string& option, const char* s)
{
  std::vector<double> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x) || x <= 0)
      throw std::invalid_argument(option + ": \"" + item + "\" is not a positive number");
    v.push_back(x);
  }
  if (v.empty()) throw std::invalid_argument(option + ": an empty list");
  return v;
}

double parse_number(const std::string& option, const char* s, bool allow_infinite = false)
{
  const std::string t = s;
  if (allow_infinite && (t == "inf" || t == "infinite"))
    return std::numeric_limits<double>::infinity();
  char* end = nullptr;
  const double x = std::strtod(s, &end);
  if (t.empty() || *end != '\0' || !std::isfinite(x) || x <= 0)
    throw std::invalid_argument(option + ": \"" + t + "\" is not a positive number");
  return x;
}

}  // namespace

int main(int argc, char** argv)
{
  std::vector<int> levels{1};
  std::vector<double> omegas{0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0};
  std::vector<double> response_omegas{1.0, 2.0, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5};
  double depth = coefficient_depth, depth_r = response_depth, check = -1, agreement = 0.1;
  int n_headings = 24, n_refine = 4;
  bool csv = false, enclosing = true, responses = true;
  const char* csv_file = nullptr;
  hydro::SymmetryChoice symmetry = hydro::SymmetryChoice::automatic;
  const char* usage =
      "usage: %s [--level N | --levels a,b,...] [--omegas w1,w2,...] [--response-omegas w1,...] "
      "[--depth d|inf]\n"
      "       [--response-depth d] [--headings n] [--refine n] [--symmetry auto|none] "
      "[--no-enclosing] [--no-responses]\n"
      "       [--csv | --csv-file path] [--check tol] [--agreement tol]\n";
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      const bool has = i + 1 < argc;
      auto integer = [&](int min) {
        const double x = parse_number(a, argv[++i]);
        if (x != std::floor(x) || x < min || x > 1000)
          throw std::invalid_argument(a + ": \"" + argv[i] + "\" is not an integer in [" +
                                      std::to_string(min) + ", 1000]");
        return static_cast<int>(x);
      };
      if (a == "--csv")
        csv = true;
      else if (a == "--csv-file" && has)
        csv_file = argv[++i];
      else if (a == "--no-enclosing")
        enclosing = false;
      else if (a == "--no-responses")
        responses = false;
      else if (a == "--level" && has)
        levels = {integer(1)};
      else if (a == "--levels" && has) {
        levels.clear();
        for (double l : parse_list(a, argv[++i])) {
          if (l != std::floor(l) || l > 10)
            throw std::invalid_argument("--levels: " + std::to_string(l) +
                                        " is not a level 1 ... 10");
          levels.push_back(static_cast<int>(l));
        }
      } else if ((a == "--omegas" || a == "--frequencies") && has)
        omegas = parse_list(a, argv[++i]);
      else if (a == "--response-omegas" && has)
        response_omegas = parse_list(a, argv[++i]);
      else if (a == "--depth" && has)
        depth = parse_number(a, argv[++i], true);
      else if (a == "--response-depth" && has)
        depth_r = parse_number(a, argv[++i], true);
      else if (a == "--headings" && has)
        n_headings = integer(1);
      else if (a == "--refine" && has) {
        const std::string v = argv[++i];
        if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos || v.size() > 2 ||
            std::stoi(v) > 20)
          throw std::invalid_argument("--refine: \"" + v + "\" is not an integer in [0, 20]");
        n_refine = std::stoi(v);
      } else if (a == "--check" && has)
        check = parse_number(a, argv[++i]);
      else if (a == "--agreement" && has)
        agreement = parse_number(a, argv[++i]);
      else if (a == "--symmetry" && has) {
        const std::string v = argv[++i];
        if (v == "none")
          symmetry = hydro::SymmetryChoice::none;
        else if (v == "auto")
          symmetry = hydro::SymmetryChoice::automatic;
        else
          throw std::invalid_argument("--symmetry takes auto or none, not \"" + v + "\"");
      } else
        throw std::invalid_argument(has || a.rfind("--", 0) != 0 ? "unknown option \"" + a + "\""
                                                                 : a + " needs a value");
    }
    for (double d : {depth, depth_r})
      if (d <= std::max(box_draft, cylinder_draft) + 0.2)
        throw std::invalid_argument("water depth " + std::to_string(d) +
                                    " m must exceed the boxes' depth 0.5 m");
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "09-box-cylinder: %s\n", e.what());
    std::fprintf(stderr, usage, argv[0]);
    return 2;
  }
  std::vector<double> headings;
  for (int h = 0; h < n_headings; ++h) headings.push_back(2 * pi * h / n_headings);
  std::FILE* out = csv ? stderr : stdout;  // the CSV keeps stdout to itself
  std::FILE* table = csv ? stdout : csv_file ? std::fopen(csv_file, "w") : nullptr;
  if (csv_file && !table) {
    std::fprintf(stderr, "09-box-cylinder: cannot write %s\n", csv_file);
    return 2;
  }
  if (table)
    std::fprintf(
        table,
        "level,layout,depth,omega,quantity,mode_i,mode_j,heading_deg,re,im,nondim_re,nondim_im\n");
  auto csv_row = [&](int level, const char* layout, double d, double w, const char* q, int i, int j,
                     double h, C v, C nd) {
    if (table)
      std::fprintf(table, "%d,%s,%g,%.17g,%s,%d,%d,%g,%.17g,%.17g,%.17g,%.17g\n", level, layout, d,
                   w, q, i, j, h, v.real(), v.imag(), nd.real(), nd.imag());
  };

  std::fprintf(
      out,
      "floating box and vertical cylinder (van Oortmerssen; Eatock Taylor & Zietsman Figs 14-18)\n"
      "body 0 cylinder: radius %.2f m, draft %.2f m, axis at x = %+.2f m; body 1 box: %.2f x %.2f "
      "m, draft %.2f m, "
      "centre x = %+.2f m\nwater: rho = %g kg/m^3, g = %g m/s^2, depth %g m (coefficients), %g m "
      "(responses); "
      "waves along +x (heading 0, box towards cylinder)\n",
      cylinder_radius, cylinder_draft, cylinder_x, box_length, box_beam, box_draft, box_x, density,
      gravity, depth, depth_r);
  std::fprintf(out,
               "non-dimensional: V(1) = %.5f m^3, V(2) = %.5f m^3, L(1) = %.3f m, L(2) = %.3f m; "
               "A_ij/(rho sqrt(V_i V_j) "
               "L_i^p_i L_j^p_j),\n  B_ij/(rho omega sqrt(V_i V_j) L_i^p_i L_j^p_j), X_i/(rho g "
               "V_i L_i^(p_i - 1)) (p = 1 "
               "for pitch, 0 for surge, heave)\n",
               scheme.volume[0], scheme.volume[1], reference_length[0], reference_length[1]);

  bool pass = true;
  double worst_identity = 0;
  std::string worst_where;
  auto take = [&](double e, const std::string& where) {
    if (e > worst_identity) worst_identity = e, worst_where = where;
  };
  std::vector<LevelRun> runs;
  double worst_agreement = 0;
  std::map<int, std::map<std::size_t, std::array<double, 3>>>
      agreement_table;  // level → frequency → A, B, X
  try {
    for (int level : levels) {
      runs.push_back(solve_level(level, depth, omegas, headings, symmetry));
      const LevelRun& lr = runs.back();
      if (runs.size() == 1) {
        // -- the bodies' mass properties and hydrostatics, the boxes' irregular frequencies
        for (int b = 0; b < 2; ++b) {
          const hydro::Hydrostatics& h = lr.hydrostatics[static_cast<std::size_t>(b)];
          const Eigen::Matrix3d& ig = lr.inertia[static_cast<std::size_t>(b)];
          const double rgv = density * gravity * h.volume;
          std::fprintf(out,
                       "%s: V = %.5f m^3, mass %.2f kg (rho V), G = (%+.3f, 0, %.3f) m (the centre "
                       "of buoyancy), "
                       "k_xx = %.4f, k_yy = %.4f m;\n  GM_T = %.4f m, GM_L = %.4f m, C33 = %.2f "
                       "N/m, C55 = %.2f N m "
                       "(about (%+.2f, 0, 0); mesh C33 vs rho g A_w: %.1e)\n",
                       body_names[static_cast<std::size_t>(b)], h.volume, h.mass,
                       h.centre_of_gravity[0], h.centre_of_gravity[2], std::sqrt(ig(0, 0) / h.mass),
                       std::sqrt(ig(1, 1) / h.mass), h.restoring[3][3] / rgv,
                       h.restoring[4][4] / rgv, h.restoring[2][2], h.restoring[4][4],
                       h.reference_point[0], lr.c33_error[static_cast<std::size_t>(b)]);
        }
        for (std::size_t b = 0; b < lr.boxes.size(); ++b) {
          const bie::Box& bx = lr.boxes[b];
          const auto irr = bie::irregular_frequencies(bx, 64.0 / gravity);
          std::fprintf(out,
                       "box S_J of %s: [%.2f, %.2f] x [%.2f, %.2f] x [-%.2f, 0]; irregular "
                       "frequencies below omega 8:",
                       body_names[b], bx.center_x - bx.half_x, bx.center_x + bx.half_x,
                       bx.center_y - bx.half_y, bx.center_y + bx.half_y, bx.depth);
          for (const auto& f : irr)
            std::fprintf(out, " (%d,%d) %.3f", f.m, f.n, std::sqrt(f.nu * gravity));
          std::fprintf(out, "\n");
        }
      }
      std::fprintf(out,
                   "\nlevel %d (symmetry %s): %d nodes in the whole problem, %d solved per irrep, "
                   "%d on S_J; setup %.1f s, "
                   "%.1f s per frequency (%d headings), %.1f s CPU in all\n",
                   level, lr.symmetry.c_str(), lr.n_nodes, lr.n_solved, lr.n_jump, lr.setup_s,
                   lr.per_frequency_s, n_headings, lr.cpu_s);
      for (int b = 0; b < 2; ++b)
        take(lr.c33_error[static_cast<std::size_t>(b)],
             "level " + std::to_string(level) + " C33 of the " +
                 body_names[static_cast<std::size_t>(b)]);
      for (std::size_t f = 0; f < lr.results.size(); ++f) {
        const hydro::FrequencyResult& r = lr.results[f];
        const double w = r.omega();
        const std::string near = near_irregular(lr.boxes, w);
        if (!near.empty())
          std::fprintf(stderr, "warning: omega = %g is within 5 %% of an irregular frequency: %s\n",
                       w, near.c_str());
        const Identities& id = lr.ids[f];
        char at[64];
        std::snprintf(at, sizeof at, "level %d, omega %g: ", level, w);
        take(id.symmetry_a, at + std::string("A symmetry"));
        take(id.symmetry_b, at + std::string("B symmetry"));
        take(id.haskind, at + std::string("Haskind"));
        take(id.energy, at + std::string("energy relation"));
        for (int i = 0; i < n_modes; ++i) {
          for (int j = 0; j < n_modes; ++j) {
            csv_row(level, "separate", depth, w, "A", i, j, -1, r.added_mass(i, j),
                    r.added_mass(i, j) / scheme.added_mass(i, j));
            csv_row(level, "separate", depth, w, "B", i, j, -1, r.damping(i, j),
                    r.damping(i, j) / scheme.damping(i, j, w));
          }
          for (int h = 0; h < r.n_headings(); ++h) {
            const double deg = r.headings[static_cast<std::size_t>(h)] * 180 / pi;
            csv_row(level, "separate", depth, w, "X", i, -1, deg, r.excitation(h, i),
                    r.excitation(h, i) / scheme.force(i));
            csv_row(level, "separate", depth, w, "XH", i, -1, deg, r.excitation_haskind(h, i),
                    r.excitation_haskind(h, i) / scheme.force(i));
          }
        }
        if (csv) continue;
        // -- 6. the tables of this frequency
        std::printf(
            "\nomega = %g rad/s (nu = %.4f 1/m, k = %.4f 1/m, omega sqrt(L(2)/g) = %.3f)%s%s\n", w,
            r.nu(), r.wavenumber(), w * std::sqrt(reference_length[1] / gravity),
            near.empty() ? "" : "  ** near ", near.c_str());
        std::printf("  added mass A_ij (non-dimensional), the paper's modes 1-6\n              ");
        for (int j : paper_modes) std::printf(" %14s", mode_name(j).c_str());
        std::printf("\n");
        for (int i : paper_modes) {
          std::printf("  %-14s", mode_name(i).c_str());
          for (int j : paper_modes)
            std::printf(" %14.5f", r.added_mass(i, j) / scheme.added_mass(i, j));
          std::printf("\n");
        }
        std::printf("  damping B_ij (non-dimensional)\n");
        for (int i : paper_modes) {
          std::printf("  %-14s", mode_name(i).c_str());
          for (int j : paper_modes)
            std::printf(" %14.5f", r.damping(i, j) / scheme.damping(i, j, w));
          std::printf("\n");
        }
        std::printf(
            "  exciting forces, heading 0        |X| N/m or N m/m   |X| non-dim   phase deg   "
            "Haskind |X|\n");
        for (int i : paper_modes)
          std::printf("  %-32s %14.5g %13.5f %11.2f %13.5g\n", mode_name(i).c_str(),
                      std::abs(r.excitation(0, i)), std::abs(r.excitation(0, i)) / scheme.force(i),
                      std::arg(r.excitation(0, i)) * 180 / pi,
                      std::abs(r.excitation_haskind(0, i)));
        std::printf(
            "  identities (12 modes, %d headings): |A-At|/|A| %.1e (cross-body %.1e), |B-Bt|/|B| "
            "%.1e (cross-body "
            "%.1e), Haskind %.1e, energy ",
            r.n_headings(), id.symmetry_a, id.cross_a, id.symmetry_b, id.cross_b, id.haskind);
        if (id.energy >= 0)
          std::printf("%.1e\n", id.energy);
        else
          std::printf("- (fewer than 8 headings)\n");
      }
      // -- 3. the enclosing box against the separate boxes at this level
      if (enclosing) {
        const LevelRun& lr = runs.back();
        const EnclosingRun er =
            solve_enclosing(lr.level, depth, omegas, symmetry != hydro::SymmetryChoice::none);
        std::fprintf(out,
                     "\nenclosing box [-1.50, 1.50] x [-0.60, 0.60] x [-0.50, 0] around both "
                     "(level %d): %d nodes, %d solved "
                     "per irrep, %d on S_J; setup %.1f s, %.1f s per frequency (1 heading)\n",
                     lr.level, er.n_nodes, er.n_solved, er.n_jump, er.setup_s, er.per_frequency_s);
        {
          const auto irr =
              bie::irregular_frequencies({0.0, 0.0, 1.5, 0.6, 0.5, false}, 64.0 / gravity);
          std::fprintf(out, "  its irregular frequencies below omega 8:");
          for (const auto& f : irr)
            std::fprintf(out, " (%d,%d) %.3f", f.m, f.n, std::sqrt(f.nu * gravity));
          std::fprintf(out, "\n");
        }
        std::fprintf(out,
                     "  relative difference enclosing vs separate (|e - s| / max(|s|, 1 %% of the "
                     "largest), 12 x 12 A and B, "
                     "12 X at heading 0)\n  omega       A         B         X    largest at\n");
        for (std::size_t f = 0; f < er.results.size(); ++f) {
          const hydro::FrequencyResult &e = er.results[f], &s = lr.results[f];
          Eigen::Index ia = 0, ib = 0, ix = 0;
          const Eigen::MatrixXd ea = e.added_mass, sa = s.added_mass, eb = e.damping,
                                sb = s.damping;
          const double da = relative_difference(ea, sa, &ia), db = relative_difference(eb, sb, &ib);
          const Eigen::VectorXcd exv = e.excitation.row(0).transpose(),
                                 sxv = s.excitation.row(0).transpose();
          const double dx = relative_difference(exv, sxv, &ix);
          const std::string near =
              near_irregular({bie::Box{0.0, 0.0, 1.5, 0.6, 0.5, false}}, e.omega());
          std::string where;
          if (da >= db && da >= dx)
            where = "A " + mode_name(static_cast<int>(ia % 12)) + " - " +
                    mode_name(static_cast<int>(ia / 12));
          else if (db >= dx)
            where = "B " + mode_name(static_cast<int>(ib % 12)) + " - " +
                    mode_name(static_cast<int>(ib / 12));
          else
            where = "X " + mode_name(static_cast<int>(ix));
          std::fprintf(out, "  %5.2f  %8.1e  %8.1e  %8.1e    %s%s%s\n", e.omega(), da, db, dx,
                       where.c_str(), near.empty() ? "" : "  ** near ", near.c_str());
          if (near.empty()) worst_agreement = std::max({worst_agreement, da, db, dx});
          agreement_table[lr.level][f] = {da, db, dx};
          for (int i = 0; i < n_modes; ++i) {
            for (int j = 0; j < n_modes; ++j) {
              csv_row(lr.level, "enclosing", depth, e.omega(), "A", i, j, -1, e.added_mass(i, j),
                      e.added_mass(i, j) / scheme.added_mass(i, j));
              csv_row(lr.level, "enclosing", depth, e.omega(), "B", i, j, -1, e.damping(i, j),
                      e.damping(i, j) / scheme.damping(i, j, e.omega()));
            }
            csv_row(lr.level, "enclosing", depth, e.omega(), "X", i, -1, 0, e.excitation(0, i),
                    e.excitation(0, i) / scheme.force(i));
          }
          take(hydro::asymmetry(e.added_mass), "enclosing A symmetry");
          take(hydro::asymmetry(e.damping), "enclosing B symmetry");
          take(hydro::haskind_error(e), "enclosing Haskind");
        }
      }
    }

    if (enclosing) {
      std::fprintf(out,
                   "\nenclosing vs separate, largest over the levels and frequencies clear of "
                   "irregular frequencies: %.2e "
                   "(limit --agreement %.2e)\n",
                   worst_agreement, agreement);
      if (check > 0 && worst_agreement > agreement) pass = false;
    }

    // -- the convergence table over the levels
    if (runs.size() > 1) {
      std::fprintf(out,
                   "\nconvergence (separate boxes): the paper's 6 x 6 A, B and 6 X (heading 0), "
                   "relative change from the "
                   "level before\n  (|a_l - a_(l-1)| / max(|a_l|, 1 %% of the largest), the "
                   "largest over the entries)\n"
                   "  and the enclosing box against the separate boxes at the same level (A, B, X "
                   "of all 12 modes)\n"
                   "level  nodes  per irrep   S_J  setup s  s/freq  omega   change A change B "
                   "change X    enc A    enc B    enc X\n");
      for (std::size_t l = 0; l < runs.size(); ++l)
        for (std::size_t f = 0; f < omegas.size(); ++f) {
          const LevelRun& lr = runs[l];
          std::fprintf(out, "%5d %6d %10d %5d %8.1f %7.1f %6.2f", lr.level, lr.n_nodes, lr.n_solved,
                       lr.n_jump, lr.setup_s, lr.per_frequency_s, omegas[f]);
          if (l == 0) {
            std::fprintf(out, "        -        -        -");
          } else {
            const hydro::FrequencyResult &a = lr.results[f], &p = runs[l - 1].results[f];
            const Eigen::MatrixXd aa = paper_block(a.added_mass), pa = paper_block(p.added_mass);
            const Eigen::MatrixXd ab = paper_block(a.damping), pb = paper_block(p.damping);
            const Eigen::VectorXcd ax = paper_forces(a), px = paper_forces(p);
            std::fprintf(out, " %8.1e %8.1e %8.1e", relative_difference(pa, aa),
                         relative_difference(pb, ab), relative_difference(px, ax));
          }
          const auto it = agreement_table.find(lr.level);
          if (it != agreement_table.end() && it->second.count(f)) {
            const auto& d = it->second.at(f);
            std::fprintf(out, " %8.1e %8.1e %8.1e\n", d[0], d[1], d[2]);
          } else
            std::fprintf(out, "\n");
        }
      // each level nearer the finest than the one before (over the paper's modes, every frequency)
      if (runs.size() > 2) {
        bool converging = true;
        const LevelRun& z = runs.back();
        for (std::size_t l = 1; l + 1 < runs.size(); ++l)
          for (std::size_t f = 0; f < omegas.size(); ++f) {
            const auto &a = runs[l - 1].results[f], &b = runs[l].results[f], &c = z.results[f];
            const Eigen::MatrixXd za = paper_block(c.added_mass), zb = paper_block(c.damping);
            const Eigen::VectorXcd zx = paper_forces(c);
            const Eigen::MatrixXd aa = paper_block(a.added_mass), ba = paper_block(b.added_mass);
            const Eigen::MatrixXd ab = paper_block(a.damping), bb = paper_block(b.damping);
            const Eigen::VectorXcd ax = paper_forces(a), bx = paper_forces(b);
            converging = converging && relative_difference(ba, za) <= relative_difference(aa, za) &&
                         relative_difference(bb, zb) <= relative_difference(ab, zb) &&
                         relative_difference(bx, zx) <= relative_difference(ax, zx);
          }
        std::fprintf(out, "each level nearer the finest than the one before: %s\n",
                     converging ? "yes" : "NO");
        if (check > 0 && !converging) pass = false;
      }
    }

    // -- 5. the responses in shallower water, at the first level
    if (responses) {
      const int level = runs.front().level;
      const ResponseRun rr = solve_responses(level, depth_r, response_omegas, symmetry, n_refine);
      std::fprintf(
          out,
          "\nresponses of the free bodies in %g m of water (level %d, heading 0, %d nodes, %d per "
          "irrep; setup %.1f "
          "s, %.1f s per frequency), per unit wave amplitude:\n  translations |xi|/A (m/m), pitch "
          "|xi|/(k A)\n"
          "  omega      k    cyl surge  cyl heave  cyl pitch  box surge  box heave  box pitch\n",
          depth_r, level, rr.n_nodes, rr.n_solved, rr.setup_s, rr.per_frequency_s);
      for (std::size_t f = 0; f < rr.omegas.size(); ++f) {
        const hydro::FrequencyResult& r = rr.results[f];
        const std::string near = near_irregular(rr.boxes, r.omega());
        if (!near.empty())
          std::fprintf(
              stderr,
              "warning: omega = %g (responses) is within 5 %% of an irregular frequency: %s\n",
              r.omega(), near.c_str());
        std::fprintf(out, "  %5.3f %6.3f", r.omega(), r.wavenumber());
        for (int i : paper_modes)
          std::fprintf(out, " %10.4f",
                       std::abs(rr.motions[f](i)) / Scheme::motion(i, r.wavenumber()));
        std::fprintf(out, "%s%s\n", near.empty() ? "" : "  ** near ", near.c_str());
        for (int i = 0; i < n_modes; ++i)
          csv_row(level, "responses", depth_r, r.omega(), "RAO", i, -1, 0, rr.motions[f](i),
                  rr.motions[f](i) / Scheme::motion(i, r.wavenumber()));
        take(hydro::asymmetry(r.added_mass), "responses A symmetry");
        take(hydro::asymmetry(r.damping), "responses B symmetry");
        take(hydro::haskind_error(r), "responses Haskind");
      }
      std::fprintf(out, "box pitch: I55 = %.4f kg m^2, C55 = %.3f N m about (%.2f, 0, 0)\n", rr.i55,
                   rr.c55, box_x);
      if (rr.resonance > 0) {
        const double w = rr.resonance;
        std::fprintf(out,
                     "box pitch resonance (omega^2 (I55 + A55(omega)) = C55, A55 linear in omega "
                     "between the frequencies "
                     "solved): omega = %.4f rad/s (period %.3f s, omega sqrt(L(2)/g) = %.4f)\n",
                     w, 2 * pi / w, w * std::sqrt(reference_length[1] / gravity));
      } else
        std::fprintf(out, "box pitch resonance: not inside the frequencies solved\n");
      if (rr.surge_pitch_resonance > 0)
        std::fprintf(out,
                     "box surge-pitch resonance with surge free (omega^2 [(M11 + A11)(M55 + A55) - "
                     "(M15 + A15)^2] = C55 "
                     "(M11 + A11)): omega = %.4f rad/s\n",
                     rr.surge_pitch_resonance);
      if (rr.cylinder_resonance > 0)
        std::fprintf(
            out, "cylinder pitch resonance (the same equation for its pitch): omega = %.4f rad/s\n",
            rr.cylinder_resonance);
      std::fprintf(out,
                   "box pitch RAO peak: |xi5|/(kA) = %.3f at omega %.4f rad/s (equations of motion "
                   "with A, B, X linear in "
                   "omega between the frequencies solved); largest solved %.3f at omega %.4f\n",
                   rr.peak, rr.peak_omega, rr.solved_peak, rr.solved_peak_omega);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "09-box-cylinder: %s\n", e.what());
    return 1;
  }

  if (table && table != stdout) std::fclose(table);
  if (check > 0) {
    if (worst_identity > check) pass = false;
    std::fprintf(out, "\nlargest identity error %.3e (%s; limit %.3e): %s\n", worst_identity,
                 worst_where.c_str(), check, pass ? "PASS" : "FAIL");
  }
  return pass ? 0 : 1;
}
