// Run:   cfebi-run CASE.json -o DIR        solve the case, write DIR/results.json and CSV tables
//        cfebi-run CASE.json --check       read and check the case, build the meshes, print the
//                                          plan (boxes, mesh sizes); no solve, nothing written
//        cfebi-run CASE.json --check --write-mesh M.msh   also write the mesh (gmsh MSH 4.1)
//        cfebi-run CASE.json -o DIR --mesh-level 3 --depth inf
//                                          override the file's mesh_level / depth ("inf": deep water)
//        cfebi-run CASE.json -o DIR --pressures   also write DIR/pressures.csv, the body pressures
//                                          (as the case key "output": {"pressures": true})
//        with "output": {"field_points": [[x, y, z], ...]} also DIR/field.csv: φ, ∇φ and η at
//                                          those points (hydro/field.hpp, docs/field-output.md)
//        cfebi-run CASE.json -o DIR --wamit     also the WAMIT-format files DIR/CASE.1 .2 .3 .4 .hst
//                                          (as "output": {"wamit": true} or {"wamit": {"ulen": L}};
//                                          io/wamit.hpp, docs/case-file.md "WAMIT-format output")
//        cfebi-run CASE.json -o DIR --threads N  the sweep on N threads (as "threads": N; default 0:
//                                          one per core; results are the same bits for any N)
//        cfebi-run CASE.json -o DIR --memory-limit-gb G   the frontal factors out of core, at most
//                                          G GiB of front in memory (as "memory_limit_gb"; same bits)
//        cfebi-run CASE.json -o DIR --resume   continue an interrupted sweep from DIR/partial/
//
// What:  the case runner of cfebi. A JSON case file (docs/case-file.md) names the water (ρ, g,
//        depth), the bodies (canonical shapes or gmsh meshes), the mesh level, the frequencies and
//        the wave headings; cfebi-run meshes every body in its own box, keeps the boxes' irregular
//        frequencies ≥ 5 % from every requested frequency, solves the coupled FE/BIE system once
//        per frequency for the six rigid modes of every body and every heading, and writes the
//        added mass, damping and exciting forces (SI units) to DIR/results.json, plus CSV tables.
//        Progress goes to stderr: after each frequency "[i/n]", the fraction done, the elapsed and
//        the estimated remaining time (one line per frequency, or one updating line on a terminal).
//
// Sections: 1. command line; 2. frequencies; 3. boxes; 4. meshes; 5. the study (hydro/study.hpp:
//        bodies, modes, motions, the sweep); 6. output.
//        Bad input (case_file.hpp and the checks here) → a message naming the key, exit code 2,
//        nothing written. results.json is written last, only when every frequency succeeded.

#include "case_file.hpp"
#include "partial.hpp"
#include "write_msh.hpp"

#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/hydro/automatic_mesh.hpp>
#include <cfebi/hydro/checks.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/hydro/field.hpp>
#include <cfebi/hydro/hydrostatics.hpp>
#include <cfebi/hydro/study.hpp>
#include <cfebi/io/gmsh.hpp>
#include <cfebi/io/wamit.hpp>
#include <cfebi/mesh/quality.hpp>
#include <cfebi/mesh/semisubmersible.hpp>
#include <cfebi/mesh/shapes.hpp>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <unistd.h>

namespace {

using namespace cfebi;
using cfebi_run::BodySpec;
using cfebi_run::BoxSpec;
using cfebi_run::Case;
using cfebi_run::CaseError;
using cfebi_run::detail::num;
using E = element::Hex20;
using Complex = std::complex<double>;
constexpr double pi = std::numbers::pi;

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// ---------------------------------------------------------------------------------------------
// 1. Command line.
struct Options {
  std::string case_path, output_dir, write_mesh;
  bool check_only = false;
  bool pressures = false;
  bool wamit = false;
  std::optional<int> mesh_level;
  std::optional<double> depth;
  std::optional<int> threads;
  std::optional<double> memory_limit_gb;
  bool resume = false;
};

const char* usage =
    "usage: cfebi-run CASE.json (-o DIR | --check) [--mesh-level N] [--depth D|inf] [--write-mesh FILE.msh] [--pressures] [--wamit] [--threads N] [--memory-limit-gb G] [--resume]\n";

/// v as a number of type T (std::stoi, std::stod) when all of it is one; nullopt otherwise.
template <class T>
std::optional<T> whole(const std::string& v)
{
  std::size_t used = 0;
  T x{};
  try {
    if constexpr (std::is_same_v<T, int>) x = std::stoi(v, &used);
    else x = std::stod(v, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != v.size()) return std::nullopt;
  return x;
}

Options parse_command_line(int argc, char** argv)
{
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw CaseError("command line: " + a + " needs a value");
      return argv[++i];
    };
    if (a == "-o") o.output_dir = value();
    else if (a == "--check") o.check_only = true;
    else if (a == "--pressures") o.pressures = true;
    else if (a == "--resume") o.resume = true;
    else if (a == "--wamit") o.wamit = true;
    else if (a == "--write-mesh") o.write_mesh = value();
    else if (a == "--mesh-level") {
      const std::string v = value();
      const auto l = whole<int>(v);
      if (!l || *l < 1 || *l > 5) throw CaseError("command line: --mesh-level " + v + ": must be 1 to 5");
      o.mesh_level = *l;
    } else if (a == "--threads") {
      const std::string v = value();
      const auto t = whole<int>(v);
      if (!t || *t < 0 || *t > 4096) throw CaseError("command line: --threads " + v + ": must be 0 (one per core) to 4096");
      o.threads = *t;
    } else if (a == "--memory-limit-gb") {
      const std::string v = value();
      const auto g = whole<double>(v);
      if (!g || !(*g > 0) || !(*g <= 1e6))
        throw CaseError("command line: --memory-limit-gb " + v + ": must be a positive number of GiB (at most 1e6)");
      o.memory_limit_gb = *g;
    } else if (a == "--depth") {
      const std::string v = value();
      if (v == "inf" || v == "infinite") o.depth = cfebi_run::infinite_depth;
      else {
        const auto d = whole<double>(v);
        if (!d || !(*d > 0) || !std::isfinite(*d)) throw CaseError("command line: --depth " + v + ": must be a positive number or inf");
        o.depth = *d;
      }
    } else if (a == "-h" || a == "--help") {
      std::fputs(usage, stdout);
      std::exit(0);
    } else if (!a.empty() && a[0] == '-') throw CaseError("command line: unknown option " + a);
    else if (o.case_path.empty()) o.case_path = a;
    else throw CaseError("command line: a second case file " + a + " (one case per run)");
  }
  if (o.case_path.empty()) throw CaseError("command line: no case file");
  if (o.output_dir.empty() && !o.check_only) throw CaseError("command line: no output directory (-o DIR), or --check");
  return o;
}

