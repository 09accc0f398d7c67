#pragma once
/// \file
/// Radiation and diffraction at one frequency, in one coupled solve: added mass A, damping B
/// (n_modes square: the rigid modes of every body, then generalised and combined modes,
/// hydro/modes.hpp) and the wave exciting forces X per heading, by direct pressure integration
/// and by the Haskind relation; plus the identity checks every solver must pass: symmetry of A
/// and B, B ≥ 0, Haskind = direct, and the energy relation
/// B_ij = k/(8πρgC_g) ∫₀^{2π} X_i(β) X_j*(β) dβ.
///
/// Conventions (derivations in docs/theory.md "Diffraction and exciting forces"):
/// time dependence e^{−iωt}; n^B the body normal into the fluid; the incident wave of unit
/// amplitude and heading β (direction of propagation, from +x toward +y)
///
///   φ0 = −(ig/ω) cosh k(z+d)/cosh kd · e^{ik(x cos β + y sin β)}   (deep water: e^{kz}),
///
/// so that the elevation (iω/g) φ0(z = 0) is e^{ik(x cos β + y sin β)}. The scattered potential φ7
/// has ∂φ7/∂n^B = −∂φ0/∂n^B; the weak form's normal points out of V1 (into the body), so its
/// load is P7(a) = ∫_{S_B} (∂φ0/∂n^B) N_a dS. Radiation potentials are per unit displacement,
/// φ_j = iω ψ_j with (K1 + K2) ψ_j = Q_j as in radiation.hpp. Then
///
///   X_i       = −iωρ [ ∫ φ0 n^B_i dS + Q_iᵀ φ7 ]     (direct)
///   X_i^H     = −iωρ [ ∫ φ0 n^B_i dS + ψ_iᵀ P7 ]      (Haskind: ρ ∫ (φ0 ∂φ_i/∂n^B − φ_i ∂φ0/∂n^B) dS)
///
/// The two differ only by the asymmetry of the discrete system (K2 = −W V⁻¹U is symmetric only
/// up to the integral equation's discretisation error); the energy relation is the independent
/// check (far-field energy flux against the near-field damping).
///
///   const hydro::Frequency f = hydro::Frequency::from_nu(nu, water);
///   const auto g = hydro::make_green<green::InfiniteDepthGreen>(f);
///   const hydro::CoupledSystem<element::Hex20> system(body.mesh, bie::singular_model(g));
///   const auto r = hydro::solve_frequency(system, g, f, {0.0, pi / 2}, hydro::ModeSet({{0, 0, 0}}));
///   r.excitation(0, 2);   // heave force of heading 0, per unit wave amplitude
///
/// Several bodies: the body faces' BoundaryTag::body ids, sorted ascending, number the bodies
/// b = 0, 1, …; rows 6b … 6b + 5 are body b's surge, sway, heave, roll, pitch, yaw about its
/// reference point (ModeSet::reference_points).
///
/// Every integral over the bodies (Q, the diffraction load P7, ∫ φ0 n^B_i dS) uses one rule,
/// BodyQuadrature<E> ((degree + 2)² Gauss points per face: exact for ∫ N_a n^B_i dS on
/// isoparametric faces of degree ≤ 2, rotations included, and a point more for the oscillating
/// φ0). body_pressures gives p = iωρφ at that rule's points, so Σ w p n^B_i over them is the
/// F_ij and X_i of the result to round-off (docs/theory.md "Body pressures").
///
/// CoupledSolver<E, VolumeRule, Green, Symmetry> fixes the element, the FE rule and the Green's
/// function in one type (docs/solver.md "Composition at compile time").

#include <cfebi/bie/green_models.hpp>
#include <cfebi/core/constants.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/element/isoparametric.hpp>
#include <cfebi/fem/element_matrices.hpp>
#include <cfebi/green/green_value.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/modes.hpp>
#include <cfebi/hydro/radiation.hpp>
#include <cfebi/hydro/symmetric_system.hpp>
#include <cfebi/hydro/waves.hpp>
#include <cfebi/mesh/mesh.hpp>
#include <cfebi/quadrature/tensor_rule.hpp>
#include <cfebi/special/dispersion.hpp>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <concepts>
#include <limits>
#include <string>
#include <vector>

