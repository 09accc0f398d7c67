// Run:   ./04-box-dtn                    every case, levels 1–3 (a few minutes)
//        ./04-box-dtn --levels 2         coarser, faster
//        ./04-box-dtn --case deep-cube   one case (prefix match)
//        ./04-box-dtn --csv              CSV: case,level,h,dofs,rel_error
//        ./04-box-dtn --case fd-seabed --levels 5   the nine seabed waves to h = 0.03125
//                                        (one assembly per level; ≈ 3 GB, tens of minutes)
//        ./04-box-dtn --max-flux N       skip levels with more than N flux unknowns
//                                        (default 14 000: the dense V takes 16 N² bytes)
//
// What:  the boundary-integral half of the coupled method on its own. On the submerged faces
//        S_J of a box, the exterior integral equation with the wave Green's function gives the
//        Dirichlet-to-Neumann map q = V⁻¹ U φ of the fluid outside the box. We impose exact
//        outgoing solutions on S_J and compare the flux the map returns with the exact flux:
//        point sources G(x; x_s) inside lifted boxes (deep and finite depth), and cylindrical
//        waves cosh k(z+d) H_n(kR) e^{inθ}, cos k_m(z+d) K_n(k_m R) e^{inθ} around a box that
//        stands on the seabed (their singular axis must stay inside the box).
//
// New idea: the exterior of the boxes is represented exactly by a boundary integral; its
//        accuracy is measured by the observed order of the DtN map, before any coupling.
//
// Sections: 1. the cases, grouped by box and Green's function; 2. one level of one group (one
//        assembly and one LU of V for all its exact solutions: bie::dtn_errors); 3. the table
//        (exit code 1 if an observed order on the finest pair is below 2). README.md beside
//        this file has the mathematics and the real output.

#include <cfebi/bie/green_models.hpp>
#include <cfebi/bie/verification.hpp>
#include <cfebi/element/quad8.hpp>
#include <cfebi/special/dispersion.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace cfebi;

// ---------------------------------------------------------------------------------------------
// 1. The cases: a box, a frequency, the coarsest element size and one or more exact exterior
//    solutions. Solutions on the same box with the same Green's function form one group: one
//    assembly of V and one LU per level serve all of them (bie::dtn_errors).
struct Group {
  std::vector<std::string> names;  // one per exact solution
  bie::Box box;
  double nu;
  double depth;  // +inf: deep water
  double h0;
  std::function<std::vector<bie::DtnError>(double h)> run;
};

std::vector<Group> make_groups()
{
  std::vector<Group> groups;
  const double inf = std::numeric_limits<double>::infinity();
  auto deep_source = [&](std::string name, bie::Box box, double nu, bie::Point3 xs, double h0) {
    groups.push_back({{name}, box, nu, inf, h0, [=](double h) {
                        const green::InfiniteDepthGreen g(nu);
                        return bie::dtn_errors<element::Quad8>(
                            box, h, g, nu, std::vector{bie::PointSourceField<green::InfiniteDepthGreen>{g, xs}});
                      }});
  };
  deep_source("deep-cube-source", {0.0, 0.0, 0.5, 0.5, 0.5, false}, 1.0, {0.1, -0.05, -0.25}, 0.25);
  deep_source("deep-flat-source", {0.3, -0.2, 0.75, 0.5, 0.25, false}, 0.6, {0.5, -0.1, -0.12}, 0.25);
  deep_source("deep-tall-source", {0.0, 0.0, 0.3, 0.3, 0.75, false}, 2.0, {0.0, 0.05, -0.5}, 0.25);

  const double d = 1.0;
  const bie::Box lifted{0.0, 0.0, 0.5, 0.4, 0.6, false};
  // lifted boxes: cube-like, flat, tall, and shorter waves (νd = 4, λ = 1.57 d)
  auto fd_source = [&](std::string name, bie::Box box, double nu, bie::Point3 xs, double h0) {
    groups.push_back({{name}, box, nu, d, h0, [=](double h) {
                        const green::FiniteDepthGreen g(nu, d);
                        return bie::dtn_errors<element::Quad8>(
                            box, h, g, nu, std::vector{bie::PointSourceField<green::FiniteDepthGreen>{g, xs}});
                      }});
  };
  fd_source("fd-lifted-source", lifted, 1.0, {0.1, 0.05, -0.3}, 0.3);
  fd_source("fd-flat-source", {0.3, -0.2, 0.75, 0.5, 0.3, false}, 0.6, {0.5, -0.1, -0.15}, 0.25);
  fd_source("fd-tall-source", {0.0, 0.0, 0.3, 0.3, 0.7, false}, 2.0, {0.0, 0.05, -0.45}, 0.25);
  fd_source("fd-lifted-nu4-source", lifted, 4.0, {0.1, 0.05, -0.3}, 0.2);

  // the box on the seabed: nine cylindrical waves (k, k_1, k_2; n = 0, 1, 2), one group
  const double nu = 1.0;
  const bie::Box seabed{0.0, 0.0, 0.5, 0.5, d, true};
  std::vector<std::string> names;
  std::vector<bie::CylindricalWave> waves;
  for (int mode = 0; mode <= 2; ++mode)
    for (int n = 0; n <= 2; ++n) {
      const double kappa = mode == 0 ? special::wavenumber(nu, d) : special::evanescent_wavenumbers(nu, d, mode).back();
      names.push_back(std::string("fd-seabed-") + (mode == 0 ? "k" : mode == 1 ? "k1" : "k2") + "-n" + std::to_string(n));
      waves.push_back({mode == 0, kappa, d, n, 0.1, -0.05});
    }
  groups.push_back({names, seabed, nu, d, 0.5, [=](double h) {
                      const green::FiniteDepthGreen g(nu, d);
                      return bie::dtn_errors<element::Quad8>(seabed, h, g, nu, waves);
                    }});
  return groups;
}

