#pragma once
/// \file
/// A study: water, bodies, frequencies and headings solved as one sweep into one result — added
/// mass, damping and exciting forces (direct and Haskind) of every mode, the motions of the free
/// bodies, and on request the body pressures, the wave field and the mean drift forces
/// (docs/theory.md "Frequencies, modes and equations of motion", "Mean drift forces").
///
/// A body is a mesh part in its own box (mesh::BodyMesh from the shape generators or a gmsh file),
/// its reference point, its mass properties, fixed or free, its generalised modes and its external
/// stiffness and damping; couplings add stiffness and damping between two bodies; combined modes
/// are made of other modes. All bodies are solved together, with their interaction:
///
///   hydro::Study<element::Hex20> s;
///   s.water = {1025, 9.81, 30.0};
///   s.bodies.push_back({.mesh = mesh::truncated_cylinder<element::Hex20>(5, 10, o)});
///   for (double w : {0.4, 0.6, 0.8}) s.frequencies.push_back(hydro::Frequency::from_omega(w, s.water));
///   s.headings = {0.0};
///   const hydro::StudyResult r = hydro::solve_study(s);   // or prepare_study(s), then solve_study(s, model)
///   r.motions[f](h, 2);        // heave RAO of body 0 at frequency f, heading h
///
/// Symmetry (Study::symmetry, default automatic): the planes x = 0, y = 0 of which the whole
/// arrangement is its own mirror image are found from the combined mesh (symmetry::find_mirror),
/// the fundamental part is cut from it (symmetry::fundamental_part; bodies mapped onto each other
/// are mirror twins) and solved irrep by irrep (SymmetricCoupledSystem); every result is that of
/// the mirror-completed problem, equal to the unreduced solve of that mesh to round-off. Half and
/// quarter body meshes (faces tagged symmetry_x / symmetry_y) are mirror-completed first.
///
/// Mode order: ModeSet (rigid modes of every body, then the generalised modes body by body, then
/// the combined modes). Bodies keep the order given; their BoundaryTag::body ids must be distinct.

#include <cfebi/bie/green_models.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/hydro/drift.hpp>
#include <cfebi/hydro/field.hpp>
#include <cfebi/hydro/hydrostatics.hpp>
#include <cfebi/hydro/modes.hpp>
#include <cfebi/hydro/motions.hpp>
#include <cfebi/hydro/waves.hpp>
#include <cfebi/mesh/quality.hpp>
#include <cfebi/mesh/shapes.hpp>
#include <cfebi/symmetry.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

