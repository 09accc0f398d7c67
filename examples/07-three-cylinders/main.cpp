// Run:   ./07-three-cylinders                   three floating cylinders, each in its own box,
//                                               level 1, ka = 0.5, 1, 2 (against Kagemoto & Yue)
//        ./07-three-cylinders --enclosing       one box around all three instead
//        ./07-three-cylinders --symmetry none   the whole mesh (default x: its half x >= 0)
//        ./07-three-cylinders --level 2         finer mesh (elements per 45° of arc = 2·level + 1)
//        ./07-three-cylinders --grading 8       bottom-edge cell h/8 (default 1: uniform cells)
//        ./07-three-cylinders --ka 0.5,1.3      other frequencies (k tanh kd = ω²/g)
//        ./07-three-cylinders --mesh-only       the meshes and the boxes' irregular frequencies
//        ./07-three-cylinders --csv             CSV: ka,layout,level,grading,quantity,body,mode,
//                                               body2,mode2,heading_deg,cfebi_re,cfebi_im,ky_re,
//                                               ky_im,relative_error,near_irregular
//        ./07-three-cylinders --check 1e-2      exit code 1 if any relative error exceeds 1e-2
//        ./07-three-cylinders --reference FILE  the Kagemoto & Yue table (default: the source
//                                               tree's tests/data/truncated_cylinder_array_ky.csv)
//
// What:  the first three-dimensional system of Eatock Taylor & Zietsman: three floating vertical
//        cylinders (radius a = 1, draft T = a, depth d = 3a) at the corners of an equilateral
//        triangle of side 4a, with their hydrodynamic interaction — every body's added mass and
//        damping (the cross-body entries included) and the exciting forces on every cylinder,
//        beside the exact interaction theory of Kagemoto & Yue (1986). Solved twice: (a) each
//        cylinder in its own box ("separate boundaries"), (b) one box around all three. The one
//        big box has many irregular frequencies in the range (the paper: its first twelve between
//        ka = 0.518 and 1.584; here fifteen below ka = 2.1); the three small boxes have one, at
//        ka = 1.517. (The paper found the small boxes much cheaper too; here they are not: the
//        FE region is condensed once, and the big box has no more nodes on S_J. README.md.)
//
// New idea: a box around several bodies, built with the block mesher (no shape generator makes
//        one): the cylinders' own cells joined with filler blocks into one box, then tagged.
//
// Sections: 1. the reference table; 2. the two meshes; 3. the boxes' irregular frequencies;
//        4. one frequency; 5. the tables and the summary.
//        README.md beside this file has the output and the measured errors and times.
//
// Reference: R. Eatock Taylor & J. Zietsman, "Hydrodynamic loading on multi-component bodies",
//        (c. 1982), section "Three vertical cylinders" and its Table 1; H. Kagemoto & D. K. P. Yue,
//        "Interactions among multiple three-dimensional bodies in water waves: an exact algebraic
//        method", J. Fluid Mech. 166 (1986) 189–209;
//        tests/reference/truncated_cylinder_array_ky.py.

#include <cfebi/bie/green_models.hpp>
#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/hydro/automatic_mesh.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/hydro/symmetric_system.hpp>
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
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#ifndef CFEBI_SOURCE_DIR
#define CFEBI_SOURCE_DIR "."
#endif

