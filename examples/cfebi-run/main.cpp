// Run:   cfebi-run CASE.json -o DIR        solve the case, write DIR/results.json and CSV tables
//        cfebi-run CASE.json --check       read and check the case, build the meshes, print the
//                                          plan (boxes, mesh sizes); no solve, nothing written
//        cfebi-run CASE.json --check --write-mesh M.msh   also write the mesh (gmsh MSH 4.1)
//        cfebi-run CASE.json -o DIR --mesh-level 3 --depth inf
//                                          override the file's mesh_level / depth ("inf": deep water)
//        cfebi-run CASE.json -o DIR --pressures   also write DIR/pressures.csv, the body pressures
//                                          (as the case key "output": {"pressures": true})
//        cfebi-run CASE.json -o DIR --drift      also the mean drift forces, near and far field, in
//                                          results.json and DIR/drift.csv (as "output": {"drift": true};
//                                          with the WAMIT output also DIR/CASE.8 .9)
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
// Sections: 1. command line; 2.–5. the case made into a study — frequencies, boxes, meshes, the
//        study (case_study.hpp over hydro/study.hpp: bodies, modes, motions, the sweep); 6. output.
//        Bad input (case_file.hpp, case_study.hpp and the checks here) → a message naming the key, exit code 2,
//        nothing written. results.json is written last, only when every frequency succeeded.

#include "case_file.hpp"
#include "case_study.hpp"
#include "partial.hpp"
#include "write_msh.hpp"

#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/hydro/automatic_mesh.hpp>
#include <cfebi/hydro/checks.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/hydro/drift_per_body.hpp>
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
using cfebi_run::BodyBox;
using cfebi_run::BodyPlan;
using cfebi_run::BodySpec;
using cfebi_run::Case;
using cfebi_run::CaseError;
using cfebi_run::detail::num;
using cfebi_run::irregular_tolerance;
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
  bool drift = false;
  bool wamit = false;
  std::optional<int> mesh_level;
  std::optional<double> depth;
  std::optional<int> threads;
  std::optional<double> memory_limit_gb;
  bool resume = false;
};

const char* usage =
    "usage: cfebi-run CASE.json (-o DIR | --check) [--mesh-level N] [--depth D|inf] [--write-mesh FILE.msh] [--pressures] [--drift] [--wamit] [--threads N] [--memory-limit-gb G] [--resume]\n";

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
    else if (a == "--drift") o.drift = true;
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