namespace cfebi::hydro {

/// One body of a study. Unset mass properties take the defaults of hydro::hydrostatics (m = ρV,
/// G = B) and the inertia of the submerged volume as a homogeneous solid of mass m.
template <class E>
struct Body {
  std::string name;                ///< for messages (default "body<b>")
  mesh::BodyMesh<E> mesh;          ///< the body in its box; mesh.body is its BoundaryTag id
  std::optional<mesh::Point3> reference_point;  ///< centre of the rotations (default mesh.reference_point)
  std::optional<double> mass;
  std::optional<mesh::Point3> centre_of_gravity;
  std::optional<Eigen::Matrix3d> inertia;  ///< about G
  bool fixed = false;              ///< held in place (a body standing on the seabed is always fixed)
  std::vector<std::pair<std::string, DisplacementField>> generalised_modes;
  Eigen::MatrixXd external_stiffness;  ///< empty, or (6 + n_generalised)², the body's own modes
  Eigen::MatrixXd external_damping;    ///< empty, or the same size; symmetric
};

/// Stiffness and damping between two bodies a ≠ b: (n_a + n_b)² matrices over [a's modes, b's
/// modes] (each body's rigid then generalised modes), e.g. a spring K between them along x:
/// K at (surge_a, surge_a) and (surge_b, surge_b), −K at the two cross entries.
struct Coupling {
  int body_a = 0, body_b = 1;
  Eigen::MatrixXd stiffness;  ///< empty or (n_a + n_b)²
  Eigen::MatrixXd damping;    ///< empty or (n_a + n_b)², symmetric
};

/// A mode made of other modes, by their labels (ModeSet::add_combined).
struct CombinedMode {
  std::string name;
  std::vector<std::pair<std::string, double>> of;
};

/// Which mirror planes a study uses: `automatic` takes every plane (x = 0, y = 0) of which the
/// whole arrangement — the bodies' meshes and boxes — is its own mirror image; `x`, `y`, `xy`
/// ask for those planes (an error if the arrangement does not have them); `none` solves the whole
/// mesh (the mirror completion of the fundamental part if the arrangement has planes, so that
/// `none` and the reduced solve agree to round-off). The loads of every mode are projected onto
/// every irrep, so reference points, mass properties and generalised modes need no symmetry.
enum class SymmetryChoice : std::uint8_t { automatic, none, x, y, xy };

constexpr std::string_view to_string(SymmetryChoice c)
{
  switch (c) {
    case SymmetryChoice::automatic: return "auto";
    case SymmetryChoice::none: return "none";
    case SymmetryChoice::x: return "x";
    case SymmetryChoice::y: return "y";
    case SymmetryChoice::xy: return "xy";
  }
  return "unknown";
}

template <class E>
struct Study {
  WaveConditions water;
  std::vector<Body<E>> bodies;
  std::vector<Frequency> frequencies;  ///< each in `water`
  std::vector<double> headings{0.0};   ///< radians, direction of propagation from +x toward +y
  std::vector<CombinedMode> combined_modes;
  std::vector<Coupling> couplings;
  SymmetryChoice symmetry = SymmetryChoice::automatic;
  bool pressures = false;                  ///< also the body pressures of every frequency
  bool drift = false;                      ///< also the mean drift forces (hydro/drift.hpp), both methods
  std::vector<mesh::Point3> field_points;  ///< also the wave field there (hydro::FluidField)
  /// Threads of the sweep over frequencies (0: std::thread::hardware_concurrency()). Each thread
  /// solves whole frequencies on the shared, read-only setup; results do not depend on it.
  int threads = 0;
  /// > 0: the frontal factors of the setup are kept out of core (a scratch file in the system's
  /// temporary folder, removed afterwards) with at most this many bytes of front in memory
  /// (solver::FrontalOptions::memory_cap); the results are the same bits. 0: in memory.
  std::size_t factor_memory_cap = 0;
};

struct StudyTiming {
  double setup_s = 0;               ///< the frequency-independent setup of the solve (K_s, its condensation, S_J)
  double sweep_s = 0;               ///< wall time of the whole frequency loop
  std::vector<double> frequency_s;  ///< each frequency's own wall time
};

/// What a study is before any solve: the bodies' mesh, the modes, the mass properties and the
/// frequency-independent matrices of the equations of motion (prepare_study).
template <class E>
struct StudyModel {
  mesh::Mesh<E> mesh;                      ///< all bodies in their boxes (mesh::combine)
  ModeSet modes;
  std::vector<std::string> labels;         ///< modes.labels()
  std::vector<Hydrostatics> hydrostatics;  ///< per body (zero for a fixed body)
  std::vector<char> floating;              ///< per body: free to move
  std::vector<Eigen::Matrix3d> inertia;    ///< per body: the inertia tensor about G used (zero if fixed)
  MotionModel motion_model;                ///< M, C, C_ext, B_ext over the independent modes
  SymmetryChoice mirror_planes = SymmetryChoice::none;  ///< the planes the arrangement has (none, x, y, xy)
  SymmetryChoice symmetry = SymmetryChoice::none;       ///< the planes the solve uses (none, x, y, xy)
};

struct StudyResult {
  ModeSet modes;
  std::vector<std::string> labels;         ///< modes.labels()
  std::vector<FrequencyResult> results;    ///< per frequency
  std::vector<Eigen::MatrixXcd> motions;   ///< per frequency: n_headings × n_modes, per unit wave amplitude
  std::vector<BodyPressures> pressures;    ///< per frequency, when asked
  std::vector<DriftForces> drift;          ///< per frequency, when asked
  std::vector<FieldValues> field;          ///< per frequency, when asked
  int n_nodes = 0, n_jump_nodes = 0;      ///< of the whole problem (the potentials' numbering)
  int n_solved_nodes = 0;                  ///< of the mesh each irrep is solved on (n_nodes without symmetry)
  SymmetryChoice symmetry = SymmetryChoice::none;  ///< the planes used (none, x, y, xy)
  StudyTiming timing;
};

namespace detail {

constexpr SymmetryChoice planes(bool x, bool y)
{
  return x && y ? SymmetryChoice::xy : x ? SymmetryChoice::x : y ? SymmetryChoice::y : SymmetryChoice::none;
}

/// A body mesh of the whole fluid region: a half or quarter mesh (BodyMesh::domain, planes tagged
/// symmetry_x / symmetry_y) is mirror-completed.
template <class E>
mesh::BodyMesh<E> whole(const mesh::BodyMesh<E>& b)
{
  bool x = false, y = false;
  for (const auto& f : b.mesh.boundary_faces) {
    x = x || f.tag.kind == mesh::BoundaryKind::symmetry_x;
    y = y || f.tag.kind == mesh::BoundaryKind::symmetry_y;
  }
  if (!x && !y) return b;
  mesh::BodyMesh<E> out = b;
  if (x && y) out.mesh = symmetry::mirror_complete<symmetry::TwoPlanes>(b.mesh).mesh;
  else if (x) out.mesh = symmetry::mirror_complete<symmetry::ReflectionX>(b.mesh).mesh;
  else out.mesh = symmetry::mirror_complete<symmetry::ReflectionY>(b.mesh).mesh;
  out.domain = mesh::Domain::full;
  return out;
}

inline std::string body_name(const std::string& name, int b)
{
  return name.empty() ? "body" + std::to_string(b) : name;
}

inline void check_square(const Eigen::MatrixXd& m, int n, bool symmetric, const std::string& what)
{
  if (m.size() == 0) return;
  CFEBI_REQUIRE(m.rows() == n && m.cols() == n, what << " is " << m.rows() << " x " << m.cols() << ", must be " << n << " x " << n);
  CFEBI_REQUIRE(m.allFinite(), what << " has entries that are not finite");
  if (symmetric) {
    const double scale = m.cwiseAbs().maxCoeff();
    CFEBI_REQUIRE((m - m.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale, what << " must be symmetric");
  }
}

}  // namespace detail

/// The modes of a study's bodies (rigid, generalised, combined); checks the combined modes.
template <class E>
ModeSet study_modes(const Study<E>& s)
{
  std::vector<mesh::Point3> refs;
  for (const auto& b : s.bodies) refs.push_back(b.reference_point.value_or(b.mesh.reference_point));
  ModeSet modes(refs);
  for (int b = 0; b < static_cast<int>(s.bodies.size()); ++b)
    for (const auto& [name, field] : s.bodies[static_cast<std::size_t>(b)].generalised_modes) modes.add_generalised(b, name, field);
  for (const auto& c : s.combined_modes) modes.add_combined(c.name, c.of);
  return modes;
}

/// The study's mesh, modes, mass properties and equations-of-motion matrices, with every check
/// of the bodies, couplings and combined modes (cfebi::invalid_argument naming the body or key).
template <class E>
StudyModel<E> prepare_study(const Study<E>& s)
{
  detail::check_water(s.water);
  const int nb = static_cast<int>(s.bodies.size());
  CFEBI_REQUIRE(nb > 0, "the study has no bodies");
  CFEBI_REQUIRE(!s.frequencies.empty(), "the study has no frequencies");
  for (std::size_t i = 0; i < s.frequencies.size(); ++i) {
    const WaveConditions& w = s.frequencies[i].water();
    CFEBI_REQUIRE(w.density == s.water.density && w.gravity == s.water.gravity && w.depth == s.water.depth,
                  "frequency " << i << " is not in the study's water");
  }
  StudyModel<E> out;
  out.modes = study_modes(s);
  out.labels = out.modes.labels();
  const ModeSet& modes = out.modes;

  std::vector<mesh::BodyMesh<E>> parts;
  for (const auto& b : s.bodies) parts.push_back(detail::whole(b.mesh));
  out.mesh = mesh::combine(parts);
  const mesh::Mesh<E>& combined = out.mesh;
  try {
    mesh::check_mesh(combined);
  } catch (const cfebi::invalid_argument& e) {
    CFEBI_REQUIRE(false, "the combined mesh fails its checks: " << e.what());
  }
  const std::vector<int> ids = body_ids(combined);
  CFEBI_REQUIRE(static_cast<int>(ids.size()) == nb, "the bodies' meshes hold " << ids.size() << " distinct body ids for "
                                                                               << nb << " bodies (give each its own id)");
  for (int b = 0; b < nb; ++b)
    CFEBI_REQUIRE(s.bodies[static_cast<std::size_t>(b)].mesh.body == ids[static_cast<std::size_t>(b)],
                  detail::body_name(s.bodies[static_cast<std::size_t>(b)].name, b)
                      << ": body ids must increase in the order of the bodies (id " << s.bodies[static_cast<std::size_t>(b)].mesh.body << ")");

  // -- mass, restoring, external matrices over the independent modes
  const int ni = modes.n_independent();
  out.motion_model = MotionModel(ni);
  MotionModel& mm = out.motion_model;
  std::vector<std::vector<int>> own(static_cast<std::size_t>(nb));  // independent modes of each body
  for (int i = 0; i < ni; ++i) own[static_cast<std::size_t>(modes.body(i))].push_back(i);
  out.hydrostatics.resize(static_cast<std::size_t>(nb));
  out.floating.assign(static_cast<std::size_t>(nb), 0);
  out.inertia.assign(static_cast<std::size_t>(nb), Eigen::Matrix3d::Zero());
  for (int b = 0; b < nb; ++b) {
    const Body<E>& body = s.bodies[static_cast<std::size_t>(b)];
    const std::string name = detail::body_name(body.name, b);
    const auto& idx = own[static_cast<std::size_t>(b)];
    const int n = static_cast<int>(idx.size());
    detail::check_square(body.external_stiffness, n, false, name + ": external_stiffness");
    detail::check_square(body.external_damping, n, true, name + ": external_damping");
    const mesh::Mesh<E>& whole = parts[static_cast<std::size_t>(b)].mesh;
    CFEBI_REQUIRE(body.fixed || bodies_on_seabed(whole).empty(),
                  name << " stands on the seabed: it cannot float (make it fixed)");
    if (body.fixed) continue;
    MassProperties mp;
    mp.mass = body.mass;
    mp.centre_of_gravity = body.centre_of_gravity;
    mp.reference_point = modes.reference_points()[static_cast<std::size_t>(b)];
    const Hydrostatics h = hydrostatics(whole, s.water.density, s.water.gravity, {{body.mesh.body, mp}}).at(0);
    out.hydrostatics[static_cast<std::size_t>(b)] = h;
    out.floating[static_cast<std::size_t>(b)] = 1;
    const Eigen::Matrix3d inertia = body.inertia ? *body.inertia
                                                 : submerged_volume_inertia(whole, body.mesh.body, h.mass, h.centre_of_gravity);
    out.inertia[static_cast<std::size_t>(b)] = inertia;
    const Eigen::Matrix<double, 6, 6> m6 = rigid_body_mass(h.mass, h.centre_of_gravity, inertia, h.reference_point);
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) {
        mm.mass(6 * b + r, 6 * b + c) = m6(r, c);
        mm.restoring(6 * b + r, 6 * b + c) = h.restoring[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      }
    add_generalised_mass_and_restoring(combined, body.mesh.body, b, modes, h.mass, s.water, mm.mass, mm.restoring);
    for (int i : idx) mm.free[static_cast<std::size_t>(i)] = 1;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        const int i = idx[static_cast<std::size_t>(r)], j = idx[static_cast<std::size_t>(c)];
        if (body.external_stiffness.size()) mm.external_stiffness(i, j) += body.external_stiffness(r, c);
        if (body.external_damping.size()) mm.external_damping(i, j) += body.external_damping(r, c);
      }
  }
  for (std::size_t k = 0; k < s.couplings.size(); ++k) {
    const Coupling& c = s.couplings[k];
    const std::string where = "coupling " + std::to_string(k);
    CFEBI_REQUIRE(c.body_a >= 0 && c.body_a < nb && c.body_b >= 0 && c.body_b < nb && c.body_a != c.body_b,
                  where << ": bodies " << c.body_a << " and " << c.body_b << " must be two different bodies of the " << nb);
    std::vector<int> idx = own[static_cast<std::size_t>(c.body_a)];
    idx.insert(idx.end(), own[static_cast<std::size_t>(c.body_b)].begin(), own[static_cast<std::size_t>(c.body_b)].end());
    const int n = static_cast<int>(idx.size());
    detail::check_square(c.stiffness, n, false, where + ": stiffness");
    detail::check_square(c.damping, n, true, where + ": damping");
    for (int r = 0; r < n; ++r)
      for (int q = 0; q < n; ++q) {
        const int i = idx[static_cast<std::size_t>(r)], j = idx[static_cast<std::size_t>(q)];
        if (c.stiffness.size()) mm.external_stiffness(i, j) += c.stiffness(r, q);
        if (c.damping.size()) mm.external_damping(i, j) += c.damping(r, q);
      }
  }
  // a combined mode of a fixed body's modes does not move
  for (int m = ni; m < modes.n_modes(); ++m)
    for (const auto& t : modes.mode(m).terms)
      CFEBI_REQUIRE(!s.bodies[static_cast<std::size_t>(t.body)].fixed,
                    "combined mode \"" << modes.mode(m).label << "\" moves "
                                       << detail::body_name(s.bodies[static_cast<std::size_t>(t.body)].name, t.body)
                                       << ", which is fixed");
  if (!s.field_points.empty()) {
    try {
      FluidField<E>(combined, bie::extract_surface(combined)).classify(s.field_points, s.water.depth);
    } catch (const cfebi::invalid_argument& e) {
      CFEBI_REQUIRE(false, "field_points: " << e.what());
    }
  }