namespace {

using namespace cfebi;
using C = std::complex<double>;
using Hex = element::Hex20;

// a = 1: lengths in units of a; ρ = g = 1 and unit wave amplitude: A/(ρa^p), B/(ρωa^p), X/(ρgAa^q)
constexpr double radius = 1.0, draft = 1.0, depth = 3.0, side = 4.0;
constexpr int n_modes = 5;  // per body: surge, sway, heave, roll, pitch (yaw vanishes for a circle)
constexpr std::array<const char*, n_modes> mode_names{"surge", "sway", "heave", "roll", "pitch"};
const std::vector<double> headings_deg{0.0, 30.0, 90.0};  // the table's headings
const hydro::WaveConditions water{1.0, 1.0, depth};

using Centres = std::vector<std::array<double, 2>>;

/// The table's triangle (config 2): side 4, centroid at the origin, one side along x below it.
Centres triangle()
{
  const double h = side * std::sqrt(3.0) / 2;
  return {{-0.5 * side, -h / 3}, {0.5 * side, -h / 3}, {0.0, 2 * h / 3}};
}

// ---------------------------------------------------------------------------------------------
// 1. The reference table: tests/data/truncated_cylinder_array_ky.csv, config 2 (the triangle).
// '#' lines are its header; kind 0 A_ij, 1 B_ij (i ≤ j over body·5 + mode − 1; mirrored here),
// 2 X on (body, mode) for a heading (degrees).
struct Reference {
  Eigen::MatrixXd added_mass, damping;       // 15 × 15
  std::map<double, Eigen::VectorXcd> force;  // heading (degrees) → 15
};

std::map<double, Reference> read_reference(const std::string& path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open the reference table " + path);
  std::string line;
  std::map<std::string, std::size_t> col;
  std::map<double, Reference> out;
  const int n = 3 * n_modes;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream s(line);
    std::string item;
    if (col.empty()) {  // the first other line names the columns
      for (std::size_t i = 0; std::getline(s, item, ','); ++i) col[item] = i;
      continue;
    }
    std::vector<double> v;
    while (std::getline(s, item, ',')) v.push_back(std::stod(item));
    auto at = [&](const char* name) { return v.at(col.at(name)); };
    if (static_cast<int>(at("config")) != 2) continue;
    // the table's ka are written with few digits (0.2, 0.3, …): key them to 1e-9
    const double ka = std::round(at("ka") * 1e9) / 1e9;
    Reference& r = out[ka];
    if (r.added_mass.size() == 0) {
      r.added_mass = r.damping = Eigen::MatrixXd::Zero(n, n);
    }
    const int i = n_modes * static_cast<int>(at("body")) + static_cast<int>(at("mode")) - 1;
    const int kind = static_cast<int>(at("kind"));
    if (kind == 2) {
      Eigen::VectorXcd& x = r.force[at("heading_deg")];
      if (x.size() == 0) x = Eigen::VectorXcd::Zero(n);
      x(i) = {at("re"), at("im")};
    } else {
      const int j = n_modes * static_cast<int>(at("body2")) + static_cast<int>(at("mode2")) - 1;
      Eigen::MatrixXd& m = kind == 0 ? r.added_mass : r.damping;
      m(i, j) = m(j, i) = at("re");
    }
  }
  if (out.empty()) throw std::runtime_error("no rows of the triangle (config 2) in " + path);
  return out;
}

// ---------------------------------------------------------------------------------------------
// 2. The two meshes.
struct Layout {
  std::string name;  // "separate" or "enclosing"
  mesh::Mesh<Hex> mesh;
  std::vector<bie::Box> boxes;                 // the boxes of S_J
  std::vector<mesh::Point3> reference_points;  // (x_b, y_b, 0): the table's centres of rotation
};

mesh::ShapeOptions cylinder_options(int level, double grading)
{
  mesh::ShapeOptions o;
  o.level = level;
  o.water_depth = depth;
  o.edge_grading = grading;
  return o;
}

// (a) Each cylinder in its automatic box (3a × 3a, depth T + a/2 = 1.5a; boxes 1a apart), as
// tests/coupled/test_truncated_cylinder_array.cpp: placed with its body id, joined by combine.
Layout separate_boxes(int level, double grading)
{
  Layout l{"separate", {}, {}, {}};
  mesh::ShapeOptions o = cylinder_options(level, grading);
  std::vector<mesh::BodyMesh<Hex>> parts;
  int b = 0;
  for (const auto& [x, y] : triangle()) {
    o.placement = {x, y, 0.0, b++};
    parts.push_back(mesh::truncated_cylinder<Hex>(radius, draft, o));
    l.boxes.push_back(hydro::box_of(parts.back().box));
    l.reference_points.push_back({x, y, 0.0});
  }
  l.mesh = mesh::combine(parts);
  return l;
}