struct IrregularWarning {
  int frequency_index, box;
  double omega, irregular_omega;
  bie::IrregularFrequency f;
};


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
  const bool write_pressures = opt.pressures || c.write_pressures;
  c.drift = c.drift || opt.drift;
  // -- boxes, meshes and the study: bodies, modes, mass properties, couplings, symmetry, the
  //    combined mesh and the field points (every check before any solve; case_study.hpp)
  const std::filesystem::path case_dir = std::filesystem::absolute(opt.case_path).parent_path();
  const cfebi_run::CaseStudy planned =
      cfebi_run::case_study(c, case_dir, write_pressures, [](const std::string& w) { std::fputs(w.c_str(), stderr); });
  const std::vector<hydro::Frequency>& freq = planned.frequencies;
  const double lambda_min = planned.lambda_min;
  const std::vector<BodyPlan>& plans = planned.plans;
  const std::vector<BodyBox>& boxes = planned.boxes;
  const hydro::Study<E>& study = planned.study;
  const hydro::StudyModel<E>& model = planned.model;
  const int nb = static_cast<int>(c.bodies.size()), nh = static_cast<int>(c.headings_deg.size());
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
  if (c.drift) digest_source["(drift)"] = true;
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
    solved = cfebi_run::solve_case(sweep, model, [&](const hydro::SolvedFrequency& f) {
      hydro::SolvedFrequency g = f;
      g.index = global[static_cast<std::size_t>(f.index)];
      cfebi_run::save_frequency(dir, digest, g);
      progress(g.index, f.seconds);
      if (abort_after && progress.done() == *abort_after) {
        std::fprintf(stderr, "cfebi-run: CFEBI_RUN_ABORT_AFTER=%d: stopping as if killed\n", *abort_after);
        std::_Exit(3);
      }
    });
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
  if (c.drift) result.drift.resize(freq.size());
  result.timing.frequency_s.assign(freq.size(), 0.0);
  for (std::size_t k = 0; k < global.size(); ++k) {
    const auto i = static_cast<std::size_t>(global[k]);
    result.results[i] = std::move(solved.results[k]);
    result.motions[i] = std::move(solved.motions[k]);
    if (write_pressures) result.pressures[i] = std::move(solved.pressures[k]);
    if (!c.field_points.empty()) result.field[i] = std::move(solved.field[k]);
    if (c.drift) result.drift[i] = std::move(solved.drift[k]);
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
    if (write_pressures != f.pressures.has_value() || c.field_points.empty() == f.field.has_value() ||
        c.drift != f.drift.has_value())
      throw CaseError("--resume: " + cfebi_run::partial_file(dir, static_cast<int>(i)).string() +
                      " does not hold the pressures, field or drift forces this case asks for");
    if (write_pressures) result.pressures[i] = std::move(*f.pressures);
    if (!c.field_points.empty()) result.field[i] = std::move(*f.field);
    if (c.drift) result.drift[i] = std::move(*f.drift);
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
  // mean drift forces per unit amplitude squared, on each body in global axes: near field (six
  // per body, about its reference point), far field (surge, sway, yaw per body from the momentum
  // flux through its own box; hydro::far_field_per_body)
  std::vector<Eigen::MatrixXd> far_per_body;
  if (c.drift) {
    json near = json::array(), far = json::array();
    for (std::size_t i = 0; i < freq.size(); ++i) {
      try {
        far_per_body.push_back(hydro::far_field_per_body(result.drift[i], nb));
      } catch (const cfebi::invalid_argument& e) {
        throw std::runtime_error(std::string("drift: the far field of each body needs each body alone in its box: ") + e.what());
      }
      near.push_back(matrix(result.drift[i].near_field));
      far.push_back(matrix(far_per_body.back()));
    }
    out["drift_near_field"] = near;
    out["drift_far_field"] = far;
  }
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
  std::filesystem::remove(dir / "drift.csv");
  if (c.drift) {
    // one row per frequency, heading and body: the near-field force and moment, the far-field
    // surge, sway and yaw (NaN near field: a body moved by a free generalised mode)
    std::ostringstream dr;
    dr.precision(17);
    dr << "omega,period,heading_deg,body,near_surge,near_sway,near_heave,near_roll,near_pitch,near_yaw,far_surge,far_sway,"
          "far_yaw\n";
    for (std::size_t i = 0; i < freq.size(); ++i)
      for (int h = 0; h < nh; ++h)
        for (int b = 0; b < nb; ++b) {
          dr << freq[i].omega() << ',' << 2 * pi / freq[i].omega() << ',' << c.headings_deg[static_cast<std::size_t>(h)] << ",body"
             << b;
          for (int j = 0; j < 6; ++j) dr << ',' << result.drift[i].near_field(h, 6 * b + j);
          for (int j = 0; j < 3; ++j) dr << ',' << far_per_body[i](h, 3 * b + j);
          dr << '\n';
        }
    write_text(dir / "drift.csv", dr.str());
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
  // WAMIT-format files DIR/<case>.1 .2 .3 .4 .hst, and .8 .9 with the drift forces (io/wamit.hpp);
  // earlier ones removed otherwise
  const std::string stem = case_name(opt.case_path);
  for (const char* extension : {".1", ".2", ".3", ".4", ".hst", ".8", ".9"}) std::filesystem::remove(dir / (stem + extension));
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
