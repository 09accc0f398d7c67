// The compiled part of the Python module cfebi (docs/python.md): the case of cfebi-run solved
// through the same functions (examples/cfebi-run/case_study.hpp), so that results and error
// messages are those of cfebi-run; the wave Green's functions over arrays; a case's mesh as
// arrays. The Python package (python/cfebi/__init__.py) turns the results into an xarray Dataset.
//
// Threads: a solve runs on a worker thread with the GIL released. The calling (Python) thread
// waits for it, and every 100 ms — or when a frequency is solved — takes the GIL back to call the
// progress callback and PyErr_CheckSignals. A KeyboardInterrupt (or an exception from the
// callback) sets a flag that the sweep's own callback turns into an exception: the sweep stops
// after the frequencies being solved, and the Python exception is raised once the worker has
// ended. PyErr_CheckSignals runs signal handlers only on Python's main thread, which is why it is
// polled here rather than called from the sweep's threads.

#include "case_study.hpp"
#include "green_points.hpp"

#include <cfebi/hydro/drift_per_body.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace py = pybind11;
using namespace pybind11::literals;

namespace {

namespace hydro = cfebi::hydro;
using cfebi_run::CaseError;

/// Thrown by the sweep's callback once Python asked to stop.
struct Stopped : std::exception {
  const char* what() const noexcept override { return "the sweep was stopped"; }
};

py::array_t<double> vector_array(const std::vector<double>& v)
{
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  auto w = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < w.shape(0); ++i) w(i) = v[static_cast<std::size_t>(i)];
  return a;
}

/// (n_frequencies, rows, cols) from one matrix per frequency.
template <class Scalar, class Get>
py::array_t<Scalar> stack(std::size_t n, py::ssize_t rows, py::ssize_t cols, Get get)
{
  py::array_t<Scalar> a({static_cast<py::ssize_t>(n), rows, cols});
  auto w = a.template mutable_unchecked<3>();
  for (std::size_t f = 0; f < n; ++f) {
    const auto& m = get(f);
    for (py::ssize_t r = 0; r < rows; ++r)
      for (py::ssize_t c = 0; c < cols; ++c) w(static_cast<py::ssize_t>(f), r, c) = m(r, c);
  }
  return a;
}

py::array_t<double> matrix_array(const Eigen::MatrixXd& m)
{
  py::array_t<double> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto w = a.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) w(r, c) = m(r, c);
  return a;
}

/// Rethrows a worker's exception as Python sees it: a bad case (CaseError, or a library check
/// the case runner does not rename) is a ValueError with cfebi-run's message.
[[noreturn]] void rethrow(const std::exception_ptr& e)
{
  try {
    std::rethrow_exception(e);
  } catch (const CaseError& x) {
    throw py::value_error(x.what());
  } catch (const cfebi::invalid_argument& x) {
    throw py::value_error(x.what());
  }
}

/// The case (its JSON text; relative mesh paths start at case_dir) made into a study.
cfebi_run::CaseStudy plan(const std::string& text, const std::string& case_dir, bool pressures,
                          std::vector<std::string>& warnings)
{
  const cfebi_run::Case c = cfebi_run::parse_case(text);
  return cfebi_run::case_study(c, case_dir, pressures,
                               [&](const std::string& w) { warnings.push_back(w); });
}

