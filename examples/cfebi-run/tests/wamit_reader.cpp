// wamit_reader — reads WAMIT-format numeric output files (.1 .2 .3 .4 .hst) as the WAMIT User
// Manual describes them (chapter "Output files", "Numeric output files"; docs/case-file.md
// "WAMIT-format output"), and compares them (used by the ctests of examples/cfebi-run).
//
//   wamit_reader round-trip results.json hydrostatics.csv STEM ULEN TOL
//       reads STEM.1 .2 .3 .4 .hst, undoes the scaling (ρ, g from results.json, L = ULEN) and the
//       conjugation (WAMIT's e^{+iωt} → cfebi's e^{−iωt}) and compares every value with
//       results.json (A, B, X Haskind, X direct, ξ) and hydrostatics.csv (C of the floating bodies'
//       rigid modes): |ours − theirs| ≤ TOL |theirs| for each value; checks that Mod and Pha agree
//       with Re and Im, that every row is there once and that no PER ≤ 0 row is written. When
//       results.json has the drift forces, also STEM.8 (PER BETA1 BETA2 I Mod Pha Re Im, I = 6b + 1,
//       6b + 2, 6b + 6: drift_far_field) and STEM.9 (I = 6b + 1 … 6b + 6: drift_near_field, its
//       null entries without a row), F = Re ρ g L^k, k = 1 forces, 2 moments; BETA1 = BETA2, Im = 0.
//   wamit_reader compare PUBLISHED_STEM STEM MODES TOL_MOD TOL_PHASE_DEG
//       compares STEM.3 with PUBLISHED_STEM.3 (a WAMIT run of the same geometry) at every period
//       and heading of STEM.3, for the modes MODES (comma-separated, e.g. 1,3,5): |Mod| within
//       TOL_MOD of the published |Mod| (relative) and the phase within TOL_PHASE_DEG; STEM.1's Abar
//       and Bbar within TOL_MOD at the periods of PUBLISHED_STEM.1, for the pairs of MODES that are
//       not zero; and STEM.hst's (3,3), (4,4), (5,5) within TOL_MOD of the published ones.
//
// Rows are whitespace-separated numbers; a first line that is not (WAMIT's own files carry a title
// line) is skipped. A mode is a rotation (its scaling exponent one higher) when its label in
// results.json ends in :roll, :pitch or :yaw; every other mode (generalised, combined) is scaled
// as a translation, as io/wamit.hpp does for combinations that include a translation.
// Exit code 0 when every check passes.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

using Complex = std::complex<double>;
constexpr double pi = std::numbers::pi;
int failures = 0;

void check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok) ++failures;
}

/// The rows of a numeric file; a leading title line is skipped.
std::vector<std::vector<double>> read_rows(const std::string& path, std::size_t columns)
{
  std::ifstream in(path);
  if (!in) {
    check(false, "cannot open " + path);
    return {};
  }
  std::vector<std::vector<double>> rows;
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> row;
    double x = 0;
    while (s >> x) row.push_back(x);
    const bool numeric = s.eof() && !row.empty();
    if (first && !numeric) {
      first = false;
      continue;
    }
    first = false;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!numeric || row.size() != columns) {
      check(false, path + ": a row of " + std::to_string(row.size()) + " numbers (" +
                       std::to_string(columns) + " expected): " + line);
      continue;
    }
    rows.push_back(row);
  }
  return rows;
}

std::string num(double x)
{
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", x);
  return b;
}

int rotational(const std::string& label)
{
  for (const char* r : {":roll", ":pitch", ":yaw"}) {
    const std::string s = r;
    if (label.size() > s.size() && label.compare(label.size() - s.size(), s.size(), s) == 0)
      return 1;
  }
  return 0;
}

/// Frequency index of a period (2π/ω to 1e-9), −1 if none.
int frequency_of(double period, const std::vector<double>& omega)
{
  for (std::size_t f = 0; f < omega.size(); ++f)
    if (std::abs(period - 2 * pi / omega[f]) <= 1e-9 * period) return static_cast<int>(f);
  return -1;
}