// (b) One box around all three. No shape generator makes a box around several bodies, so the box
// is put together here from pieces the block mesher can join node for node:
//
//     y = 4.04  +--------+-----------------+--------+
//               | filler |    cylinder 2   | filler |      each cylinder in its own CELL, meshed by
//     y = 2.31  +--------+       (0, 2.31) +--------+      truncated_cylinder with box half-lengths
//               | filler |                 | filler |      (2a, √3 a): the cells of the lower two
//     y = 0.58  +--------+--------+--------+--------+      meet at x = 0, the upper one sits on
//               |    cylinder 0   |    cylinder 1   |      them; every cell side is split at its
//               |  (−2, −1.15)    |    (2, −1.15)   |      midpoint, each half into 2·level + 1
//     y = −2.89 +-----------------+-----------------+      equal cells: the sides meet conformingly.
//             x = −4     −2       0        2        4
//
// The four corner pieces are plain blocks (one element layer per cell layer of the cylinders'
// graded z spacing, read off a cylinder mesh), the pieces are appended, coincident nodes merged,
// and the exposed faces tagged anew: the box [−4, 4] × [−2.89, 4.04] × [−1.5, 0] with id 0, and
// three bodies. The box is 8a × 4√3 a, the cylinders' walls are 0.73a from it in y and 1a in x.
struct EnclosingClassifier {
  mesh::BoxClassifier box;
  Centres centres;
  mesh::BoundaryTag operator()(const std::vector<mesh::Point3>& x) const
  {
    mesh::BoundaryTag tag = box(x);
    if (tag.kind != mesh::BoundaryKind::body) return tag;
    // a body face: the cylinder whose axis is nearest to the face's first node
    std::size_t nearest = 0;
    for (std::size_t j = 1; j < centres.size(); ++j)
      if (std::hypot(x[0][0] - centres[j][0], x[0][1] - centres[j][1]) <
          std::hypot(x[0][0] - centres[nearest][0], x[0][1] - centres[nearest][1]))
        nearest = j;
    tag.body = static_cast<int>(nearest);
    return tag;
  }
};

