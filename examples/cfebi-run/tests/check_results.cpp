// check_results — checks a cfebi-run results.json (used by the ctests of examples/cfebi-run).
//
//   check_results results.json --frequencies N --headings H --bodies B
//                 [--hemisphere RADIUS TOL KA A33 B33 A11 B11]...   Hulme (1982) non-dimensional values
//                 [--symmetric TOL]   |A − Aᵀ|, |B − Bᵀ| ≤ TOL · their largest entry
//                 [--haskind TOL]     |X − X_Haskind| ≤ TOL · max |X| per frequency and heading
//                 [--axisymmetric TOL] X_surge(β) = X_surge(0) cos β, X_sway(β) = X_surge(0) sin β,
//                                      X_heave(β) = X_heave(0) (a body of revolution about z)
//                 [--long-wave motions.csv RADIUS TOL]  at the lowest k: heave ξ3 = 1 ± TOL, pitch ξ5 = −ik ± 5 TOL k
//                 [--table CSV CASE RADIUS TOL]  A11, B11, A33, B33, |X1|, |X3| against a reference table
//                 [--energy TOL]       B33, B11 from |X3|², |X1|² at heading 0 (body of revolution)
//                 [--pressures pressures.csv TOL]  −Σ weight p n over each body's points reproduces the
//                                      translational X (diffraction rows) and ω²A + iωB (radiation rows)
//                 [--rigid-heave MODE NORM MASS C33 TOL]  MODE a combined mode Σ c_i (mode i) of a
//                                      rigid structure whose heave is decoupled, NORM = Σ c_i²: its
//                                      motion Σ c_i ξ_i (docs/case-file.md) / NORM equals
//                                      X/(−ω²(MASS + A) − iωB + C33) from its own A, B, X, to TOL
//                 [--field field.csv TOL]  every frequency, problem and point present; deep water: the
//                                      heave damping from the far-field elevation, B33 = 2ρg³|c|²/ω⁵
//                                      with η3 = c H0⁽¹⁾(kR) at the points on z = 0 with kR ≥ 10,
//                                      equals results.json's B33 within TOL (docs/field-output.md)
//                 [--drift-table CSV D_OVER_A RADIUS TOL]  near-field surge drift F/(ρ g a) at heading 0
//                                      against the column drift_x of the rows d_over_a = D_OVER_A
//                                      at the same ka (tests/data/maccamy_fuchs_drift.csv), to TOL relative
//                 [--drift-near-far TOL]  every body's near-field surge, sway, yaw drift equals its far-field
//                                      one within TOL · the largest |far-field surge, sway| of its frequency
//                 [--drift-csv drift.csv]  one row per frequency, heading and body, equal to results.json
//
// results.json must have the documented keys, with drift_near_field and drift_far_field when the
// case asks for the drift forces (both or neither; their null entries are NaN).
//
// Exit code 0 when every check passes; each failed check is printed.

#include <nlohmann/json.hpp>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <array>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <tuple>
#include <string>
#include <vector>

namespace {

int failures = 0;

void check(bool ok, const std::string& what)
{
  std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what.c_str());
  if (!ok) ++failures;
}

bool shape_is(const nlohmann::json& v, const std::vector<std::size_t>& dims, std::size_t level = 0)
{
  if (level == dims.size()) return v.is_number();
  if (!v.is_array() || v.size() != dims[level]) return false;
  for (const auto& x : v)
    if (!shape_is(x, dims, level + 1)) return false;
  return true;
}

// The comma-separated cells of one CSV line (no quoting in the runner's files).
std::vector<std::string> split_csv(const std::string& line)
{
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (std::size_t p = 0; p <= line.size(); ++p)
    if (p == line.size() || line[p] == ',') {
      cells.push_back(line.substr(start, p - start));
      start = p + 1;
    }
  return cells;
}

}  // namespace

