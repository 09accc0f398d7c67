#pragma once
// The case of cfebi-run made into a hydro::Study (docs/case-file.md): the frequencies, a box
// around every body (given, or chosen clear of the irregular frequencies), the bodies' meshes
// (generated at the mesh level's size, or read from gmsh files), and the study with its checks
// (hydro::prepare_study). Every problem is a CaseError naming the key, with the message
// cfebi-run prints; the Python module (python/, docs/python.md) takes the same case through the
// same functions, so that its ValueError carries the same message.
//
//   const cfebi_run::Case c = cfebi_run::parse_case(text);
//   const cfebi_run::CaseStudy s = cfebi_run::case_study(c, case_dir, false, warn);
//   const hydro::StudyResult r = cfebi_run::solve_case(s.study, s.model, on_solved);

#include "case_file.hpp"

#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/hydro/automatic_mesh.hpp>
#include <cfebi/hydro/study.hpp>
#include <cfebi/io/gmsh.hpp>
#include <cfebi/mesh/quality.hpp>
#include <cfebi/mesh/semisubmersible.hpp>
#include <cfebi/mesh/shapes.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace cfebi_run {

namespace bie = cfebi::bie;
namespace element = cfebi::element;
namespace hydro = cfebi::hydro;
namespace io = cfebi::io;
namespace mesh = cfebi::mesh;
namespace symmetry = cfebi::symmetry;
using E = element::Hex20;  ///< the element of every case
using detail::num;

// ---------------------------------------------------------------------------------------------
// 1. Frequencies: each made once (hydro::Frequency: ω, ν = ω²/g, k with ν = k tanh kd).
inline std::vector<hydro::Frequency> frequencies(const Case& c)
{
  const hydro::WaveConditions water{c.rho, c.g, c.depth};
  std::vector<hydro::Frequency> out;
  for (double v : c.frequency_values) switch (c.frequency_kind) {
      case FrequencyKind::omega: out.push_back(hydro::Frequency::from_omega(v, water)); break;
      case FrequencyKind::period: out.push_back(hydro::Frequency::from_period(v, water)); break;
      case FrequencyKind::wavenumber: out.push_back(hydro::Frequency::from_wavenumber(v, water)); break;
    }
  return out;
}

// ---------------------------------------------------------------------------------------------
// 2. Boxes. A given box is taken as it is (the case file's checks made sure it contains the
//    body); otherwise bie::propose_box picks, among clearances of 0.5 to 1.5 body sizes, the
//    smallest box whose irregular frequencies ν_mn stay ≥ 5 % from every requested ν — lifted
//    above the seabed, or (finite depth, when no lifted box is clear) reaching it.
struct BodyBox {
  bie::Box box;
  bool automatic = false;
  bool clear = true;
};

constexpr double irregular_tolerance = 0.05;

inline BodyBox choose_box(const BodySpec& b, const Case& c, const std::vector<double>& nus)
{
  const auto e = body_extent(b, c.depth);
  if (b.box) {
    const BoxSpec& s = *b.box;
    return {{b.x, b.y, s.half_x, s.half_y, s.seabed ? c.depth : s.depth, s.seabed}, false, true};
  }
  // a bottom_cylinder's box reaches the seabed whatever its "draft"; its size is its radius
  const bool on_seabed = b.shape == "bottom_cylinder";
  const double draft = on_seabed ? std::min(e.half_x, 0.5 * c.depth) : e.draft;
  hydro::AutomaticBoxOptions o;
  o.tolerance = irregular_tolerance;
  try {
    const hydro::AutomaticBox box = hydro::automatic_box({b.x, b.y, e.half_x, e.half_y, draft}, c.depth, nus, on_seabed, o);
    return {box.box, true, box.clear};
  } catch (const cfebi::invalid_argument&) {
    throw CaseError(b.where + ": no box fits between the body (draft " + num(e.draft) + ") and the seabed at " +
                    num(c.depth) + "; give \"box\" with \"depth\": \"seabed\"");
  }
}