Layout enclosing_box(int level, double grading)
{
  Layout l{"enclosing", {}, {}, {}};
  const Centres c = triangle();
  const double half_x = 0.5 * side, half_y = 0.5 * (c[2][1] - c[0][1]);  // 2a, √3 a: the rows meet
  const double box_depth = draft + 0.5 * radius;                         // as the separate boxes
  mesh::ShapeOptions o = cylinder_options(level, grading);
  o.box = {half_x, half_y, box_depth};
  std::vector<mesh::BodyMesh<Hex>> cells;
  for (std::size_t j = 0; j < c.size(); ++j) {
    o.placement = {c[j][0], c[j][1], 0.0, static_cast<int>(j)};
    cells.push_back(mesh::truncated_cylinder<Hex>(radius, draft, o));
    l.reference_points.push_back({c[j][0], c[j][1], 0.0});
  }
  mesh::BoxExtents box;
  box.x_min = c[0][0] - half_x;
  box.x_max = c[1][0] + half_x;
  box.y_min = c[0][1] - half_y;
  box.y_max = c[2][1] + half_y;
  box.bottom = -box_depth;
  l.boxes.push_back(hydro::box_of(box));

  // the cells' z spacing: the nodes on a vertical edge of cell 0's box (corners and mid-edge nodes
  // alternate, so every other one is a cell boundary)
  const mesh::BoxExtents& cell0 = cells[0].box;
  std::vector<double> z;
  for (const auto& p : cells[0].mesh.nodes)
    if (std::abs(p[0] - cell0.x_max) < 1e-9 && std::abs(p[1] - cell0.y_max) < 1e-9)
      z.push_back(p[2]);
  std::sort(z.begin(), z.end());
  std::vector<double> z_cells;  // cell boundaries, bottom to top
  for (std::size_t i = 0; i < z.size(); i += 2) z_cells.push_back(z[i]);

  // the corner fillers: x ∈ [−4, −2] and [2, 4], y from the lower row's top to the box's top, split
  // at cylinder 2's centre line, 2·level + 1 cells along each (as the cylinder cells' half-sides)
  const int m = 2 * level + 1;
  const double y0 = c[0][1] + half_y, y1 = c[2][1], y2 = box.y_max;
  std::vector<mesh::Block> fillers;
  for (const auto& [x0, x1] :
       {std::pair{box.x_min, c[2][0] - half_x}, std::pair{c[2][0] + half_x, box.x_max}})
    for (const auto& [ya, yb] : {std::pair{y0, y1}, std::pair{y1, y2}})
      for (std::size_t k = 0; k + 1 < z_cells.size(); ++k) {
        mesh::Block b;  // vertices in the Hex8 order: (−,−,−) (+,−,−) (+,+,−) (−,+,−), then z = zb
        const double za = z_cells[k], zb = z_cells[k + 1];
        b.vertices = {{{x0, ya, za},
                       {x1, ya, za},
                       {x1, yb, za},
                       {x0, yb, za},
                       {x0, ya, zb},
                       {x1, ya, zb},
                       {x1, yb, zb},
                       {x0, yb, zb}}};
        b.n_cells = {m, m, 1};
        fillers.push_back(b);
      }
  const double tolerance = 1e-9 * (box.x_max - box.x_min);
  l.mesh = mesh::mesh_blocks<Hex>(fillers, tolerance);
  for (const auto& cell : cells) mesh::append_merging(l.mesh, cell.mesh, 1e-7);
  mesh::BoxClassifier classify;
  classify.box = box;
  classify.tolerance = tolerance;
  mesh::tag_boundary(l.mesh, EnclosingClassifier{classify, c});
  // the checks that apply to one box holding several bodies (check_mesh also asks one box per body)
  mesh::check_jacobians(l.mesh);
  mesh::check_conforming(l.mesh);
  mesh::check_box_faces(l.mesh);
  mesh::check_boxes_pierce(l.mesh);
  return l;
}

// ---------------------------------------------------------------------------------------------
// 3. The boxes' irregular frequencies, as ka (ν_mn = ω²/g → k by the dispersion relation).
double ka_of_nu(double nu)
{
  return hydro::Frequency::from_nu(nu, water).wavenumber() * radius;
}

/// The box irregular frequencies within 5 % of ν (every class: the triangle has no symmetry
/// about any box's planes) as "(m,n) ka …", each (m, n) once (the separate boxes are alike);
/// empty when ν is clear of them.
std::string near_irregular(const Layout& l, double nu)
{
  std::set<std::pair<int, int>> seen;
  std::string out;
  for (const auto& box : l.boxes)
    for (const auto& f : bie::near_irregular_frequencies(box, nu, 0.05)) {
      if (!seen.insert({f.m, f.n}).second) continue;
      char s[64];
      std::snprintf(s, sizeof s, "%s(%d,%d) ka %.3f", out.empty() ? "" : " ", f.m, f.n,
                    ka_of_nu(f.nu));
      out += s;
    }
  return out;
}

// ---------------------------------------------------------------------------------------------
// 4. One frequency: the coupled solve (system assembled once per layout), non-dimensional values.
struct Computed {
  Eigen::MatrixXd added_mass, damping;       // 15 × 15, as the table
  std::map<double, Eigen::VectorXcd> force;  // heading (degrees) → 15
  double haskind = 0;                        // Haskind vs direct X (hydro::haskind_error)
  double seconds = 0, cpu_seconds = 0;       // wall and processor time of the solve
};

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
/// Processor time of this process since `c0` (std::clock()): on a loaded machine the fair cost.
double cpu_seconds_since(std::clock_t c0)
{
  return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
}