  // -- symmetry: the planes of the arrangement, and those asked for
  std::array<symmetry::MirrorMatch, 2> match{symmetry::find_mirror(combined, 0), symmetry::find_mirror(combined, 1)};
  out.mirror_planes = detail::planes(match[0].symmetric, match[1].symmetric);
  if (s.symmetry == SymmetryChoice::automatic) {
    out.symmetry = out.mirror_planes;
  } else if (s.symmetry != SymmetryChoice::none) {
    const bool want_x = s.symmetry != SymmetryChoice::y, want_y = s.symmetry != SymmetryChoice::x;
    for (int axis = 0; axis < 2; ++axis) {
      if (!(axis == 0 ? want_x : want_y) || match[static_cast<std::size_t>(axis)].symmetric) continue;
      const auto& m = match[static_cast<std::size_t>(axis)];
      const auto at = std::find(ids.begin(), ids.end(), m.breaking_body);
      const std::string who = at == ids.end() ? std::string("the arrangement")
                                              : detail::body_name(s.bodies[static_cast<std::size_t>(at - ids.begin())].name,
                                                                  static_cast<int>(at - ids.begin()));
      CFEBI_REQUIRE(false, "symmetry \"" << to_string(s.symmetry) << "\": the arrangement is not symmetric about "
                                          << "xy"[axis] << " = 0: " << who << " breaks it (" << m.reason << ")");
    }
    out.symmetry = s.symmetry;
  }
  return out;
}

/// Study::threads as a count of threads: 0 means one per hardware thread (the sweep uses at most
/// one per frequency).
inline std::size_t sweep_threads(int threads)
{
  CFEBI_REQUIRE(threads >= 0, "threads = " << threads << " must be 0 (one per core) or positive");
  if (threads > 0) return static_cast<std::size_t>(threads);
  return std::max(1u, std::thread::hardware_concurrency());
}

/// One solved frequency, as the sweep's callback sees it: references into the result being
/// filled, valid during the call (pressures and field null unless the study asks for them).
struct SolvedFrequency {
  int index = 0;          ///< into Study::frequencies
  double seconds = 0;     ///< its wall time
  const FrequencyResult& result;
  const Eigen::MatrixXcd& motions;
  const BodyPressures* pressures = nullptr;
  const FieldValues* field = nullptr;
  const DriftForces* drift = nullptr;
};

/// Called once per solved frequency (to report progress, or to save it as soon as it is done).
using SweepCallback = std::function<void(const SolvedFrequency&)>;

/// Solves the study (see the file comment). `on_solved`, when given, is called after each
/// frequency, one call at a time (from the sweep's threads, in the order the frequencies
/// finish); an exception from it stops the sweep like a failed frequency.
template <class E>
StudyResult solve_study(const Study<E>& s, const StudyModel<E>& model, const SweepCallback& on_solved = {})
{
  using Clock = std::chrono::steady_clock;
  auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  const auto t0 = Clock::now();
  StudyResult out;
  out.modes = model.modes;
  out.labels = model.labels;
  const ModeSet& modes = model.modes;
  const MotionModel& mm = model.motion_model;
  const mesh::Mesh<E>& combined = model.mesh;
  // -- the sweep, on the system `system` (its mesh() numbers the potentials)
  auto sweep = [&]<class Green>(std::type_identity<Green>, const auto& system) {
    (void)system.condensation_info();  // the frequency-independent condensation belongs to the setup
    out.n_nodes = system.mesh().n_nodes();
    out.n_jump_nodes = system.surface().n_potential();
    out.timing.setup_s = since(t0);
    const auto t_sweep = Clock::now();
    const std::size_t nf = s.frequencies.size();
    out.results.resize(nf);
    out.motions.resize(nf);
    if (s.pressures) out.pressures.resize(nf);
    if (s.drift) out.drift.resize(nf);
    if (!s.field_points.empty()) out.field.resize(nf);
    out.timing.frequency_s.assign(nf, 0.0);
    // Frequencies are independent: each worker takes the next one and writes only its slots; the
    // progress callback is serialised; the first exception stops the others after their current
    // frequency and is rethrown here.
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    std::mutex report;
    std::exception_ptr failure;
    auto work = [&] {
      for (std::size_t i; !stop.load() && (i = next.fetch_add(1)) < nf;) {
        try {
          const auto t = Clock::now();
          const Frequency& f = s.frequencies[i];
          const Green g = make_green<Green>(f);
          out.results[i] = solve_frequency(system, g, f, s.headings, modes);
          const FrequencyResult& r = out.results[i];
          out.motions[i] = solve_motions(mm, r);
          if (s.pressures) out.pressures[i] = body_pressures(system.mesh(), r);
          if (s.drift) out.drift[i] = drift_forces(system.mesh(), system.surface(), r, out.motions[i], model.hydrostatics);
          if (!s.field_points.empty())
            out.field[i] = FluidField<E>(system.mesh(), system.surface()).evaluate(r, g, s.field_points);
          out.timing.frequency_s[i] = since(t);
          const std::lock_guard lock(report);
          if (on_solved)
            on_solved({static_cast<int>(i), out.timing.frequency_s[i], r, out.motions[i],
                       s.pressures ? &out.pressures[i] : nullptr, s.field_points.empty() ? nullptr : &out.field[i],
                       s.drift ? &out.drift[i] : nullptr});
        } catch (...) {
          const std::lock_guard lock(report);
          if (!failure) failure = std::current_exception();
          stop = true;
        }
      }
    };
    const std::size_t n_threads = std::min<std::size_t>(nf, sweep_threads(s.threads));
    if (n_threads <= 1) {
      work();
    } else {
      std::vector<std::jthread> pool;
      for (std::size_t k = 0; k < n_threads; ++k) pool.emplace_back(work);
    }
    if (failure) std::rethrow_exception(failure);
    out.timing.sweep_s = since(t_sweep);
  };
  // -- the system: reduced by the planes used, or the whole (mirror-completed) problem
  auto with_group = [&]<class Green, class G>(std::type_identity<Green> green_type, std::type_identity<G>) {
    const bie::SingularModel sm = bie::singular_model(make_green<Green>(s.frequencies.front()));
    if constexpr (G::order == 1) {
      const CoupledSystem<E> system(combined, sm, SolveStrategy::frontal, s.factor_memory_cap);
      out.n_solved_nodes = combined.n_nodes();
      sweep(green_type, system);
    } else {
      const mesh::Mesh<E> fundamental = symmetry::fundamental_part<G>(combined);
      const auto [bodies, boxes] = symmetry::mesh_permutations<G>(combined);
      out.n_solved_nodes = fundamental.n_nodes();
      if (model.symmetry != SymmetryChoice::none) {
        const SymmetricCoupledSystem<E, G> system(fundamental, sm, bodies, SolveStrategy::frontal, boxes, s.factor_memory_cap);
        sweep(green_type, system);
      } else {
        const auto problem = mirror_completed_problem<G>(fundamental, bodies, boxes);
        const CoupledSystem<E> system(problem.mesh(), problem.surface(), sm, SolveStrategy::frontal, s.factor_memory_cap);
        out.n_solved_nodes = problem.mesh().n_nodes();
        sweep(green_type, system);
      }
    }
  };
  out.symmetry = model.symmetry;
  const SymmetryChoice planes = model.symmetry != SymmetryChoice::none ? model.symmetry : model.mirror_planes;
  auto with_green = [&]<class Green>(std::type_identity<Green> green_type) {
    switch (planes) {
      case SymmetryChoice::x: with_group(green_type, std::type_identity<symmetry::ReflectionX>{}); break;
      case SymmetryChoice::y: with_group(green_type, std::type_identity<symmetry::ReflectionY>{}); break;
      case SymmetryChoice::xy: with_group(green_type, std::type_identity<symmetry::TwoPlanes>{}); break;
      default: with_group(green_type, std::type_identity<symmetry::Trivial>{}); break;
    }
  };
  if (std::isfinite(s.water.depth)) with_green(std::type_identity<green::FiniteDepthGreen>{});
  else with_green(std::type_identity<green::InfiniteDepthGreen>{});
  return out;
}

/// prepare_study and solve_study in one call.
template <class E>
StudyResult solve_study(const Study<E>& s, const SweepCallback& on_solved = {})
{
  return solve_study(s, prepare_study(s), on_solved);
}

}  // namespace cfebi::hydro