/// Boxes of different bodies must be apart (a gap between their plan rectangles).
inline void check_boxes_apart(const std::vector<BodySpec>& bodies, const std::vector<BodyBox>& boxes)
{
  for (std::size_t i = 0; i < boxes.size(); ++i)
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const bie::Box &a = boxes[i].box, &b = boxes[j].box;
      const bool apart = std::abs(a.center_x - b.center_x) > a.half_x + b.half_x ||
                         std::abs(a.center_y - b.center_y) > a.half_y + b.half_y;
      if (!apart) {
        std::ostringstream m;
        m << bodies[i].where << ".box and " << bodies[j].where << ".box: the boxes overlap or touch ([" << a.center_x - a.half_x
          << ", " << a.center_x + a.half_x << "] x [" << a.center_y - a.half_y << ", " << a.center_y + a.half_y << "] and ["
          << b.center_x - b.half_x << ", " << b.center_x + b.half_x << "] x [" << b.center_y - b.half_y << ", "
          << b.center_y + b.half_y << "]" << (boxes[i].automatic || boxes[j].automatic ? "; automatic boxes: give smaller boxes or move the bodies apart" : "")
          << ")";
        throw CaseError(m.str());
      }
    }
}


// ---------------------------------------------------------------------------------------------
// 3. Meshes. mesh_level sets the largest element edge relative to λ_min = 2π/k_max and the
//    least number of elements per quarter circumference (docs/case-file.md, "Mesh levels";
//    hydro::mesh_level_rule, hydro::mesh_for_wavelength).
inline mesh::BodyMesh<E> generate(const BodySpec& b, const BodyBox& box, const Case& c, int level, int id)
{
  mesh::ShapeOptions o;
  o.level = level;
  o.water_depth = c.depth;
  o.box = {box.box.half_x, box.box.half_y, box.box.depth};
  o.placement = {b.x, b.y, b.yaw_deg * std::numbers::pi / 180.0, id};
  // a body of revolution about z does not change with yaw; its mesh does (the yawed O-grid
  // skews against the axis-aligned box), so it is meshed unyawed
  if (b.shape == "hemisphere" || b.shape == "vertical_cylinder" || b.shape == "bottom_cylinder") o.placement.yaw = 0;
  if (b.shape == "hemisphere") return mesh::hemisphere<E>(b.radius, o);
  if (b.shape == "vertical_cylinder") {
    // the velocity is singular at the sharp bottom edge: cells graded toward it, the one at the
    // edge 4 times smaller (as tests/coupled/test_truncated_cylinder.cpp, docs/validation.md §7)
    o.edge_grading = 4.0;
    return mesh::truncated_cylinder<E>(b.radius, b.draft, o);
  }
  if (b.shape == "bottom_cylinder") return mesh::bottom_mounted_cylinder<E>(b.radius, o);
  if (b.shape == "barge") return mesh::barge<E>(b.length, b.beam, b.draft, o);
  if (b.shape == "semisubmersible_hull") {
    mesh::SemisubmersibleHull h;
    h.pontoon_length = b.length;
    h.pontoon_beam = b.beam;
    h.pontoon_height = b.pontoon_height;
    h.draft = b.draft;
    h.column_radius = b.column_radius;
    h.column_positions = b.column_positions;
    h.column_shape = b.square_columns ? mesh::ColumnShape::square : mesh::ColumnShape::circular;
    h.axial_cell_ratio = b.axial_cell_ratio;
    return mesh::semisubmersible_hull<E>(h, o);
  }
  // the generator's axis is along y at yaw 0, the case file's along x
  o.placement.yaw = (b.yaw_deg + 90.0) * std::numbers::pi / 180.0;
  return mesh::horizontal_cylinder<E>(b.radius, b.length, o);
}

struct BodyPlan {
  mesh::BodyMesh<E> mesh;
  BodyBox box;
  int generator_level = 0;  ///< 0 for a mesh file
  double max_edge = 0;
  mesh::Point3 reference_point{};
};