int heading_of(double beta, const std::vector<double>& headings)
{
  for (std::size_t h = 0; h < headings.size(); ++h)
    if (std::abs(beta - headings[h]) <= 1e-9 * (1 + std::abs(headings[h])))
      return static_cast<int>(h);
  return -1;
}

int round_trip(int argc, char** argv)
{
  if (argc != 7) {
    std::fprintf(stderr,
                 "usage: wamit_reader round-trip results.json hydrostatics.csv STEM ULEN TOL\n");
    return 2;
  }
  std::ifstream in(argv[2]);
  const nlohmann::json r = nlohmann::json::parse(in);
  const std::string stem = argv[4];
  const double L = std::stod(argv[5]), tol = std::stod(argv[6]);
  const double rho = r["rho"], g = r["g"];
  const std::vector<double> omega = r["omega"], headings = r["headings_deg"];
  const std::vector<std::string> modes = r["modes"];
  const int nf = static_cast<int>(omega.size()), nh = static_cast<int>(headings.size()),
            nm = static_cast<int>(modes.size());
  std::vector<int> rot;
  for (const auto& m : modes) rot.push_back(rotational(m));

  // .1: PER I J Abar Bbar; A = Abar ρ L^k, B = Bbar ρ ω L^k
  {
    const auto rows = read_rows(stem + ".1", 5);
    check(static_cast<int>(rows.size()) == nf * nm * nm,
          stem + ".1: " + std::to_string(rows.size()) + " rows, " + std::to_string(nf * nm * nm) +
              " expected (no PER <= 0 rows)");
    double worst = 0;
    std::map<std::tuple<int, int, int>, int> seen;
    for (const auto& row : rows) {
      const int f = frequency_of(row[0], omega), i = static_cast<int>(row[1]) - 1,
                j = static_cast<int>(row[2]) - 1;
      if (f < 0 || i < 0 || i >= nm || j < 0 || j >= nm) {
        check(false, stem + ".1: a row with PER " + num(row[0]) + ", I " + std::to_string(i + 1) +
                         ", J " + std::to_string(j + 1));
        continue;
      }
      ++seen[{f, i, j}];
      const double w = 2 * pi / row[0], lk = std::pow(L, 3 + rot[i] + rot[j]);
      const double a = row[3] * rho * lk, b = row[4] * rho * w * lk;
      const double a0 = r["added_mass"][f][i][j], b0 = r["damping"][f][i][j];
      for (const auto& [x, x0] : {std::pair{a, a0}, {b, b0}}) {
        const double e = x0 == 0 ? (x == 0 ? 0 : 1) : std::abs(x - x0) / std::abs(x0);
        worst = std::max(worst, e);
      }
    }
    check(static_cast<int>(seen.size()) == nf * nm * nm, stem + ".1: every (PER, I, J) once");
    check(worst <= tol,
          stem + ".1: A, B recovered to " + num(worst) + " relative (tolerance " + num(tol) + ")");
  }
  // .2, .3, .4: PER BETA I Mod Pha Re Im; cfebi's X = conj(Re + i Im) · scale
  auto complex_file = [&](const std::string& ext, const std::string& re_key,
                          const std::string& im_key, bool force) {
    const auto rows = read_rows(stem + ext, 7);
    check(static_cast<int>(rows.size()) == nf * nh * nm,
          stem + ext + ": " + std::to_string(rows.size()) + " rows, " +
              std::to_string(nf * nh * nm) + " expected");
    double worst = 0, worst_polar = 0;
    std::map<std::tuple<int, int, int>, int> seen;
    for (const auto& row : rows) {
      const int f = frequency_of(row[0], omega), h = heading_of(row[1], headings),
                i = static_cast<int>(row[2]) - 1;
      if (f < 0 || h < 0 || i < 0 || i >= nm) {
        check(false, stem + ext + ": a row with PER " + num(row[0]) + ", BETA " + num(row[1]) +
                         ", I " + std::to_string(i + 1));
        continue;
      }
      ++seen[{f, h, i}];
      const double scale = force ? rho * g * std::pow(L, 2 + rot[i]) : 1 / std::pow(L, rot[i]);
      const Complex x = std::conj(Complex(row[5], row[6])) * scale;
      const Complex x0(r[re_key][f][h][i].get<double>(), r[im_key][f][h][i].get<double>());
      worst = std::max(worst, std::abs(x0) == 0 ? std::abs(x) : std::abs(x - x0) / std::abs(x0));
      // Mod and Pha describe the same complex number as Re and Im (the phase in degrees, of the
      // e^{+iωt} value)
      const Complex polar = std::polar(row[3], row[4] * pi / 180);
      worst_polar = std::max(worst_polar,
                             std::abs(polar - Complex(row[5], row[6])) / std::max(row[3], 1e-300));
    }
    check(static_cast<int>(seen.size()) == nf * nh * nm,
          stem + ext + ": every (PER, BETA, I) once");
    check(worst <= tol, stem + ext + ": " + re_key + " recovered to " + num(worst) +
                            " relative (tolerance " + num(tol) + ")");
    check(worst_polar <= tol, stem + ext + ": Mod, Pha agree with Re, Im to " + num(worst_polar));
  };
  complex_file(".2", "excitation_haskind_re", "excitation_haskind_im", true);
  complex_file(".3", "excitation_re", "excitation_im", true);
  complex_file(".4", "motions_re", "motions_im", false);

  // .8, .9: PER BETA1 BETA2 I Mod Pha Re Im of the mean drift; F = Re ρ g L^k (k = 1, 2)
  auto drift_file = [&](const std::string& ext, const std::string& key, int per_body) {
    const auto rows = read_rows(stem + ext, 8);
    const auto& values = r[key];
    int expected = 0;
    for (const auto& f : values)
      for (const auto& h : f)
        for (const auto& v : h) expected += v.is_null() ? 0 : 1;
    check(static_cast<int>(rows.size()) == expected, stem + ext + ": " +
                                                         std::to_string(rows.size()) + " rows, " +
                                                         std::to_string(expected) + " expected");
    double worst = 0, worst_polar = 0;
    bool directions = true;
    std::map<std::tuple<int, int, int>, int> seen;
    for (const auto& row : rows) {
      const int f = frequency_of(row[0], omega), h = heading_of(row[1], headings),
                i = static_cast<int>(row[3]) - 1;
      const int b = i / 6, j = i % 6;
      const int c = per_body == 6 ? j : (j == 5 ? 2 : (j < 2 ? j : -1));
      if (f < 0 || h < 0 || i < 0 || c < 0 ||
          per_body * b + c >= static_cast<int>(values[0][0].size()) ||
          values[f][h][per_body * b + c].is_null()) {
        check(false, stem + ext + ": a row with PER " + num(row[0]) + ", BETA1 " + num(row[1]) +
                         ", I " + std::to_string(i + 1));
        continue;
      }
      directions = directions && row[2] == row[1] && row[7] == 0;
      ++seen[{f, h, i}];
      const double x = row[6] * rho * g * std::pow(L, j < 3 ? 1 : 2),
                   x0 = values[f][h][per_body * b + c].get<double>();
      worst = std::max(worst, x0 == 0 ? std::abs(x) : std::abs(x - x0) / std::abs(x0));
      worst_polar = std::max(
          worst_polar, std::abs(std::polar(row[4], row[5] * pi / 180) - Complex(row[6], row[7])) /
                           std::max(row[4], 1e-300));
    }
    check(static_cast<int>(seen.size()) == expected, stem + ext + ": every (PER, BETA, I) once");
    check(directions, stem + ext + ": BETA2 = BETA1 and Im = 0 on every row");
    check(worst <= tol, stem + ext + ": " + key + " recovered to " + num(worst) +
                            " relative (tolerance " + num(tol) + ")");
    check(worst_polar <= tol, stem + ext + ": Mod, Pha agree with Re, Im to " + num(worst_polar));
  };
  if (r.contains("drift_near_field")) {
    drift_file(".8", "drift_far_field", 3);
    drift_file(".9", "drift_near_field", 6);
  } else {
    check(!std::ifstream(stem + ".8") && !std::ifstream(stem + ".9"),
          "no .8, .9 files without the drift forces");
  }

  // .hst: I J Cbar; C = Cbar ρ g L^k against hydrostatics.csv (C33 … C56 of each floating body)
  {
    const auto rows = read_rows(stem + ".hst", 3);
    check(static_cast<int>(rows.size()) == nm * nm, stem + ".hst: " + std::to_string(rows.size()) +
                                                        " rows, " + std::to_string(nm * nm) +
                                                        " expected");
    std::map<std::pair<int, int>, double> c;
    for (const auto& row : rows) {
      const int i = static_cast<int>(row[0]) - 1, j = static_cast<int>(row[1]) - 1;
      if (i < 0 || i >= nm || j < 0 || j >= nm) continue;
      c[{i, j}] = row[2] * rho * g * std::pow(L, 2 + rot[i] + rot[j]);
    }
    std::ifstream h(argv[3]);
    std::string line;
    std::getline(h, line);  // header
    double worst = 0;
    int n_checked = 0;
    const std::pair<int, int> entries[] = {{2, 2}, {2, 3}, {2, 4}, {3, 3},
                                           {3, 4}, {3, 5}, {4, 4}, {4, 5}};
    while (std::getline(h, line)) {
      std::vector<double> cells;
      std::stringstream s(line);
      std::string cell;
      while (std::getline(s, cell, ',')) cells.push_back(std::stod(cell));
      const int b = static_cast<int>(cells[0]);
      if (cells[1] == 0) continue;  // a fixed body: no restoring
      for (std::size_t e = 0; e < 8; ++e) {
        const auto [i, j] = entries[e];
        const double c0 = cells[10 + e], x = c[{6 * b + i, 6 * b + j}];
        worst = std::max(worst, c0 == 0 ? std::abs(x) : std::abs(x - c0) / std::abs(c0));
        ++n_checked;
      }
    }
    check(n_checked > 0 && worst <= tol, stem + ".hst: C recovered to " + num(worst) +
                                             " relative over " + std::to_string(n_checked) +
                                             " entries of hydrostatics.csv (tolerance " + num(tol) +
                                             ")");
    double asym = 0;
    for (const auto& [ij, v] : c) asym = std::max(asym, std::abs(v - c[{ij.second, ij.first}]));
    std::printf("      .hst largest |C_ij - C_ji|: %s\n", num(asym).c_str());
  }
  return failures == 0 ? 0 : 1;
}

