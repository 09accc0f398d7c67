// Run:   ./10-catamaran                        the catamaran at level 1, periods 2 ... 5 s and 20 s, beam seas
//        ./10-catamaran --level 2              finer mesh (2·level + 1 elements per 45° of a column's arc)
//        ./10-catamaran --periods 2.5,3,3.5    other wave periods (s)
//        ./10-catamaran --levels 1,2,3         the convergence table: the same periods at each level
//                                              (level 2 needs more than 14 GB of memory)
//        ./10-catamaran --symmetry none        solve the whole (mirror-completed) mesh, not irrep by irrep
//        ./10-catamaran --threads 1 --memory-limit-gb 2   one frequency at a time, the frontal factors
//                                              out of core (at most 2 GiB of front in memory): for level 2
//        ./10-catamaran --headings 24          equally spaced headings over 360° (must include 90°; 1: beam seas only)
//        ./10-catamaran --axial 1              cells along the pontoons h long (default 3: up to 3 h
//                                              between the columns' cells; the hydrostatics are the same);
//                                              a list (--axial 3,2,1) solves each in turn, like --levels
//        ./10-catamaran --csv                  CSV: level,axial,period_s,omega,A33_kg,B33_kg_s,X3_re,X3_im,X3_abs,
//                                              rao_re,rao_im,rao_abs,rao_coupled_abs
//        ./10-catamaran --csv-file out.csv     the tables, and the same CSV into out.csv
//        ./10-catamaran --check 1e-3           exit code 1 if an identity or a check below exceeds 1e-3
//
// What:  the semisubmersible catamaran of Eatock Taylor & Zietsman (Fig 19, model scale, 3 m deep
//        tank): two hulls, each a submerged pontoon with four circular columns, 0.95 m apart,
//        floating freely as ONE rigid structure in beam seas. Each hull is a body in its own box
//        (mesh::semisubmersible_hull); hydro::Study finds the two mirror planes x = 0 and y = 0 of
//        the arrangement and solves a quarter of it (half of one hull) irrep by irrep. The rigid
//        structure's six modes are combined modes of the hulls' rigid modes (section 2); its
//        equations of motion are solved here from their A, B, X and the structure's mass and
//        restoring (section 4). It prints the heave added mass, damping and exciting force, the
//        heave RAO, the heave natural period, and the identities every result must pass.
//
// New idea: a rigid structure made of several bodies, by combined modes; a study solved by
//        symmetry (two planes, mirror-twin bodies) without being told.
//
// Sections: 1. dimensions; 2. the study (hulls, structure modes, headings, a stiff coupling for
//        the cross-check); 3. one sweep; 4. the structure's equations of motion; 5. identities
//        and checks; 6. the tables.
//
// Reference: R. Eatock Taylor & J. Zietsman, "Hydrodynamic loading on multi-component bodies",
//        section "Semisubmersible catamaran", Figs 19–21, Table 1 (mesh 11); F. Tasai,
//        H. Arakawa & M. Kurihara (1970), "A study of the motions of a semi submersible catamaran
//        hull in regular waves", Rep. Res. Inst. Appl. Mech., Kyushu Univ. XVII, 9–32 (the model
//        tests). docs/examples/10-catamaran.md
//        gives the dimensions chosen where Fig 19 is not legible.

#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/core/constants.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/hydro/study.hpp>
#include <cfebi/mesh/semisubmersible.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace cfebi;
using E = element::Hex20;
using C = std::complex<double>;

// ---------------------------------------------------------------------------------------------
// 1. Dimensions (metres, model scale; docs/examples/10-catamaran.md says which are read from
// Fig 19 and which are chosen): four columns of diameter 0.16 at 0.62 spacing on a pontoon 2.26
// long, 0.30 wide and 0.15 high, draft 0.30, hulls 0.95 apart centre to centre, water 3.0 deep.
constexpr double pontoon_length = 2.26, pontoon_beam = 0.30, pontoon_height = 0.15, draft = 0.30;
constexpr double column_diameter = 0.16, column_spacing = 0.62, hull_spacing = 0.95, water_depth = 3.0;
constexpr double density = 1000.0, gravity = 9.81;  // fresh water of the tank
constexpr double beam_seas = 0.5 * pi;                 // heading 90°: waves travelling along +y