// ---------------------------------------------------------------------------------------------
// 2. Frequencies: each made once (hydro::Frequency: ω, ν = ω²/g, k with ν = k tanh kd).
std::vector<hydro::Frequency> frequencies(const Case& c)
{
  const hydro::WaveConditions water{c.rho, c.g, c.depth};
  std::vector<hydro::Frequency> out;
  for (double v : c.frequency_values) switch (c.frequency_kind) {
      case cfebi_run::FrequencyKind::omega: out.push_back(hydro::Frequency::from_omega(v, water)); break;
      case cfebi_run::FrequencyKind::period: out.push_back(hydro::Frequency::from_period(v, water)); break;
      case cfebi_run::FrequencyKind::wavenumber: out.push_back(hydro::Frequency::from_wavenumber(v, water)); break;
    }
  return out;
}

// ---------------------------------------------------------------------------------------------
// 3. Boxes. A given box is taken as it is (the case file's checks made sure it contains the
//    body); otherwise bie::propose_box picks, among clearances of 0.5 to 1.5 body sizes, the
//    smallest box whose irregular frequencies ν_mn stay ≥ 5 % from every requested ν — lifted
//    above the seabed, or (finite depth, when no lifted box is clear) reaching it.
struct BodyBox {
  bie::Box box;
  bool automatic = false;
  bool clear = true;
};

constexpr double irregular_tolerance = 0.05;