bool selected(const std::string& name, const std::string& prefix) { return name.compare(0, prefix.size(), prefix) == 0; }

}  // namespace

int main(int argc, char** argv)
{
  int levels = 3;
  int max_flux = 14000;  // V is 16 n_flux² bytes: 3.1 GB at 14 000
  bool csv = false;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--csv")) csv = true;
    else if (!std::strcmp(argv[i], "--levels") && i + 1 < argc) levels = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--max-flux") && i + 1 < argc) max_flux = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--case") && i + 1 < argc) only = argv[++i];
    else {
      std::printf("usage: 04-box-dtn [--levels N] [--case PREFIX] [--max-flux N] [--csv]\n");
      return std::strcmp(argv[i], "--help") ? 2 : 0;
    }
  }
  if (levels < 2) {
    std::fprintf(stderr, "04-box-dtn: --levels must be at least 2 (an order needs two levels)\n");
    return 2;
  }
  if (max_flux < 1) {
    std::fprintf(stderr, "04-box-dtn: --max-flux must be positive\n");
    return 2;
  }

  // -------------------------------------------------------------------------------------------
  // 2–3. Each group at levels 1 … L (h halves), then the table. A level whose surface has more
  //      than --max-flux flux unknowns is not run (memory: the dense V); the order is then
  //      taken on the finest pair that was run.
  bool ok = true;
  if (csv) std::printf("case,level,h,dofs,rel_error\n");
  else {
    std::printf("Exterior DtN map on box faces S_J: relative L2 error of the flux (dofs = potential unknowns;\n"
                "seconds = wall time of the level, shared by the cases of one box)\n\n");
    std::printf("%-20s %5s %8s %6s %12s %6s %8s\n", "case", "level", "h", "dofs", "rel_error", "order", "seconds");
  }
  for (const auto& group : make_groups()) {
    bool any = false;
    for (const auto& name : group.names) any = any || selected(name, only);
    if (!any) continue;
    if (!bie::near_irregular_frequencies(group.box, group.nu, 0.05).empty()) {
      std::fprintf(stderr, "04-box-dtn: case %s is within 5 %% of an irregular frequency\n", group.names.front().c_str());
      return 1;
    }
    const std::size_t m = group.names.size();
    std::vector<std::vector<double>> errors(m);  // per case, per level run
    std::vector<std::vector<std::string>> lines(m);
    for (int level = 1; level <= levels; ++level) {
      const double h = group.h0 / std::pow(2.0, level - 1);
      const int n_flux = bie::box_surface<element::Quad8>(group.box, h).n_flux();
      if (n_flux > max_flux) {
        std::fprintf(stderr, "04-box-dtn: %s: level %d (h = %g) has %d flux unknowns > --max-flux %d; not run\n",
                     group.names.front().c_str(), level, h, n_flux, max_flux);
        break;
      }
      const auto start = std::chrono::steady_clock::now();
      const auto r = group.run(h);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      for (std::size_t c = 0; c < m; ++c) {
        if (!selected(group.names[c], only)) continue;
        const double e = r[c].relative_error;
        const double order = errors[c].empty() ? 0.0 : std::log2(errors[c].back() / e);
        char line[160];
        if (csv)
          std::snprintf(line, sizeof line, "%s,%d,%.6g,%d,%.6e", group.names[c].c_str(), level, h, r[c].n_potential, e);
        else if (!errors[c].empty())
          std::snprintf(line, sizeof line, "%-20s %5d %8.4f %6d %12.3e %6.2f %8.1f", group.names[c].c_str(), level, h,
                        r[c].n_potential, e, order, seconds);
        else
          std::snprintf(line, sizeof line, "%-20s %5d %8.4f %6d %12.3e %6s %8.1f", group.names[c].c_str(), level, h,
                        r[c].n_potential, e, "", seconds);
        errors[c].push_back(e);
        lines[c].push_back(line);
        if (m == 1) std::printf("%s\n", line);  // one case: print as it comes
      }
      std::fflush(stdout);
    }
    for (std::size_t c = 0; c < m; ++c) {
      if (!selected(group.names[c], only)) continue;
      if (m > 1)
        for (const auto& line : lines[c]) std::printf("%s\n", line.c_str());
      const auto& e = errors[c];
      const double order = e.size() >= 2 ? std::log2(e[e.size() - 2] / e.back()) : 0.0;
      if (order < 2.0) {
        std::fprintf(stderr, "04-box-dtn: case %s: observed order %.2f below 2 (or fewer than two levels run)\n",
                     group.names[c].c_str(), order);
        ok = false;
      }
    }
    std::fflush(stdout);
  }
  return ok ? 0 : 1;
}