namespace cfebi::hydro {

/// The distinct BoundaryTag::body ids of the mesh's body faces, ascending (body b ↔ ids[b]).
template <class E>
std::vector<int> body_ids(const mesh::Mesh<E>& mesh)
{
  std::vector<int> ids;
  for (const auto& f : mesh.boundary_faces)
    if (f.tag.kind == mesh::BoundaryKind::body) ids.push_back(f.tag.body);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  CFEBI_REQUIRE(!ids.empty(), "the mesh has no body faces (BoundaryKind::body)");
  return ids;
}

/// The rule of every integral over the bodies in solve_frequency and of body_pressures:
/// (degree + 2) Gauss points per direction of the face. For faces of degree p ≤ 2 it integrates
/// N_a n^B_i dS exactly for all six modes: n dS is a polynomial of degree 2p − 1 per variable,
/// (x − x_ref) × n dS of 3p − 1, times N_a at most 4p − 1 ≤ 2 (p + 2) − 1.
template <class E>
using BodyQuadrature = quadrature::TensorRule<quadrature::GaussLegendre<E::FaceElement::degree + 2>, E::dim - 1>;

namespace detail {
/// Calls f(b, face_index, s, w, nodes) at every point q of the face rule Rule on every body face:
/// b the body's index in `ids`, s the face's surface map at q (s.x, s.unit_normal out of the
/// fluid element, s.shape), w = weight × area element, nodes the face's mesh nodes.
template <class E, class Rule, class F>
void for_each_body_point(const mesh::Mesh<E>& mesh, const std::vector<int>& ids, F&& f)
{
  using Face = typename E::FaceElement;
  for (int fi = 0; fi < static_cast<int>(mesh.boundary_faces.size()); ++fi) {
    const auto& face = mesh.boundary_faces[static_cast<std::size_t>(fi)];
    if (face.tag.kind != mesh::BoundaryKind::body) continue;
    const int b = static_cast<int>(std::lower_bound(ids.begin(), ids.end(), face.tag.body) - ids.begin());
    const auto x = element::face_coordinates<E>(mesh.element_nodes(face.element), face.local_face);
    const auto nodes = mesh.face_nodes(face);
    for (int q = 0; q < Rule::n_points; ++q) {
      const auto s = element::surface_map<Face>(x, Rule::points[q], face.local_face);
      f(b, fi, s, Rule::weights[q] * s.area_element, nodes);
    }
  }
}
}  // namespace detail

/// Q (n_nodes × n_modes): Q(a, i) = ∫_{S_B} n^B_i N_a dS, n^B_i = u_i · n^B the generalised normal
/// of mode i (on the faces of the bodies that mode i moves), by the face rule Rule.
template <class E, class Rule = BodyQuadrature<E>>
Eigen::MatrixXd body_normal_loads(const mesh::Mesh<E>& mesh, const ModeSet& modes)
{
  using Face = typename E::FaceElement;
  const std::vector<int> ids = body_ids(mesh);
  CFEBI_REQUIRE(modes.n_bodies() == static_cast<int>(ids.size()),
                "the modes are of " << modes.n_bodies() << " bodies, the mesh has " << ids.size() << " (body faces' ids)");
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(mesh.n_nodes(), modes.n_modes());
  Eigen::VectorXd n_i(modes.n_modes());
  detail::for_each_body_point<E, Rule>(mesh, ids, [&](int b, int, const auto& s, double w, const auto& nodes) {
    modes.normals(b, {s.x[0], s.x[1], s.x[2]}, {-s.unit_normal[0], -s.unit_normal[1], -s.unit_normal[2]}, n_i);
    for (int a = 0; a < Face::n_nodes; ++a) q.row(nodes[a]) += (w * s.shape[a]) * n_i.transpose();
  });
  return q;
}

/// The incident-wave data on the bodies, for each heading h:
///   load(a, h)     = ∫_{S_B} (∂φ0/∂n^B) N_a dS     (the diffraction load of the weak form)
///   froude_krylov(h, i) = ∫_{S_B} φ0 n^B_i dS       (mode i)
/// by the face rule Rule (default one point more per direction than the element's rule, since
/// φ0 oscillates along the body).
struct IncidentWaveData {
  Eigen::MatrixXcd load;           ///< n_nodes × n_headings
  Eigen::MatrixXcd froude_krylov;  ///< n_headings × n_modes
};

template <class E, class Rule = BodyQuadrature<E>>
IncidentWaveData incident_wave_data(const mesh::Mesh<E>& mesh, const Frequency& f, const std::vector<double>& headings,
                                    const ModeSet& modes)
{
  using Face = typename E::FaceElement;
  using Complex = std::complex<double>;
  const std::vector<int> ids = body_ids(mesh);
  CFEBI_REQUIRE(modes.n_bodies() == static_cast<int>(ids.size()),
                "the modes are of " << modes.n_bodies() << " bodies, the mesh has " << ids.size() << " (body faces' ids)");
  std::vector<IncidentWave> waves;
  for (double beta : headings) waves.emplace_back(f, beta);
  const int nh = static_cast<int>(headings.size());
  IncidentWaveData out;
  out.load = Eigen::MatrixXcd::Zero(mesh.n_nodes(), nh);
  out.froude_krylov = Eigen::MatrixXcd::Zero(nh, modes.n_modes());
  Eigen::VectorXd n_i(modes.n_modes());
  detail::for_each_body_point<E, Rule>(mesh, ids, [&](int b, int, const auto& s, double w, const auto& nodes) {
    const mesh::Point3 p{s.x[0], s.x[1], s.x[2]};
    const mesh::Point3 n_body{-s.unit_normal[0], -s.unit_normal[1], -s.unit_normal[2]};
    modes.normals(b, p, n_body, n_i);
    for (int h = 0; h < nh; ++h) {
      const auto v = waves[static_cast<std::size_t>(h)].evaluate(p);
      const Complex dn = v.gradient[0] * n_body[0] + v.gradient[1] * n_body[1] + v.gradient[2] * n_body[2];
      for (int a = 0; a < Face::n_nodes; ++a) out.load(nodes[a], h) += w * s.shape[a] * dn;
      out.froude_krylov.row(h) += (w * v.potential) * n_i.transpose().cast<Complex>();
    }
  });
  return out;
}

/// Everything one frequency gives (see the file comment for the formulas).
struct FrequencyResult {
  Frequency frequency = Frequency::from_nu(1.0, {});  ///< ω, ν, k and the water of the solve
  std::vector<double> headings;     ///< radians, direction of propagation from +x toward +y
  std::vector<int> body_ids;        ///< BoundaryTag::body of body b = 0, 1, …
  ModeSet mode_set;                 ///< the modes of the rows and columns below
  std::vector<std::string> modes;   ///< their labels: "body0:surge" … "body0:yaw", …, generalised, combined
  Eigen::MatrixXd added_mass;       ///< n_modes²: A_ij, force i per unit acceleration of mode j
  Eigen::MatrixXd damping;          ///< n_modes²: B_ij, force i per unit velocity of mode j
  Eigen::MatrixXcd excitation;           ///< n_headings × n_modes, direct, per unit wave amplitude
  Eigen::MatrixXcd excitation_haskind;   ///< the same by the Haskind relation
  Eigen::MatrixXcd froude_krylov;        ///< the incident-wave part −iωρ ∫ φ0 n^B_i dS of both
  Eigen::MatrixXcd radiation_potential;    ///< n_nodes × n_modes, φ_j per unit displacement
  Eigen::MatrixXcd diffraction_potential;  ///< n_nodes × n_headings, scattered φ7 per unit amplitude
  /// ∂φ_j/∂n and ∂φ7/∂n on S_J (n out of the boxes, into V2), face-wise: n_flux × n_modes and
  /// n_flux × n_headings, numbered by the system's surface().element_flux (CoupledSystem::
  /// solve_with_flux). The data of the field outside the boxes (hydro/field.hpp).
  Eigen::MatrixXcd radiation_flux;
  Eigen::MatrixXcd diffraction_flux;