mesh::SemisubmersibleHull hull_dimensions(double axial_cell_ratio)
{
  mesh::SemisubmersibleHull h;
  h.pontoon_length = pontoon_length;
  h.pontoon_beam = pontoon_beam;
  h.pontoon_height = pontoon_height;
  h.draft = draft;
  h.column_radius = 0.5 * column_diameter;
  h.column_positions = {-1.5 * column_spacing, -0.5 * column_spacing, 0.5 * column_spacing, 1.5 * column_spacing};
  h.axial_cell_ratio = axial_cell_ratio;
  return h;
}

// ---------------------------------------------------------------------------------------------
// 2. The study. Hull b (b = 0 port at y = −0.475, b = 1 starboard at y = +0.475) is a body with
// its reference point (0, y_b, 0) and the defaults of hydro::hydrostatics: mass ρV, G at the
// centre of buoyancy, inertia of the submerged volume as a homogeneous solid.
//
// The rigid structure moves every point by ξ + θ × r (r from the origin, the structure's centre
// on the waterplane). Seen from hull b at (0, y_b, 0), whose rigid modes rotate about its own
// reference point, θ × r = θ × (r − r_b) + θ × r_b, and θ × r_b = (θ_y·0 − θ_z y_b, 0, θ_x y_b)
// for r_b = (0, y_b, 0): a roll θ_x of the structure is a roll of each hull plus a heave y_b θ_x,
// a yaw θ_z a yaw of each hull plus a surge −y_b θ_z; surge, sway, heave and pitch are those of
// both hulls. So the structure's modes are the combined modes
//   surge = s0 + s1, sway = w0 + w1, heave = h0 + h1, roll = r0 + y0 h0 + r1 + y1 h1,
//   pitch = p0 + p1, yaw = yaw0 − y0 s0 + yaw1 − y1 s1,
// i.e. the columns of T (12 × 6, hull modes per structure mode), ξ_hulls = T q.
hydro::Study<E> make_study(int level, double axial, const std::vector<double>& periods, int n_headings,
                           hydro::SymmetryChoice symmetry, bool stiff_coupling)
{
  hydro::Study<E> s;
  s.water = {density, gravity, water_depth};
  const double y[2] = {-0.5 * hull_spacing, 0.5 * hull_spacing};
  mesh::ShapeOptions o;
  o.level = level;
  o.water_depth = water_depth;
  for (int b = 0; b < 2; ++b) {
    o.placement = {0.0, y[b], 0.0, b};
    hydro::Body<E> body;
    body.name = b == 0 ? "port hull" : "starboard hull";
    body.mesh = mesh::semisubmersible_hull<E>(hull_dimensions(axial), o);
    s.bodies.push_back(std::move(body));
  }
  for (double t : periods) s.frequencies.push_back(hydro::Frequency::from_period(t, s.water));
  s.headings.clear();
  if (n_headings <= 1) s.headings = {beam_seas};
  else
    for (int h = 0; h < n_headings; ++h) s.headings.push_back(2 * pi * h / n_headings);
  s.symmetry = symmetry;
  auto m = [](int b, const char* mode) { return "body" + std::to_string(b) + ":" + mode; };
  s.combined_modes = {
      {"surge", {{m(0, "surge"), 1.0}, {m(1, "surge"), 1.0}}},
      {"sway", {{m(0, "sway"), 1.0}, {m(1, "sway"), 1.0}}},
      {"heave", {{m(0, "heave"), 1.0}, {m(1, "heave"), 1.0}}},
      {"roll", {{m(0, "roll"), 1.0}, {m(0, "heave"), y[0]}, {m(1, "roll"), 1.0}, {m(1, "heave"), y[1]}}},
      {"pitch", {{m(0, "pitch"), 1.0}, {m(1, "pitch"), 1.0}}},
      {"yaw", {{m(0, "yaw"), 1.0}, {m(0, "surge"), -y[0]}, {m(1, "yaw"), 1.0}, {m(1, "surge"), -y[1]}}},
  };
  // The cross-check (option b of the docs page): the two free hulls joined by a stiff spring
  // K = k (I − T (TᵀT)⁻¹ Tᵀ), which costs no energy in a rigid motion of the structure (range T)
  // and k in any relative motion of the hulls; k = 1e6 × the largest restoring coefficient of a
  // hull. The library's own equations of motion of the 12 hull modes then give hull motions that
  // differ from the rigid structure's by O(restoring/k) = O(1e-6).
  if (stiff_coupling) {
    const hydro::ModeSet modes = hydro::study_modes(s);
    const Eigen::MatrixXd T = modes.combination<Eigen::MatrixXd>().bottomRows(6).transpose();
    const Eigen::MatrixXd P = Eigen::MatrixXd::Identity(12, 12) - T * (T.transpose() * T).inverse() * T.transpose();
    const mesh::SemisubmersibleHull h = hull_dimensions(axial);
    const double c33 = density * gravity * static_cast<double>(h.column_positions.size()) * h.column_area();
    hydro::Coupling c;
    c.body_a = 0;
    c.body_b = 1;
    c.stiffness = 1e6 * c33 * 0.5 * (P + P.transpose());
    s.couplings.push_back(c);
  }
  return s;
}