/// A gmsh body: exactly one body and its box, renumbered to `id`.
inline BodyPlan read_mesh_body(const BodySpec& b, const Case& c, const std::filesystem::path& case_dir, int id)
{
  const std::filesystem::path path =
      std::filesystem::path(b.mesh_path).is_absolute() ? std::filesystem::path(b.mesh_path) : case_dir / b.mesh_path;
  if (!std::filesystem::exists(path)) throw CaseError(b.where + ".mesh: no file " + path.string());
  mesh::Mesh<E> m;
  try {
    m = io::read_gmsh<E>(path.string());
  } catch (const std::exception& e) {
    throw CaseError(b.where + ".mesh: " + path.string() + ": " + e.what());
  }
  std::set<int> body_ids, box_ids;
  bool plane_x = false, plane_y = false;
  for (const auto& f : m.boundary_faces) {
    if (f.tag.kind == mesh::BoundaryKind::body) body_ids.insert(f.tag.body);
    plane_x = plane_x || f.tag.kind == mesh::BoundaryKind::symmetry_x;
    plane_y = plane_y || f.tag.kind == mesh::BoundaryKind::symmetry_y;
    if (f.tag.kind == mesh::BoundaryKind::box_face || f.tag.kind == mesh::BoundaryKind::free_surface ||
        f.tag.kind == mesh::BoundaryKind::seabed)
      box_ids.insert(f.tag.body);
  }
  if (body_ids.size() != 1 || box_ids.size() != 1 || *body_ids.begin() != *box_ids.begin())
    throw CaseError(b.where + ".mesh: " + path.string() +
                    " must hold exactly one body (body:<b>) and its box (box:<b>:..., free_surface:<b>) with the same id");
  for (auto& f : m.boundary_faces) f.tag.body = id;
  // A half or quarter mesh (physical groups symmetry_x / symmetry_y) stands for its mirror completion.
  try {
    if (plane_x && plane_y) m = symmetry::mirror_complete<symmetry::TwoPlanes>(m).mesh;
    else if (plane_x) m = symmetry::mirror_complete<symmetry::ReflectionX>(m).mesh;
    else if (plane_y) m = symmetry::mirror_complete<symmetry::ReflectionY>(m).mesh;
  } catch (const std::exception& e) {
    throw CaseError(b.where + ".mesh: " + path.string() + ": " + e.what());
  }
  BodyPlan p;
  try {
    mesh::check_mesh(m);
  } catch (const std::exception& e) {
    throw CaseError(b.where + ".mesh: " + path.string() + ": " + e.what());
  }
  const mesh::BoxExtents x = mesh::box_extents(m, id);
  if (std::isfinite(c.depth) && -x.bottom > c.depth * (1 + 1e-9))
    throw CaseError(b.where + ".mesh: the box reaches z = " + num(x.bottom) + ", below the seabed at depth " +
                    num(c.depth));
  if (x.on_seabed && (!std::isfinite(c.depth) || std::abs(-x.bottom - c.depth) > 1e-9 * c.depth))
    throw CaseError(b.where + ".mesh: the mesh has a seabed at z = " + num(x.bottom) + " but \"depth\" is " +
                    (std::isfinite(c.depth) ? num(c.depth) : std::string("infinite")));
  p.box.box = {0.5 * (x.x_min + x.x_max), 0.5 * (x.y_min + x.y_max), 0.5 * (x.x_max - x.x_min), 0.5 * (x.y_max - x.y_min),
               -x.bottom, x.on_seabed};
  // the default reference point: the centre of the body's plan bounding box, z = 0
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const auto& f : m.boundary_faces)
    if (f.tag.kind == mesh::BoundaryKind::body)
      for (int n : m.face_nodes(f))
        for (int k = 0; k < 2; ++k) {
          lo[k] = std::min(lo[k], m.nodes[static_cast<std::size_t>(n)][static_cast<std::size_t>(k)]);
          hi[k] = std::max(hi[k], m.nodes[static_cast<std::size_t>(n)][static_cast<std::size_t>(k)]);
        }
  p.reference_point = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.0};
  p.max_edge = mesh::max_edge(m);
  p.mesh.mesh = std::move(m);
  p.mesh.box = x;
  p.mesh.body = id;
  p.mesh.reference_point = p.reference_point;
  return p;
}