  double nu() const { return frequency.nu(); }
  double omega() const { return frequency.omega(); }
  double wavenumber() const { return frequency.wavenumber(); }
  const WaveConditions& water() const { return frequency.water(); }
  const std::vector<mesh::Point3>& reference_points() const { return mode_set.reference_points(); }
  int n_bodies() const { return static_cast<int>(body_ids.size()); }
  int n_modes() const { return static_cast<int>(modes.size()); }
  int n_headings() const { return static_cast<int>(headings.size()); }
};

/// A coupled system solve_frequency can solve: CoupledSystem, or SymmetricCoupledSystem (which
/// presents the mirror-completed problem: its mesh() and surface() are the full ones).
template <class S>
concept CoupledSystemType = requires(const S& s, const Eigen::MatrixXcd& phi) {
  s.mesh().n_nodes();
  s.surface().n_flux();
  { s.surface_potentials(phi) } -> std::convertible_to<Eigen::MatrixXcd>;
};

/// Radiation of every mode of `modes` and diffraction of every heading at frequency f, in one
/// coupled solve with n_modes + n_headings right-hand sides. g must be f's Green's function
/// (make_green(f); its singular model the system's).
template <CoupledSystemType System, class Green>
FrequencyResult solve_frequency(const System& system, const Green& g, const Frequency& f,
                                const std::vector<double>& headings, const ModeSet& modes)
{
  using Complex = std::complex<double>;
  for (std::size_t h = 0; h < headings.size(); ++h)
    CFEBI_REQUIRE(std::isfinite(headings[h]), "heading " << h << " is " << headings[h] << ", must be finite");
  detail::check_green(g, f);
  const auto& mesh = system.mesh();
  const double density = f.water().density;
  FrequencyResult r;
  r.frequency = f;
  r.headings = headings;
  r.body_ids = body_ids(mesh);
  r.mode_set = modes;
  r.modes = modes.labels();
  const Eigen::MatrixXd q = body_normal_loads(mesh, modes);  // checks the count
  const IncidentWaveData inc = incident_wave_data(mesh, f, headings, modes);
  const int nm = static_cast<int>(q.cols()), nh = static_cast<int>(headings.size());

  Eigen::MatrixXcd loads(mesh.n_nodes(), nm + nh);
  loads.leftCols(nm) = q.cast<Complex>();
  loads.rightCols(nh) = inc.load;
  Eigen::MatrixXcd flux;
  const Eigen::MatrixXcd solution = system.solve_with_flux(g, f.nu(), loads, flux);
  const Eigen::MatrixXcd psi = solution.leftCols(nm);
  const Complex i_omega(0, f.omega());
  const Eigen::MatrixXcd qc = q.cast<Complex>();

  const Eigen::MatrixXcd qpsi = qc.transpose() * psi;
  r.added_mass = density * qpsi.real();
  r.damping = density * f.omega() * qpsi.imag();
  r.radiation_potential = i_omega * psi;
  r.diffraction_potential = solution.rightCols(nh);
  r.radiation_flux = i_omega * flux.leftCols(nm);
  r.diffraction_flux = flux.rightCols(nh);

  const Complex factor = -i_omega * density;  // −iωρ
  r.froude_krylov = factor * inc.froude_krylov;
  r.excitation = factor * (inc.froude_krylov + (qc.transpose() * r.diffraction_potential).transpose());
  r.excitation_haskind = factor * (inc.froude_krylov + (psi.transpose() * inc.load).transpose());
  return r;
}

/// The same with the Green's function made from f (make_green<Green>(f)).
template <class Green, CoupledSystemType System>
FrequencyResult solve_frequency(const System& system, const Frequency& f,
                                const std::vector<double>& headings, const ModeSet& modes)
{
  return solve_frequency(system, make_green<Green>(f), f, headings, modes);
}

// ---------------------------------------------------------------------------------------------
// Body pressures (docs/theory.md "Body pressures").

/// The hydrodynamic pressure amplitudes on the wetted body surfaces at the points of a face rule
/// (body_pressures). Time dependence e^{−iωt}: the pressure is Re{p e^{−iωt}}, p = iωρφ, the
/// linear dynamic part −ρ ∂Φ/∂t (no hydrostatic −ρgz, no restoring term of a moving body).
/// Columns: radiation mode j = 6b + k per unit DISPLACEMENT amplitude ξ_j (multiply by 1/(−iω)
/// for per unit velocity), heading h per unit wave amplitude A = 1. Integrals:
///
///   F_ij = −Σ_q w_q p_j(q) n^B_i(q)  (= ω² A_ij + iω B_ij),   X_i = −Σ_q w_q p_h(q) n^B_i(q)
///
/// over the points q of body b (n^B_i about that body's reference point): integrate_pressures.
struct BodyPressures {
  std::vector<int> body;              ///< body index b = 0, 1, … of each point
  std::vector<int> face;              ///< the point's face: index into mesh.boundary_faces
  std::vector<mesh::Point3> points;   ///< x of each point
  std::vector<mesh::Point3> normals;  ///< unit body normal n^B, out of the body into the fluid
  std::vector<double> weights;        ///< rule weight × area element: Σ_q w_q f(q) ≈ ∫_{S_B} f dS
  Eigen::MatrixXcd radiation;         ///< n_points × 6 n_bodies: p_j = iωρ φ_j per unit displacement
  Eigen::MatrixXcd incident;          ///< n_points × n_headings: iωρ φ0 (the Froude-Krylov pressure)
  Eigen::MatrixXcd diffraction;       ///< n_points × n_headings: iωρ (φ0 + φ7), total, per unit amplitude

