// Run:   ./06-cylinder-array                   two cylinders at (±2, 0), d/a = 1, ka = 0.3 ... 2 (level 1)
//        ./06-cylinder-array --square          four cylinders at (±2, ±2)
//        ./06-cylinder-array --depth 2         water depth d/a = 2
//        ./06-cylinder-array --level 2         finer mesh (elements per 45° of arc = 2·level + 1)
//        ./06-cylinder-array --ka 0.5,1.0      other frequencies (k the wavenumber, k tanh kd = ω²/g)
//        ./06-cylinder-array --heading-deg 30  incident wave direction (0: along +x)
//        ./06-cylinder-array --csv             CSV: ka,cylinder,x,y,quantity,cfebi_re,cfebi_im,
//                                              exact_re,exact_im,relative_error,alone_abs
//        ./06-cylinder-array --check 2e-3      exit code 1 if any relative error exceeds 2e-3
//        ./06-cylinder-array --reference-check tests/data/linton_evans.csv
//                                              only the exact solution of section 1, row by row
//                                              against the Python script's table (no mesh)
//
// What:  several bodies in one coupled solve. N bottom-mounted vertical cylinders of radius
//        a = 1 stand on the seabed and pierce the free surface; a regular wave of unit amplitude
//        comes in. Each cylinder is meshed in its own box (mesh::bottom_mounted_cylinder with
//        ShapeOptions::placement), the meshes are joined (mesh::combine), and ONE system couples
//        the finite elements around every cylinder with the boundary integral on all the boxes
//        (finite-depth Green's function): the wave scattered by one cylinder reaches the others
//        through the integral. The exciting forces are compared with the exact multiple-
//        scattering solution (Linton & Evans 1990), computed here in a few dozen lines, and with
//        the force on the same cylinder standing alone: the difference is the interaction.
//
// New idea: a multi-body mesh: BoundaryTag::body ids number the bodies, solve_frequency returns
//        6 modes per body; a box per body instead of one box around everything.
//
// Sections: 1. the exact solution (integer-order Bessel functions by recurrence, the scattering
//        system); 2. the array and its mesh; 3. one frequency; 4. the table; 5. the reference check.
//        README.md beside this file has the mathematics and the real output.
//
// Reference: C. M. Linton & D. V. Evans, "The interaction of waves with arrays of vertical
//        circular cylinders", J. Fluid Mech. 215 (1990) 549–569; docs/theory.md, "Arrays of
//        bottom-mounted cylinders" (the formulas used in section 1, cfebi's conventions).

#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/core/constants.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/mesh/shapes.hpp>
#include <cfebi/special/bessel.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

using namespace cfebi;
using C = std::complex<double>;
constexpr C I{0.0, 1.0};
constexpr double radius = 1.0;  // a: every length is in units of a, forces of ρgAa², moments of ρgAa³

// ---------------------------------------------------------------------------------------------
// 1. The exact solution (docs/theory.md, "Arrays of bottom-mounted cylinders").
//
// Bessel functions J_n(x), Y_n(x), n = 0 ... n_max, x > 0, from cfebi::special's orders 0 and 1.
// Y_n: forward recurrence Y_{n+1} = (2n/x) Y_n − Y_{n−1}, stable because Y_n grows with n.
// J_n: the same recurrence run forward loses J_n once n > x (J_n falls like (x/2)^n/n! and the
// recurrence amplifies the Y-like rounding), so it is run BACKWARD (Miller) from an order L far
// above n_max and x, starting from (J_{L+1}, J_L) = (0, 1): the decaying solution dominates going
// down, the ratios J_n/J_{n+1} come out right, and one known value (J0 or J1, whichever is
// larger, from special::bessel_j0_y0/j1_y1) fixes the scale. Measured against mpmath for
// x = 0.2 ... 12.4 (every argument ka, kR used here) and n ≤ 40: J_n within 2.5e-15, Y_n within
// 2.8e-15 (relative where n ≥ x, relative to √(J_n² + Y_n²) below); the forces built on them match
// the Python script's table to 1.8e-15 (section 5).
struct BesselJY {
  std::vector<double> j, y;  // index n = 0 ... n_max
  double x = 0;