/// A generated body at the coarsest generator level that meets the mesh level's rule.
inline BodyPlan mesh_body(const BodySpec& b, const BodyBox& box, const Case& c, double lambda_min, int id)
{
  BodyPlan p;
  hydro::WavelengthMesh<E> m;
  try {
    m = hydro::mesh_for_wavelength<E>(
        [&](int level) {
          mesh::BodyMesh<E> body;
          try {
            body = generate(b, box, c, level, id);
          } catch (const std::exception& e) {
            throw CaseError(b.where + ": cannot mesh the body in its box: " + std::string(e.what()));
          }
          try {
            mesh::check_jacobians(body.mesh);
          } catch (const std::exception& e) {
            throw CaseError(b.where + (b.yaw_deg != 0 ? ".yaw_deg: at this yaw" : ":") +
                            " the mesh of the body in its box has inverted elements (" + e.what() +
                            "); give a larger box or a yaw nearer a multiple of 90");
          }
          return body;
        },
        b.shape != "barge" && !(b.shape == "semisubmersible_hull" && b.square_columns), hydro::mesh_level_rule(c.mesh_level),
        lambda_min);
  } catch (const cfebi::invalid_argument& e) {
    const std::string what = e.what();
    const auto at = what.find("elements of at most");
    throw CaseError(b.where + ": mesh_level " + std::to_string(c.mesh_level) + " needs " +
                    (at == std::string::npos ? what : what.substr(at)));
  }
  p.mesh = std::move(m.mesh);
  p.box = box;
  p.generator_level = m.generator_level;
  p.max_edge = m.max_edge;
  p.reference_point = p.mesh.reference_point;
  return p;
}

// ---------------------------------------------------------------------------------------------
// 4. The study (hydro/study.hpp): the case's bodies — meshes, reference points, mass properties,
//    fixed or free, generalised modes, external stiffness and damping — with the couplings and
//    combined modes, solved over the frequencies and headings in one sweep: A, B, X (direct and
//    Haskind) of every mode, the motions of the free bodies, and on request the body pressures
//    ("output": {"pressures": true} or --pressures), the mean drift forces ("output": {"drift":
//    true} or --drift) and the wave field at "output.field_points".
inline Eigen::MatrixXd square(const std::vector<double>& v, int n)
{
  Eigen::MatrixXd m(n, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) m(r, c) = v[static_cast<std::size_t>(n * r + c)];
  return m;
}

/// The length along the body's own x axis of a generalised mode's beam (docs/case-file.md).
inline double beam_length(const BodySpec& b, const BodyPlan& p)
{
  if (b.shape == "barge" || b.shape == "horizontal_cylinder" || b.shape == "semisubmersible_hull") return b.length;
  if (b.shape != "mesh") return 2 * b.radius;
  double lo = 1e300, hi = -1e300;
  for (const auto& f : p.mesh.mesh.boundary_faces)
    if (f.tag.kind == mesh::BoundaryKind::body)
      for (int n : p.mesh.mesh.face_nodes(f)) {
        lo = std::min(lo, p.mesh.mesh.nodes[static_cast<std::size_t>(n)][0]);
        hi = std::max(hi, p.mesh.mesh.nodes[static_cast<std::size_t>(n)][0]);
      }
  return hi - lo;
}