  int n_points() const { return static_cast<int>(points.size()); }
};

/// The pressures of one frequency's result on the body faces of `mesh` (the mesh of the solve):
/// φ_j, φ7 interpolated from the nodes by the face's shape functions, φ0 evaluated exactly, at
/// the points of Rule (default BodyQuadrature<E>, the rule of solve_frequency's body integrals,
/// so that integrate_pressures reproduces r's forces to round-off).
template <class E, class Rule = BodyQuadrature<E>>
BodyPressures body_pressures(const mesh::Mesh<E>& mesh, const FrequencyResult& r)
{
  static_assert(CompileTimeRule<Rule, E::dim - 1>, "body_pressures<E, Rule>: Rule must be a compile-time rule on the face");
  using Face = typename E::FaceElement;
  using Complex = std::complex<double>;
  CFEBI_REQUIRE(r.radiation_potential.rows() == mesh.n_nodes() && r.diffraction_potential.rows() == mesh.n_nodes(),
                "the result has potentials on " << r.radiation_potential.rows() << " nodes, the mesh has "
                                                << mesh.n_nodes());
  CFEBI_REQUIRE(r.diffraction_potential.cols() == r.n_headings() && r.radiation_potential.cols() == r.n_modes(),
                "the result's potentials do not match its " << r.n_modes() << " modes and " << r.n_headings()
                                                            << " headings");
  const std::vector<int> ids = body_ids(mesh);
  CFEBI_REQUIRE(ids == r.body_ids, "the mesh's bodies are not the result's");
  std::vector<IncidentWave> waves;
  for (double beta : r.headings) waves.emplace_back(r.frequency, beta);
  const Complex factor(0, r.omega() * r.water().density);  // iωρ
  const int nm = r.n_modes(), nh = r.n_headings();

  BodyPressures out;
  std::vector<std::array<double, Face::n_nodes>> shapes;
  std::vector<std::array<int, Face::n_nodes>> face_nodes;
  detail::for_each_body_point<E, Rule>(mesh, ids, [&](int b, int fi, const auto& s, double w, const auto& nodes) {
    out.body.push_back(b);
    out.face.push_back(fi);
    out.points.push_back({s.x[0], s.x[1], s.x[2]});
    out.normals.push_back({-s.unit_normal[0], -s.unit_normal[1], -s.unit_normal[2]});
    out.weights.push_back(w);
    std::array<double, Face::n_nodes> sh{};
    std::array<int, Face::n_nodes> nd{};
    for (int a = 0; a < Face::n_nodes; ++a) {
      sh[static_cast<std::size_t>(a)] = s.shape[a];
      nd[static_cast<std::size_t>(a)] = nodes[a];
    }
    shapes.push_back(sh);
    face_nodes.push_back(nd);
  });
  const int np = out.n_points();
  out.radiation = Eigen::MatrixXcd::Zero(np, nm);
  out.incident = Eigen::MatrixXcd::Zero(np, nh);
  out.diffraction = Eigen::MatrixXcd::Zero(np, nh);
  for (int p = 0; p < np; ++p) {
    const auto& sh = shapes[static_cast<std::size_t>(p)];
    const auto& nd = face_nodes[static_cast<std::size_t>(p)];
    for (int a = 0; a < Face::n_nodes; ++a) {
      const double n_a = sh[static_cast<std::size_t>(a)];
      const int node = nd[static_cast<std::size_t>(a)];
      out.radiation.row(p) += n_a * r.radiation_potential.row(node);
      out.diffraction.row(p) += n_a * r.diffraction_potential.row(node);
    }
    for (int h = 0; h < nh; ++h)
      out.incident(p, h) = waves[static_cast<std::size_t>(h)].evaluate(out.points[static_cast<std::size_t>(p)]).potential;
  }
  out.radiation *= factor;
  out.incident *= factor;
  out.diffraction = factor * out.diffraction + out.incident;
  return out;
}

/// The generalised forces of pressure columns p (n_points × n_columns, e.g. BodyPressures::
/// radiation or diffraction): F(c, i) = −Σ_q w_q p(q, c) n^B_i(q) for every mode i of `modes`.
/// Radiation columns give F_ij = ω² A_ij + iω B_ij (as F(j, i)); diffraction columns the
/// exciting forces X (n_headings × n_modes, the layout of FrequencyResult).
inline Eigen::MatrixXcd integrate_pressures(const BodyPressures& s, const Eigen::MatrixXcd& p, const ModeSet& modes)
{
  CFEBI_REQUIRE(p.rows() == s.n_points(), "pressures have " << p.rows() << " rows for " << s.n_points() << " points");
  const int nb = modes.n_bodies();
  Eigen::MatrixXcd f = Eigen::MatrixXcd::Zero(p.cols(), modes.n_modes());
  Eigen::VectorXd n_i(modes.n_modes());
  for (int q = 0; q < s.n_points(); ++q) {
    const int b = s.body[static_cast<std::size_t>(q)];
    CFEBI_REQUIRE(b >= 0 && b < nb, "point " << q << " is on body " << b << ", the modes are of " << nb << " bodies");
    modes.normals(b, s.points[static_cast<std::size_t>(q)], s.normals[static_cast<std::size_t>(q)], n_i);
    f -= (s.weights[static_cast<std::size_t>(q)] * p.row(q).transpose()) * n_i.transpose().cast<std::complex<double>>();
  }
  return f;
}

// ---------------------------------------------------------------------------------------------
// Compile-time composition: CoupledSolver<E, VolumeRule, Green, Symmetry>.

/// The trivial symmetry group: the mesh covers the whole fluid domain.
using NoSymmetry = symmetry::Trivial;

/// A Green's function type the CoupledSolver can build per frequency: GreenFunction, made from
/// (ν) for deep water (InfiniteDepthGreen) or (ν, depth) for finite depth (FiniteDepthGreen),
/// with a bie::singular_model overload.
template <class G>
concept WaveGreenFunction = green::GreenFunction<G> && FrequencyGreenFunction<G> &&
                            requires(const G& g) {
                              { bie::singular_model(g) } -> std::same_as<bie::SingularModel>;
                            };

namespace detail {
template <bool Reduced, class E, class G, class VolumeRule>
struct SystemOf {
  using type = CoupledSystem<E, VolumeRule>;
};
template <class E, class G, class VolumeRule>
struct SystemOf<true, E, G, VolumeRule> {
  using type = SymmetricCoupledSystem<E, G, VolumeRule>;
};
}  // namespace detail

/// One type for one composition: element E, FE volume rule, Green's function, symmetry group.
///
///   using Solver = hydro::CoupledSolver<element::Hex20, quadrature::TensorRule<quadrature::GaussLegendre<3>, 3>,
///                                       green::InfiniteDepthGreen>;
///   const Solver solver(body.mesh, {1.0, 1.0, inf});       // setup, once per geometry
///   const hydro::ModeSet modes({{0, 0, 0}});                // six rigid modes of one body
///   const hydro::FrequencyResult r = solver.solve(solver.frequency_from_nu(nu), headings, modes);
///
/// It owns the CoupledSystem<E, VolumeRule> (Symmetry = NoSymmetry, the mesh covers the whole
/// fluid) or the SymmetricCoupledSystem<E, Symmetry, VolumeRule> (symmetry::ReflectionX,
/// ReflectionY or TwoPlanes: the mesh is the fundamental part, x ≥ 0 and/or y ≥ 0, and every
/// result is of the mirror-completed problem), and builds Green(ν) or Green(ν, depth) per frequency.
///
///   using Quarter = hydro::CoupledSolver<element::Hex20, fem::DefaultRule<element::Hex20>,
///                                        green::InfiniteDepthGreen, symmetry::TwoPlanes>;
///   const Quarter solver(quarter.mesh, water);              // r.radiation_potential on solver.mesh()
template <class E, class VolumeRule = fem::DefaultRule<E>, class Green = green::InfiniteDepthGreen, class Symmetry = NoSymmetry>
class CoupledSolver {
  static_assert(WaveGreenFunction<Green>,
                "CoupledSolver<E, VolumeRule, Green, ...>: Green must be a wave Green's function "
                "(green::GreenFunction, constructible from (nu) or (nu, depth), with bie::singular_model), "
                "e.g. green::InfiniteDepthGreen or green::FiniteDepthGreen");
  static_assert(symmetry::SymmetryGroup<Symmetry>,
                "CoupledSolver<E, VolumeRule, Green, Symmetry>: Symmetry must be a symmetry group "
                "(symmetry::SymmetryGroup: hydro::NoSymmetry = symmetry::Trivial, symmetry::ReflectionX, "
                "symmetry::ReflectionY or symmetry::TwoPlanes)");