template <class System>
Computed solve(const System& system, const Layout& l, double nu)
{
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  const hydro::Frequency f = hydro::Frequency::from_nu(nu, water);
  std::vector<double> headings;
  for (double h : headings_deg) headings.push_back(h * pi / 180);
  const auto r = hydro::solve_frequency(system, hydro::make_green<green::FiniteDepthGreen>(f), f,
                                        headings, hydro::ModeSet(l.reference_points));
  const int n = 3 * n_modes;
  auto at = [](int i) { return 6 * (i / n_modes) + i % n_modes; };  // table index → cfebi mode
  Computed c;
  c.added_mass.resize(n, n);
  c.damping.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      c.added_mass(i, j) = r.added_mass(at(i), at(j));
      c.damping(i, j) = r.damping(at(i), at(j)) / r.omega();
    }
  for (std::size_t h = 0; h < headings.size(); ++h) {
    Eigen::VectorXcd x(n);
    for (int i = 0; i < n; ++i) x(i) = r.excitation(static_cast<Eigen::Index>(h), at(i));
    c.force[headings_deg[h]] = x;
  }
  c.haskind = hydro::haskind_error(r, radius);
  c.seconds = seconds_since(t0);
  c.cpu_seconds = cpu_seconds_since(c0);
  return c;
}

/// Relative error of entry i of `value` against `ref`: |value − ref| / max(|ref|, 1 % of the
/// largest |ref| of the group) — the group being the matrix (A or B) at this frequency, or the
/// forces and moments on all cylinders for one heading
/// (tests/coupled/test_truncated_cylinder_array.cpp).
template <class M>
double relative_error(const M& value, const M& ref, Eigen::Index i)
{
  const double floor = 0.01 * ref.cwiseAbs().maxCoeff();
  return std::abs(value.data()[i] - ref.data()[i]) / std::max(std::abs(ref.data()[i]), floor);
}

struct Worst {
  double value = 0;
  std::string where;
  void take(double e, const std::string& at)
  {
    if (e > value) value = e, where = at;
  }
};

std::string entry_name(int i)
{
  return "b" + std::to_string(i / n_modes) + " " +
         mode_names[static_cast<std::size_t>(i % n_modes)];
}

std::vector<double> parse_list(const char* s)
{
  std::vector<double> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) v.push_back(std::stod(item));
  return v;
}

}  // namespace