/// The structure's mode k (0 … 5) in a result: index 12 + k.
constexpr int structure(int k) { return 12 + k; }

// ---------------------------------------------------------------------------------------------
// 4. The structure's equations of motion: M_S = Tᵀ M T, C_S = Tᵀ C T from the hulls' mass and
// restoring matrices (StudyModel::motion_model, 12 × 12 about their reference points),
// [−ω²(M_S + A_S) − iω B_S + C_S] q = X_S with A_S, B_S, X_S the combined modes' own coefficients.
struct Structure {
  Eigen::MatrixXd T, mass, restoring;
};

Structure structure_matrices(const hydro::StudyModel<E>& model)
{
  Structure st;
  st.T = model.modes.combination<Eigen::MatrixXd>().bottomRows(6).transpose();
  st.mass = st.T.transpose() * model.motion_model.mass * st.T;
  st.restoring = st.T.transpose() * model.motion_model.restoring * st.T;
  return st;
}

Eigen::MatrixXcd structure_motions(const Structure& st, const hydro::FrequencyResult& r)
{
  const double w = r.omega();
  const Eigen::MatrixXd a = r.added_mass.block(12, 12, 6, 6), b = r.damping.block(12, 12, 6, 6);
  const Eigen::MatrixXcd z = (-w * w * (st.mass + a) + st.restoring).cast<C>() - C(0, w) * b.cast<C>();
  const Eigen::MatrixXcd x = r.excitation.rightCols(6).transpose();  // 6 × n_headings
  return Eigen::FullPivLU<Eigen::MatrixXcd>(z).solve(x).transpose();  // n_headings × 6
}

// ---------------------------------------------------------------------------------------------
// 5. Identities and checks of one frequency.
struct Identities {
  double symmetry_a = 0, symmetry_b = 0;  // max |A − Aᵀ| / max |A| over all 18 modes, the same for B
  double combined = 0;                    // the structure's A, B against Tᵀ A T, Tᵀ B T of the hull modes
  double haskind = 0;                     // hydro::haskind_error over all modes and headings
  double energy = -1;                     // hydro::energy_relation_error (when the headings cover 360°)
  double coupled = 0;                     // |heave RAO, stiff coupling − heave RAO, combined modes| / |RAO|
};