  static constexpr bool reduced = [] {
    if constexpr (symmetry::SymmetryGroup<Symmetry>)
      return Symmetry::order > 1;
    else
      return false;
  }();

 public:
  using System = typename detail::SystemOf<reduced, E, Symmetry, VolumeRule>::type;
  using GreenFunction = Green;
  using SymmetryGroup = Symmetry;

  /// `mesh`: the whole mesh (NoSymmetry) or the fundamental one; `bodies`: π_g on the body ids
  /// for mirror twins (symmetric groups only; empty: every body lies on the mirrors).
  CoupledSolver(const mesh::Mesh<E>& mesh, const WaveConditions& water, SolveStrategy strategy = SolveStrategy::frontal,
                const symmetry::BodyPermutation<Symmetry>& bodies = {})
      : water_(checked(water)), system_(make_system(mesh, water, strategy, bodies))
  {
  }

  const System& system() const { return system_; }
  /// The mesh of every result (the mirror completion of the fundamental mesh if Symmetry is a
  /// reflection group).
  const mesh::Mesh<E>& mesh() const { return system_.mesh(); }
  const WaveConditions& water() const { return water_; }

  /// A frequency in this solver's water.
  Frequency frequency_from_omega(double omega) const { return Frequency::from_omega(omega, water_); }
  Frequency frequency_from_nu(double nu) const { return Frequency::from_nu(nu, water_); }

