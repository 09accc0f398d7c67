#pragma once
/// \file
/// Modes of motion of the bodies: the six rigid modes of every body, generalised modes given as
/// displacement fields, and combined modes made of other modes (docs/theory.md "Frequencies,
/// modes and equations of motion").
///
/// A mode j moves the wetted surface by a displacement field u_j(x) per unit amplitude; its
/// generalised normal is n^B_j = u_j · n^B (n^B the body normal into the fluid), which for the
/// rigid modes is (n^B, (x − x_ref) × n^B). A ModeSet numbers the modes of all bodies:
///
///   rigid modes first, body-major: 6b + j (surge, sway, heave, roll, pitch, yaw of body b,
///   rotations about the body's reference point), labels "body<b>:surge" …;
///   then the generalised modes in the order they were added, labels "body<b>:<name>";
///   then the combined modes, labels "combined:<name>".
///
///   hydro::ModeSet modes({{0, 0, 0}, {4, 0, 0}});                   // two bodies, 12 rigid modes
///   modes.add_generalised(0, "bend2", hydro::vertical_bending(2, 10.0, {0, 0, 0}, 0.0));
///   modes.add_combined("split", {{"body0:sway", 1.0}, {"body1:sway", -1.0}});

#include <cfebi/core/error.hpp>
#include <cfebi/mesh/mesh.hpp>

#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

namespace cfebi::hydro {

/// Rigid-body modes in the order of the 6 × 6 blocks.
enum class RigidMode : int { surge = 0, sway = 1, heave = 2, roll = 3, pitch = 4, yaw = 5 };

constexpr std::string_view to_string(RigidMode m)
{
  constexpr std::array<std::string_view, 6> names{"surge", "sway", "heave", "roll", "pitch", "yaw"};
  return names[static_cast<std::size_t>(m)];
}

/// The generalised body normal (n^B, (x − x_ref) × n^B) for the unit normal n^B into the fluid.
inline std::array<double, 6> generalised_normal(const mesh::Point3& x, const mesh::Point3& n_body,
                                                const mesh::Point3& reference)
{
  const double rx = x[0] - reference[0], ry = x[1] - reference[1], rz = x[2] - reference[2];
  return {n_body[0],
          n_body[1],
          n_body[2],
          ry * n_body[2] - rz * n_body[1],
          rz * n_body[0] - rx * n_body[2],
          rx * n_body[1] - ry * n_body[0]};
}

/// The displacement of rigid mode j (0 … 5) at x: e_j, or e_{j−3} × (x − x_ref).
inline mesh::Point3 rigid_displacement(int j, const mesh::Point3& x, const mesh::Point3& reference)
{
  const double rx = x[0] - reference[0], ry = x[1] - reference[1], rz = x[2] - reference[2];
  switch (j) {
    case 0: return {1, 0, 0};
    case 1: return {0, 1, 0};
    case 2: return {0, 0, 1};
    case 3: return {0, -rz, ry};
    case 4: return {rz, 0, -rx};
    default: return {-ry, rx, 0};
  }
}

/// A generalised mode's displacement field u(x) per unit amplitude and its divergence ∇·u
/// (needed by the restoring matrix; when not given it is taken by central differences).
struct DisplacementField {
  std::function<mesh::Point3(const mesh::Point3&)> displacement;
  std::function<double(const mesh::Point3&)> divergence;
};

namespace detail {
/// P_n, P_n′, P_n″ at t by the three-term recurrences.
inline std::array<double, 3> legendre(int n, double t)
{
  double p0 = 1, p1 = t, d0 = 0, d1 = 1, s0 = 0, s1 = 0;
  if (n == 0) return {1, 0, 0};
  for (int k = 1; k < n; ++k) {
    const double p2 = ((2 * k + 1) * t * p1 - k * p0) / (k + 1);
    const double d2 = d0 + (2 * k + 1) * p1;  // P′_{k+1} = P′_{k−1} + (2k + 1) P_k
    const double s2 = s0 + (2 * k + 1) * d1;
    p0 = p1, p1 = p2, d0 = d1, d1 = d2, s0 = s1, s1 = s2;
  }
  return {p1, d1, s1};
}
}  // namespace detail

/// The vertical bending mode of order n of a body of length L (Newman 1994): the Legendre
/// deflection w = P_n(2x′/L) along the body's axis x′ (through `centre`, at angle `yaw` from +x)
/// with beam kinematics u = (−z′ w′(x′), 0, w(x′)) in the body's axes, z′ = z − centre_z;
/// ∇·u = −z′ w″(x′). Order 0 is heave, order 1 is −(2/L) × pitch about `centre`.
inline DisplacementField vertical_bending(int order, double length, const mesh::Point3& centre, double yaw)
{
  CFEBI_REQUIRE(order >= 0 && order <= 40, "vertical bending order " << order << " must be 0 to 40");
  CFEBI_REQUIRE(std::isfinite(length) && length > 0, "body length " << length << " must be positive");
  CFEBI_REQUIRE(std::isfinite(yaw), "yaw " << yaw << " must be finite");
  const double ca = std::cos(yaw), sa = std::sin(yaw), s = 2 / length;
  auto local = [=](const mesh::Point3& x) {
    const double xp = (x[0] - centre[0]) * ca + (x[1] - centre[1]) * sa;
    return std::pair{detail::legendre(order, s * xp), x[2] - centre[2]};
  };
  DisplacementField f;
  f.displacement = [=](const mesh::Point3& x) {
    const auto [p, zp] = local(x);
    const double ux = -zp * s * p[1];
    return mesh::Point3{ux * ca, ux * sa, p[0]};
  };
  f.divergence = [=](const mesh::Point3& x) {
    const auto [p, zp] = local(x);
    return -zp * s * s * p[2];
  };
  return f;
}

/// The modes of all bodies of one solve (see the file comment for their order and labels).
class ModeSet {
 public:
  /// One part of a mode: `coefficient` × (rigid mode `rigid` of body `body`, or its `field`).
  struct Term {
    int body = 0;
    int rigid = -1;  ///< 0 … 5, or −1 for a displacement field
    std::shared_ptr<const DisplacementField> field;
    double coefficient = 1;
  };
  struct Mode {
    std::string label;
    std::vector<Term> terms;
    bool combined = false;
  };

