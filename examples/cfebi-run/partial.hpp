#pragma once
// Each solved frequency, saved as soon as it is done: DIR/partial/frequency-<i>.json, written to
// a temporary name in the same folder and renamed (rename is atomic on POSIX file systems: a
// crash leaves the old file or the new one, never half of one). `--resume` reads them back and
// solves only the frequencies missing, so that an interrupted sweep loses at most the
// frequencies in flight (docs/case-file.md "Interrupted sweeps").
//
// A file holds everything the output needs of its frequency — A, B, X direct and Haskind, the
// motions, and the pressures, field and mean drift forces when the case asks for them — with the digest of the
// case it belongs to (CaseDigest) and the code version; doubles are written with 17 significant
// digits, so they read back to the same bits and a resumed run's results.json equals an
// uninterrupted run's.
#include <cfebi/core/version.hpp>
#include <cfebi/hydro/study.hpp>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cfebi_run {

/// FNV-1a (64 bit) of the case as solved — the case file's JSON with the command-line overrides
/// applied and "threads", "memory_limit_gb" removed (results do not depend on them) — in hex.
inline std::string case_digest(nlohmann::json effective_case)
{
  effective_case.erase("threads");
  effective_case.erase("memory_limit_gb");
  const std::string text = effective_case.dump();
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  std::ostringstream o;
  o << std::hex << h;
  return o.str();
}

namespace detail {

inline nlohmann::json real_matrix(const Eigen::MatrixXd& m)
{
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      row.push_back(std::isnan(m(r, c)) ? nlohmann::json(nullptr) : nlohmann::json(m(r, c)));  // η below z = 0
    rows.push_back(row);
  }
  return rows;
}

inline nlohmann::json complex_matrix(const Eigen::MatrixXcd& m)
{
  return {{"re", real_matrix(m.real())}, {"im", real_matrix(m.imag())}};
}

inline Eigen::MatrixXd read_real(const nlohmann::json& v)
{
  const Eigen::Index rows = static_cast<Eigen::Index>(v.size());
  const Eigen::Index cols = rows ? static_cast<Eigen::Index>(v[0].size()) : 0;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    if (static_cast<Eigen::Index>(v[static_cast<std::size_t>(r)].size()) != cols)
      throw std::runtime_error("a ragged matrix");
    for (Eigen::Index c = 0; c < cols; ++c) {
      const auto& x = v[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      m(r, c) = x.is_null() ? std::numeric_limits<double>::quiet_NaN() : x.get<double>();
    }
  }
  return m;
}

inline Eigen::MatrixXcd read_complex(const nlohmann::json& v)
{
  const Eigen::MatrixXd re = read_real(v.at("re")), im = read_real(v.at("im"));
  if (re.rows() != im.rows() || re.cols() != im.cols()) throw std::runtime_error("re and im differ in size");
  Eigen::MatrixXcd m(re.rows(), re.cols());
  m.real() = re;
  m.imag() = im;
  return m;
}

inline nlohmann::json points(const std::vector<cfebi::mesh::Point3>& p)
{
  nlohmann::json out = nlohmann::json::array();
  for (const auto& x : p) out.push_back({x[0], x[1], x[2]});
  return out;
}

inline std::vector<cfebi::mesh::Point3> read_points(const nlohmann::json& v)
{
  std::vector<cfebi::mesh::Point3> out;
  for (const auto& x : v) out.push_back({x.at(0).get<double>(), x.at(1).get<double>(), x.at(2).get<double>()});
  return out;
}

}  // namespace detail

/// One frequency of a sweep, as saved.
struct SavedFrequency {
  int index = 0;
  double omega = 0, seconds = 0;
  Eigen::MatrixXd added_mass, damping;
  Eigen::MatrixXcd excitation, excitation_haskind, motions;
  std::optional<cfebi::hydro::BodyPressures> pressures;
  std::optional<cfebi::hydro::FieldValues> field;
  std::optional<cfebi::hydro::DriftForces> drift;
};

inline std::filesystem::path partial_dir(const std::filesystem::path& dir) { return dir / "partial"; }

inline std::filesystem::path partial_file(const std::filesystem::path& dir, int index)
{
  return partial_dir(dir) / ("frequency-" + std::to_string(index) + ".json");
}