  /// The Green's function at frequency f (f's water must be this solver's).
  Green green(const Frequency& f) const
  {
    check_frequency(f);
    return make_green<Green>(f);
  }

  /// solve_frequency at f (headings in radians) for the given modes.
  FrequencyResult solve(const Frequency& f, const std::vector<double>& headings, const ModeSet& modes) const
  {
    return solve_frequency(system_, green(f), f, headings, modes);
  }

  /// The pressures of a result of this solver (body_pressures on its mesh).
  BodyPressures pressures(const FrequencyResult& r) const { return body_pressures(system_.mesh(), r); }

 private:
  static const WaveConditions& checked(const WaveConditions& w)
  {
    detail::check_water(w);
    return w;
  }
  static System make_system(const mesh::Mesh<E>& mesh, const WaveConditions& water, SolveStrategy strategy,
                            const symmetry::BodyPermutation<Symmetry>& bodies)
  {
    const bie::SingularModel model = bie::singular_model(make_green<Green>(Frequency::from_nu(1.0, water)));
    if constexpr (reduced) {
      return System(mesh, model, bodies, strategy);
    } else {
      CFEBI_REQUIRE(bodies.n_bodies() == 0, "CoupledSolver: a body permutation needs a reflection group");
      return System(mesh, model, strategy);
    }
  }
  void check_frequency(const Frequency& f) const
  {
    const WaveConditions& w = f.water();
    CFEBI_REQUIRE(w.density == water_.density && w.gravity == water_.gravity && w.depth == water_.depth,
                  "the frequency's water (density " << w.density << ", gravity " << w.gravity << ", depth " << w.depth
                                                   << ") is not the solver's (" << water_.density << ", " << water_.gravity
                                                   << ", " << water_.depth << ")");
  }