  BesselJY(int n_max, double x_) : j(n_max + 2), y(n_max + 2), x(x_)
  {
    const int n_top = n_max + 1;  // one more order for the derivatives
    double j0, y0, j1, y1;
    special::bessel_j0_y0(x, j0, y0);
    special::bessel_j1_y1(x, j1, y1);
    y[0] = y0;
    y[1] = y1;
    for (int n = 1; n < n_top; ++n) y[n + 1] = 2.0 * n / x * y[n] - y[n - 1];

    // start order: J_L/J_{n_top} ≈ (x/2)^{L−n_top} n_top!/L! must be far below 1e-16
    const int big = std::max(n_top, static_cast<int>(x) + 1);
    const int L = big + 20 + static_cast<int>(std::sqrt(160.0 * big));
    double above = 0.0, here = 1.0;  // J_{n+1}, J_n (unnormalised)
    for (int n = L; n >= 1; --n) {
      if (n <= n_top) j[n] = here;
      const double below = 2.0 * n / x * here - above;  // J_{n−1}
      above = here;
      here = below;
      if (std::abs(here) > 1e250) {  // rescale: the values grow by many decades going down
        above *= 1e-250;
        here *= 1e-250;
        for (int m = n; m <= n_top; ++m) j[m] *= 1e-250;
      }
    }
    j[0] = here;
    const double scale = std::abs(j0) > std::abs(j1) ? j0 / j[0] : j1 / j[1];
    for (double& v : j) v *= scale;
  }
  // orders of either sign: Z_{−n} = (−1)^n Z_n for Z = J, Y
  double sign(int n) const { return n < 0 && (-n) % 2 == 1 ? -1.0 : 1.0; }
  double J(int n) const { return sign(n) * j[std::abs(n)]; }
  C H(int n) const { return sign(n) * C(j[std::abs(n)], y[std::abs(n)]); }  // H_n⁽¹⁾ = J_n + iY_n
  double J_prime(int n) const { return 0.5 * (J(n - 1) - J(n + 1)); }       // Z_n' = (Z_{n−1} − Z_{n+1})/2
  C H_prime(int n) const { return 0.5 * (H(n - 1) - H(n + 1)); }
};

/// The four nonzero exciting forces of a bottom-mounted cylinder and their mode in cfebi's six
/// (surge, sway, heave, roll, pitch, yaw); heave and yaw vanish (vertical walls, circular).
struct Quantity {
  const char* name;
  int mode;
  bool moment;
};
constexpr std::array<Quantity, 4> quantities{
    {{"surge", 0, false}, {"sway", 1, false}, {"roll", 3, true}, {"pitch", 4, true}}};

using Centres = std::vector<std::array<double, 2>>;
using Forces = std::vector<std::array<C, 4>>;  // per cylinder: surge, sway, roll, pitch

/// The multiple-scattering system truncated to |n| ≤ M, solved for the coefficients A_n^j, and the
/// forces from A_{±1}^j. ka: wavenumber × a; d: depth / a; beta: heading.
Forces exact_forces_truncated(double ka, double d, const Centres& c, double beta, int M)
{
  const int N = static_cast<int>(c.size()), size = 2 * M + 1;
  const double k = ka / radius;
  const BesselJY at_a(M + 1, k * radius);
  Eigen::VectorXcd Z(size);  // Z_n = J_n'(ka)/H_n'(ka) at index n + M, the same for every cylinder
  for (int n = -M; n <= M; ++n) Z(n + M) = at_a.J_prime(n) / at_a.H_prime(n);
  // Diagonal scaling s_n = (ka/2)^|n|/|n|! (about |J_n(ka)|): unknowns s_n A_n, rows times s_m.
  // Unscaled, the entries span hundreds of decades and the forces drift as M grows (theory.md).
  Eigen::VectorXd s(size);
  for (int n = -M; n <= M; ++n) s(n + M) = std::pow(ka / 2, std::abs(n)) / std::tgamma(std::abs(n) + 1.0);

  Eigen::MatrixXcd S = Eigen::MatrixXcd::Identity(N * size, N * size);
  Eigen::VectorXcd rhs(N * size);
  for (int j = 0; j < N; ++j) {
    const auto [xj, yj] = c[static_cast<std::size_t>(j)];
    const C incident_phase = std::exp(I * k * (xj * std::cos(beta) + yj * std::sin(beta)));  // I_j
    for (int m = -M; m <= M; ++m)
      rhs(j * size + m + M) = -incident_phase * std::pow(I, m) * std::exp(-I * (m * beta)) * s(m + M);
    for (int l = 0; l < N; ++l) {
      if (l == j) continue;
      const auto [xl, yl] = c[static_cast<std::size_t>(l)];
      const double R = std::hypot(xj - xl, yj - yl), alpha = std::atan2(yj - yl, xj - xl);  // c_j − c_l
      const BesselJY at_R(2 * M, k * R);
      // Graf: the field of cylinder l, H_n(k r_l) e^{inθ_l}, seen from c_j
      for (int m = -M; m <= M; ++m)
        for (int n = -M; n <= M; ++n)
          S(j * size + m + M, l * size + n + M) =
              at_R.H(n - m) * std::exp(I * ((n - m) * alpha)) * Z(n + M) * s(m + M) / s(n + M);
    }
  }
  const Eigen::VectorXcd v = S.partialPivLu().solve(rhs);

  // X_surge = 2iρg tanh(kd)(A_1 − A_−1)/(k² H_1'(ka)), X_sway = −2ρg tanh(kd)(A_1 + A_−1)/(k² H_1'(ka));
  // moments about the seabed point: roll = −sway m_z/f_z, pitch = surge m_z/f_z.
  const double kd = k * d, fz = std::tanh(kd) / k;
  const double mz = (kd * std::sinh(kd) + 1 - std::cosh(kd)) / (k * k * std::cosh(kd));
  const C hp = at_a.H_prime(1);
  Forces X(static_cast<std::size_t>(N));
  for (int j = 0; j < N; ++j) {
    const C a1 = v(j * size + M + 1) / s(M + 1);
    const C am1 = v(j * size + M - 1) / s(M - 1);
    const C surge = 2.0 * I * fz * (a1 - am1) / (k * hp), sway = -2.0 * fz * (a1 + am1) / (k * hp);
    X[static_cast<std::size_t>(j)] = {surge, sway, -sway * mz / fz, surge * mz / fz};
  }
  return X;
}