py::dict solve(const std::string& text, const std::string& case_dir, const py::object& progress)
{
  std::mutex m;
  std::condition_variable cv;
  std::vector<std::pair<int, double>> events;  // (frequency index, seconds) not yet reported
  bool done = false;
  bool stop = false;
  std::exception_ptr failure;
  std::optional<cfebi_run::CaseStudy> planned;
  std::vector<std::string> warnings;
  hydro::StudyResult result;

  std::thread worker([&] {
    try {
      cfebi_run::CaseStudy p = plan(text, case_dir, false, warnings);
      {
        const std::lock_guard lock(m);
        planned.emplace(std::move(p));
      }
      result = cfebi_run::solve_case(planned->study, planned->model,
                                     [&](const hydro::SolvedFrequency& f) {
                                       {
                                         const std::lock_guard lock(m);
                                         events.emplace_back(f.index, f.seconds);
                                         if (stop) throw Stopped();
                                       }
                                       cv.notify_one();
                                     });
    } catch (...) {
      const std::lock_guard lock(m);
      failure = std::current_exception();
    }
    {
      const std::lock_guard lock(m);
      done = true;
    }
    cv.notify_one();
  });

  std::exception_ptr python_error;  // KeyboardInterrupt, or what the progress callback raised
  int n_reported = 0;
  {
    py::gil_scoped_release no_gil;
    for (bool finished = false; !finished;) {
      std::vector<std::pair<int, double>> now;
      std::size_t n_frequencies = 0;
      {
        std::unique_lock lock(m);
        cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return done || !events.empty(); });
        now.swap(events);
        finished = done;
        if (planned) n_frequencies = planned->frequencies.size();
      }
      const py::gil_scoped_acquire gil;
      if (python_error) continue;
      try {
        for (const auto& [index, seconds] : now) {
          ++n_reported;
          if (!progress.is_none()) {
            const hydro::Frequency& f = planned->frequencies[static_cast<std::size_t>(index)];
            progress(n_reported, n_frequencies, f.omega(), seconds);
          }
        }
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      } catch (...) {
        python_error = std::current_exception();
        const std::lock_guard lock(m);
        stop = true;
      }
    }
    worker.join();
  }
  if (python_error) std::rethrow_exception(python_error);
  if (failure) rethrow(failure);

  // -- the results, per frequency, as arrays (the Python side names the dimensions)
  const cfebi_run::CaseStudy& p = *planned;
  const std::size_t nf = p.frequencies.size();
  const auto n = static_cast<py::ssize_t>(result.labels.size());
  const auto nh = static_cast<py::ssize_t>(p.study.headings.size());
  std::vector<double> omega, wavenumber, period;
  for (const auto& f : p.frequencies) {
    omega.push_back(f.omega());
    wavenumber.push_back(f.wavenumber());
    period.push_back(2 * std::numbers::pi / f.omega());
  }
  // mass and restoring of every mode (combined ones included): Cᵀ M C over the independent modes
  const Eigen::MatrixXd c = result.modes.combination<Eigen::MatrixXd>();
  const hydro::MotionModel& mm = p.model.motion_model;
  const auto& r = result.results;
  const hydro::WaveConditions& water = p.study.water;
  py::dict out(
      "omega"_a = vector_array(omega), "wavenumber"_a = vector_array(wavenumber),
      "period"_a = vector_array(period), "wave_direction"_a = vector_array(p.study.headings),
      "modes"_a = result.labels,
      "added_mass"_a = stack<double>(
          nf, n, n, [&](std::size_t f) -> const auto& { return r[f].added_mass; }),
      "damping"_a = stack<double>(
          nf, n, n, [&](std::size_t f) -> const auto& { return r[f].damping; }),
      "excitation"_a = stack<std::complex<double>>(
          nf, nh, n, [&](std::size_t f) -> const auto& { return r[f].excitation; }),
      "excitation_haskind"_a = stack<std::complex<double>>(
          nf, nh, n, [&](std::size_t f) -> const auto& { return r[f].excitation_haskind; }),
      "motions"_a = stack<std::complex<double>>(
          nf, nh, n, [&](std::size_t f) -> const auto& { return result.motions[f]; }),
      "inertia"_a = matrix_array(c * mm.mass * c.transpose()),
      "restoring"_a = matrix_array(c * mm.restoring * c.transpose()), "rho"_a = water.density,
      "g"_a = water.gravity, "water_depth"_a = water.depth,
      "symmetry"_a = std::string(hydro::to_string(result.symmetry)),
      "setup_s"_a = result.timing.setup_s, "sweep_s"_a = result.timing.sweep_s,
      "warnings"_a = warnings);
  // the mean drift forces when the case asks for them ("output": {"drift": true}): near field six
  // per body, far field surge, sway, yaw per body from its own box (hydro::far_field_per_body)
  if (!result.drift.empty()) {
    const auto nb = static_cast<int>(p.study.bodies.size());
    std::vector<Eigen::MatrixXd> far;
    for (const auto& d : result.drift) far.push_back(hydro::far_field_per_body(d, nb));
    out["drift_near_field"] = stack<double>(nf, nh, 6 * nb, [&](std::size_t f) -> const auto& { return result.drift[f].near_field; });
    out["drift_far_field"] = stack<double>(nf, nh, 3 * nb, [&](std::size_t f) -> const auto& { return far[f]; });
  }
  return out;
}