  WaveConditions water_;
  System system_;
};

// ---------------------------------------------------------------------------------------------
// Identity checks, on non-dimensional matrices: entry (i, j) divided by L^{p_i + p_j} with
// p = 0 for translations and 1 for rotations (ρL³, ρL⁴, ρL⁵ for the translation, coupling and
// rotation blocks of A; the common factor does not change the ratios), X_i by L^{p_i}.

/// 0 for a translation (surge, sway, heave), 1 for a rotation, of body-major mode index i.
constexpr int rotation_power(int i) { return (i % 6) >= 3 ? 1 : 0; }

/// m(i, j) / L^{p_i + p_j}.
inline Eigen::MatrixXd nondimensional(const Eigen::MatrixXd& m, double length)
{
  CFEBI_REQUIRE(std::isfinite(length) && length > 0, "length scale " << length << " must be positive");
  Eigen::MatrixXd out = m;
  for (int i = 0; i < m.rows(); ++i)
    for (int j = 0; j < m.cols(); ++j) out(i, j) /= std::pow(length, rotation_power(i) + rotation_power(j));
  return out;
}

/// X(h, i) / L^{p_i}.
inline Eigen::MatrixXcd nondimensional_excitation(const Eigen::MatrixXcd& x, double length)
{
  CFEBI_REQUIRE(std::isfinite(length) && length > 0, "length scale " << length << " must be positive");
  Eigen::MatrixXcd out = x;
  for (int i = 0; i < x.cols(); ++i) out.col(i) /= std::pow(length, rotation_power(i));
  return out;
}

/// max |M − Mᵀ| / max |M| of the non-dimensional matrix.
inline double asymmetry(const Eigen::MatrixXd& m, double length = 1.0)
{
  CFEBI_REQUIRE(m.rows() == m.cols() && m.size() > 0, "asymmetry of a " << m.rows() << " x " << m.cols() << " matrix");
  const Eigen::MatrixXd a = nondimensional(m, length);
  const double scale = a.cwiseAbs().maxCoeff();
  CFEBI_REQUIRE(scale > 0, "asymmetry of a zero matrix");
  return (a - a.transpose()).cwiseAbs().maxCoeff() / scale;
}

/// Smallest eigenvalue of the symmetric part of the non-dimensional B over its largest |entry|
/// (≥ 0 for a passive body up to discretisation: ω/2 ξᴴBξ is the radiated power).
inline double smallest_eigenvalue_ratio(const Eigen::MatrixXd& damping, double length = 1.0)
{
  CFEBI_REQUIRE(damping.rows() == damping.cols() && damping.size() > 0, "damping must be square");
  const Eigen::MatrixXd b = nondimensional(damping, length);
  const double scale = b.cwiseAbs().maxCoeff();
  CFEBI_REQUIRE(scale > 0, "smallest_eigenvalue_ratio of a zero matrix");
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (b + b.transpose()), Eigen::EigenvaluesOnly);
  return eig.eigenvalues().minCoeff() / scale;
}