/// Writes frequency f.index of the case `digest` atomically (temporary file, then rename).
inline void save_frequency(const std::filesystem::path& dir, const std::string& digest,
                           const cfebi::hydro::SolvedFrequency& f)
{
  using detail::complex_matrix;
  using detail::real_matrix;
  nlohmann::json j{{"case_digest", digest},
                   {"version", cfebi::version_string},
                   {"index", f.index},
                   {"omega", f.result.omega()},
                   {"seconds", f.seconds},
                   {"added_mass", real_matrix(f.result.added_mass)},
                   {"damping", real_matrix(f.result.damping)},
                   {"excitation", complex_matrix(f.result.excitation)},
                   {"excitation_haskind", complex_matrix(f.result.excitation_haskind)},
                   {"motions", complex_matrix(f.motions)}};
  if (f.pressures) {
    const auto& p = *f.pressures;
    j["pressures"] = {{"body", p.body},
                      {"face", p.face},
                      {"points", detail::points(p.points)},
                      {"normals", detail::points(p.normals)},
                      {"weights", p.weights},
                      {"radiation", complex_matrix(p.radiation)},
                      {"incident", complex_matrix(p.incident)},
                      {"diffraction", complex_matrix(p.diffraction)}};
  }
  if (f.field) {
    const auto& v = *f.field;
    std::vector<int> inner;
    for (auto r : v.region) inner.push_back(r == cfebi::hydro::FieldRegion::inner ? 1 : 0);
    j["field"] = {{"points", detail::points(v.points)},
                  {"inner", inner},
                  {"element", v.element},
                  {"potential", complex_matrix(v.potential)},
                  {"velocity", {complex_matrix(v.velocity[0]), complex_matrix(v.velocity[1]), complex_matrix(v.velocity[2])}},
                  {"elevation", complex_matrix(v.elevation)}};
  }
  if (f.drift) {
    const auto& d = *f.drift;
    j["drift"] = {{"near_field", real_matrix(d.near_field)},
                  {"far_field", real_matrix(d.far_field)},
                  {"box_ids", d.box_ids},
                  {"box_bodies", d.box_bodies},
                  {"box_reference", detail::points(d.box_reference)}};
  }
  std::filesystem::create_directories(partial_dir(dir));
  const std::filesystem::path target = partial_file(dir, f.index);
  const std::filesystem::path temporary = target.string() + ".part";
  {
    std::ofstream out(temporary);
    out << j.dump() << '\n';
    out.close();
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, target);
}

/// Reads DIR/partial/frequency-<index>.json if it is there and belongs to the case `digest` at
/// this code version and frequency; nullopt if it is absent. A file of another case, version or
/// frequency, or one that does not read, is an error naming the file (the caller turns it into
/// its message).
inline std::optional<SavedFrequency> load_frequency(const std::filesystem::path& dir, const std::string& digest,
                                                    int index, double omega)
{
  const std::filesystem::path file = partial_file(dir, index);
  if (!std::filesystem::exists(file)) return std::nullopt;
  const std::string where = file.string() + ": ";
  nlohmann::json j;
  try {
    std::ifstream in(file);
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(where + "does not read (" + e.what() + "); remove it to solve that frequency again");
  }
  if (j.value("case_digest", "") != digest)
    throw std::runtime_error(where + "belongs to another case (digest " + j.value("case_digest", "?") + ", this case " + digest +
                             "): resume only with the same case file and options, or use a new output folder");
  if (j.value("version", "") != std::string(cfebi::version_string))
    throw std::runtime_error(where + "was written by cfebi " + j.value("version", "?") + ", this is " + cfebi::version_string);
  SavedFrequency s;
  try {
    s.index = j.at("index").get<int>();
    s.omega = j.at("omega").get<double>();
    s.seconds = j.at("seconds").get<double>();
    s.added_mass = detail::read_real(j.at("added_mass"));
    s.damping = detail::read_real(j.at("damping"));
    s.excitation = detail::read_complex(j.at("excitation"));
    s.excitation_haskind = detail::read_complex(j.at("excitation_haskind"));
    s.motions = detail::read_complex(j.at("motions"));
    if (j.contains("pressures")) {
      const auto& p = j["pressures"];
      cfebi::hydro::BodyPressures b;
      b.body = p.at("body").get<std::vector<int>>();
      b.face = p.at("face").get<std::vector<int>>();
      b.points = detail::read_points(p.at("points"));
      b.normals = detail::read_points(p.at("normals"));
      b.weights = p.at("weights").get<std::vector<double>>();
      b.radiation = detail::read_complex(p.at("radiation"));
      b.incident = detail::read_complex(p.at("incident"));
      b.diffraction = detail::read_complex(p.at("diffraction"));
      s.pressures = std::move(b);
    }
    if (j.contains("field")) {
      const auto& v = j["field"];
      cfebi::hydro::FieldValues f;
      f.points = detail::read_points(v.at("points"));
      for (int inner : v.at("inner").get<std::vector<int>>())
        f.region.push_back(inner ? cfebi::hydro::FieldRegion::inner : cfebi::hydro::FieldRegion::outer);
      f.element = v.at("element").get<std::vector<int>>();
      f.potential = detail::read_complex(v.at("potential"));
      for (std::size_t d = 0; d < 3; ++d) f.velocity[d] = detail::read_complex(v.at("velocity").at(d));
      f.elevation = detail::read_complex(v.at("elevation"));
      s.field = std::move(f);
    }
    if (j.contains("drift")) {
      const auto& v = j["drift"];
      cfebi::hydro::DriftForces d;
      d.near_field = detail::read_real(v.at("near_field"));
      d.far_field = detail::read_real(v.at("far_field"));
      d.box_ids = v.at("box_ids").get<std::vector<int>>();
      d.box_bodies = v.at("box_bodies").get<std::vector<std::vector<int>>>();
      d.box_reference = detail::read_points(v.at("box_reference"));
      s.drift = std::move(d);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(where + "is incomplete (" + e.what() + "); remove it to solve that frequency again");
  }
  if (s.index != index || s.omega != omega)
    throw std::runtime_error(where + "holds frequency " + std::to_string(s.index) + " (omega " + std::to_string(s.omega) +
                             "), not frequency " + std::to_string(index));
  return s;
}

}  // namespace cfebi_run