inline hydro::Study<E> make_study(const Case& c, const std::vector<BodyPlan>& plans, const std::vector<hydro::Frequency>& freq,
                           bool pressures)
{
  hydro::Study<E> s;
  s.water = {c.rho, c.g, c.depth};
  s.frequencies = freq;
  s.headings.clear();
  for (double h : c.headings_deg) s.headings.push_back(h * std::numbers::pi / 180.0);
  for (std::size_t i = 0; i < c.bodies.size(); ++i) {
    const BodySpec& b = c.bodies[i];
    const BodyPlan& p = plans[i];
    hydro::Body<E> body;
    body.name = b.where;
    body.mesh = p.mesh;
    body.reference_point = p.reference_point;
    body.mass = b.mass;
    if (b.cog) body.centre_of_gravity = mesh::Point3{(*b.cog)[0], (*b.cog)[1], (*b.cog)[2]};
    if (b.inertia) {
      Eigen::Matrix3d m;
      for (int r = 0; r < 3; ++r)
        for (int q = 0; q < 3; ++q) m(r, q) = (*b.inertia)[static_cast<std::size_t>(3 * r + q)];
      body.inertia = m;
    }
    const bool on_seabed = b.shape == "bottom_cylinder" || !hydro::bodies_on_seabed(p.mesh.mesh).empty();
    if (on_seabed && b.fixed && !*b.fixed)
      throw CaseError(b.where + ".fixed: the body stands on the seabed and cannot float");
    body.fixed = b.fixed.value_or(on_seabed);
    const double yaw = b.shape == "mesh" ? 0.0 : b.yaw_deg * std::numbers::pi / 180.0;
    for (const auto& g : b.generalised_modes)
      body.generalised_modes.emplace_back(g.name, hydro::vertical_bending(g.order, beam_length(b, p), {b.shape == "mesh" ? p.reference_point[0] : b.x, b.shape == "mesh" ? p.reference_point[1] : b.y, 0.0}, yaw));
    if (!b.external_stiffness.empty()) body.external_stiffness = square(b.external_stiffness, b.n_modes());
    if (!b.external_damping.empty()) body.external_damping = square(b.external_damping, b.n_modes());
    s.bodies.push_back(std::move(body));
  }
  for (const auto& m : c.combined_modes) s.combined_modes.push_back({m.name, m.of});
  for (const auto& k : c.couplings) {
    hydro::Coupling cp;
    cp.body_a = k.body_a;
    cp.body_b = k.body_b;
    const int n = c.bodies[static_cast<std::size_t>(k.body_a)].n_modes() + c.bodies[static_cast<std::size_t>(k.body_b)].n_modes();
    if (!k.stiffness.empty()) cp.stiffness = square(k.stiffness, n);
    if (!k.damping.empty()) cp.damping = square(k.damping, n);
    s.couplings.push_back(std::move(cp));
  }
  s.pressures = pressures;
  s.drift = c.drift;
  s.threads = c.threads;
  if (c.memory_limit_gb) s.factor_memory_cap = static_cast<std::size_t>(*c.memory_limit_gb * 1073741824.0);
  s.symmetry = c.symmetry == "none" ? hydro::SymmetryChoice::none
               : c.symmetry == "x"  ? hydro::SymmetryChoice::x
               : c.symmetry == "y"  ? hydro::SymmetryChoice::y
               : c.symmetry == "xy" ? hydro::SymmetryChoice::xy
                                    : hydro::SymmetryChoice::automatic;
  for (const auto& x : c.field_points) s.field_points.push_back({x[0], x[1], x[2]});
  // the modes and the combined modes' labels, named by their keys
  for (std::size_t k = 0; k < c.combined_modes.size(); ++k) {
    hydro::Study<E> partial = s;
    partial.combined_modes.resize(k + 1);
    try {
      (void)hydro::study_modes(partial);
    } catch (const std::exception& e) {
      const std::string what = e.what();
      const auto at = what.find("no mode");
      throw CaseError(c.combined_modes[k].where + ".of: " + (at == std::string::npos ? what : what.substr(at)));
    }
    for (const auto& [label, coefficient] : c.combined_modes[k].of)
      for (std::size_t i = 0; i < c.bodies.size(); ++i)
        if (s.bodies[i].fixed && label.rfind("body" + std::to_string(i) + ":", 0) == 0)
          throw CaseError(c.combined_modes[k].where + ".of." + label + ": " + c.bodies[i].where + " is fixed; its modes do not move");
  }
  return s;
}


// ---------------------------------------------------------------------------------------------
// 5. The whole case: frequencies, boxes, meshes, study and model, every check before any solve.
struct CaseStudy {
  std::vector<hydro::Frequency> frequencies;
  double lambda_min = 0;         ///< 2π / k_max, the shortest wavelength
  std::vector<BodyBox> boxes;    ///< per body
  std::vector<BodyPlan> plans;   ///< per body
  hydro::Study<E> study;
  hydro::StudyModel<E> model;    ///< hydro::prepare_study(study)
};

/// Called with each warning line (a mesh file's elements longer than the mesh level asks).
using WarningSink = std::function<void(const std::string&)>;