/// The damping from the exciting forces, k/(8πρgC_g) ∫₀^{2π} X_i(β) X_j*(β) dβ, by the
/// trapezoidal rule over equally spaced headings β0 + 2πh/n (h = 0 … n−1, any order, any β0;
/// exact for trigonometric polynomials of degree < n). Complex: its imaginary part is 0 in
/// the continuous problem (docs/theory.md), a further check.
inline Eigen::MatrixXcd energy_relation_damping(const Eigen::MatrixXcd& excitation,
                                                const std::vector<double>& headings, const Frequency& f)
{
  const int n = static_cast<int>(headings.size());
  CFEBI_REQUIRE(n >= 1 && excitation.rows() == n, "excitation has " << excitation.rows() << " rows for " << n
                                                                       << " headings");
  const double step = 2 * pi / n;
  std::vector<double> offsets;
  for (double b : headings) {
    CFEBI_REQUIRE(std::isfinite(b), "heading " << b << " must be finite");
    const double t = (b - headings[0]) / step;
    CFEBI_REQUIRE(std::abs(t - std::round(t)) < 1e-9, "headings must be equally spaced over 2 pi (step " << step
                                                                                                       << "): " << b);
    const double m = std::fmod(std::fmod(std::round(t), n) + n, n);
    offsets.push_back(m);
  }
  std::sort(offsets.begin(), offsets.end());
  for (int h = 0; h < n; ++h)
    CFEBI_REQUIRE(offsets[static_cast<std::size_t>(h)] == h, "headings must cover 2 pi once: "
                                                               << n << " equally spaced directions");
  const WaveConditions& water = f.water();
  const double factor = f.wavenumber() / (8 * pi * water.density * water.gravity * f.group_velocity()) * step;
  return factor * (excitation.transpose() * excitation.conjugate());
}

/// X at n equally spaced headings β0 + 2πh/n of a body axisymmetric about the vertical through
/// its reference point, from X at β0 (a row of 6 n_bodies, one body): rotating the wave by α
/// rotates (X1, X2) and (X4, X5) by α and leaves X3, X6 unchanged.
inline Eigen::MatrixXcd axisymmetric_excitation(const Eigen::RowVectorXcd& x0, int n)
{
  CFEBI_REQUIRE(x0.size() == 6, "axisymmetric_excitation is for one body (6 modes), got " << x0.size());
  CFEBI_REQUIRE(n >= 1, "heading count " << n << " must be positive");
  Eigen::MatrixXcd out(n, 6);
  for (int h = 0; h < n; ++h) {
    const double a = 2 * pi * h / n, c = std::cos(a), s = std::sin(a);
    out(h, 0) = c * x0(0) - s * x0(1);
    out(h, 1) = s * x0(0) + c * x0(1);
    out(h, 2) = x0(2);
    out(h, 3) = c * x0(3) - s * x0(4);
    out(h, 4) = s * x0(3) + c * x0(4);
    out(h, 5) = x0(5);
  }
  return out;
}

/// max |B − B_E| / max |B| of the non-dimensional matrices, B_E = Re energy_relation_damping
/// (the result's headings must be equally spaced over 2π).
inline double energy_relation_error(const FrequencyResult& r, double length = 1.0)
{
  const Eigen::MatrixXd be = energy_relation_damping(r.excitation, r.headings, r.frequency).real();
  const Eigen::MatrixXd b = nondimensional(r.damping, length);
  const double scale = b.cwiseAbs().maxCoeff();
  CFEBI_REQUIRE(scale > 0, "energy_relation_error: the damping is zero");
  return (b - nondimensional(be, length)).cwiseAbs().maxCoeff() / scale;
}

/// max over headings and modes of |X − X^H| / max(|X|, floor · max |X|) on the non-dimensional
/// forces (floor = 1 %: the project's relative-error rule).
inline double haskind_error(const FrequencyResult& r, double length = 1.0, double floor = 0.01)
{
  const Eigen::MatrixXcd x = nondimensional_excitation(r.excitation, length);
  const Eigen::MatrixXcd xh = nondimensional_excitation(r.excitation_haskind, length);
  const double big = x.cwiseAbs().maxCoeff();
  CFEBI_REQUIRE(big > 0, "haskind_error: the exciting forces are zero");
  double e = 0;
  for (int h = 0; h < x.rows(); ++h)
    for (int i = 0; i < x.cols(); ++i)
      e = std::max(e, std::abs(x(h, i) - xh(h, i)) / std::max(std::abs(x(h, i)), floor * big));
  return e;
}

}  // namespace cfebi::hydro