/// The same, converged in the truncation: M raised by 2 until no force moves by 1e-13 of the largest.
Forces exact_forces(double ka, double d, const Centres& c, double beta)
{
  Forces X = exact_forces_truncated(ka, d, c, beta, 4);
  for (int M = 6; M <= 50; M += 2) {
    const Forces X2 = exact_forces_truncated(ka, d, c, beta, M);
    double change = 0, largest = 0;
    for (std::size_t j = 0; j < X.size(); ++j)
      for (std::size_t q = 0; q < 4; ++q) {
        change = std::max(change, std::abs(X2[j][q] - X[j][q]));
        largest = std::max(largest, std::abs(X2[j][q]));
      }
    X = X2;
    if (change < 1e-13 * largest) return X;
  }
  std::fprintf(stderr, "warning: the exact solution did not converge by M = 50 (ka = %g)\n", ka);
  return X;
}

// ---------------------------------------------------------------------------------------------
// 5. The reference check: every row of tests/data/linton_evans.csv (both arrays, d/a = 1 and 2,
// ka = 0.2 ... 2.2, headings 0 and 30°), the forces and the lone-cylinder surge and sway, against
// section 1. The difference is measured relative to the largest force (moment) of its group.
int reference_check(const char* path, double limit)
{
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "cannot open %s\n", path);
    return 2;
  }
  std::string line;
  std::getline(in, line);
  std::map<std::string, std::size_t> col;
  {
    std::stringstream h(line);
    std::string name;
    for (std::size_t i = 0; std::getline(h, name, ','); ++i) col[name] = i;
  }
  // group the rows by (config, depth, ka, heading): one exact solve per group
  std::map<std::tuple<double, double, double, double>, std::vector<std::vector<double>>> groups;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream r(line);
    std::string item;
    while (std::getline(r, item, ',')) row.push_back(std::stod(item));
    groups[{row[col.at("config")], row[col.at("d_over_a")], row[col.at("ka")], row[col.at("heading")]}].push_back(row);
  }
  auto value = [&](const std::vector<double>& row, const std::string& name) {
    return C(row[col.at(name + "_re")], row[col.at(name + "_im")]);
  };
  double worst = 0;
  std::size_t n_rows = 0;
  for (const auto& [key, rows] : groups) {
    const auto [config, d, ka, beta] = key;
    Centres c(rows.size());
    for (const auto& row : rows)
      c[static_cast<std::size_t>(row[col.at("cyl")])] = {row[col.at("x")], row[col.at("y")]};
    const Forces X = exact_forces(ka, d, c, beta);
    double force_max = 0, moment_max = 0, diff_force = 0, diff_moment = 0;
    for (const auto& row : rows) {
      const auto j = static_cast<std::size_t>(row[col.at("cyl")]);
      for (std::size_t q = 0; q < 4; ++q) {
        const C ref = value(row, quantities[q].name);
        double& largest = quantities[q].moment ? moment_max : force_max;
        largest = std::max(largest, std::abs(ref));
        double& diff = quantities[q].moment ? diff_moment : diff_force;
        diff = std::max(diff, std::abs(X[j][q] - ref));
      }
      const Forces alone = exact_forces(ka, d, {c[j]}, beta);
      diff_force = std::max({diff_force, std::abs(alone[0][0] - value(row, "alone_surge")),
                             std::abs(alone[0][1] - value(row, "alone_sway"))});
      ++n_rows;
    }
    worst = std::max({worst, diff_force / force_max, diff_moment / moment_max});
  }
  std::printf("%zu rows in %zu groups of %s: largest difference %.2e of the largest force or moment of the group "
              "(limit %.1e): %s\n",
              n_rows, groups.size(), path, worst, limit, worst <= limit ? "PASS" : "FAIL");
  return worst <= limit ? 0 : 1;
}