  ModeSet() = default;

  /// The six rigid modes of each body, rotations about reference_points[b].
  explicit ModeSet(std::vector<mesh::Point3> reference_points) : reference_points_(std::move(reference_points))
  {
    for (std::size_t b = 0; b < reference_points_.size(); ++b)
      for (int j = 0; j < 6; ++j)
        modes_.push_back({"body" + std::to_string(b) + ":" + std::string(to_string(static_cast<RigidMode>(j))),
                          {{static_cast<int>(b), j, nullptr, 1.0}},
                          false});
    n_rigid_ = static_cast<int>(modes_.size());
  }

  /// A generalised mode of body b (label "body<b>:<name>"); returns its index. Generalised modes
  /// are added before any combined mode.
  int add_generalised(int body, const std::string& name, DisplacementField field)
  {
    CFEBI_REQUIRE(body >= 0 && body < n_bodies(), "generalised mode \"" << name << "\": body " << body << " does not exist ("
                                                                       << n_bodies() << " bodies)");
    CFEBI_REQUIRE(static_cast<bool>(field.displacement), "generalised mode \"" << name << "\" has no displacement field");
    CFEBI_REQUIRE(n_combined() == 0, "generalised mode \"" << name << "\" added after a combined mode");
    const std::string label = "body" + std::to_string(body) + ":" + name;
    check_new_label(label);
    modes_.push_back({label, {{body, -1, std::make_shared<const DisplacementField>(std::move(field)), 1.0}}, false});
    return n_modes() - 1;
  }

  /// A combined mode Σ c_i (mode i) of existing rigid or generalised modes, named by label
  /// (label "combined:<name>"); returns its index.
  int add_combined(const std::string& name, const std::vector<std::pair<std::string, double>>& of)
  {
    CFEBI_REQUIRE(!of.empty(), "combined mode \"" << name << "\" combines no modes");
    Mode m{"combined:" + name, {}, true};
    check_new_label(m.label);
    for (const auto& [label, c] : of) {
      CFEBI_REQUIRE(std::isfinite(c), "combined mode \"" << name << "\": coefficient of " << label << " is " << c);
      const int i = index(label);
      CFEBI_REQUIRE(!modes_[static_cast<std::size_t>(i)].combined,
                    "combined mode \"" << name << "\": " << label << " is itself a combined mode");
      for (Term t : modes_[static_cast<std::size_t>(i)].terms) {
        t.coefficient *= c;
        m.terms.push_back(std::move(t));
      }
      m_of_.emplace_back(n_modes(), i, c);
    }
    modes_.push_back(std::move(m));
    return n_modes() - 1;
  }