int compare(int argc, char** argv)
{
  if (argc != 7) {
    std::fprintf(stderr,
                 "usage: wamit_reader compare PUBLISHED_STEM STEM MODES TOL_MOD TOL_PHASE_DEG\n");
    return 2;
  }
  const std::string published = argv[2], stem = argv[3];
  std::vector<int> modes;
  {
    std::stringstream s(argv[4]);
    std::string m;
    while (std::getline(s, m, ',')) modes.push_back(std::stoi(m));
  }
  const double tol_mod = std::stod(argv[5]), tol_phase = std::stod(argv[6]);
  const auto theirs = read_rows(published + ".3", 7), ours = read_rows(stem + ".3", 7);
  int compared = 0;
  for (const auto& o : ours) {
    const int i = static_cast<int>(o[2]);
    if (std::find(modes.begin(), modes.end(), i) == modes.end()) continue;
    const std::vector<double>* match = nullptr;
    for (const auto& t : theirs)
      if (std::abs(t[0] - o[0]) <= 1e-5 * o[0] && std::abs(t[1] - o[1]) <= 1e-6 &&
          static_cast<int>(t[2]) == i)
        match = &t;
    if (!match) {
      check(false, "no published row for PER " + num(o[0]) + ", BETA " + num(o[1]) + ", I " +
                       std::to_string(i));
      continue;
    }
    const auto& t = *match;
    const double dmod = std::abs(o[3] - t[3]) / t[3];
    double dphase = std::remainder(o[4] - t[4], 360.0);
    char what[256];
    std::snprintf(
        what, sizeof what,
        ".3 PER %.4f BETA %g I %d: Mod %.5g vs %.5g (%.2f %%), Pha %.3f vs %.3f deg (%.3f)", o[0],
        o[1], i, o[3], t[3], 100 * dmod, o[4], t[4], dphase);
    check(dmod <= tol_mod && std::abs(dphase) <= tol_phase, what);
    ++compared;
  }
  check(compared > 0, "compared " + std::to_string(compared) + " rows of " + stem + ".3");
  // .1 at the published periods: the pairs (I, J) of MODES with a published |Abar| or |Bbar| above
  // 1e-3 of the largest (the others are zero by symmetry, WAMIT's panel noise)
  const auto one_theirs = read_rows(published + ".1", 5), one_ours = read_rows(stem + ".1", 5);
  double largest = 0;
  for (const auto& t : one_theirs) largest = std::max({largest, std::abs(t[3]), std::abs(t[4])});
  int compared_1 = 0;
  for (const auto& t : one_theirs) {
    const int i = static_cast<int>(t[1]), j = static_cast<int>(t[2]);
    if (std::find(modes.begin(), modes.end(), i) == modes.end() ||
        std::find(modes.begin(), modes.end(), j) == modes.end())
      continue;
    if (std::max(std::abs(t[3]), std::abs(t[4])) < 1e-3 * largest) continue;
    const std::vector<double>* match = nullptr;
    for (const auto& o : one_ours)
      if (std::abs(t[0] - o[0]) <= 1e-5 * t[0] && static_cast<int>(o[1]) == i &&
          static_cast<int>(o[2]) == j)
        match = &o;
    if (!match) {
      check(false, "no row of " + stem + ".1 for the published PER " + num(t[0]) + ", I " +
                       std::to_string(i) + ", J " + std::to_string(j));
      continue;
    }
    const auto& o = *match;
    const double da = std::abs(o[3] - t[3]) / std::abs(t[3]),
                 db = std::abs(o[4] - t[4]) / std::abs(t[4]);
    char what[256];
    std::snprintf(what, sizeof what,
                  ".1 PER %.4f I %d J %d: Abar %.5g vs %.5g (%.2f %%), Bbar %.5g vs %.5g (%.2f %%)",
                  o[0], i, j, o[3], t[3], 100 * da, o[4], t[4], 100 * db);
    check(da <= tol_mod && db <= tol_mod, what);
    ++compared_1;
  }
  check(compared_1 > 0, "compared " + std::to_string(compared_1) + " rows of " + stem + ".1");
  const auto hst_theirs = read_rows(published + ".hst", 3), hst_ours = read_rows(stem + ".hst", 3);
  for (int k : {3, 4, 5}) {
    double a = NAN, b = NAN;
    for (const auto& t : hst_theirs)
      if (t[0] == k && t[1] == k) b = t[2];
    for (const auto& o : hst_ours)
      if (o[0] == k && o[1] == k) a = o[2];
    char what[128];
    std::snprintf(what, sizeof what, ".hst (%d,%d): %.6g vs %.6g (%.3f %%)", k, k, a, b,
                  100 * std::abs(a - b) / std::abs(b));
    check(std::abs(a - b) <= tol_mod * std::abs(b), what);
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv)
{
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "round-trip") return round_trip(argc, argv);
  if (mode == "compare") return compare(argc, argv);
  std::fprintf(stderr, "usage: wamit_reader round-trip ... | compare ... (see the file comment)\n");
  return 2;
}