int main(int argc, char** argv)
{
  int level = 1;
  double grading = 1.0, check = -1;
  bool enclosing = false, csv = false, mesh_only = false, symmetric = true;
  std::string reference_path =
      std::string(CFEBI_SOURCE_DIR) + "/tests/data/truncated_cylinder_array_ky.csv";
  std::vector<double> kas{0.5, 1.0, 2.0};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--enclosing"))
      enclosing = true;
    else if (!std::strcmp(argv[i], "--symmetry") && i + 1 < argc && !std::strcmp(argv[i + 1], "none"))
      symmetric = false, ++i;
    else if (!std::strcmp(argv[i], "--symmetry") && i + 1 < argc && !std::strcmp(argv[i + 1], "x"))
      symmetric = true, ++i;
    else if (!std::strcmp(argv[i], "--csv"))
      csv = true;
    else if (!std::strcmp(argv[i], "--mesh-only"))
      mesh_only = true;
    else if (!std::strcmp(argv[i], "--level") && i + 1 < argc)
      level = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--grading") && i + 1 < argc)
      grading = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--ka") && i + 1 < argc)
      kas = parse_list(argv[++i]);
    else if (!std::strcmp(argv[i], "--check") && i + 1 < argc)
      check = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--reference") && i + 1 < argc)
      reference_path = argv[++i];
    else {
      std::fprintf(
          stderr,
          "usage: %s [--enclosing] [--symmetry x|none] [--level N] [--grading g] [--ka a,b,...] [--mesh-only] [--csv] "
          "[--check rel] [--reference truncated_cylinder_array_ky.csv]\n",
          argv[0]);
      return 2;
    }
  }
  const std::map<double, Reference> reference = read_reference(reference_path);

  // -------------------------------------------------------------------------------------------
  // 2. and 3. The mesh of the chosen layout, its size, its boxes' irregular frequencies.
  const auto t_mesh = std::chrono::steady_clock::now();
  const Layout l = enclosing ? enclosing_box(level, grading) : separate_boxes(level, grading);
  const double mesh_seconds = seconds_since(t_mesh);
  const bie::BoundarySurface<element::Quad8> surface = bie::extract_surface(l.mesh);
  if (!csv) {
    std::printf("3 floating cylinders a = 1, T = 1, d = 3, triangle of side 4; %s; "
                "level %d, edge grading %g\n",
                enclosing ? "ONE box around all three" : "each in its own box", level, grading);
    std::printf("mesh: %d nodes, %d elements, %d nodes on S_J (%d boxes; meshed in %.2f s)\n",
                l.mesh.n_nodes(), l.mesh.n_elements(), surface.n_potential(),
                static_cast<int>(l.boxes.size()), mesh_seconds);
    for (const auto& b : l.boxes)
      std::printf("box [%.3f, %.3f] x [%.3f, %.3f] x [-%.2f, 0]\n", b.center_x - b.half_x,
                  b.center_x + b.half_x, b.center_y - b.half_y, b.center_y + b.half_y, b.depth);
    // the boxes of a layout have one shape: the first one's irregular frequencies to ka = 2.1
    const auto list = bie::irregular_frequencies(l.boxes[0], 2.1 * std::tanh(2.1 * depth));
    std::printf("irregular frequencies of %s below ka = 2.1: %zu\n",
                enclosing ? "the box" : "each box", list.size());
    for (const auto& f : list)
      std::printf("  (%d,%d) nu a = %.4f  ka = %.4f\n", f.m, f.n, f.nu, ka_of_nu(f.nu));
  }
  if (mesh_only) return 0;

  // -------------------------------------------------------------------------------------------
  // 4. and 5. Per frequency: solve, compare, print.
  const auto t_setup = std::chrono::steady_clock::now();
  const std::clock_t c_setup = std::clock();
  const green::FiniteDepthGreen g0 =
      hydro::make_green<green::FiniteDepthGreen>(hydro::Frequency::from_nu(0.5, water));
  // The triangle is symmetric about x = 0 (cylinder 2 on the plane, 0 and 1 mirror twins): by
  // default it is solved on its half, irrep by irrep (hydro::SymmetricCoupledSystem; the same
  // results as the whole mesh to round-off); --symmetry none solves the whole mesh.
  std::function<Computed(double)> solve_at;
  if (symmetric) {
    using X = symmetry::ReflectionX;
    const auto half = std::make_shared<mesh::Mesh<Hex>>(symmetry::fundamental_part<X>(l.mesh));
    const auto [bodies, boxes] = symmetry::mesh_permutations<X>(l.mesh);
    const auto system = std::make_shared<hydro::SymmetricCoupledSystem<Hex, X>>(
        *half, bie::singular_model(g0), bodies, hydro::SolveStrategy::frontal, boxes);
    for (int chi = 0; chi < X::order; ++chi) (void)system->condensation_info(chi);
    std::printf("symmetry: x = 0, %d of %d nodes solved per irrep\n", half->n_nodes(), l.mesh.n_nodes());
    solve_at = [half, system, &l](double nu) { return solve(*system, l, nu); };
  } else {
    const auto system = std::make_shared<hydro::CoupledSystem<Hex>>(l.mesh, bie::singular_model(g0));
    (void)system->condensation_info();  // the frequency-independent part, done once
    std::printf("symmetry: none, %d nodes\n", l.mesh.n_nodes());
    solve_at = [system, &l](double nu) { return solve(*system, l, nu); };
  }
  const double setup_seconds = seconds_since(t_setup), setup_cpu = cpu_seconds_since(c_setup);
  std::fprintf(csv ? stderr : stdout,
               "setup (K_s condensed onto S_F and S_J, static operators): %.1f s (%.1f s CPU)\n",
               setup_seconds, setup_cpu);
  if (csv)
    std::printf("ka,layout,level,grading,quantity,body,mode,body2,mode2,heading_deg,"
                "cfebi_re,cfebi_im,ky_re,ky_im,relative_error,near_irregular\n");

  // over the frequencies with a reference and clear of irregular frequencies
  Worst worst_x, worst_a, worst_b;
  std::vector<double> frequency_seconds, frequency_cpu;
  std::string flagged;
  const int n = 3 * n_modes;
  for (const double ka : kas) {
    const double nu = ka * std::tanh(ka * depth) / radius;
    const std::string near = near_irregular(l, nu);
    const Computed c = solve_at(nu);
    frequency_seconds.push_back(c.seconds);
    frequency_cpu.push_back(c.cpu_seconds);
    const auto it = reference.find(std::round(ka * 1e9) / 1e9);
    const Reference* ref = it == reference.end() ? nullptr : &it->second;
    if (!near.empty()) {
      char s[32];
      std::snprintf(s, sizeof s, "%s%g", flagged.empty() ? "" : ", ", ka);
      flagged += s;
    }
    const bool counts = ref && near.empty();
    char at[96];
    auto tag = [&](const char* what, const std::string& e) {
      std::snprintf(at, sizeof at, "ka = %g, %s %s", ka, what, e.c_str());
      return std::string(at);
    };
    // the errors of every entry (0 without a reference)
    std::map<double, Eigen::VectorXd> ex;
    Eigen::MatrixXd ea = Eigen::MatrixXd::Zero(n, n), eb = Eigen::MatrixXd::Zero(n, n);
    double max_x = 0, max_a = 0, max_b = 0;
    if (ref) {
      for (const auto& [h, x] : ref->force) {
        Eigen::VectorXd e(n);
        for (int i = 0; i < n; ++i) {
          e(i) = relative_error(c.force.at(h), x, i);
          max_x = std::max(max_x, e(i));
          if (counts)
            worst_x.take(
                e(i), tag("X", entry_name(i) + ", heading " + std::to_string(static_cast<int>(h))));
        }
        ex[h] = e;
      }
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          ea(i, j) = relative_error(c.added_mass, ref->added_mass, i + n * j);
          eb(i, j) = relative_error(c.damping, ref->damping, i + n * j);
          max_a = std::max(max_a, ea(i, j));
          max_b = std::max(max_b, eb(i, j));
          if (counts) {
            worst_a.take(ea(i, j), tag("A", entry_name(i) + " - " + entry_name(j)));
            worst_b.take(eb(i, j), tag("B", entry_name(i) + " - " + entry_name(j)));
          }
        }
    }

    if (csv) {
      auto row = [&](const char* q, int i, int j, double h, C v, C r, double e) {
        std::printf("%.17g,%s,%d,%g,%s,%d,%d,%d,%d,%g,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n", ka,
                    l.name.c_str(), level, grading, q, i / n_modes, i % n_modes + 1,
                    j < 0 ? -1 : j / n_modes, j < 0 ? -1 : j % n_modes + 1, h, v.real(), v.imag(),
                    r.real(), r.imag(), ref ? e : -1.0, near.empty() ? 0 : 1);
      };
      for (const double h : headings_deg)
        for (int i = 0; i < n; ++i)
          row("X", i, -1, h, c.force.at(h)(i), ref ? ref->force.at(h)(i) : C(NAN),
              ref ? ex[h](i) : 0);
      for (int i = 0; i < n; ++i)
        for (int j = i; j < n; ++j) {
          row("A", i, j, -1, c.added_mass(i, j), ref ? ref->added_mass(i, j) : NAN, ea(i, j));
          row("B", i, j, -1, c.damping(i, j), ref ? ref->damping(i, j) : NAN, eb(i, j));
        }
      std::fprintf(stderr, "ka = %g: solved in %.1f s (%.1f s CPU)%s%s\n", ka, c.seconds,
                   c.cpu_seconds, near.empty() ? "" : ", near ", near.c_str());
      continue;
    }

    std::printf(
        "\nka = %g (nu a = %.4f): solved in %.1f s (%.1f s CPU), Haskind vs direct %.1e%s%s\n", ka,
        nu * radius, c.seconds, c.cpu_seconds, c.haskind,
        near.empty() ? "" : "\n  ** within 5 % of irregular frequencies of the box: ",
        near.c_str());
    if (!ref) std::printf("  (no row of the reference table at this ka)\n");
    std::printf(
        "exciting forces, heading 0 (forces / rho g A a^2, moments / rho g A a^3)\n"
        " cyl  quantity  |X| cfebi    |X| KY    rel err\n");
    for (int i = 0; i < n; ++i) {
      const C x = c.force.at(0.0)(i);
      if (ref)
        std::printf("%4d  %-8s %9.5f  %9.5f  %9.2e\n", i / n_modes,
                    mode_names[static_cast<std::size_t>(i % n_modes)], std::abs(x),
                    std::abs(ref->force.at(0.0)(i)), ex[0.0](i));
      else
        std::printf("%4d  %-8s %9.5f\n", i / n_modes,
                    mode_names[static_cast<std::size_t>(i % n_modes)], std::abs(x));
    }
    // sway and heave of every body, and two cross-body entries
    const std::vector<std::pair<int, int>> entries{{1, 1},   {2, 2},   {6, 6}, {7, 7},
                                                   {11, 11}, {12, 12}, {2, 7}, {1, 11}};
    std::printf(
        "added mass A / rho a^3, damping B / rho omega a^3\n"
        " entry                 A cfebi      A KY    rel err    B cfebi      B KY    rel err\n");
    for (const auto& [i, j] : entries) {
      const std::string name = entry_name(i) + " - " + entry_name(j);
      if (ref)
        std::printf(" %-19s %9.5f  %9.5f  %9.2e  %9.5f  %9.5f  %9.2e\n", name.c_str(),
                    c.added_mass(i, j), ref->added_mass(i, j), ea(i, j), c.damping(i, j),
                    ref->damping(i, j), eb(i, j));
      else
        std::printf(" %-19s %9.5f             %9.5f\n", name.c_str(), c.added_mass(i, j),
                    c.damping(i, j));
    }
    if (ref)
      std::printf(
          "largest relative errors at this ka (3 headings x 15 forces; 15 x 15 A and B): X %.2e  A "
          "%.2e  "
          "B %.2e\n",
          max_x, max_a, max_b);
  }

  double mean = 0, mean_cpu = 0;
  for (std::size_t i = 0; i < frequency_seconds.size(); ++i) {
    mean += frequency_seconds[i] / static_cast<double>(frequency_seconds.size());
    mean_cpu += frequency_cpu[i] / static_cast<double>(frequency_seconds.size());
  }
  const double worst = std::max({worst_x.value, worst_a.value, worst_b.value});
  {
    std::FILE* out = csv ? stderr : stdout;  // the CSV keeps stdout to itself
    std::fprintf(out,
                 "\nsummary: %s, level %d, grading %g: %d nodes, %d elements, %d on S_J; "
                 "setup %.1f s (%.1f s CPU), %.1f s per frequency (%.1f s CPU)\n",
                 l.name.c_str(), level, grading, l.mesh.n_nodes(), l.mesh.n_elements(),
                 surface.n_potential(), setup_seconds, setup_cpu, mean, mean_cpu);
    if (!flagged.empty())
      std::fprintf(out, "within 5 %% of an irregular frequency (not counted below): ka = %s\n",
                   flagged.c_str());
    std::fprintf(out,
                 "largest relative errors: X %.2e (%s)\n"
                 "                         A %.2e (%s)\n"
                 "                         B %.2e (%s)\n",
                 worst_x.value, worst_x.where.c_str(), worst_a.value, worst_a.where.c_str(),
                 worst_b.value, worst_b.where.c_str());
  }
  if (check > 0) {
    std::fprintf(csv ? stderr : stdout, "largest relative error %.3e (limit %.3e): %s\n", worst,
                 check, worst <= check ? "PASS" : "FAIL");
    return worst <= check ? 0 : 1;
  }
  return 0;
}