int main(int argc, char** argv)
{
  if (argc < 2) {
    std::fprintf(stderr, "usage: check_results results.json --frequencies N --headings H --bodies B [checks]\n");
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::fprintf(stderr, "check_results: cannot open %s\n", argv[1]);
    return 1;
  }
  const nlohmann::json r = nlohmann::json::parse(in);
  std::size_t nf = 0, nh = 0, nb = 0, nm = 0;
  for (int i = 2; i + 1 < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frequencies") nf = std::stoul(argv[++i]);
    else if (a == "--headings") nh = std::stoul(argv[++i]);
    else if (a == "--bodies") nb = std::stoul(argv[++i]);
    else if (a == "--modes") nm = std::stoul(argv[++i]);
  }
  if (nm == 0) nm = 6 * nb;  // rigid modes only unless --modes gives the count with generalised and combined ones

  // -- the keys of the case-file interface (docs/case-file.md), exactly ------------------------
  const std::set<std::string> keys{"omega", "wavenumber", "headings_deg", "modes", "added_mass", "damping",
                                   "excitation_re", "excitation_im", "excitation_haskind_re", "excitation_haskind_im",
                                   "motions_re", "motions_im", "symmetry", "timing", "irregular_frequency_warnings", "rho", "g",
                                   "depth", "checks", "warnings"};
  std::set<std::string> present;
  for (const auto& [k, v] : r.items()) present.insert(k);
  const bool drift = present.contains("drift_near_field");
  std::set<std::string> expected = keys;
  if (drift) expected.insert({"drift_near_field", "drift_far_field"});
  check(present == expected, std::string("results.json has exactly the documented keys") + (drift ? " (with the drift forces)" : ""));
  if (present != expected) return 1;
  if (drift) {
    // numbers, or null for NaN (a body with a free generalised mode has no near-field drift)
    auto shaped = [](const nlohmann::json& v, std::size_t a, std::size_t b, std::size_t c) {
      if (!v.is_array() || v.size() != a) return false;
      for (const auto& u : v) {
        if (!u.is_array() || u.size() != b) return false;
        for (const auto& w : u) {
          if (!w.is_array() || w.size() != c) return false;
          for (const auto& e : w)
            if (!e.is_number() && !e.is_null()) return false;
        }
      }
      return true;
    };
    check(shaped(r["drift_near_field"], nf, nh, 6 * nb), "drift_near_field: frequency x heading x 6 bodies");
    check(shaped(r["drift_far_field"], nf, nh, 3 * nb), "drift_far_field: frequency x heading x 3 bodies");
  }
  check(shape_is(r["omega"], {nf}) && shape_is(r["wavenumber"], {nf}), "omega and wavenumber: " + std::to_string(nf) + " numbers");
  check(shape_is(r["headings_deg"], {nh}), "headings_deg: " + std::to_string(nh) + " numbers");
  bool modes_ok = r["modes"].is_array() && r["modes"].size() == nm;
  const char* names[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
  for (std::size_t i = 0; modes_ok && i < 6 * nb; ++i)
    modes_ok = r["modes"][i] == "body" + std::to_string(i / 6) + ":" + names[i % 6];
  check(modes_ok, "modes: body-major body0:surge ... body" + std::to_string(nb - 1) + ":yaw");
  check(shape_is(r["added_mass"], {nf, nm, nm}) && shape_is(r["damping"], {nf, nm, nm}), "added_mass, damping: frequency x mode x mode");
  for (const char* k : {"excitation_re", "excitation_im", "excitation_haskind_re", "excitation_haskind_im"})
    check(shape_is(r[k], {nf, nh, nm}), std::string(k) + ": frequency x heading x mode");
  for (const char* k : {"motions_re", "motions_im"})
    check(shape_is(r[k], {nf, nh, nm}), std::string(k) + ": frequency x heading x mode");
  check(r["timing"].is_object() && r["timing"]["setup_s"].is_number() && r["timing"]["sweep_s"].is_number() &&
            shape_is(r["timing"]["frequency_s"], {nf}),
        "timing: setup_s, sweep_s, frequency_s (one per frequency)");
  check(r["symmetry"] == "none" || r["symmetry"] == "x" || r["symmetry"] == "y" || r["symmetry"] == "xy",
        "symmetry: none, x, y or xy");
  check(r["irregular_frequency_warnings"].is_array(), "irregular_frequency_warnings is a list");
  {
    bool ok = r["checks"].is_array() && r["checks"].size() == nf && r["warnings"].is_array();
    for (std::size_t f = 0; ok && f < nf; ++f) {
      const auto& k = r["checks"][f];
      ok = k.is_object() && k.size() == 6 && (k["energy_relation"].is_number() || k["energy_relation"].is_null());
      for (const char* name : {"added_mass_asymmetry", "damping_asymmetry", "haskind", "damping_eigenvalue_ratio", "irregular_distance"})
        ok = ok && k[name].is_number();
    }
    check(ok, "checks: one object per frequency with the six self-checks; warnings is a list");
  }
  check(r["rho"].is_number() && r["g"].is_number() && (r["depth"].is_number() || r["depth"] == "infinite"), "rho, g, depth");
  if (failures) return 1;

  const double rho = r["rho"].get<double>();
  auto x = [&](const char* re, const char* im, std::size_t f, std::size_t h, std::size_t m) {
    return std::complex<double>(r[re][f][h][m].get<double>(), r[im][f][h][m].get<double>());
  };
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--hemisphere" && i + 7 < argc) {
      const double radius = std::atof(argv[i + 1]), tol = std::atof(argv[i + 2]), ka = std::atof(argv[i + 3]);
      const double ref[4] = {std::atof(argv[i + 4]), std::atof(argv[i + 5]), std::atof(argv[i + 6]), std::atof(argv[i + 7])};
      i += 7;
      // the frequency with k a = ka (deep water: k = ω²/g)
      std::size_t f = nf;
      for (std::size_t j = 0; j < nf; ++j)
        if (std::abs(r["wavenumber"][j].get<double>() * radius - ka) < 1e-9 * ka) f = j;
      check(f < nf, "a frequency with ka = " + std::to_string(ka));
      if (f == nf) continue;
      const double m = rho * 2.0 / 3.0 * std::numbers::pi * radius * radius * radius;
      const double omega = r["omega"][f].get<double>();
      const double got[4] = {r["added_mass"][f][2][2].get<double>() / m, r["damping"][f][2][2].get<double>() / (m * omega),
                             r["added_mass"][f][0][0].get<double>() / m, r["damping"][f][0][0].get<double>() / (m * omega)};
      const char* what[4] = {"A33", "B33", "A11", "B11"};
      for (int k = 0; k < 4; ++k) {
        const double e = std::abs(got[k] - ref[k]) / std::abs(ref[k]);
        char line[200];
        std::snprintf(line, sizeof line, "ka = %g: %s/(rho 2/3 pi a^3%s) = %.5f, Hulme %.4f, error %.2e (limit %.2e)", ka, what[k],
                      k % 2 ? " omega" : "", got[k], ref[k], e, tol);
        check(e <= tol, line);
      }
    } else if (a == "--symmetry" && i + 1 < argc) {
      const std::string want = argv[++i];
      check(r["symmetry"] == want, "symmetry is \"" + want + "\" (results.json: " + r["symmetry"].dump() + ")");
    } else if (a == "--same-as" && i + 2 < argc) {
      // every matrix and vector of another results.json of the same case, to tol of its largest entry
      std::ifstream other_in(argv[i + 1]);
      const double tol = std::atof(argv[i + 2]);
      i += 2;
      check(static_cast<bool>(other_in), std::string("--same-as: the other run's ") + argv[i - 1] + " opens");
      if (!other_in) continue;
      nlohmann::json o;
      other_in >> o;
      auto flat = [](const nlohmann::json& v, std::vector<double>& out, auto&& self) -> void {
        if (v.is_array())
          for (const auto& e : v) self(e, out, self);
        else
          out.push_back(v.is_null() ? 0.0 : v.get<double>());
      };
      std::vector<const char*> compared{"added_mass", "damping", "excitation_re", "excitation_im", "excitation_haskind_re",
                                        "excitation_haskind_im", "motions_re", "motions_im"};
      check(r.contains("drift_near_field") == o.contains("drift_near_field"), "--same-as: both runs have the drift forces, or neither");
      if (r.contains("drift_near_field") && o.contains("drift_near_field")) {
        compared.push_back("drift_near_field");
        compared.push_back("drift_far_field");
      }
      for (const char* k : compared) {
        std::vector<double> u, v;
        flat(r[k], u, flat);
        flat(o[k], v, flat);
        double scale = 0, worst = 0;
        for (double e : v) scale = std::max(scale, std::abs(e));
        for (std::size_t j = 0; j < std::min(u.size(), v.size()); ++j) worst = std::max(worst, std::abs(u[j] - v[j]));
        char line[200];
        std::snprintf(line, sizeof line, "%s equals the other run's: max difference %.2e of the largest entry (limit %.1e)", k,
                      scale > 0 ? worst / scale : 1.0, tol);
        check(u.size() == v.size() && scale > 0 && worst <= tol * scale, line);
      }
    } else if (a == "--combination" && i + 5 < argc) {
      // mode m = ca (mode p) + cb (mode q) in A, B (rows and columns), X, X_Haskind and the motions
      const std::size_t m = std::stoul(argv[i + 1]), p = std::stoul(argv[i + 2]), q = std::stoul(argv[i + 3]);
      const double ca = std::atof(argv[i + 4]), cb = std::atof(argv[i + 5]);
      i += 5;
      double worst = 0;
      for (const char* k : {"added_mass", "damping"})
        for (std::size_t f = 0; f < nf; ++f) {
          double scale = 0;
          for (std::size_t u = 0; u < nm; ++u)
            for (std::size_t v = 0; v < nm; ++v) scale = std::max(scale, std::abs(r[k][f][u][v].get<double>()));
          for (std::size_t j = 0; j < nm; ++j) {
            if (j == m) continue;
            worst = std::max(worst, std::abs(r[k][f][m][j].get<double>() - ca * r[k][f][p][j].get<double>() -
                                             cb * r[k][f][q][j].get<double>()) / scale);
          }
        }
      for (const auto& [re, im] : {std::pair{"excitation_re", "excitation_im"}, std::pair{"excitation_haskind_re", "excitation_haskind_im"},
                                   std::pair{"motions_re", "motions_im"}})
        for (std::size_t f = 0; f < nf; ++f)
          for (std::size_t h = 0; h < nh; ++h) {
            double scale = 0;
            for (std::size_t u = 0; u < nm; ++u) scale = std::max(scale, std::abs(x(re, im, f, h, u)));
            worst = std::max(worst, std::abs(x(re, im, f, h, m) - ca * x(re, im, f, h, p) - cb * x(re, im, f, h, q)) / scale);
          }
      char line[200];
      std::snprintf(line, sizeof line, "mode %zu = %g (mode %zu) + %g (mode %zu): largest difference %.2e of the largest entry",
                    m, ca, p, cb, q, worst);
      check(worst < 1e-9, line);
    } else if (a == "--rigid-heave" && i + 5 < argc) {
      // the equations of motion of the hulls joined by a stiff coupling against those of the rigid
      // structure in its own heave mode (examples/cases/make_catamaran.py): hull motions ξ = T q,
      // so the combined mode's Tᵀξ = (TᵀT) q, TᵀT = NORM for a mode decoupled from the others
      const std::size_t m = std::stoul(argv[i + 1]);
      const double norm = std::atof(argv[i + 2]), mass = std::atof(argv[i + 3]), c33 = std::atof(argv[i + 4]),
                   tol = std::atof(argv[i + 5]);
      i += 5;
      for (std::size_t f = 0; f < nf; ++f)
        for (std::size_t h = 0; h < nh; ++h) {
          const double w = r["omega"][f].get<double>();
          const double a33 = r["added_mass"][f][m][m].get<double>(), b33 = r["damping"][f][m][m].get<double>();
          const std::complex<double> z(-w * w * (mass + a33) + c33, -w * b33);
          const std::complex<double> rao = x("excitation_re", "excitation_im", f, h, m) / z;
          const std::complex<double> q = x("motions_re", "motions_im", f, h, m) / norm;
          const double err = std::abs(q - rao) / std::abs(rao);
          char line[220];
          std::snprintf(line, sizeof line, "frequency %zu, heading %zu: mode %zu's motion %.6g against its own equation of motion %.6g, "
                        "relative difference %.2e (limit %.1e)", f, h, m, std::abs(q), std::abs(rao), err, tol);
          check(std::isfinite(err) && err <= tol, line);
        }
    } else if (a == "--symmetric" && i + 1 < argc) {
      const double tol = std::atof(argv[++i]);
      for (const char* k : {"added_mass", "damping"})
        for (std::size_t f = 0; f < nf; ++f) {
          double scale = 0, worst = 0;
          for (std::size_t p = 0; p < nm; ++p)
            for (std::size_t q = 0; q < nm; ++q) {
              scale = std::max(scale, std::abs(r[k][f][p][q].get<double>()));
              worst = std::max(worst, std::abs(r[k][f][p][q].get<double>() - r[k][f][q][p].get<double>()));
            }
          char line[200];
          std::snprintf(line, sizeof line, "frequency %zu: max |%s - transpose| / max entry = %.2e (limit %.2e)", f, k,
                        scale > 0 ? worst / scale : 1.0, tol);
          check(scale > 0 && worst <= tol * scale, line);
        }
    } else if (a == "--haskind" && i + 1 < argc) {
      const double tol = std::atof(argv[++i]);
      for (std::size_t f = 0; f < nf; ++f)
        for (std::size_t h = 0; h < nh; ++h) {
          double scale = 0, worst = 0;
          for (std::size_t m = 0; m < nm; ++m) scale = std::max(scale, std::abs(x("excitation_re", "excitation_im", f, h, m)));
          for (std::size_t m = 0; m < nm; ++m)
            worst = std::max(worst, std::abs(x("excitation_re", "excitation_im", f, h, m) -
                                             x("excitation_haskind_re", "excitation_haskind_im", f, h, m)));
          char line[200];
          std::snprintf(line, sizeof line, "frequency %zu, heading %zu: max |X - X_Haskind| / max |X| = %.2e (limit %.2e)", f, h,
                        scale > 0 ? worst / scale : 1.0, tol);
          check(scale > 0 && worst <= tol * scale, line);
        }
    } else if (a == "--energy" && i + 1 < argc) {
      // a body of revolution about z: X3 does not depend on β, X1 = X1(0) cos β, so the energy
      // relation B_ij = k/(8πρgC_g) ∫ X_i X_j* dβ gives B33 = k|X3|²/(4ρgC_g), B11 = k|X1|²/(8ρgC_g)
      // relative to max(|B|, 1 % of its largest value over the sweep) (the project's error rule)
      const double tol = std::atof(argv[++i]);
      const double g = r["g"].get<double>();
      for (const auto& [name, mode, share] : {std::tuple{"B33", 2, 4.0}, std::tuple{"B11", 0, 8.0}}) {
        double largest = 0;
        for (std::size_t f = 0; f < nf; ++f) largest = std::max(largest, std::abs(r["damping"][f][mode][mode].get<double>()));
        for (std::size_t f = 0; f < nf; ++f) {
          const double k = r["wavenumber"][f].get<double>(), omega = r["omega"][f].get<double>();
          const double cg = r["depth"].is_number()
                                ? omega / (2 * k) * (1 + 2 * k * r["depth"].get<double>() / std::sinh(2 * k * r["depth"].get<double>()))
                                : omega / (2 * k);
          const double from_x = k * std::norm(x("excitation_re", "excitation_im", f, 0, static_cast<std::size_t>(mode))) / (share * rho * g * cg);
          const double b = r["damping"][f][mode][mode].get<double>();
          const double scale = std::max(std::abs(b), 0.01 * largest);
          char line[220];
          std::snprintf(line, sizeof line, "frequency %zu: energy relation %s from X %.6g, damping %.6g, error %.2e (limit %.2e)", f,
                        name, from_x, b, std::abs(from_x - b) / scale, tol);
          check(std::abs(from_x - b) <= tol * scale, line);
        }
      }
    } else if (a == "--pressures" && i + 2 < argc) {
      // pressures.csv (docs/case-file.md): F_i = −Σ_q w_q p(q) n_i(q) over the points of body b,
      // i = surge, sway, heave of that body (moments need the reference point, not in the CSV)
      const std::string path = argv[i + 1];
      const double tol = std::atof(argv[i + 2]);
      i += 2;
      std::ifstream t(path);
      check(static_cast<bool>(t), "pressures.csv " + path + " exists");
      std::string line;
      std::getline(t, line);
      check(line == "omega,wavenumber,problem,mode,heading_deg,body,point,x,y,z,nx,ny,nz,weight,p_re,p_im",
            "pressures.csv header");
      // (frequency, column) → forces, column = mode index (radiation) or nm + heading
      std::map<std::pair<std::size_t, std::size_t>, std::vector<std::complex<double>>> forces;
      std::size_t rows = 0;
      while (std::getline(t, line)) {
        const std::vector<std::string> cells = split_csv(line);
        if (cells.size() != 16) {
          check(false, "pressures.csv row of 16 cells: " + line);
          break;
        }
        ++rows;
        const double omega = std::stod(cells[0]);
        std::size_t f = nf;
        for (std::size_t j = 0; j < nf; ++j)
          if (std::abs(r["omega"][j].get<double>() - omega) <= 1e-12 * omega) f = j;
        std::size_t col = nm + nh;
        if (cells[2] == "radiation") {
          for (std::size_t m = 0; m < nm; ++m)
            if (r["modes"][m] == cells[3]) col = m;
        } else if (cells[2] == "diffraction") {
          for (std::size_t h = 0; h < nh; ++h)
            if (std::abs(r["headings_deg"][h].get<double>() - std::stod(cells[4])) < 1e-12) col = nm + h;
        }
        if (f == nf || col == nm + nh) {
          check(false, "pressures.csv row names a frequency, mode or heading of results.json: " + line);
          break;
        }
        auto& v = forces[{f, col}];
        v.resize(nm);
        const std::size_t b = std::stoul(cells[5]);
        const double w = std::stod(cells[13]);
        const std::complex<double> p(std::stod(cells[14]), std::stod(cells[15]));
        for (std::size_t k = 0; k < 3; ++k) v[6 * b + k] -= w * std::stod(cells[10 + k]) * p;
      }
      check(forces.size() == nf * (nm + nh), "pressures.csv has every frequency, mode and heading (" +
                                                 std::to_string(rows) + " rows)");
      // relative to the largest translational force of the same frequency and problem
      auto reference = [&](std::size_t f, std::size_t col, std::size_t m) {
        const double omega = r["omega"][f].get<double>();
        return col < nm ? std::complex<double>(omega * omega * r["added_mass"][f][m][col].get<double>(),
                                               omega * r["damping"][f][m][col].get<double>())
                        : x("excitation_re", "excitation_im", f, col - nm, m);
      };
      std::map<std::pair<std::size_t, bool>, double> scale;
      for (const auto& [key, v] : forces)
        for (std::size_t m = 0; m < nm; ++m)
          if (m % 6 < 3) {
            double& s = scale[{key.first, key.second < nm}];
            s = std::max(s, std::abs(reference(key.first, key.second, m)));
          }
      for (const auto& [key, v] : forces) {
        const auto [f, col] = key;
        double worst = 0;
        for (std::size_t m = 0; m < nm; ++m)
          if (m % 6 < 3) worst = std::max(worst, std::abs(v[m] - reference(f, col, m)));
        const double sc = scale[{f, col < nm}];
        char line2[220];
        std::snprintf(line2, sizeof line2, "frequency %zu, %s %zu: pressures integrate to %s within %.2e (limit %.2e)", f,
                      col < nm ? "mode" : "heading", col < nm ? col : col - nm, col < nm ? "omega^2 A + i omega B" : "X",
                      sc > 0 ? worst / sc : 1.0, tol);
        check(sc > 0 && worst <= tol * sc, line2);
      }
    } else if (a == "--field" && i + 2 < argc) {
      const std::string path = argv[i + 1];
      const double tol = std::atof(argv[i + 2]);
      i += 2;
      std::ifstream t(path);
      check(static_cast<bool>(t), "field.csv " + path + " exists");
      std::string line;
      std::getline(t, line);
      check(line == "omega,wavenumber,problem,mode,heading_deg,point,x,y,z,region,phi_re,phi_im,u_re,u_im,v_re,v_im,w_re,"
                    "w_im,eta_re,eta_im",
            "field.csv header");
      std::set<std::tuple<double, std::string, std::string, std::size_t>> seen;
      std::set<std::size_t> points;
      std::size_t rows = 0, far_points = 0;
      const double g = r["g"].get<double>();
      while (std::getline(t, line)) {
        const std::vector<std::string> cells = split_csv(line);
        if (cells.size() != 20) {
          check(false, "field.csv row of 20 cells: " + line);
          break;
        }
        ++rows;
        const double omega = std::stod(cells[0]), k = std::stod(cells[1]);
        const std::size_t point = std::stoul(cells[5]);
        seen.insert({omega, cells[3], cells[4], point});
        points.insert(point);
        const double xx = std::stod(cells[6]), yy = std::stod(cells[7]), zz = std::stod(cells[8]), R = std::hypot(xx, yy);
        if (cells[2] != "radiation" || cells[3] != "body0:heave" || zz != 0 || k * R < 10 || r["depth"] != "infinite") continue;
        std::size_t f = nf;
        for (std::size_t j = 0; j < nf; ++j)
          if (std::abs(r["omega"][j].get<double>() - omega) <= 1e-12 * omega) f = j;
        if (f == nf) {
          check(false, "field.csv row names a frequency of results.json: " + line);
          break;
        }
        ++far_points;
        const std::complex<double> eta(std::stod(cells[18]), std::stod(cells[19]));
        const std::complex<double> h0(std::cyl_bessel_j(0, k * R), std::cyl_neumann(0, k * R));
        const double b = 2 * rho * g * g * g * std::norm(eta / h0) / std::pow(omega, 5);
        const double b33 = r["damping"][f][2][2].get<double>();
        char text[200];
        std::snprintf(text, sizeof text, "frequency %zu, point %zu (kR = %.3g): B33 from the far field %.6g, results.json %.6g (%.2e, limit %.2e)",
                      f, point, k * R, b, b33, std::abs(b - b33) / b33, tol);
        check(std::abs(b - b33) <= tol * b33, text);
      }
      check(rows == nf * (nm + nh) * points.size() && seen.size() == rows,
            "field.csv has every frequency, mode, heading and point once (" + std::to_string(rows) + " rows, " +
                std::to_string(points.size()) + " points)");
      check(r["depth"] != "infinite" || far_points > 0, "field.csv has a far point on z = 0 for the energy check");
    } else if (a == "--table" && i + 4 < argc) {
      // a reference table with the columns case, ka, A11, B11, A33, B33, X1_abs, X3_abs
      // (tests/data/truncated_cylinder_emm.csv: A/(ρa³), B/(ρωa³), |X|/(ρga²), heading 0); error
      // relative to max(|ref|, 1 % of the largest |ref| over the compared rows)
      const std::string path = argv[i + 1], which = argv[i + 2];
      const double radius = std::atof(argv[i + 3]), tol = std::atof(argv[i + 4]);
      i += 4;
      std::ifstream t(path);
      std::string line;
      std::vector<std::string> header;
      std::vector<std::map<std::string, double>> rows;
      while (std::getline(t, line)) {
        if (line.empty() || line[0] == '#') continue;
        const std::vector<std::string> cells = split_csv(line);
        if (header.empty()) {
          header = cells;
          continue;
        }
        if (cells.empty() || cells[0] != which) continue;
        std::map<std::string, double> row;
        for (std::size_t c = 1; c < cells.size() && c < header.size(); ++c) row[header[c]] = std::stod(cells[c]);
        rows.push_back(row);
      }
      const double g = r["g"].get<double>(), a3 = radius * radius * radius;
      const char* names[6] = {"A11", "B11", "A33", "B33", "X1_abs", "X3_abs"};
      std::vector<std::array<double, 6>> got, ref;
      std::vector<double> kas;
      for (std::size_t f = 0; f < nf; ++f) {
        const double ka = r["wavenumber"][f].get<double>() * radius, omega = r["omega"][f].get<double>();
        for (const auto& row : rows)
          if (std::abs(row.at("ka") - ka) < 1e-9 * ka) {
            kas.push_back(ka);
            got.push_back({r["added_mass"][f][0][0].get<double>() / (rho * a3), r["damping"][f][0][0].get<double>() / (rho * omega * a3),
                           r["added_mass"][f][2][2].get<double>() / (rho * a3), r["damping"][f][2][2].get<double>() / (rho * omega * a3),
                           std::abs(x("excitation_re", "excitation_im", f, 0, 0)) / (rho * g * radius * radius),
                           std::abs(x("excitation_re", "excitation_im", f, 0, 2)) / (rho * g * radius * radius)});
            ref.push_back({row.at("A11"), row.at("B11"), row.at("A33"), row.at("B33"), row.at("X1_abs"), row.at("X3_abs")});
          }
      }
      check(!kas.empty(), "frequencies found in " + path + " (case " + which + ")");
      for (std::size_t q = 0; q < 6; ++q) {
        double largest = 0;
        for (const auto& v : ref) largest = std::max(largest, std::abs(v[q]));
        for (std::size_t j = 0; j < kas.size(); ++j) {
          const double e = std::abs(got[j][q] - ref[j][q]) / std::max(std::abs(ref[j][q]), 0.01 * largest);
          char text[200];
          std::snprintf(text, sizeof text, "ka = %g: %s = %.5f, reference %.5f, error %.2e (limit %.2e)", kas[j], names[q], got[j][q],
                        ref[j][q], e, tol);
          check(e <= tol, text);
        }
      }
    } else if (a == "--long-wave" && i + 3 < argc) {
      // motions.csv of a freely floating body at k a ≪ 1 follow the wave: heave ξ3 → 1 and pitch
      // ξ5 → −ik (the surface slope ∂η/∂x = ik at the origin, heading 0; pitch turns +x down)
      const std::string csv = argv[i + 1];
      const double radius = std::atof(argv[i + 2]), tol = std::atof(argv[i + 3]);
      i += 3;
      std::size_t f = 0;
      for (std::size_t j = 1; j < nf; ++j)
        if (r["wavenumber"][j].get<double>() < r["wavenumber"][f].get<double>()) f = j;
      const double k = r["wavenumber"][f].get<double>(), omega = r["omega"][f].get<double>();
      std::ifstream m(csv);
      std::string line;
      std::complex<double> heave(NAN, NAN), pitch(NAN, NAN);
      while (std::getline(m, line)) {
        // omega,wavenumber,heading_deg,mode,re,im,...
        const std::vector<std::string> cells = split_csv(line);
        if (cells.size() < 6 || cells[0] == "omega") continue;
        if (std::abs(std::stod(cells[0]) - omega) > 1e-12 * omega || std::stod(cells[2]) != 0.0) continue;
        const std::complex<double> v(std::stod(cells[4]), std::stod(cells[5]));
        if (cells[3] == "body0:heave") heave = v;
        if (cells[3] == "body0:pitch") pitch = v;
      }
      char text[200];
      std::snprintf(text, sizeof text, "ka = %.3g: heave motion %.5f%+.5fi per unit amplitude, |xi3 - 1| = %.2e (limit %.2e)",
                    k * radius, heave.real(), heave.imag(), std::abs(heave - 1.0), tol);
      check(std::abs(heave - 1.0) <= tol, text);
      std::snprintf(text, sizeof text, "ka = %.3g: pitch motion %.5f%+.5fi, -ik = %+.5fi, relative difference %.2e (limit %.2e)",
                    k * radius, pitch.real(), pitch.imag(), -k, std::abs(pitch - std::complex<double>(0, -k)) / k, 5 * tol);
      check(std::abs(pitch - std::complex<double>(0, -k)) <= 5 * tol * k, text);
    } else if (a == "--drift-table" && i + 4 < argc) {
      const std::string path = argv[i + 1];
      const double d_over_a = std::atof(argv[i + 2]), radius = std::atof(argv[i + 3]), tol = std::atof(argv[i + 4]);
      i += 4;
      check(drift, "--drift-table: results.json has the drift forces");
      if (!drift) continue;
      std::ifstream t(path);
      std::string line;
      std::vector<std::string> header;
      std::map<std::string, std::size_t> column;
      std::vector<std::pair<double, double>> table;  // ka, drift_x
      while (std::getline(t, line)) {
        if (line.empty() || line[0] == '#') continue;
        const std::vector<std::string> cells = split_csv(line);
        if (header.empty()) {
          header = cells;
          for (std::size_t c = 0; c < header.size(); ++c) column[header[c]] = c;
          continue;
        }
        if (std::stod(cells.at(column.at("d_over_a"))) != d_over_a) continue;
        table.emplace_back(std::stod(cells.at(column.at("ka"))), std::stod(cells.at(column.at("drift_x"))));
      }
      const double scale = rho * r["g"].get<double>() * radius;
      int compared = 0;
      check(std::abs(r["headings_deg"][0].get<double>()) < 1e-12, "--drift-table: the first heading is 0");
      for (std::size_t f = 0; f < nf; ++f) {
        const double ka = r["wavenumber"][f].get<double>() * radius;
        for (const auto& [ka_ref, ref] : table)
          if (std::abs(ka_ref - ka) < 1e-9 * ka) {
            const double got = r["drift_near_field"][f][0][0].get<double>() / scale, e = std::abs(got - ref) / std::abs(ref);
            char text[200];
            std::snprintf(text, sizeof text, "ka = %g: near-field surge drift F/(rho g a A^2) = %.6f, closed form %.6f, error %.2e (limit %.2e)",
                          ka, got, ref, e, tol);
            check(e <= tol, text);
            ++compared;
          }
      }
      check(compared == static_cast<int>(nf), "--drift-table: every frequency's ka is in " + path + " (d/a = " + argv[i - 2] + ")");
    } else if (a == "--drift-near-far" && i + 1 < argc) {
      const double tol = std::atof(argv[++i]);
      check(drift, "--drift-near-far: results.json has the drift forces");
      if (!drift) continue;
      for (std::size_t f = 0; f < nf; ++f)
        for (std::size_t h = 0; h < nh; ++h)
          for (std::size_t b = 0; b < nb; ++b) {
            const auto& near = r["drift_near_field"][f][h];
            const auto& far = r["drift_far_field"][f][h];
            if (near[6 * b].is_null()) continue;
            const double scale = std::max(std::abs(far[3 * b].get<double>()), std::abs(far[3 * b + 1].get<double>()));
            double worst = 0;
            for (const auto& [j, k] : {std::pair<std::size_t, std::size_t>{0, 0}, {1, 1}, {5, 2}})
              worst = std::max(worst, std::abs(near[6 * b + j].get<double>() - far[3 * b + k].get<double>()));
            char text[220];
            std::snprintf(text, sizeof text,
                          "frequency %zu, heading %zu, body %zu: near vs far surge, sway, yaw drift differ by %.2e of the largest "
                          "far-field force %.6g (limit %.2e)",
                          f, h, b, scale > 0 ? worst / scale : worst, scale, tol);
            check(worst <= tol * scale, text);
          }
    } else if (a == "--drift-csv" && i + 1 < argc) {
      const std::string path = argv[++i];
      check(drift, "--drift-csv: results.json has the drift forces");
      if (!drift) continue;
      std::ifstream t(path);
      std::string line;
      std::getline(t, line);
      check(line == "omega,period,heading_deg,body,near_surge,near_sway,near_heave,near_roll,near_pitch,near_yaw,far_surge,far_sway,"
                    "far_yaw",
            "drift.csv: the documented header");
      std::size_t rows = 0;
      double worst = 0;
      while (std::getline(t, line)) {
        const auto cells = split_csv(line);
        const std::size_t f = rows / (nh * nb), h = rows / nb % nh, b = rows % nb;
        ++rows;
        if (cells.size() != 13 || f >= nf) continue;
        const double omega = r["omega"][f].get<double>();
        worst = std::max({worst, std::abs(std::stod(cells[0]) - omega) / omega,
                          std::abs(std::stod(cells[1]) - 2 * std::numbers::pi / omega) * omega,
                          std::abs(std::stod(cells[2]) - r["headings_deg"][h].get<double>())});
        check(cells[3] == "body" + std::to_string(b), "drift.csv row " + std::to_string(rows) + ": body" + std::to_string(b));
        for (std::size_t j = 0; j < 9; ++j) {
          const auto& v = j < 6 ? r["drift_near_field"][f][h][6 * b + j] : r["drift_far_field"][f][h][3 * b + j - 6];
          const double x = std::stod(cells[4 + j]);
          if (v.is_null()) worst = std::max(worst, std::isnan(x) ? 0.0 : 1.0);
          else worst = std::max(worst, std::abs(x - v.get<double>()) / std::max(1.0, std::abs(v.get<double>())));
        }
      }
      check(rows == nf * nh * nb, "drift.csv: " + std::to_string(rows) + " rows, one per frequency, heading and body");
      check(worst <= 1e-15, "drift.csv equals results.json (largest relative difference " + std::to_string(worst) + ")");
    } else if (a == "--axisymmetric" && i + 1 < argc) {
      const double tol = std::atof(argv[++i]);
      for (std::size_t f = 0; f < nf; ++f) {
        const auto s0 = x("excitation_re", "excitation_im", f, 0, 0), z0 = x("excitation_re", "excitation_im", f, 0, 2);
        check(std::abs(r["headings_deg"][0].get<double>()) < 1e-12, "the first heading is 0");
        for (std::size_t h = 1; h < nh; ++h) {
          const double beta = r["headings_deg"][h].get<double>() * std::numbers::pi / 180;
          const double scale = std::max(std::abs(s0), std::abs(z0));
          const double e = std::max({std::abs(x("excitation_re", "excitation_im", f, h, 0) - s0 * std::cos(beta)),
                                     std::abs(x("excitation_re", "excitation_im", f, h, 1) - s0 * std::sin(beta)),
                                     std::abs(x("excitation_re", "excitation_im", f, h, 2) - z0)}) / scale;
          char line[200];
          std::snprintf(line, sizeof line, "frequency %zu, heading %g deg: surge/sway/heave vs heading 0 rotated: %.2e (limit %.2e)", f,
                        beta * 180 / std::numbers::pi, e, tol);
          check(e <= tol, line);
        }
      }
    }
  }
  std::printf("%d failed checks\n", failures);
  return failures ? 1 : 0;
}