Identities identities(const Structure& st, const hydro::FrequencyResult& r, const Eigen::MatrixXcd& q,
                      const Eigen::MatrixXcd& hull_motions, int beam)
{
  Identities id;
  auto asym = [](const Eigen::MatrixXd& m) { return (m - m.transpose()).cwiseAbs().maxCoeff() / m.cwiseAbs().maxCoeff(); };
  id.symmetry_a = asym(r.added_mass);
  id.symmetry_b = asym(r.damping);
  const Eigen::MatrixXd a = st.T.transpose() * r.added_mass.topLeftCorner(12, 12) * st.T;
  const Eigen::MatrixXd b = st.T.transpose() * r.damping.topLeftCorner(12, 12) * st.T;
  id.combined = std::max((a - r.added_mass.block(12, 12, 6, 6)).cwiseAbs().maxCoeff() / a.cwiseAbs().maxCoeff(),
                         (b - r.damping.block(12, 12, 6, 6)).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff());
  id.haskind = hydro::haskind_error(r, 1.0);
  if (r.n_headings() > 1) id.energy = hydro::energy_relation_error(r, 1.0);
  // with the stiff coupling both hulls heave with the structure and roll ±y_b of it: their mean
  const C coupled = 0.5 * (hull_motions(beam, 2) + hull_motions(beam, 8));
  id.coupled = std::abs(coupled - q(beam, 2)) / std::abs(q(beam, 2));
  return id;
}

// ---------------------------------------------------------------------------------------------
// 3. One sweep: the study solved at one level (and axial ratio), and what the tables need.
struct Row {
  double period, omega, a33, b33;
  C x3, rao, rao_coupled;
  Identities id;
};
struct LevelResult {
  int level = 1;
  double axial = 1;
  int n_nodes = 0, n_solved = 0, n_jump = 0;
  double setup_s = 0, per_frequency_s = 0;
  double mass = 0, c33 = 0, c33_exact = 0;
  std::vector<Row> rows;
  std::string symmetry;
};

/// How the sweep runs (not what it computes): hydro::Study::threads and factor_memory_cap.
struct Resources {
  int threads = 0;
  std::size_t factor_memory_cap = 0;
};

LevelResult solve_level(int level, double axial, const std::vector<double>& periods, int n_headings,
                        hydro::SymmetryChoice symmetry, const Resources& resources)
{
  hydro::Study<E> s = make_study(level, axial, periods, n_headings, symmetry, true);
  s.threads = resources.threads;
  s.factor_memory_cap = resources.factor_memory_cap;
  const hydro::StudyModel<E> model = hydro::prepare_study(s);
  const Structure st = structure_matrices(model);
  const hydro::StudyResult r = hydro::solve_study(s, model);
  int beam = 0;
  for (std::size_t h = 0; h < s.headings.size(); ++h)
    if (std::abs(s.headings[h] - beam_seas) < 1e-12) beam = static_cast<int>(h);

  LevelResult out;
  out.level = level;
  out.axial = axial;
  out.n_nodes = r.n_nodes;
  out.n_solved = r.n_solved_nodes;
  out.n_jump = r.n_jump_nodes;
  out.setup_s = r.timing.setup_s;
  out.per_frequency_s = r.timing.sweep_s / static_cast<double>(periods.size());
  out.mass = st.mass(2, 2);
  out.c33 = st.restoring(2, 2);
  const mesh::SemisubmersibleHull h = hull_dimensions(axial);
  out.c33_exact = 2 * density * gravity * static_cast<double>(h.column_positions.size()) * h.column_area();
  out.symmetry = std::string(hydro::to_string(r.symmetry));
  for (std::size_t f = 0; f < r.results.size(); ++f) {
    const hydro::FrequencyResult& fr = r.results[f];
    const Eigen::MatrixXcd q = structure_motions(st, fr);
    Row row{periods[f], fr.omega(), fr.added_mass(structure(2), structure(2)), fr.damping(structure(2), structure(2)),
            fr.excitation(beam, structure(2)), q(beam, 2), 0.5 * (r.motions[f](beam, 2) + r.motions[f](beam, 8)),
            identities(st, fr, q, r.motions[f], beam)};
    out.rows.push_back(row);
  }
  return out;
}

