#pragma once
// The case file of cfebi-run (docs/case-file.md): reading and checking it.
//
// Every key is read through a Reader that knows its path in the file ("bodies[1].box.half_x"),
// so that each error names the key and the problem; a key that nothing reads is an error
// ("unknown key"). Nothing is computed here beyond unit conversions: the result is a Case whose
// values are all present, finite and in range, or a CaseError.

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cfebi_run {

/// A problem in the case file (or on the command line): the message names the key.
struct CaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr double infinite_depth = std::numeric_limits<double>::infinity();

/// A box around one body, centred on the body's centre; `seabed`: the box reaches the seabed.
struct BoxSpec {
  double half_x = 0, half_y = 0, depth = 0;
  bool seabed = false;
};

struct BodySpec {
  std::string where;  ///< "bodies[i]"
  /// hemisphere, vertical_cylinder, bottom_cylinder, barge, horizontal_cylinder,
  /// semisubmersible_hull, or "mesh"
  std::string shape;
  std::string mesh_path;  ///< for shape "mesh": the gmsh file (relative paths: to the case file's folder)
  double radius = 0, draft = 0, length = 0, beam = 0;
  /// semisubmersible_hull: length, beam are the pontoon's; its columns (mesh/semisubmersible.hpp)
  double pontoon_height = 0, column_radius = 0, axial_cell_ratio = 1;
  std::vector<double> column_positions;
  bool square_columns = false;
  double x = 0, y = 0, yaw_deg = 0;
  std::optional<BoxSpec> box;
  std::optional<std::array<double, 3>> ref_point;
  std::optional<double> mass;
  std::optional<std::array<double, 3>> cog;
  std::optional<std::array<double, 9>> inertia;  ///< row-major 3 × 3 about the centre of gravity
  std::optional<bool> fixed;  ///< "fixed": default false, true for bodies standing on the seabed
  struct GeneralisedMode {
    std::string name, kind;  ///< kind "vertical_bending"
    int order = 0;
  };
  std::vector<GeneralisedMode> generalised_modes;
  /// "external_stiffness", "external_damping": (6 + n_generalised)², row-major; empty if not given
  std::vector<double> external_stiffness, external_damping;
  int n_modes() const { return 6 + static_cast<int>(generalised_modes.size()); }
};

/// "combined_modes": [{"name": ..., "of": {"body0:sway": 1, "body1:sway": -1}}]
struct CombinedSpec {
  std::string where, name;
  std::vector<std::pair<std::string, double>> of;
};

/// "couplings": [{"bodies": [a, b], "stiffness": [[...]], "damping": [[...]]}], (n_a + n_b)²
struct CouplingSpec {
  std::string where;
  int body_a = 0, body_b = 1;
  std::vector<double> stiffness, damping;
};

enum class FrequencyKind { omega, period, wavenumber };

struct Case {
  double rho = 1025.0, g = 9.81, depth = infinite_depth;
  std::vector<BodySpec> bodies;
  int mesh_level = 2;
  FrequencyKind frequency_kind = FrequencyKind::omega;
  std::vector<double> frequency_values;  ///< as given (ω [rad/s], T [s] or k [1/m])
  std::vector<double> headings_deg{0.0};
  bool write_pressures = false;  ///< "output": {"pressures": true}: also write pressures.csv
  /// "output": {"drift": true}: also the mean drift forces (hydro/drift.hpp), both methods, in
  /// results.json and drift.csv (and the WAMIT .8, .9 files with the WAMIT output)
  bool drift = false;
  /// "output": {"field_points": [[x, y, z], ...]}: also write field.csv, the wave field there
  std::vector<std::array<double, 3>> field_points;
  /// "output": {"wamit": true} or {"wamit": {"ulen": L}}: also write the WAMIT-format files
  /// (include/cfebi/io/wamit.hpp) with length scale L (default 1)
  std::optional<double> wamit_ulen;
  std::vector<CombinedSpec> combined_modes;
  std::vector<CouplingSpec> couplings;
  /// "symmetry": "auto" (default: every mirror plane of the arrangement), "none", "x" (the plane
  /// x = 0), "y" (y = 0) or "xy" (both)
  std::string symmetry = "auto";
  /// "threads": the sweep's threads (0, the default: one per core; hydro::Study::threads)
  int threads = 0;
  /// "memory_limit_gb": the frontal factors out of core with at most this much front in memory
  /// (hydro::Study::factor_memory_cap); absent: in memory
  std::optional<double> memory_limit_gb;
};

namespace detail {

inline std::string type_name(const nlohmann::json& v)
{
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

inline std::string quote(const std::string& s) { return '"' + s + '"'; }

/// A number as people write it (%g with up to 10 digits).
inline std::string num(double x)
{
  std::ostringstream o;
  o.precision(10);
  o << x;
  return o.str();
}

/// Reads the members of one JSON object and remembers which were read.
class Reader {
 public:
  Reader(const nlohmann::json& object, std::string path) : object_(object), path_(std::move(path))
  {
    if (!object_.is_object()) fail(path_, "expected an object, got " + type_name(object_));
  }

  [[noreturn]] static void fail(const std::string& key, const std::string& problem)
  {
    throw CaseError(key + ": " + problem);
  }

  std::string key(const std::string& name) const { return path_.empty() ? name : path_ + "." + name; }
  bool has(const std::string& name) const { return object_.contains(name); }
  const nlohmann::json& raw(const std::string& name)
  {
    if (!has(name)) fail(key(name), "missing");
    used_.insert(name);
    return object_.at(name);
  }

  /// An integer in [lo, hi] (JSON integers beyond int's range are refused, not wrapped).
  static int as_integer(const nlohmann::json& v, const std::string& key, int lo, int hi)
  {
    const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
    if (!v.is_number_integer()) fail(key, "expected an integer " + range + ", got " + v.dump());
    bool in_range = false;
    if (v.is_number_unsigned()) {  // a non-negative integer; compared as unsigned (hi ≥ 0 here)
      const std::uint64_t u = v.get<std::uint64_t>();
      in_range = hi >= 0 && u <= static_cast<std::uint64_t>(hi) && static_cast<std::int64_t>(u) >= lo;
    } else {
      const std::int64_t i = v.get<std::int64_t>();
      in_range = i >= lo && i <= hi;
    }
    if (!in_range) fail(key, "must be an integer " + range + " (got " + v.dump() + ")");
    return static_cast<int>(v.get<std::int64_t>());
  }

  static double as_number(const nlohmann::json& v, const std::string& key)
  {
    if (!v.is_number()) fail(key, "expected a number, got " + type_name(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(key, "must be finite (got " + v.dump() + ")");
    return x;
  }
  double number(const std::string& name)
  {
    if (!has(name)) fail(key(name), "missing");
    return as_number(raw(name), key(name));
  }
  std::optional<double> optional_number(const std::string& name)
  {
    if (!has(name)) return std::nullopt;
    return number(name);
  }
  double positive(const std::string& name)
  {
    const double v = number(name);
    if (!(v > 0)) fail(key(name), "must be positive (got " + num(v) + ")");
    return v;
  }
  std::string string(const std::string& name)
  {
    if (!has(name)) fail(key(name), "missing");
    const auto& v = raw(name);
    if (!v.is_string()) fail(key(name), "expected a string, got " + type_name(v));
    return v.get<std::string>();
  }
  template <std::size_t N>
  std::array<double, N> vector(const std::string& name)
  {
    const auto& v = raw(name);
    if (!v.is_array() || v.size() != N)
      fail(key(name), "expected an array of " + std::to_string(N) + " numbers, got " +
                          (v.is_array() ? "an array of " + std::to_string(v.size()) : type_name(v)));
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = as_number(v[i], key(name) + "[" + std::to_string(i) + "]");
    return out;
  }
  std::vector<double> list(const std::string& name)
  {
    const auto& v = raw(name);
    if (!v.is_array()) fail(key(name), "expected an array of numbers, got " + type_name(v));
    if (v.empty()) fail(key(name), "is empty");
    std::vector<double> out;
    for (std::size_t i = 0; i < v.size(); ++i) out.push_back(as_number(v[i], key(name) + "[" + std::to_string(i) + "]"));
    return out;
  }

  /// A square n × n matrix of numbers (an array of n rows), row-major.
  std::vector<double> square_matrix(const std::string& name, int n, bool symmetric)
  {
    const auto& v = raw(name);
    const std::string k = key(name);
    const std::string size = std::to_string(n) + " x " + std::to_string(n);
    if (!v.is_array() || v.size() != static_cast<std::size_t>(n))
      fail(k, "expected a " + size + " array of numbers (" + (v.is_array() ? std::to_string(v.size()) + " rows" : type_name(v)) + ")");
    std::vector<double> out;
    for (std::size_t a = 0; a < v.size(); ++a) {
      if (!v[a].is_array() || v[a].size() != static_cast<std::size_t>(n))
        fail(k + "[" + std::to_string(a) + "]", "expected a row of " + std::to_string(n) + " numbers (the matrix is " + size + ")");
      for (std::size_t b = 0; b < v[a].size(); ++b)
        out.push_back(as_number(v[a][b], k + "[" + std::to_string(a) + "][" + std::to_string(b) + "]"));
    }
    if (symmetric)
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < a; ++b) {
          const double x = out[static_cast<std::size_t>(n * a + b)], y = out[static_cast<std::size_t>(n * b + a)];
          if (std::abs(x - y) > 1e-12 * (std::abs(x) + std::abs(y)))
            fail(k, "must be symmetric (entry [" + std::to_string(a) + "][" + std::to_string(b) + "] is " + num(x) +
                        ", [" + std::to_string(b) + "][" + std::to_string(a) + "] is " + num(y) + ")");
        }
    return out;
  }

  /// Every member must have been read: the first one that was not is an unknown key.
  void finish(const std::string& hint = "") const
  {
    for (const auto& [name, value] : object_.items())
      if (!used_.count(name)) fail(key(name), "unknown key" + (hint.empty() ? "" : " (" + hint + ")"));
  }

 private:
  const nlohmann::json& object_;
  std::string path_;
  std::set<std::string> used_;
};

/// Plan half-extents (x, y after yaw) and draft of a parametric body.
struct Extent {
  double half_x, half_y, draft;
};

}  // namespace detail

/// The plan half-extents of a parametric body after yaw and its draft (the box must contain it).
inline detail::Extent body_extent(const BodySpec& b, double water_depth)
{
  const double yaw = b.yaw_deg * std::numbers::pi / 180.0;
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  if (b.shape == "hemisphere") return {b.radius, b.radius, b.radius};
  if (b.shape == "vertical_cylinder") return {b.radius, b.radius, b.draft};
  if (b.shape == "bottom_cylinder") return {b.radius, b.radius, water_depth};
  if (b.shape == "barge" || b.shape == "semisubmersible_hull")
    return {c * b.length / 2 + s * b.beam / 2, s * b.length / 2 + c * b.beam / 2, b.draft};
  // horizontal_cylinder: axis along x at yaw 0
  return {c * b.length / 2 + s * b.radius, s * b.length / 2 + c * b.radius, b.radius};
}

namespace detail {

/// The columns of a semisubmersible_hull (length, beam, draft, pontoon_height and column_radius
/// already read): what mesh::semisubmersible_hull needs, each problem named by its key.
inline void read_hull(Reader& r, BodySpec& b)
{
  if (!r.has("column_positions")) Reader::fail(r.key("column_positions"), "missing (shape \"semisubmersible_hull\" needs it)");
  b.column_positions = r.list("column_positions");
  if (b.column_positions.empty()) Reader::fail(r.key("column_positions"), "is empty (a hull needs at least one column)");
  if (r.has("column_shape")) {
    const std::string shape = r.string("column_shape");
    if (shape != "circular" && shape != "square")
      Reader::fail(r.key("column_shape"), "unknown column shape " + quote(shape) + " (circular, square)");
    b.square_columns = shape == "square";
  }
  if (r.has("axial_cell_ratio")) {
    b.axial_cell_ratio = r.number("axial_cell_ratio");
    if (!(b.axial_cell_ratio >= 1)) Reader::fail(r.key("axial_cell_ratio"), "must be at least 1 (got " + num(b.axial_cell_ratio) + ")");
  }
  const double s = 0.5 * b.beam;
  if (!(b.draft > b.pontoon_height))
    Reader::fail(r.key("draft"), num(b.draft) + " must exceed pontoon_height " + num(b.pontoon_height) +
                                     " (the columns stand on the pontoon and pierce the surface)");
  if (b.square_columns ? !(b.column_radius <= s) : !(b.column_radius < s))
    Reader::fail(r.key("column_radius"), num(b.column_radius) + " must be " + (b.square_columns ? "at most" : "less than") +
                                             " half the beam " + num(s) + " (a column stands on the pontoon)");
  std::vector<double> p = b.column_positions;
  std::sort(p.begin(), p.end());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!(std::abs(p[i]) <= 0.5 * b.length - s + 1e-12 * b.length))
      Reader::fail(r.key("column_positions"), "the column at " + num(p[i]) + " with its cell (beam/2 = " + num(s) +
                                                  " either side) does not lie on the pontoon: |position| <= " +
                                                  num(0.5 * b.length - s));
    if (i > 0 && !(p[i] - p[i - 1] >= b.beam - 1e-12 * b.length))
      Reader::fail(r.key("column_positions"), "columns at " + num(p[i - 1]) + " and " + num(p[i]) +
                                                  " are closer than the beam " + num(b.beam));
  }
}

}  // namespace detail

/// The key path ("output.wamit.ulen", "frequencies.omega[0]") of the value at which a SAX parse
/// fails: names the key of a number that overflows a double (1e999), which JSON readers refuse
/// before any key is read.
class FailurePath : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::string path;
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
#if NLOHMANN_JSON_VERSION_MAJOR > 3 || \
    (NLOHMANN_JSON_VERSION_MAJOR == 3 && NLOHMANN_JSON_VERSION_MINOR >= 8)
  bool binary(binary_t&) override
  {
    return value();
  }
#endif
  bool start_object(std::size_t) override
  {
    value();
    stack_.push_back({true, "", -1});
    return true;
  }
  bool key(string_t& k) override
  {
    stack_.back().key = k;
    return true;
  }
  bool end_object() override
  {
    stack_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override
  {
    value();
    stack_.push_back({false, "", -1});
    return true;
  }
  bool end_array() override
  {
    stack_.pop_back();
    return true;
  }
  /// The failing value is the innermost object's last key's, or the innermost array's next element.
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override
  {
    path.clear();
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
    for (const Level& l : stack_) {
      if (l.object) {
        if (!path.empty()) path += '.';
        path += l.key;
      } else {
        path += '[';
        path += std::to_string(l.index);
        path += ']';
      }
    }
    return false;
  }

 private:
  struct Level {
    bool object;
    std::string key;
    int index;
  };
  std::vector<Level> stack_;
  bool value()
  {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
    return true;
  }
};

/// Parses and checks the case file's text; `name` is used in messages.
inline Case parse_case(const std::string& text)
{
  using detail::num;
  using detail::quote;
  using detail::Reader;
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // parse_error; out_of_range for 1e999
    if (e.id == 406) {  // a number that overflows a double: name its key
      FailurePath where;
      nlohmann::json::sax_parse(text, &where);
      if (!where.path.empty()) throw CaseError(where.path + ": must be finite (not valid JSON: " + e.what() + ")");
    }
    std::string hint;
    for (const char* word : {"NaN", "Infinity"})
      if (text.find(word) != std::string::npos) hint = " (NaN and Infinity are not JSON numbers; deep water is \"depth\": \"infinite\")";
    throw CaseError(std::string("not valid JSON: ") + e.what() + hint);
  }
  Reader top(doc, "");
  Case c;
  if (top.has("rho")) c.rho = top.positive("rho");
  if (top.has("g")) c.g = top.positive("g");
  if (top.has("depth")) {
    const auto& d = top.raw("depth");
    if (d.is_string()) {
      if (d.get<std::string>() != "infinite")
        Reader::fail("depth", "expected a number or \"infinite\", got the string " + d.dump());
    } else {
      c.depth = top.positive("depth");
    }
  }
  if (top.has("mesh_level")) {
    const auto& l = top.raw("mesh_level");
    c.mesh_level = Reader::as_integer(l, "mesh_level", 1, 5);
    if (c.mesh_level < 1 || c.mesh_level > 5)
      Reader::fail("mesh_level", "must be 1, 2, 3, 4 or 5 (got " + std::to_string(c.mesh_level) + ")");
  }

  // frequencies: exactly one of omega, period, wavenumber
  if (!top.has("frequencies")) Reader::fail("frequencies", "missing");
  {
    Reader f(top.raw("frequencies"), "frequencies");
    int given = 0;
    for (const auto& [name, kind] : {std::pair{"omega", FrequencyKind::omega}, std::pair{"period", FrequencyKind::period},
                                     std::pair{"wavenumber", FrequencyKind::wavenumber}})
      if (f.has(name)) {
        ++given;
        c.frequency_kind = kind;
        c.frequency_values = f.list(name);
        for (std::size_t i = 0; i < c.frequency_values.size(); ++i)
          if (!(c.frequency_values[i] > 0))
            Reader::fail(f.key(name) + "[" + std::to_string(i) + "]",
                         "must be positive (got " + num(c.frequency_values[i]) + ")");
      }
    f.finish("give one of omega, period, wavenumber");
    if (given != 1)
      Reader::fail("frequencies", given == 0 ? "give one of \"omega\", \"period\", \"wavenumber\""
                                             : "give only one of \"omega\", \"period\", \"wavenumber\"");
  }
  if (top.has("headings_deg")) {
    c.headings_deg = top.list("headings_deg");
  }
  if (top.has("output")) {
    Reader o(top.raw("output"), "output");
    if (o.has("pressures")) {
      const auto& v = o.raw("pressures");
      if (!v.is_boolean()) Reader::fail("output.pressures", "expected true or false, got " + detail::type_name(v));
      c.write_pressures = v.get<bool>();
    }
    if (o.has("drift")) {
      const auto& v = o.raw("drift");
      if (!v.is_boolean()) Reader::fail("output.drift", "expected true or false, got " + detail::type_name(v));
      c.drift = v.get<bool>();
    }
    if (o.has("field_points")) {
      const auto& v = o.raw("field_points");
      if (!v.is_array()) Reader::fail("output.field_points", "expected a list of points [x, y, z], got " + detail::type_name(v));
      for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string key = "output.field_points[" + std::to_string(i) + "]";
        const auto& p = v[i];
        if (!p.is_array() || p.size() != 3) Reader::fail(key, "expected a point [x, y, z], got " + detail::type_name(p));
        std::array<double, 3> x{};
        for (std::size_t k = 0; k < 3; ++k) {
          if (!p[k].is_number()) Reader::fail(key, "expected numbers, got " + detail::type_name(p[k]));
          x[k] = p[k].get<double>();
          if (!std::isfinite(x[k])) Reader::fail(key, "coordinates must be finite");
        }
        if (x[2] > 0) Reader::fail(key, "z = " + num(x[2]) + " is above the free surface z = 0");
        c.field_points.push_back(x);
      }
    }
    if (o.has("wamit")) {
      const auto& v = o.raw("wamit");
      if (v.is_boolean()) {
        if (v.get<bool>()) c.wamit_ulen = 1.0;
      } else if (v.is_object()) {
        Reader w(v, "output.wamit");
        c.wamit_ulen = w.has("ulen") ? w.positive("ulen") : 1.0;
        w.finish("output.wamit has ulen");
      } else {
        Reader::fail("output.wamit", "expected true, false or {\"ulen\": L}, got " + detail::type_name(v));
      }
    }
    o.finish("output has pressures, drift, field_points, wamit");
  }

  if (!top.has("bodies")) Reader::fail("bodies", "missing");
  const auto& bodies = top.raw("bodies");
  if (!bodies.is_array()) Reader::fail("bodies", "expected an array of objects, got " + detail::type_name(bodies));
  if (bodies.empty()) Reader::fail("bodies", "is empty");
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    BodySpec b;
    b.where = "bodies[" + std::to_string(i) + "]";
    Reader r(bodies[i], b.where);
    const bool from_file = r.has("mesh");
    if (from_file) {
      if (r.has("shape")) Reader::fail(r.key("shape"), "a body is either \"shape\" or \"mesh\", not both");
      b.shape = "mesh";
      b.mesh_path = r.string("mesh");
      if (b.mesh_path.empty()) Reader::fail(r.key("mesh"), "is empty");
    } else {
      b.shape = r.string("shape");
      // required parameters per shape (docs/case-file.md)
      std::vector<std::string> required;
      if (b.shape == "hemisphere") required = {"radius"};
      else if (b.shape == "vertical_cylinder") required = {"radius", "draft"};
      else if (b.shape == "bottom_cylinder") required = {"radius"};
      else if (b.shape == "barge") required = {"length", "beam", "draft"};
      else if (b.shape == "horizontal_cylinder") required = {"radius", "length"};
      else if (b.shape == "semisubmersible_hull") required = {"length", "beam", "draft", "pontoon_height", "column_radius"};
      else
        Reader::fail(r.key("shape"), "unknown shape " + quote(b.shape) +
                                         " (hemisphere, vertical_cylinder, bottom_cylinder, barge, horizontal_cylinder, "
                                         "semisubmersible_hull)");
      for (const auto& p : required) {
        if (!r.has(p)) Reader::fail(r.key(p), "missing (shape " + quote(b.shape) + " needs it)");
        const double v = r.positive(p);
        if (p == "radius") b.radius = v;
        if (p == "draft") b.draft = v;
        if (p == "length") b.length = v;
        if (p == "beam") b.beam = v;
        if (p == "pontoon_height") b.pontoon_height = v;
        if (p == "column_radius") b.column_radius = v;
      }
      for (const char* p : {"radius", "draft", "length", "beam", "pontoon_height", "column_radius"})
        if (r.has(p) && std::find(required.begin(), required.end(), p) == required.end())
          Reader::fail(r.key(p), std::string("not a parameter of shape ") + quote(b.shape));
      const bool hull = b.shape == "semisubmersible_hull";
      for (const char* p : {"column_positions", "column_shape", "axial_cell_ratio"})
        if (r.has(p) && !hull) Reader::fail(r.key(p), std::string("not a parameter of shape ") + quote(b.shape));
      if (hull) read_hull(r, b);
      if (r.has("center")) {
        const auto xy = r.vector<2>("center");
        b.x = xy[0];
        b.y = xy[1];
      }
      if (r.has("yaw_deg")) b.yaw_deg = r.number("yaw_deg");
      if (b.shape == "horizontal_cylinder" || b.shape == "semisubmersible_hull") {
        const double q = b.yaw_deg / 90.0;
        if (std::abs(q - std::round(q)) > 1e-9)
          Reader::fail(r.key("yaw_deg"), std::string(b.shape == "horizontal_cylinder" ? "a horizontal cylinder" : "a semisubmersible hull") +
                                             "'s yaw must be a multiple of 90 (got " + num(b.yaw_deg) + ")");
      }
      if (r.has("box")) {
        Reader br(r.raw("box"), r.key("box"));
        BoxSpec box;
        box.half_x = br.positive("half_x");
        box.half_y = br.positive("half_y");
        if (br.has("depth")) {
          const auto& d = br.raw("depth");
          if (d.is_string()) {
            if (d.get<std::string>() != "seabed")
              Reader::fail(br.key("depth"), "expected a number or \"seabed\", got the string " + d.dump());
            box.seabed = true;
          } else {
            box.depth = br.positive("depth");
          }
        } else if (b.shape == "bottom_cylinder") {
          box.seabed = true;
        } else {
          Reader::fail(br.key("depth"), "missing (a number, or \"seabed\")");
        }
        br.finish("a box has half_x, half_y, depth");
        b.box = box;
      }
    }
    if (r.has("ref_point")) b.ref_point = r.vector<3>("ref_point");
    if (r.has("mass")) b.mass = r.positive("mass");
    if (r.has("cog")) b.cog = r.vector<3>("cog");
    if (r.has("inertia")) {
      const auto& v = r.raw("inertia");
      std::array<double, 9> m{};
      if (v.is_array() && v.size() == 3 && v[0].is_array()) {
        for (std::size_t a = 0; a < 3; ++a) {
          if (!v[a].is_array() || v[a].size() != 3) Reader::fail(r.key("inertia"), "expected a 3 x 3 array of numbers");
          for (std::size_t bb = 0; bb < 3; ++bb)
            m[3 * a + bb] = Reader::as_number(v[a][bb], r.key("inertia") + "[" + std::to_string(a) + "][" + std::to_string(bb) + "]");
        }
      } else {
        Reader::fail(r.key("inertia"), "expected a 3 x 3 array of numbers, got " + detail::type_name(v));
      }
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t bb = 0; bb < a; ++bb)
          if (std::abs(m[3 * a + bb] - m[3 * bb + a]) > 1e-9 * (std::abs(m[3 * a + bb]) + std::abs(m[3 * bb + a])))
            Reader::fail(r.key("inertia"), "must be symmetric");
      for (std::size_t a = 0; a < 3; ++a)
        if (!(m[4 * a] > 0)) Reader::fail(r.key("inertia"), "diagonal entries must be positive");
      b.inertia = m;
    }
    if (r.has("fixed")) {
      const auto& v = r.raw("fixed");
      if (!v.is_boolean()) Reader::fail(r.key("fixed"), "expected true or false, got " + detail::type_name(v));
      b.fixed = v.get<bool>();
      if (!*b.fixed && b.shape == "bottom_cylinder")
        Reader::fail(r.key("fixed"), "a bottom_cylinder stands on the seabed and cannot float");
    }
    if (r.has("generalised_modes")) {
      const auto& v = r.raw("generalised_modes");
      if (!v.is_array()) Reader::fail(r.key("generalised_modes"), "expected an array of objects, got " + detail::type_name(v));
      for (std::size_t k = 0; k < v.size(); ++k) {
        Reader g(v[k], r.key("generalised_modes") + "[" + std::to_string(k) + "]");
        BodySpec::GeneralisedMode m;
        m.name = g.string("name");
        if (m.name.empty() || m.name.find(':') != std::string::npos)
          Reader::fail(g.key("name"), "must be a non-empty name without ':' (got " + quote(m.name) + ")");
        for (const char* rigid : {"surge", "sway", "heave", "roll", "pitch", "yaw"})
          if (m.name == rigid) Reader::fail(g.key("name"), quote(m.name) + " is a rigid mode's name");
        for (const auto& other : b.generalised_modes)
          if (other.name == m.name) Reader::fail(g.key("name"), quote(m.name) + " is given twice");
        m.kind = g.string("kind");
        if (m.kind != "vertical_bending") Reader::fail(g.key("kind"), "unknown kind " + quote(m.kind) + " (vertical_bending)");
        const auto& o = g.raw("order");
        m.order = Reader::as_integer(o, g.key("order"), 0, 40);
        g.finish("a generalised mode has name, kind, order");
        b.generalised_modes.push_back(m);
      }
    }
    if (r.has("external_stiffness")) b.external_stiffness = r.square_matrix("external_stiffness", b.n_modes(), false);
    if (r.has("external_damping")) b.external_damping = r.square_matrix("external_damping", b.n_modes(), true);
    r.finish(from_file ? "a mesh body has mesh, ref_point, mass, cog, inertia, fixed, generalised_modes, external_stiffness, external_damping"
                       : "a " + b.shape + " body has shape, its parameters, center, yaw_deg, box, ref_point, mass, cog, inertia, "
                         "fixed, generalised_modes, external_stiffness, external_damping");
    c.bodies.push_back(b);
  }
  if (top.has("combined_modes")) {
    const auto& v = top.raw("combined_modes");
    if (!v.is_array()) Reader::fail("combined_modes", "expected an array of objects, got " + detail::type_name(v));
    for (std::size_t k = 0; k < v.size(); ++k) {
      CombinedSpec m;
      m.where = "combined_modes[" + std::to_string(k) + "]";
      Reader g(v[k], m.where);
      m.name = g.string("name");
      if (m.name.empty() || m.name.find(':') != std::string::npos)
        Reader::fail(g.key("name"), "must be a non-empty name without ':' (got " + quote(m.name) + ")");
      for (const auto& other : c.combined_modes)
        if (other.name == m.name) Reader::fail(g.key("name"), quote(m.name) + " is given twice");
      Reader of(g.raw("of"), g.key("of"));
      for (const auto& [label, value] : g.raw("of").items()) {
        const double x = of.number(label);
        if (x == 0) Reader::fail(of.key(label), "a coefficient of 0 adds nothing");
        m.of.emplace_back(label, x);
      }
      if (m.of.empty()) Reader::fail(g.key("of"), "combines no modes");
      g.finish("a combined mode has name, of");
      c.combined_modes.push_back(m);
    }
  }
  if (top.has("couplings")) {
    const auto& v = top.raw("couplings");
    if (!v.is_array()) Reader::fail("couplings", "expected an array of objects, got " + detail::type_name(v));
    for (std::size_t k = 0; k < v.size(); ++k) {
      CouplingSpec s;
      s.where = "couplings[" + std::to_string(k) + "]";
      Reader g(v[k], s.where);
      const auto& ab = g.raw("bodies");
      const int nb = static_cast<int>(c.bodies.size());
      if (!ab.is_array() || ab.size() != 2 || !ab[0].is_number_integer() || !ab[1].is_number_integer())
        Reader::fail(g.key("bodies"), "expected two body indices [a, b], got " + ab.dump());
      s.body_a = Reader::as_integer(ab[0], g.key("bodies") + "[0]", 0, nb - 1);
      s.body_b = Reader::as_integer(ab[1], g.key("bodies") + "[1]", 0, nb - 1);
      if (s.body_a < 0 || s.body_a >= nb || s.body_b < 0 || s.body_b >= nb || s.body_a == s.body_b)
        Reader::fail(g.key("bodies"), "must be two different bodies 0 to " + std::to_string(nb - 1) + " (got " + ab.dump() + ")");
      const int n = c.bodies[static_cast<std::size_t>(s.body_a)].n_modes() + c.bodies[static_cast<std::size_t>(s.body_b)].n_modes();
      if (g.has("stiffness")) s.stiffness = g.square_matrix("stiffness", n, false);
      if (g.has("damping")) s.damping = g.square_matrix("damping", n, true);
      if (s.stiffness.empty() && s.damping.empty()) Reader::fail(s.where, "give \"stiffness\", \"damping\" or both");
      g.finish("a coupling has bodies, stiffness, damping");
      c.couplings.push_back(s);
    }
  }
  if (top.has("symmetry")) {
    c.symmetry = top.string("symmetry");
    if (c.symmetry != "auto" && c.symmetry != "none" && c.symmetry != "x" && c.symmetry != "y" && c.symmetry != "xy")
      Reader::fail("symmetry", "unknown value " + quote(c.symmetry) + " (auto, none, x, y or xy)");
  }
  if (top.has("threads")) c.threads = Reader::as_integer(top.raw("threads"), "threads", 0, 4096);
  if (top.has("memory_limit_gb")) {
    c.memory_limit_gb = top.positive("memory_limit_gb");
    if (*c.memory_limit_gb > 1e6) Reader::fail("memory_limit_gb", "must be at most 1e6 (got " + num(*c.memory_limit_gb) + ")");
  }
  top.finish("top-level keys: rho, g, depth, bodies, mesh_level, frequencies, headings_deg, output, combined_modes, couplings, "
             "symmetry, threads, memory_limit_gb");

  // -- checks that need several keys: the body in the water, the box around the body ----------
  for (const BodySpec& b : c.bodies) {
    if (b.shape == "mesh") continue;
    if (b.shape == "bottom_cylinder" && !std::isfinite(c.depth))
      Reader::fail(b.where + ".shape", "a bottom_cylinder needs a finite \"depth\" (the water is infinitely deep)");
    const auto e = body_extent(b, c.depth);
    if (b.shape != "bottom_cylinder" && !(e.draft < c.depth)) {
      const std::string what = b.shape == "vertical_cylinder" || b.shape == "barge" || b.shape == "semisubmersible_hull" ? "draft" : "radius";
      Reader::fail(b.where + "." + what, num(e.draft) + " reaches the seabed at depth " + num(c.depth) +
                                             ": the body must float in the water (use bottom_cylinder for a column on the seabed)");
    }
    if (b.box) {
      const BoxSpec& box = *b.box;
      if (box.seabed && !std::isfinite(c.depth))
        Reader::fail(b.where + ".box.depth", "\"seabed\" needs a finite water \"depth\"");
      if (b.shape == "bottom_cylinder" && !box.seabed && box.depth != c.depth)
        Reader::fail(b.where + ".box.depth", "the box of a bottom_cylinder reaches the seabed (omit depth or write \"seabed\")");
      if (!(box.half_x > e.half_x))
        Reader::fail(b.where + ".box.half_x", num(box.half_x) + " is smaller than the body's half-extent " +
                                                  num(e.half_x) + " along x: the box must contain the body");
      if (!(box.half_y > e.half_y))
        Reader::fail(b.where + ".box.half_y", num(box.half_y) + " is smaller than the body's half-extent " +
                                                  num(e.half_y) + " along y: the box must contain the body");
      if (!box.seabed && !(box.depth > e.draft))
        Reader::fail(b.where + ".box.depth", num(box.depth) + " is not below the body's draft " +
                                                 num(e.draft) + ": the box must contain the body");
      if (!box.seabed && box.depth > c.depth)
        Reader::fail(b.where + ".box.depth", num(box.depth) + " exceeds the water depth " + num(c.depth));
    }
  }
  return c;
}

}  // namespace cfebi_run