BodyBox choose_box(const BodySpec& b, const Case& c, const std::vector<double>& nus)
{
  const auto e = cfebi_run::body_extent(b, c.depth);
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
void check_boxes_apart(const std::vector<BodySpec>& bodies, const std::vector<BodyBox>& boxes)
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

struct IrregularWarning {
  int frequency_index, box;
  double omega, irregular_omega;
  bie::IrregularFrequency f;
};

// ---------------------------------------------------------------------------------------------
// 4. Meshes. mesh_level sets the largest element edge relative to λ_min = 2π/k_max and the
//    least number of elements per quarter circumference (docs/case-file.md, "Mesh levels";
//    hydro::mesh_level_rule, hydro::mesh_for_wavelength).
mesh::BodyMesh<E> generate(const BodySpec& b, const BodyBox& box, const Case& c, int level, int id)
{
  mesh::ShapeOptions o;
  o.level = level;
  o.water_depth = c.depth;
  o.box = {box.box.half_x, box.box.half_y, box.box.depth};
  o.placement = {b.x, b.y, b.yaw_deg * pi / 180.0, id};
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
  o.placement.yaw = (b.yaw_deg + 90.0) * pi / 180.0;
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
BodyPlan read_mesh_body(const BodySpec& b, const Case& c, const std::filesystem::path& case_dir, int id)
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
BodyPlan mesh_body(const BodySpec& b, const BodyBox& box, const Case& c, double lambda_min, int id)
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
// 5. The study (hydro/study.hpp): the case's bodies — meshes, reference points, mass properties,
//    fixed or free, generalised modes, external stiffness and damping — with the couplings and
//    combined modes, solved over the frequencies and headings in one sweep: A, B, X (direct and
//    Haskind) of every mode, the motions of the free bodies, and on request the body pressures
//    ("output": {"pressures": true} or --pressures) and the wave field at "output.field_points".
Eigen::MatrixXd square(const std::vector<double>& v, int n)
{
  Eigen::MatrixXd m(n, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) m(r, c) = v[static_cast<std::size_t>(n * r + c)];
  return m;
}

/// The length along the body's own x axis of a generalised mode's beam (docs/case-file.md).
double beam_length(const BodySpec& b, const BodyPlan& p)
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

hydro::Study<E> make_study(const Case& c, const std::vector<BodyPlan>& plans, const std::vector<hydro::Frequency>& freq,
                           bool pressures)
{
  hydro::Study<E> s;
  s.water = {c.rho, c.g, c.depth};
  s.frequencies = freq;
  s.headings.clear();
  for (double h : c.headings_deg) s.headings.push_back(h * pi / 180.0);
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
    const double yaw = b.shape == "mesh" ? 0.0 : b.yaw_deg * pi / 180.0;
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
// 6. Output.

/// The irreps of the solve's group whose reduced system an irregular frequency of a box affects
/// (bie::affected_irreps); "all" without symmetry.
nlohmann::json affected_irrep_names(hydro::SymmetryChoice planes, const bie::Box& box, const bie::IrregularFrequency& f)
{
  nlohmann::json names = nlohmann::json::array();
  auto add = [&]<class G>(std::type_identity<G>) {
    const auto affected = bie::affected_irreps<G>(box, f);
    for (int chi = 0; chi < G::order; ++chi)
      if (affected[static_cast<std::size_t>(chi)]) names.push_back(std::string(G::irrep_names[static_cast<std::size_t>(chi)]));
  };
  switch (planes) {
    case hydro::SymmetryChoice::x: add(std::type_identity<symmetry::ReflectionX>{}); break;
    case hydro::SymmetryChoice::y: add(std::type_identity<symmetry::ReflectionY>{}); break;
    case hydro::SymmetryChoice::xy: add(std::type_identity<symmetry::TwoPlanes>{}); break;
    default: names.push_back("all"); break;
  }
  return names;
}
std::string depth_text(double d) { return std::isfinite(d) ? num(d) : std::string("infinite"); }

/// The output directory DIR must be a directory that can be written, or one that can be made: its
/// nearest existing ancestor a writable directory. Checked before anything is meshed or solved,
/// and without touching DIR.
void check_output_dir(const std::string& d)
{
  namespace fs = std::filesystem;
  const fs::path p = fs::absolute(d);
  std::error_code ec;
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec))
      throw CaseError("command line: -o " + d + ": exists and is not a directory");
    if (::access(p.c_str(), W_OK | X_OK) != 0)
      throw CaseError("command line: -o " + d + ": the directory is not writable (" +
                      std::strerror(errno) + ")");
    return;
  }
  fs::path a = p.parent_path();
  while (a != a.root_path() && !fs::exists(a, ec)) a = a.parent_path();
  if (!fs::is_directory(a, ec))
    throw CaseError("command line: -o " + d + ": cannot be made: " + a.string() +
                    " is not a directory");
  if (::access(a.c_str(), W_OK | X_OK) != 0)
    throw CaseError("command line: -o " + d + ": cannot be made: " + a.string() +
                    " is not writable (" + std::strerror(errno) + ")");
}

/// The case's name: the case file's name without ".json" (the stem of the WAMIT files).
std::string case_name(const std::string& path)
{
  std::string n = std::filesystem::path(path).filename().string();
  if (n.size() > 5 && n.compare(n.size() - 5, 5, ".json") == 0) n.resize(n.size() - 5);
  return n;
}

/// Progress after frequency i of n: "[i/n]", the frequency, its time, the fraction done, the
/// elapsed time and the remaining time estimated from the mean time per frequency so far. On a
/// terminal one line is rewritten (\r); otherwise one line per frequency.
class Progress {
 public:
  /// `already`: frequencies saved by an earlier run (--resume), counted as done.
  Progress(const std::vector<hydro::Frequency>& freq, std::size_t threads, int already = 0)
      : freq_(freq), threads_(static_cast<double>(std::max<std::size_t>(1, std::min(threads, freq.size())))),
        tty_(::isatty(::fileno(stderr)) != 0), done_(already), already_(already)
  {
  }
  int done() const { return done_; }
  /// Frequency i is solved (called one at a time, in the order frequencies finish: with several
  /// threads that is not their order in the case). [done/n] counts the solved ones; the time left
  /// is the mean time per frequency times those left, shared by the threads.
  void operator()(int i, double seconds)
  {
    const auto& f = freq_[static_cast<std::size_t>(i)];
    const int n = static_cast<int>(freq_.size()), done = ++done_;
    solved_s_ += seconds;
    const double elapsed = seconds_since(t0_);
    const double remaining = solved_s_ / (done - already_) * (n - done) / threads_;
    std::fprintf(stderr,
                 "%scfebi-run: [%d/%d] omega = %.6g rad/s, k = %.6g 1/m: %.1f s; %.0f %% done, "
                 "elapsed %.1f s, about %.1f s left%s",
                 tty_ ? "\r" : "", done, n, f.omega(), f.wavenumber(), seconds, 100.0 * done / n, elapsed, remaining,
                 tty_ ? (done == n ? "\033[K\n" : "\033[K") : "\n");
    std::fflush(stderr);
  }