  int n_bodies() const { return static_cast<int>(reference_points_.size()); }
  int n_modes() const { return static_cast<int>(modes_.size()); }
  int n_rigid() const { return n_rigid_; }
  int n_combined() const
  {
    int n = 0;
    for (const auto& m : modes_) n += m.combined;
    return n;
  }
  /// Rigid and generalised modes: the independent coordinates of the motions.
  int n_independent() const { return n_modes() - n_combined(); }
  const Mode& mode(int i) const { return modes_.at(static_cast<std::size_t>(i)); }
  const std::vector<mesh::Point3>& reference_points() const { return reference_points_; }

  std::vector<std::string> labels() const
  {
    std::vector<std::string> out;
    for (const auto& m : modes_) out.push_back(m.label);
    return out;
  }

  /// The index of the mode with this label; throws naming it.
  int index(const std::string& label) const
  {
    for (int i = 0; i < n_modes(); ++i)
      if (modes_[static_cast<std::size_t>(i)].label == label) return i;
    CFEBI_REQUIRE(false, "no mode \"" << label << "\" (modes: " << joined() << ")");
    return -1;
  }

  /// The body a rigid or generalised mode moves (−1 for a combined mode).
  int body(int i) const { return mode(i).combined ? -1 : mode(i).terms.front().body; }

  /// The combination matrix C (n_modes × n_independent): mode i = Σ_j C(i, j) (independent mode j).
  template <class Matrix>
  Matrix combination() const
  {
    Matrix c = Matrix::Zero(n_modes(), n_independent());
    for (int i = 0; i < n_independent(); ++i) c(i, i) = 1;
    for (const auto& [m, i, v] : m_of_) c(m, i) += v;
    return c;
  }

  /// u of mode i at x of body b (zero when mode i does not move body b).
  mesh::Point3 displacement(int i, int b, const mesh::Point3& x) const
  {
    mesh::Point3 u{0, 0, 0};
    for (const Term& t : mode(i).terms) {
      if (t.body != b) continue;
      const mesh::Point3 v = t.rigid >= 0 ? rigid_displacement(t.rigid, x, reference_points_[static_cast<std::size_t>(b)])
                                          : t.field->displacement(x);
      for (int k = 0; k < 3; ++k) u[static_cast<std::size_t>(k)] += t.coefficient * v[static_cast<std::size_t>(k)];
    }
    return u;
  }

  /// ∇·u of mode i at x of body b (0 for rigid modes).
  double divergence(int i, int b, const mesh::Point3& x) const
  {
    double d = 0;
    for (const Term& t : mode(i).terms) {
      if (t.body != b || t.rigid >= 0) continue;
      if (t.field->divergence) {
        d += t.coefficient * t.field->divergence(x);
        continue;
      }
      for (int k = 0; k < 3; ++k) {
        const double h = 1e-5 * (1 + std::abs(x[static_cast<std::size_t>(k)]));
        mesh::Point3 xp = x, xm = x;
        xp[static_cast<std::size_t>(k)] += h;
        xm[static_cast<std::size_t>(k)] -= h;
        d += t.coefficient * (t.field->displacement(xp)[static_cast<std::size_t>(k)] -
                              t.field->displacement(xm)[static_cast<std::size_t>(k)]) /
             (2 * h);
      }
    }
    return d;
  }

  /// n^B_i = u_i · n^B of every mode at a point x of body b with body normal n (out[i]).
  template <class Vector>
  void normals(int b, const mesh::Point3& x, const mesh::Point3& n, Vector& out) const
  {
    const auto gn = generalised_normal(x, n, reference_points_[static_cast<std::size_t>(b)]);
    for (int i = 0; i < n_modes(); ++i) {
      double v = 0;
      for (const Term& t : modes_[static_cast<std::size_t>(i)].terms) {
        if (t.body != b) continue;
        if (t.rigid >= 0) v += t.coefficient * gn[static_cast<std::size_t>(t.rigid)];
        else {
          const mesh::Point3 u = t.field->displacement(x);
          v += t.coefficient * (u[0] * n[0] + u[1] * n[1] + u[2] * n[2]);
        }
      }
      out[i] = v;
    }
  }

 private:
  void check_new_label(const std::string& label) const
  {
    for (const auto& m : modes_) CFEBI_REQUIRE(m.label != label, "mode \"" << label << "\" is defined twice");
  }
  std::string joined() const
  {
    std::string s;
    for (const auto& m : modes_) s += (s.empty() ? "" : ", ") + m.label;
    return s;
  }

  std::vector<mesh::Point3> reference_points_;
  std::vector<Mode> modes_;
  std::vector<std::tuple<int, int, double>> m_of_;  // (combined mode, independent mode, coefficient)
  int n_rigid_ = 0;
};

}  // namespace cfebi::hydro