std::vector<double> parse_list(const char* s)
{
  std::vector<double> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) v.push_back(std::stod(item));
  return v;
}

double seconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv)
{
  int level = 1;
  bool csv = false, square = false;
  double check = -1, depth = 1.0, heading_deg = 0.0;
  const char* reference = nullptr;
  std::vector<double> kas{0.3, 0.6, 1.0, 1.3, 1.7, 2.0};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--csv")) csv = true;
    else if (!std::strcmp(argv[i], "--square")) square = true;
    else if (!std::strcmp(argv[i], "--level") && i + 1 < argc) level = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--depth") && i + 1 < argc) depth = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--ka") && i + 1 < argc) kas = parse_list(argv[++i]);
    else if (!std::strcmp(argv[i], "--heading-deg") && i + 1 < argc) heading_deg = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--check") && i + 1 < argc) check = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--reference-check") && i + 1 < argc) reference = argv[++i];
    else {
      std::fprintf(stderr,
                   "usage: %s [--square] [--depth d] [--level N] [--ka a,b,...] [--heading-deg deg] [--csv] "
                   "[--check rel] [--reference-check linton_evans.csv]\n",
                   argv[0]);
      return 2;
    }
  }
  if (reference) return reference_check(reference, 1e-10);

  // -------------------------------------------------------------------------------------------
  // 2. The array: one mesh per cylinder in its own box (3a × 3a to the seabed, the shape's
  // default), placed at its centre with its body id, then joined. Box j is needed only to know
  // its irregular frequencies: the array has no symmetry about a box's planes, so all classes count.
  const Centres centres = square ? Centres{{2.0, 2.0}, {-2.0, 2.0}, {-2.0, -2.0}, {2.0, -2.0}}
                                 : Centres{{-2.0, 0.0}, {2.0, 0.0}};
  const double beta = heading_deg * pi / 180.0;
  mesh::ShapeOptions options;
  options.level = level;
  options.water_depth = depth;
  std::vector<mesh::BodyMesh<element::Hex20>> parts;
  std::vector<bie::Box> boxes;
  std::vector<mesh::Point3> reference_points;  // moments about each cylinder's seabed point
  for (std::size_t j = 0; j < centres.size(); ++j) {
    const auto [x, y] = centres[j];
    options.placement = {x, y, 0.0, static_cast<int>(j)};
    parts.push_back(mesh::bottom_mounted_cylinder<element::Hex20>(radius, options));
    const auto& b = parts.back().box;
    boxes.push_back({0.5 * (b.x_min + b.x_max), 0.5 * (b.y_min + b.y_max), 0.5 * (b.x_max - b.x_min),
                     0.5 * (b.y_max - b.y_min), depth, true});
    reference_points.push_back({x, y, -depth});
  }
  const auto m = mesh::combine(parts);
  const hydro::WaveConditions water{1.0, 1.0, depth};  // ρ = g = 1, unit amplitude: X is already non-dimensional
  if (!csv) {
    std::printf("%zu bottom-mounted cylinders a = 1 (%s), d/a = %g, heading %g deg, level %d: %d nodes, %d elements\n",
                centres.size(), square ? "square at (±2, ±2)" : "pair at (±2, 0)", depth, heading_deg, level,
                m.n_nodes(), m.n_elements());
    std::printf("boxes %g a x %g a to the seabed; their first irregular frequencies nu a =", 2 * boxes[0].half_x,
                2 * boxes[0].half_y);
    for (const auto& f : bie::irregular_frequencies(boxes[0], 3.0)) std::printf(" %.3f (%d,%d)", f.nu, f.m, f.n);
    std::printf("\n");
  }

  // -------------------------------------------------------------------------------------------
  // 3. and 4. Per frequency: the coupled solve, the exact values, the lone cylinders; the table.
  double worst = 0;
  std::string worst_at;
  if (csv) std::printf("ka,cylinder,x,y,quantity,cfebi_re,cfebi_im,exact_re,exact_im,relative_error,alone_abs\n");
  std::unique_ptr<hydro::CoupledSystem<element::Hex20>> system;  // assembled once, at the first frequency
  for (double ka : kas) {
    const double nu = ka * std::tanh(ka * depth);  // ν a = ω²a/g
    bool near = false;
    for (const auto& box : boxes) near = near || !bie::near_irregular_frequencies(box, nu, 0.05).empty();
    if (near) {
      std::fprintf(stderr, "ka = %g (nu a = %.4f) is within 5 %% of an irregular frequency of the boxes: skipped\n",
                   ka, nu);
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const green::FiniteDepthGreen g(nu, depth);
    if (!system) system = std::make_unique<hydro::CoupledSystem<element::Hex20>>(m, bie::singular_model(g));
    const auto r = hydro::solve_frequency(*system, g, hydro::Frequency::from_nu(nu, water), {beta}, hydro::ModeSet(reference_points));
    const double seconds = seconds_since(t0);

    const Forces exact = exact_forces(ka, depth, centres, beta);
    // relative error |X − X_exact| / max(|X_exact|, 1 % of the largest |X_exact| of its kind, forces
    // or moments, at this ka); a component that vanishes exactly (sway and roll of the pair at
    // heading 0, by the mirror symmetry y → −y) is measured against the largest of its kind
    double force_max = 0, moment_max = 0;
    for (const auto& row : exact)
      for (std::size_t q = 0; q < 4; ++q) {
        double& largest = quantities[q].moment ? moment_max : force_max;
        largest = std::max(largest, std::abs(row[q]));
      }
    if (!csv)
      std::printf("\nka = %.3g (nu a = %.4f): solved in %.1f s, Haskind relation %.1e\n"
                  " cyl      x      y  quantity   |X| cfebi   |X| exact    rel err  |X| alone\n",
                  ka, nu, seconds, hydro::haskind_error(r, 1.0));
    double vanishing = 0;  // the largest cfebi value of a component that is zero exactly, over its kind's largest
    std::string vanishing_names;
    for (std::size_t j = 0; j < centres.size(); ++j) {
      const Forces alone = exact_forces(ka, depth, {centres[j]}, beta);
      for (std::size_t q = 0; q < 4; ++q) {
        const C x = r.excitation(0, 6 * static_cast<int>(j) + quantities[q].mode), ref = exact[j][q];
        const double largest = quantities[q].moment ? moment_max : force_max;
        const bool zero = std::abs(ref) < 1e-12 * largest;
        const double e = std::abs(x - ref) / (zero ? largest : std::max(std::abs(ref), 0.01 * largest));
        if (e > worst) {
          char where[80];
          std::snprintf(where, sizeof where, "ka = %g, cylinder %zu, %s", ka, j, quantities[q].name);
          worst_at = where;
          worst = e;
        }
        if (csv)
          std::printf("%.17g,%zu,%g,%g,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", ka, j, centres[j][0], centres[j][1],
                      quantities[q].name, x.real(), x.imag(), ref.real(), ref.imag(), e, std::abs(alone[0][q]));
        else if (zero) {  // the table shows only their largest error
          vanishing = std::max(vanishing, e);
          if (vanishing_names.find(quantities[q].name) == std::string::npos)
            vanishing_names += std::string(vanishing_names.empty() ? "" : ", ") + quantities[q].name;
        } else
          std::printf("%4zu %6.1f %6.1f  %-8s %11.6f %11.6f %10.2e %10.6f\n", j, centres[j][0], centres[j][1],
                      quantities[q].name, std::abs(x), std::abs(ref), e, std::abs(alone[0][q]));
      }
    }
    if (!csv && !vanishing_names.empty())
      std::printf("%s: zero by symmetry; cfebi's are within %.1e of the largest of their kind\n",
                  vanishing_names.c_str(), vanishing);
  }
  if (!csv && !worst_at.empty()) std::printf("\nlargest relative error %.2e (%s)\n", worst, worst_at.c_str());
  if (check > 0) {
    std::printf("largest relative error %.3e (limit %.3e): %s\n", worst, check, worst <= check ? "PASS" : "FAIL");
    return worst <= check ? 0 : 1;
  }
  return 0;
}