/// The case's combined mesh (all bodies in their boxes) as arrays; no solve.
py::dict case_mesh(const std::string& text, const std::string& case_dir)
{
  std::vector<std::string> warnings;
  std::optional<cfebi_run::CaseStudy> p;
  {
    py::gil_scoped_release no_gil;
    try {
      p.emplace(plan(text, case_dir, false, warnings));
    } catch (...) {
      const py::gil_scoped_acquire gil;
      rethrow(std::current_exception());
    }
  }
  using E = cfebi_run::E;
  const cfebi::mesh::Mesh<E>& mesh = p->model.mesh;
  py::array_t<double> nodes({static_cast<py::ssize_t>(mesh.n_nodes()), py::ssize_t{3}});
  auto x = nodes.mutable_unchecked<2>();
  for (int i = 0; i < mesh.n_nodes(); ++i)
    for (int d = 0; d < 3; ++d)
      x(i, d) = mesh.nodes[static_cast<std::size_t>(i)][static_cast<std::size_t>(d)];
  py::array_t<int> elements({static_cast<py::ssize_t>(mesh.n_elements()), py::ssize_t{E::n_nodes}});
  auto e = elements.mutable_unchecked<2>();
  for (int i = 0; i < mesh.n_elements(); ++i)
    for (int a = 0; a < E::n_nodes; ++a)
      e(i, a) = mesh.elements[static_cast<std::size_t>(i)][static_cast<std::size_t>(a)];
  const auto n_faces = static_cast<py::ssize_t>(mesh.boundary_faces.size());
  constexpr py::ssize_t face_nodes = std::tuple_size_v<std::decay_t<decltype(E::faces[0])>>;
  py::array_t<int> faces({n_faces, face_nodes}), face_body(n_faces);
  std::vector<std::string> face_kind;
  auto fw = faces.mutable_unchecked<2>();
  auto bw = face_body.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n_faces; ++i) {
    const auto& f = mesh.boundary_faces[static_cast<std::size_t>(i)];
    const auto global = mesh.face_nodes(f);
    for (py::ssize_t a = 0; a < face_nodes; ++a) fw(i, a) = global[static_cast<std::size_t>(a)];
    bw(i) = f.tag.body;
    face_kind.emplace_back(cfebi::mesh::to_string(f.tag.kind));
  }
  return py::dict("nodes"_a = nodes, "elements"_a = elements, "faces"_a = faces,
                  "face_kind"_a = face_kind, "face_body"_a = face_body, "warnings"_a = warnings);
}

/// G, ∂G/∂R, ∂G/∂z, ∂G/∂ζ at the points (R[i], z[i], zeta[i]) of three 1-D arrays of one length:
/// a (4, n) complex array. A point outside the water raises ValueError (the kernel's own check).
template <class Green>
py::array_t<std::complex<double>> evaluate(
    const Green& g, const py::array_t<double, py::array::c_style | py::array::forcecast>& R,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& z,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& zeta)
{
  if (R.ndim() != 1 || z.ndim() != 1 || zeta.ndim() != 1 || R.shape(0) != z.shape(0) ||
      R.shape(0) != zeta.shape(0))
    throw py::value_error("evaluate: R, z, zeta must be 1-D arrays of one length");
  const py::ssize_t n = R.shape(0);
  py::array_t<std::complex<double>> out({py::ssize_t{4}, n});
  std::complex<double>* o = out.mutable_data();
  {
    py::gil_scoped_release no_gil;
    cfebi_python::evaluate_points(g, R.data(), z.data(), zeta.data(), n, o);
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_cfebi, m)
{
  m.doc() = "The compiled part of cfebi (docs/python.md); use the package cfebi.";
  m.def("solve", &solve, "case_text"_a, "case_dir"_a, "progress"_a = py::none(),
        "Solves the case (JSON text of docs/case-file.md); a dict of arrays.");
  m.def("case_mesh", &case_mesh, "case_text"_a, "case_dir"_a,
        "The case's mesh (all bodies in their boxes) as arrays.");
  py::class_<cfebi::green::FiniteDepthGreen>(m, "FiniteDepthGreen")
      .def(py::init(&cfebi_python::finite_depth_green), "nu"_a, "depth"_a)
      .def_property_readonly("nu", &cfebi::green::FiniteDepthGreen::nu)
      .def_property_readonly("depth", &cfebi::green::FiniteDepthGreen::depth)
      .def_property_readonly("wavenumber", &cfebi::green::FiniteDepthGreen::wavenumber)
      .def("evaluate", &evaluate<cfebi::green::FiniteDepthGreen>, "R"_a, "z"_a, "zeta"_a);
  py::class_<cfebi::green::InfiniteDepthGreen>(m, "InfiniteDepthGreen")
      .def(py::init(&cfebi_python::infinite_depth_green), "nu"_a)
      .def_property_readonly("nu", &cfebi::green::InfiniteDepthGreen::nu)
      .def("evaluate", &evaluate<cfebi::green::InfiniteDepthGreen>, "R"_a, "z"_a, "zeta"_a);
}