 private:
  const std::vector<hydro::Frequency>& freq_;
  double threads_;
  bool tty_;
  int done_ = 0, already_ = 0;
  double solved_s_ = 0;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

void write_text(const std::filesystem::path& p, const std::string& text)
{
  std::ofstream out(p);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

int run(const Options& opt)
{
  const auto t_start = std::chrono::steady_clock::now();
  // -- the case file --------------------------------------------------------------------------
  std::ifstream in(opt.case_path);
  if (!in) throw CaseError("cannot open the case file");
  std::stringstream text;
  text << in.rdbuf();
  Case c;
  nlohmann::json effective;  // the case as solved: the file with the command-line overrides
  try {
    c = cfebi_run::parse_case(text.str());
    effective = nlohmann::json::parse(text.str());
    if (opt.depth || opt.mesh_level || opt.threads || opt.memory_limit_gb) {
      // re-check with the overrides (the body in the water, the boxes)
      if (opt.depth) effective["depth"] = std::isfinite(*opt.depth) ? nlohmann::json(*opt.depth) : nlohmann::json("infinite");
      if (opt.mesh_level) effective["mesh_level"] = *opt.mesh_level;
      if (opt.threads) effective["threads"] = *opt.threads;
      if (opt.memory_limit_gb) effective["memory_limit_gb"] = *opt.memory_limit_gb;
      c = cfebi_run::parse_case(effective.dump());
    }
  } catch (const CaseError& e) {
    throw CaseError(e.what());
  }
  if (!opt.check_only) check_output_dir(opt.output_dir);
  const auto freq = frequencies(c);
  std::vector<double> nus;
  double k_max = 0;
  for (const auto& f : freq) {
    nus.push_back(f.nu());
    k_max = std::max(k_max, f.wavenumber());
  }
  const double lambda_min = 2 * pi / k_max;
  const int nb = static_cast<int>(c.bodies.size()), nh = static_cast<int>(c.headings_deg.size());

  // -- boxes and meshes -----------------------------------------------------------------------
  const std::filesystem::path case_dir = std::filesystem::absolute(opt.case_path).parent_path();
  std::vector<BodyPlan> plans;
  std::vector<BodyBox> boxes;
  for (int i = 0; i < nb; ++i) {
    const BodySpec& b = c.bodies[static_cast<std::size_t>(i)];
    if (b.shape == "mesh") {
      plans.push_back(read_mesh_body(b, c, case_dir, i));
      if (plans.back().max_edge > lambda_min / hydro::mesh_level_rule(c.mesh_level).per_wavelength)
        std::fprintf(stderr, "cfebi-run: warning: %s.mesh: its longest element edge %.4g m exceeds lambda_min/%d = %.4g m (mesh_level %d)\n",
                     b.where.c_str(), plans.back().max_edge, hydro::mesh_level_rule(c.mesh_level).per_wavelength,
                     lambda_min / hydro::mesh_level_rule(c.mesh_level).per_wavelength, c.mesh_level);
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
  const bool write_pressures = opt.pressures || c.write_pressures;
  const hydro::Study<E> study = make_study(c, plans, freq, write_pressures);
  hydro::StudyModel<E> model;
  try {
    model = hydro::prepare_study(study);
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
  const mesh::Mesh<E>& combined = model.mesh;
  if (!opt.write_mesh.empty()) {
    cfebi_run::write_msh(combined, opt.write_mesh);
    std::fprintf(stderr, "cfebi-run: wrote the mesh to %s (gmsh MSH 4.1)\n", opt.write_mesh.c_str());
  }

  // -- irregular-frequency warnings -----------------------------------------------------------
  std::vector<IrregularWarning> warnings;
  for (int i = 0; i < nb; ++i)
    for (std::size_t fi = 0; fi < freq.size(); ++fi)
      for (const auto& f : bie::near_irregular_frequencies(boxes[static_cast<std::size_t>(i)].box, freq[fi].nu(), irregular_tolerance))
        warnings.push_back({static_cast<int>(fi), i, freq[fi].omega(), std::sqrt(f.nu * c.g), f});

  // -- the plan -------------------------------------------------------------------------------
  std::fprintf(stderr, "cfebi-run: %s: %d bodies, depth %s, %zu frequencies (lambda_min = %.4g m), %d headings, mesh_level %d\n",
               opt.case_path.c_str(), nb, depth_text(c.depth).c_str(), freq.size(), lambda_min, nh, c.mesh_level);
  for (int i = 0; i < nb; ++i) {
    const auto& p = plans[static_cast<std::size_t>(i)];
    const auto& bx = boxes[static_cast<std::size_t>(i)];
    std::fprintf(stderr,
                 "  body %d (%s): box %s half %.4g x %.4g, depth %s%s; %d nodes, %d elements, longest edge %.3g m%s\n", i,
                 c.bodies[static_cast<std::size_t>(i)].shape.c_str(), bx.automatic ? "automatic" : "given", bx.box.half_x,
                 bx.box.half_y, bx.box.to_seabed ? "to the seabed" : num(bx.box.depth).c_str(),
                 bx.automatic && !bx.clear ? " (no box clears every frequency)" : "", p.mesh.mesh.n_nodes(),
                 p.mesh.mesh.n_elements(), p.max_edge,
                 p.generator_level ? (", generator level " + std::to_string(p.generator_level)).c_str() : "");
  }
  for (const auto& w : warnings)
    std::fprintf(stderr,
                 "cfebi-run: warning: omega = %.6g rad/s (frequency %d) is within %.0f %% of the irregular frequency %.6g rad/s "
                 "(m = %d, n = %d, %s) of body %d's box: its results may be wrong\n",
                 w.omega, w.frequency_index, 100 * irregular_tolerance, w.irregular_omega, w.f.m, w.f.n,
                 bie::to_string(w.f.symmetry).c_str(), w.box);
  const std::vector<std::string>& modes = model.labels;
  const int n_modes = static_cast<int>(modes.size());
  if (opt.check_only) {
    std::printf("case is valid: %d bodies, %d nodes, %zu frequencies, %d headings, %zu irregular-frequency warnings\n", nb,
                combined.n_nodes(), freq.size(), nh, warnings.size());
    return 0;
  }

  // -- what an earlier run saved (--resume), read and checked before the output is touched
  // test hook (ctest cfebi-run.resume): stop without any cleanup once this many are saved
  std::optional<int> abort_after;
  if (const char* v = std::getenv("CFEBI_RUN_ABORT_AFTER")) abort_after = std::atoi(v);
  nlohmann::json digest_source = effective;
  digest_source["(pressures)"] = write_pressures;
  const std::string digest = cfebi_run::case_digest(digest_source);
  std::vector<std::optional<cfebi_run::SavedFrequency>> saved(freq.size());
  try {
    if (opt.resume)
      for (std::size_t i = 0; i < freq.size(); ++i)
        saved[i] = cfebi_run::load_frequency(opt.output_dir, digest, static_cast<int>(i), freq[i].omega());
  } catch (const std::exception& e) {
    throw CaseError(std::string("--resume: ") + e.what());
  }
  // -- the output directory, before the sweep: a run that solves leaves no results.json of an
  //    earlier run behind unless it succeeds (it is written again at the end)
  const std::filesystem::path dir(opt.output_dir);
  try {
    std::filesystem::create_directories(dir);
    std::filesystem::remove(dir / "results.json");
    if (!opt.resume) std::filesystem::remove_all(cfebi_run::partial_dir(dir));
  } catch (const std::filesystem::filesystem_error& e) {
    throw CaseError("command line: -o " + opt.output_dir + ": " + e.what());
  }
  if (!std::filesystem::is_directory(dir)) throw CaseError("command line: -o " + opt.output_dir + " is not a directory");

  // -- the sweep ------------------------------------------------------------------------------
  // Each frequency is saved to DIR/partial/ as soon as it is solved (partial.hpp), then reported;
  // --resume solves only the frequencies not saved there by an earlier run of the same case.
  std::fprintf(stderr, "cfebi-run: %d modes (%d independent), %d of %d bodies free\n", n_modes, model.modes.n_independent(),
               static_cast<int>(std::count(model.floating.begin(), model.floating.end(), 1)), nb);
  hydro::Study<E> sweep = study;
  std::vector<int> global;  // the sweep's frequency k is the case's frequency global[k]
  sweep.frequencies.clear();
  for (std::size_t i = 0; i < freq.size(); ++i)
    if (!saved[i]) {
      global.push_back(static_cast<int>(i));
      sweep.frequencies.push_back(freq[i]);
    }
  if (opt.resume)
    std::fprintf(stderr, "cfebi-run: --resume: %zu of %zu frequencies saved in %s, %zu to solve\n", freq.size() - global.size(),
                 freq.size(), cfebi_run::partial_dir(dir).string().c_str(), global.size());
  Progress progress(freq, hydro::sweep_threads(study.threads), static_cast<int>(freq.size() - global.size()));
  hydro::StudyResult solved;
  if (!sweep.frequencies.empty()) {
    try {
      solved = hydro::solve_study(sweep, model, [&](const hydro::SolvedFrequency& f) {
        hydro::SolvedFrequency g = f;
        g.index = global[static_cast<std::size_t>(f.index)];
        cfebi_run::save_frequency(dir, digest, g);
        progress(g.index, f.seconds);
        if (abort_after && progress.done() == *abort_after) {
          std::fprintf(stderr, "cfebi-run: CFEBI_RUN_ABORT_AFTER=%d: stopping as if killed\n", *abort_after);
          std::_Exit(3);
        }
      });
    } catch (const cfebi::invalid_argument& e) {
      // the one input checked only once the frontal solver knows its front: the memory limit
      const std::string what = e.what();
      const auto at = what.find("memory cap ");
      if (at == std::string::npos) throw;
      throw CaseError("memory_limit_gb: " + what.substr(at) + " (give a larger limit)");
    }
    std::fprintf(stderr, "cfebi-run: setup %.1f s (%d nodes, %d on S_J; symmetry %s, %d nodes solved per irrep), sweep %.1f s\n",
                 solved.timing.setup_s, solved.n_nodes, solved.n_jump_nodes, std::string(hydro::to_string(solved.symmetry)).c_str(),
                 solved.n_solved_nodes, solved.timing.sweep_s);
  }
  // the whole sweep: the frequencies solved now and those read back
  hydro::StudyResult result;
  result.modes = model.modes;
  result.labels = model.labels;
  result.symmetry = model.symmetry;
  result.timing.setup_s = solved.timing.setup_s;
  result.timing.sweep_s = solved.timing.sweep_s;
  result.results.resize(freq.size());
  result.motions.resize(freq.size());
  if (write_pressures) result.pressures.resize(freq.size());
  if (!c.field_points.empty()) result.field.resize(freq.size());
  result.timing.frequency_s.assign(freq.size(), 0.0);
  for (std::size_t k = 0; k < global.size(); ++k) {
    const auto i = static_cast<std::size_t>(global[k]);
    result.results[i] = std::move(solved.results[k]);
    result.motions[i] = std::move(solved.motions[k]);
    if (write_pressures) result.pressures[i] = std::move(solved.pressures[k]);
    if (!c.field_points.empty()) result.field[i] = std::move(solved.field[k]);
    result.timing.frequency_s[i] = solved.timing.frequency_s[k];
  }
  for (std::size_t i = 0; i < freq.size(); ++i) {
    if (!saved[i]) continue;
    cfebi_run::SavedFrequency& f = *saved[i];
    hydro::FrequencyResult& r = result.results[i];
    r.frequency = freq[i];
    r.headings = study.headings;
    r.body_ids = hydro::body_ids(model.mesh);
    r.mode_set = model.modes;
    r.modes = model.labels;
    r.added_mass = std::move(f.added_mass);
    r.damping = std::move(f.damping);
    r.excitation = std::move(f.excitation);
    r.excitation_haskind = std::move(f.excitation_haskind);
    result.motions[i] = std::move(f.motions);
    if (write_pressures != f.pressures.has_value() || c.field_points.empty() == f.field.has_value())
      throw CaseError("--resume: " + cfebi_run::partial_file(dir, static_cast<int>(i)).string() +
                      " does not hold the pressures or field this case asks for");
    if (write_pressures) result.pressures[i] = std::move(*f.pressures);
    if (!c.field_points.empty()) result.field[i] = std::move(*f.field);
    result.timing.frequency_s[i] = f.seconds;
  }
  const auto& results = result.results;

  // -- output ---------------------------------------------------------------------------------
  using nlohmann::json;
  json out;
  json omega = json::array(), wavenumber = json::array(), a = json::array(), bb = json::array();
  json xre = json::array(), xim = json::array(), hre = json::array(), him = json::array();
  auto matrix = [](const Eigen::MatrixXd& m) {
    json rows = json::array();
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      json row = json::array();
      for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
      rows.push_back(row);
    }
    return rows;
  };
  for (std::size_t i = 0; i < freq.size(); ++i) {
    omega.push_back(freq[i].omega());
    wavenumber.push_back(freq[i].wavenumber());
    a.push_back(matrix(results[i].added_mass));
    bb.push_back(matrix(results[i].damping));
    xre.push_back(matrix(results[i].excitation.real()));
    xim.push_back(matrix(results[i].excitation.imag()));
    hre.push_back(matrix(results[i].excitation_haskind.real()));
    him.push_back(matrix(results[i].excitation_haskind.imag()));
  }
  json warn = json::array();
  for (const auto& w : warnings) {
    const bie::Box& bx = boxes[static_cast<std::size_t>(w.box)].box;
    warn.push_back({{"frequency_index", w.frequency_index},
                    {"omega", w.omega},
                    {"irregular_omega", w.irregular_omega},
                    {"m", w.f.m},
                    {"n", w.f.n},
                    {"symmetry_class", bie::to_string(w.f.symmetry)},
                    {"irreps", affected_irrep_names(result.symmetry, bx, w.f)},
                    {"box", {{"body", w.box},
                             {"center", {bx.center_x, bx.center_y}},
                             {"half_x", bx.half_x},
                             {"half_y", bx.half_y},
                             {"depth", bx.to_seabed ? json("seabed") : json(bx.depth)}}}});
  }
  out["omega"] = omega;
  out["wavenumber"] = wavenumber;
  out["headings_deg"] = c.headings_deg;
  out["modes"] = modes;
  out["added_mass"] = a;
  out["damping"] = bb;
  out["excitation_re"] = xre;
  out["excitation_im"] = xim;
  out["excitation_haskind_re"] = hre;
  out["excitation_haskind_im"] = him;
  json mre = json::array(), mim = json::array();
  for (std::size_t i = 0; i < freq.size(); ++i) {
    mre.push_back(matrix(result.motions[i].real()));
    mim.push_back(matrix(result.motions[i].imag()));
  }
  out["motions_re"] = mre;
  out["motions_im"] = mim;
  out["timing"] = json{{"setup_s", result.timing.setup_s}, {"sweep_s", result.timing.sweep_s}, {"frequency_s", result.timing.frequency_s}};
  out["symmetry"] = std::string(hydro::to_string(result.symmetry));
  out["irregular_frequency_warnings"] = warn;
  // the self-checks of every frequency (hydro/checks.hpp), and those beyond their thresholds
  std::vector<bie::Box> box_list;
  for (const auto& b : boxes) box_list.push_back(b.box);
  json checks = json::array(), check_warn = json::array();
  for (std::size_t i = 0; i < freq.size(); ++i) {
    const hydro::FrequencyChecks k = hydro::check_frequency(results[i], box_list);
    checks.push_back({{"added_mass_asymmetry", k.added_mass_asymmetry},
                      {"damping_asymmetry", k.damping_asymmetry},
                      {"haskind", k.haskind},
                      {"energy_relation", k.energy_relation ? json(*k.energy_relation) : json(nullptr)},
                      {"damping_eigenvalue_ratio", k.damping_eigenvalue_ratio},
                      {"irregular_distance", k.irregular_distance}});
    for (const std::string& w : hydro::check_warnings(k)) {
      std::fprintf(stderr, "cfebi-run: warning: omega = %.6g rad/s (frequency %zu): %s\n", freq[i].omega(), i, w.c_str());
      check_warn.push_back({{"frequency_index", i}, {"omega", freq[i].omega()}, {"check", w}});
    }
  }
  out["checks"] = checks;
  out["warnings"] = check_warn;
  out["rho"] = c.rho;
  out["g"] = c.g;
  out["depth"] = std::isfinite(c.depth) ? json(c.depth) : json("infinite");

  // CSV tables
  std::ostringstream rad, exc, box_csv;
  rad.precision(17);
  exc.precision(17);
  box_csv.precision(17);
  rad << "omega,wavenumber,mode_i,mode_j,added_mass,damping\n";
  exc << "omega,wavenumber,heading_deg,mode,re,im,abs,phase_deg,haskind_re,haskind_im,haskind_abs\n";
  for (std::size_t i = 0; i < freq.size(); ++i) {
    for (int r = 0; r < n_modes; ++r)
      for (int s = 0; s < n_modes; ++s)
        rad << freq[i].omega() << ',' << freq[i].wavenumber() << ',' << modes[static_cast<std::size_t>(r)] << ','
            << modes[static_cast<std::size_t>(s)] << ',' << results[i].added_mass(r, s) << ',' << results[i].damping(r, s) << '\n';
    for (int h = 0; h < nh; ++h)
      for (int r = 0; r < n_modes; ++r) {
        const Complex x = results[i].excitation(h, r), xh = results[i].excitation_haskind(h, r);
        exc << freq[i].omega() << ',' << freq[i].wavenumber() << ',' << c.headings_deg[static_cast<std::size_t>(h)] << ','
            << modes[static_cast<std::size_t>(r)] << ',' << x.real() << ',' << x.imag() << ',' << std::abs(x) << ','
            << std::arg(x) * 180 / pi << ',' << xh.real() << ',' << xh.imag() << ',' << std::abs(xh) << '\n';
      }
  }
  box_csv << "body,shape,center_x,center_y,half_x,half_y,depth,seabed,automatic,generator_level,n_nodes,n_elements,max_edge\n";
  for (int i = 0; i < nb; ++i) {
    const auto& bx = boxes[static_cast<std::size_t>(i)];
    const auto& p = plans[static_cast<std::size_t>(i)];
    box_csv << i << ',' << c.bodies[static_cast<std::size_t>(i)].shape << ',' << bx.box.center_x << ',' << bx.box.center_y << ','
            << bx.box.half_x << ',' << bx.box.half_y << ',' << bx.box.depth << ',' << bx.box.to_seabed << ',' << bx.automatic << ','
            << p.generator_level << ',' << p.mesh.mesh.n_nodes() << ',' << p.mesh.mesh.n_elements() << ',' << p.max_edge << '\n';
  }
  write_text(dir / "radiation.csv", rad.str());
  write_text(dir / "excitation.csv", exc.str());
  write_text(dir / "boxes.csv", box_csv.str());
  std::ostringstream mot, hyd;
  mot.precision(17);
  hyd.precision(17);
  mot << "omega,wavenumber,heading_deg,mode,re,im,abs,phase_deg\n";
  for (std::size_t i = 0; i < freq.size(); ++i) {
    const Eigen::MatrixXcd& xi = result.motions[i];
    for (int h = 0; h < nh; ++h)
      for (int r = 0; r < n_modes; ++r)
        mot << freq[i].omega() << ',' << freq[i].wavenumber() << ',' << c.headings_deg[static_cast<std::size_t>(h)] << ','
            << modes[static_cast<std::size_t>(r)] << ',' << xi(h, r).real() << ',' << xi(h, r).imag() << ',' << std::abs(xi(h, r))
            << ',' << std::arg(xi(h, r)) * 180 / pi << '\n';
  }
  hyd << "body,floating,volume,mass,cog_x,cog_y,cog_z,ref_x,ref_y,ref_z,C33,C34,C35,C44,C45,C46,C55,C56,"
         "Ixx,Iyy,Izz,Ixy,Ixz,Iyz\n";
  for (int i = 0; i < nb; ++i) {
    const auto& h = model.hydrostatics[static_cast<std::size_t>(i)];
    const Eigen::Matrix3d& inertia = model.inertia[static_cast<std::size_t>(i)];
    hyd << i << ',' << static_cast<int>(model.floating[static_cast<std::size_t>(i)]) << ',' << h.volume << ',' << h.mass << ',' << h.centre_of_gravity[0] << ',' << h.centre_of_gravity[1]
        << ',' << h.centre_of_gravity[2] << ',' << h.reference_point[0] << ',' << h.reference_point[1] << ',' << h.reference_point[2];
    for (const auto& [r, s] : {std::pair{2, 2}, {2, 3}, {2, 4}, {3, 3}, {3, 4}, {3, 5}, {4, 4}, {4, 5}}) hyd << ',' << h.restoring[static_cast<std::size_t>(r)][static_cast<std::size_t>(s)];
    for (const auto& [r, s] : {std::pair{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}) hyd << ',' << inertia(r, s);
    hyd << '\n';
  }
  write_text(dir / "motions.csv", mot.str());
  write_text(dir / "hydrostatics.csv", hyd.str());
  std::filesystem::remove(dir / "pressures.csv");
  if (write_pressures) {
    // one row per frequency, problem (radiation mode or diffraction heading) and point
    std::ofstream pr(dir / "pressures.csv");
    pr.precision(17);
    pr << "omega,wavenumber,problem,mode,heading_deg,body,point,x,y,z,nx,ny,nz,weight,p_re,p_im\n";
    for (std::size_t i = 0; i < freq.size(); ++i) {
      const hydro::BodyPressures& p = result.pressures[i];
      auto rows = [&](const char* problem, const std::string& mode, const std::string& heading, const Eigen::VectorXcd& col) {
        for (int q = 0; q < p.n_points(); ++q) {
          const auto& x = p.points[static_cast<std::size_t>(q)];
          const auto& n = p.normals[static_cast<std::size_t>(q)];
          pr << freq[i].omega() << ',' << freq[i].wavenumber() << ',' << problem << ',' << mode << ',' << heading << ','
             << p.body[static_cast<std::size_t>(q)] << ',' << q << ',' << x[0] << ',' << x[1] << ',' << x[2] << ',' << n[0]
             << ',' << n[1] << ',' << n[2] << ',' << p.weights[static_cast<std::size_t>(q)] << ',' << col(q).real() << ','
             << col(q).imag() << '\n';
        }
      };
      for (int m = 0; m < n_modes; ++m) rows("radiation", modes[static_cast<std::size_t>(m)], "", p.radiation.col(m));
      for (int h = 0; h < nh; ++h) {
        std::ostringstream heading;
        heading.precision(17);
        heading << c.headings_deg[static_cast<std::size_t>(h)];
        rows("diffraction", "", heading.str(), p.diffraction.col(h));
      }
    }
    pr.close();
    if (!pr) throw std::runtime_error("cannot write " + (dir / "pressures.csv").string());
  }
  std::filesystem::remove(dir / "field.csv");
  if (!c.field_points.empty()) {
    // one row per frequency, problem (radiation mode per unit displacement, or heading: incident
    // + scattered per unit wave amplitude) and point; η only on z = 0 ("nan" below it)
    std::ofstream fo(dir / "field.csv");
    fo.precision(17);
    fo << "omega,wavenumber,problem,mode,heading_deg,point,x,y,z,region,phi_re,phi_im,u_re,u_im,v_re,v_im,w_re,w_im,eta_re,"
          "eta_im\n";
    for (std::size_t i = 0; i < freq.size(); ++i) {
      const hydro::FieldValues& f = result.field[i];
      auto rows = [&](const char* problem, const std::string& mode, const std::string& heading, int col) {
        for (int q = 0; q < f.n_points(); ++q) {
          const auto& x = f.points[static_cast<std::size_t>(q)];
          const Complex eta = f.elevation(q, col);
          fo << freq[i].omega() << ',' << freq[i].wavenumber() << ',' << problem << ',' << mode << ',' << heading << ',' << q << ','
             << x[0] << ',' << x[1] << ',' << x[2] << ','
             << (f.region[static_cast<std::size_t>(q)] == hydro::FieldRegion::inner ? "inner" : "outer") << ','
             << f.potential(q, col).real() << ',' << f.potential(q, col).imag();
          for (std::size_t d = 0; d < 3; ++d) fo << ',' << f.velocity[d](q, col).real() << ',' << f.velocity[d](q, col).imag();
          if (std::isnan(eta.real())) fo << ",nan,nan\n";
          else fo << ',' << eta.real() << ',' << eta.imag() << '\n';
        }
      };
      for (int m = 0; m < n_modes; ++m) rows("radiation", modes[static_cast<std::size_t>(m)], "", m);
      for (int h = 0; h < nh; ++h) {
        std::ostringstream heading;
        heading.precision(17);
        heading << c.headings_deg[static_cast<std::size_t>(h)];
        rows("diffraction", "", heading.str(), n_modes + h);
      }
    }
    fo.close();
    if (!fo) throw std::runtime_error("cannot write " + (dir / "field.csv").string());
  }
  // WAMIT-format files DIR/<case>.1 .2 .3 .4 .hst (io/wamit.hpp); earlier ones removed otherwise
  const std::string stem = case_name(opt.case_path);
  for (const char* extension : {".1", ".2", ".3", ".4", ".hst"}) std::filesystem::remove(dir / (stem + extension));
  if (opt.wamit || c.wamit_ulen)
    io::write_wamit(dir / stem, result, model.motion_model.restoring, {c.rho, c.g, c.wamit_ulen.value_or(1.0)});
  // results.json last, complete or not at all
  write_text(dir / "results.json.part", out.dump(1) + "\n");
  std::filesystem::rename(dir / "results.json.part", dir / "results.json");
  std::fprintf(stderr, "cfebi-run: wrote %s (total %.1f s)\n", (dir / "results.json").string().c_str(), seconds_since(t_start));
  return 0;
}

}  // namespace

int main(int argc, char** argv)
{
  std::string where;  // the case file, once known
  try {
    const Options o = parse_command_line(argc, argv);
    where = o.case_path + ": ";
    return run(o);
  } catch (const CaseError& e) {
    std::fprintf(stderr, "cfebi-run: error: %s%s\n", where.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cfebi-run: failed: %s\n", e.what());
    return 1;
  }
}