/// The case made into a study; `pressures`: also the body pressures; `case_dir`: where relative
/// mesh paths start.
inline CaseStudy case_study(const Case& c, const std::filesystem::path& case_dir, bool pressures, const WarningSink& warn = {})
{
  CaseStudy out;
  out.frequencies = frequencies(c);
  const auto& freq = out.frequencies;
  std::vector<double> nus;
  double k_max = 0;
  for (const auto& f : freq) {
    nus.push_back(f.nu());
    k_max = std::max(k_max, f.wavenumber());
  }
  out.lambda_min = 2 * std::numbers::pi / k_max;
  const double lambda_min = out.lambda_min;
  const int nb = static_cast<int>(c.bodies.size());

  // -- boxes and meshes -----------------------------------------------------------------------
  std::vector<BodyPlan>& plans = out.plans;
  std::vector<BodyBox>& boxes = out.boxes;
  for (int i = 0; i < nb; ++i) {
    const BodySpec& b = c.bodies[static_cast<std::size_t>(i)];
    if (b.shape == "mesh") {
      plans.push_back(read_mesh_body(b, c, case_dir, i));
      if (warn && plans.back().max_edge > lambda_min / hydro::mesh_level_rule(c.mesh_level).per_wavelength) {
        char line[512];
        std::snprintf(line, sizeof line,
                      "cfebi-run: warning: %s.mesh: its longest element edge %.4g m exceeds lambda_min/%d = %.4g m (mesh_level %d)\n",
                      b.where.c_str(), plans.back().max_edge, hydro::mesh_level_rule(c.mesh_level).per_wavelength,
                      lambda_min / hydro::mesh_level_rule(c.mesh_level).per_wavelength, c.mesh_level);
        warn(line);
      }
      boxes.push_back(plans.back().box);
    } else {
      try {
        boxes.push_back(choose_box(b, c, nus));
      } catch (const CaseError&) {
        throw;
      } catch (const std::exception& e) {
        throw CaseError(b.where + ": cannot choose a box: " + e.what());
      }
    }
  }
  check_boxes_apart(c.bodies, boxes);
  for (int i = 0; i < nb; ++i) {
    const BodySpec& b = c.bodies[static_cast<std::size_t>(i)];
    if (b.shape != "mesh") plans.insert(plans.begin() + i, mesh_body(b, boxes[static_cast<std::size_t>(i)], c, lambda_min, i));
    if (b.ref_point) plans[static_cast<std::size_t>(i)].reference_point = *b.ref_point;
  }
  // -- the study: bodies, modes, mass properties, couplings, symmetry, the combined mesh and the
  //    field points (every check before any solve; hydro::prepare_study)
  out.study = make_study(c, plans, freq, pressures);
  try {
    out.model = hydro::prepare_study(out.study);
  } catch (const cfebi::invalid_argument& e) {
    const std::string what = e.what();
    if (const auto at = what.find("symmetry \""); at != std::string::npos) throw CaseError("symmetry: " + what.substr(at + 9));
    if (const auto at = what.find("field_points: "); at != std::string::npos) {
      const auto point = what.find("point ", at);
      throw CaseError("output.field_points: " + what.substr(point == std::string::npos ? at + 14 : point));
    }
    if (const auto at = what.find("the combined mesh fails its checks: "); at != std::string::npos) throw CaseError(what.substr(at));
    throw CaseError(what);
  }
  return out;
}

/// hydro::solve_study with the one input checked only during the solve — the memory limit, once
/// the frontal solver knows its front — made a CaseError.
inline hydro::StudyResult solve_case(const hydro::Study<E>& s, const hydro::StudyModel<E>& model,
                                     const hydro::SweepCallback& on_solved = {})
{
  try {
    return hydro::solve_study(s, model, on_solved);
  } catch (const cfebi::invalid_argument& e) {
    // the one input checked only once the frontal solver knows its front: the memory limit
    const std::string what = e.what();
    const auto at = what.find("memory cap ");
    if (at == std::string::npos) throw;
    throw CaseError("memory_limit_gb: " + what.substr(at) + " (give a larger limit)");
  }
}

}  // namespace cfebi_run