/// The heave natural period: T with ω² (M33 + A33(T)) = C33, A33 interpolated linearly in T between
/// the computed periods (none if the equation has no root inside them).
double natural_period(const LevelResult& lr)
{
  std::vector<Row> rows = lr.rows;
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.period < b.period; });
  auto f = [&](const Row& r) { return r.omega * r.omega * (lr.mass + r.a33) - lr.c33; };
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
    const double f0 = f(rows[i]), f1 = f(rows[i + 1]);
    if (f0 == 0) return rows[i].period;
    if ((f0 > 0) == (f1 > 0)) continue;
    double lo = rows[i].period, hi = rows[i + 1].period;  // bisection on the interpolated equation
    for (int it = 0; it < 60; ++it) {
      const double t = 0.5 * (lo + hi), u = (t - rows[i].period) / (rows[i + 1].period - rows[i].period);
      const double a = (1 - u) * rows[i].a33 + u * rows[i + 1].a33, w = 2 * pi / t;
      ((w * w * (lr.mass + a) - lr.c33 > 0) == (f0 > 0) ? lo : hi) = t;
    }
    return 0.5 * (lo + hi);
  }
  return -1;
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
  std::vector<int> levels{1};
  std::vector<double> periods{2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 20.0};
  bool csv = false;
  const char* csv_file = nullptr;
  double check = -1;
  std::vector<double> axials{3.0};
  int n_headings = 24;
  hydro::SymmetryChoice symmetry = hydro::SymmetryChoice::automatic;
  Resources resources;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--csv")) csv = true;
    else if (!std::strcmp(argv[i], "--csv-file") && i + 1 < argc) csv_file = argv[++i];
    else if (!std::strcmp(argv[i], "--level") && i + 1 < argc) levels = {std::atoi(argv[++i])};
    else if (!std::strcmp(argv[i], "--levels") && i + 1 < argc) {
      levels.clear();
      for (double l : parse_list(argv[++i])) levels.push_back(static_cast<int>(l));
    } else if (!std::strcmp(argv[i], "--periods") && i + 1 < argc) periods = parse_list(argv[++i]);
    else if (!std::strcmp(argv[i], "--headings") && i + 1 < argc) n_headings = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--axial") && i + 1 < argc) axials = parse_list(argv[++i]);
    else if (!std::strcmp(argv[i], "--check") && i + 1 < argc) check = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) {
      resources.threads = std::atoi(argv[++i]);
      if (resources.threads < 0) {
        std::fprintf(stderr, "--threads %d: must be 0 (one per core) or positive\n", resources.threads);
        return 2;
      }
    } else if (!std::strcmp(argv[i], "--memory-limit-gb") && i + 1 < argc) {
      const double gb = std::atof(argv[++i]);
      if (!(gb > 0) || !(gb <= 1e6)) {
        std::fprintf(stderr, "--memory-limit-gb %s: must be a positive number of GiB\n", argv[i]);
        return 2;
      }
      resources.factor_memory_cap = static_cast<std::size_t>(gb * 1073741824.0);
    } else if (!std::strcmp(argv[i], "--symmetry") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (v == "none") symmetry = hydro::SymmetryChoice::none;
      else if (v == "auto") symmetry = hydro::SymmetryChoice::automatic;
      else {
        std::fprintf(stderr, "--symmetry takes auto or none, not %s\n", v.c_str());
        return 2;
      }
    } else {
      std::fprintf(stderr,
                   "usage: %s [--level N | --levels a,b,...] [--periods a,b,...] [--headings n] [--axial r] "
                   "[--symmetry auto|none] [--threads n] [--memory-limit-gb g] [--csv] [--csv-file path] [--check rel]\n",
                   argv[0]);
      return 2;
    }
  }
  if (n_headings > 1 && n_headings % 4 != 0) {
    std::fprintf(stderr, "--headings %d: must be 1 or a multiple of 4 (so that 90° is one of them)\n", n_headings);
    return 2;
  }

  if (!csv) {
    const mesh::SemisubmersibleHull h = hull_dimensions(axials.front());
    std::printf("semisubmersible catamaran (Eatock Taylor & Zietsman Fig 19), model scale, water depth %.2f m\n"
                "two hulls at y = ±%.3f m: pontoon %.2f x %.2f x %.2f m, draft %.2f m, 4 columns of diameter %.2f m "
                "at x = ±%.2f, ±%.2f m\n"
                "each hull: V = %.5f m^3, A_w = %.5f m^2; the structure: mass %.2f kg (ρV), C33 = %.1f N/m (ρ g A_w)\n",
                water_depth, 0.5 * hull_spacing, pontoon_length, pontoon_beam, pontoon_height, draft, column_diameter,
                0.5 * column_spacing, 1.5 * column_spacing, h.volume(), 4 * h.column_area(), 2 * density * h.volume(),
                2 * density * gravity * 4 * h.column_area());
    // the boxes' irregular frequencies (automatic box: L_p/2 + B_p/2 along, B_p across, T + B_p/2 deep)
    const bie::Box box{0.0, 0.5 * hull_spacing, 0.5 * (pontoon_length + pontoon_beam), pontoon_beam,
                       draft + 0.5 * pontoon_beam, false};
    const auto irr = bie::irregular_frequencies(box, 40.0);
    if (!irr.empty())
      std::printf("each box %.2f x %.2f x %.2f m: lowest irregular frequency nu = %.2f 1/m (omega %.2f rad/s, "
                  "period %.2f s), above every period asked for if the shortest is longer\n",
                  2 * box.half_x, 2 * box.half_y, box.depth, irr.front().nu, std::sqrt(irr.front().nu * gravity),
                  2 * pi / std::sqrt(irr.front().nu * gravity));
  }
  bool pass = true;
  std::vector<LevelResult> results;
  std::FILE* table = csv ? stdout : csv_file ? std::fopen(csv_file, "w") : nullptr;
  if (csv_file && !table) {
    std::fprintf(stderr, "cannot write %s\n", csv_file);
    return 2;
  }
  if (table) std::fprintf(table, "level,axial,period_s,omega,A33_kg,B33_kg_s,X3_re,X3_im,X3_abs,rao_re,rao_im,rao_abs,rao_coupled_abs\n");
  for (int level : levels)
    for (double axial : axials) {
    results.push_back(solve_level(level, axial, periods, n_headings, symmetry, resources));
    const LevelResult& lr = results.back();
    if (table) {
      for (const Row& r : lr.rows)
        std::fprintf(table, "%d,%g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", level, axial, r.period, r.omega,
                    r.a33, r.b33, r.x3.real(), r.x3.imag(), std::abs(r.x3), r.rao.real(), r.rao.imag(), std::abs(r.rao),
                    std::abs(r.rao_coupled));
      std::fflush(table);
    }
    if (csv) continue;
    // -- 6. the tables
    const double rho_v = lr.mass, rho_g_aw = lr.c33;
    std::printf("\nlevel %d, axial cell ratio %g (symmetry %s): %d nodes in the whole problem, %d solved per irrep, "
                "%d on S_J; setup %.1f s, %.1f s per frequency (%zu headings)\n",
                level, axial, lr.symmetry.c_str(), lr.n_nodes, lr.n_solved, lr.n_jump, lr.setup_s, lr.per_frequency_s,
                n_headings <= 1 ? std::size_t{1} : static_cast<std::size_t>(n_headings));
    std::printf("C33 of the mesh %.4f N/m, closed form %.4f N/m (rel %.1e)\n", lr.c33, lr.c33_exact,
                std::abs(lr.c33 - lr.c33_exact) / lr.c33_exact);
    std::printf("\nheave of the structure, beam seas (heading 90°), per unit wave amplitude\n"
                "  T s  omega   A33 kg  A33/ρV  B33 kg/s  B33/(ρVω)   |X3| N/m  |X3|/ρgAw  |ξ3| m/m  phase°\n");
    for (const Row& r : lr.rows)
      std::printf("%5.2f %6.3f %8.2f %7.4f %9.3f %10.5f %10.3f %10.5f %9.4f %7.1f\n", r.period, r.omega, r.a33,
                  r.a33 / rho_v, r.b33, r.b33 / (rho_v * r.omega), std::abs(r.x3), std::abs(r.x3) / rho_g_aw,
                  std::abs(r.rao), std::arg(r.rao) * 180 / pi);
    const double tn = natural_period(lr);
    if (tn > 0) std::printf("heave natural period (ω² (ρV + A33(T)) = C33, A33 interpolated in T): %.3f s\n", tn);
    else std::printf("heave natural period: not inside the periods computed\n");
    std::printf("\nidentities (max over all 18 modes: 12 hull modes, 6 of the structure)\n"
                "  T s   |A-At|/|A|  |B-Bt|/|B|  combined  Haskind   energy   coupled\n");
    for (const Row& r : lr.rows) {
      std::printf("%5.2f %11.1e %11.1e %9.1e %8.1e ", r.period, r.id.symmetry_a, r.id.symmetry_b, r.id.combined,
                  r.id.haskind);
      if (r.id.energy >= 0) std::printf("%8.1e ", r.id.energy);
      else std::printf("%8s ", "-");
      std::printf("%9.1e\n", r.id.coupled);
    }
    std::printf("combined: the structure's A, B against Tᵀ A T, Tᵀ B T of the hull modes; energy: B against the\n"
                "far-field energy relation over the headings; coupled: heave RAO of two hulls joined by a stiff spring\n"
                "against that of the rigid structure (expected O(1e-6), the spring's compliance)\n");
    }

  // -- the convergence table over the levels
  if (!csv && results.size() > 1) {
    std::printf("\nconvergence (heave of the structure, beam seas): relative change from the level before\n"
                "level axial  nodes whole  per irrep   S_J  setup s  s/freq   T s     A33     B33    |X3|    |ξ3|\n");
    for (std::size_t l = 0; l < results.size(); ++l)
      for (std::size_t f = 0; f < results[l].rows.size(); ++f) {
        const Row& r = results[l].rows[f];
        std::printf("%5d %5g %12d %10d %5d %8.1f %7.1f %5.2f", results[l].level, results[l].axial, results[l].n_nodes, results[l].n_solved,
                    results[l].n_jump, results[l].setup_s, results[l].per_frequency_s, r.period);
        if (l == 0) {
          std::printf("       -       -       -       -\n");
          continue;
        }
        const Row& p = results[l - 1].rows[f];
        std::printf(" %7.1e %7.1e %7.1e %7.1e\n", std::abs(r.a33 - p.a33) / std::abs(r.a33),
                    std::abs(r.b33 - p.b33) / std::abs(r.b33), std::abs(std::abs(r.x3) - std::abs(p.x3)) / std::abs(r.x3),
                    std::abs(r.rao - p.rao) / std::abs(r.rao));
      }
  }

  // -- the check: every identity of every level and frequency within `check`; the mesh's C33 within
  // `check` of the closed form; and, over three or more meshes (levels or axial ratios, coarse to
  // fine), each must be nearer the finest than the one before (A33, B33, |X3| at every period).
  if (check > 0) {
    double worst = 0;
    for (const LevelResult& lr : results) {
      worst = std::max(worst, std::abs(lr.c33 - lr.c33_exact) / lr.c33_exact);
      for (const Row& r : lr.rows)
        worst = std::max({worst, r.id.symmetry_a, r.id.symmetry_b, r.id.combined, r.id.haskind, r.id.energy, r.id.coupled});
    }
    // each mesh nearer the last (finest) than the one before: |q_l − q_last| shrinks with l
    bool converging = true;
    const LevelResult& finest = results.back();
    for (std::size_t l = 1; l + 1 < results.size(); ++l)
      for (std::size_t f = 0; f < periods.size(); ++f) {
        const Row &a = results[l - 1].rows[f], &b = results[l].rows[f], &z = finest.rows[f];
        converging = converging && std::abs(b.a33 - z.a33) <= std::abs(a.a33 - z.a33) &&
                     std::abs(b.b33 - z.b33) <= std::abs(a.b33 - z.b33) &&
                     std::abs(std::abs(b.x3) - std::abs(z.x3)) <= std::abs(std::abs(a.x3) - std::abs(z.x3));
      }
    pass = worst <= check && converging;
    std::printf("largest identity error %.3e (limit %.3e)%s: %s\n", worst, check,
                results.size() > 2 ? (converging ? ", each mesh nearer the finest than the one before"
                                              : ", a mesh is NOT nearer the finest than the one before")
                                   : "",
                pass ? "PASS" : "FAIL");
  }
  if (table && table != stdout) std::fclose(table);
  return pass ? 0 : 1;
}
