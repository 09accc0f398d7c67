// Run:   ./05-hemisphere                     heave and surge at ka = 0.2, 0.5, 1, 1.4, 2 (level 1)
//        ./05-hemisphere --level 2           finer mesh (elements per 45° of arc = 2·level + 1)
//        ./05-hemisphere --ka 0.5,1.0        other frequencies (ka = νa, deep water)
//        ./05-hemisphere --csv               CSV: ka,mode,quantity,cfebi,hulme,rel_error
//        ./05-hemisphere --check 0.02        exit code 1 if any relative error exceeds 0.02
//        ./05-hemisphere --box 1.5           box half-lengths and depth 1.5 instead of the proposal
//
// What:  the first hydrodynamic result of the coupled method. A hemisphere of radius a = 1
//        floats in deep water; it is forced to heave and surge. The FE region V1 is the water
//        between the body and a box S_J around it; outside the box the wave Green's function
//        represents the fluid exactly. The added mass A and damping B, non-dimensionalised by
//        ρ(2/3)πa³ and ρ(2/3)πa³ω, are compared with Hulme (1982).
//
// New idea: the box is chosen so that its irregular frequencies (where the exterior integral
//        equation on S_J is singular) stay ≥ 5 % away from every requested ka
//        (bie::propose_box); the forces are ω²ρ Qᵀψ with Q the generalised-normal loads
//        (hydro/radiation.hpp).
//
// Sections: 1. Hulme's values; 2. the box and the mesh; 3. one frequency; 4. the table.
//        README.md beside this file has the mathematics and the real output.
//
// Reference: A. Hulme, "The wave forces acting on a floating hemisphere undergoing forced
//        periodic oscillations", J. Fluid Mech. 121 (1982) 443–463, Table 1 (heave) and
//        Table 2 (surge). Values and where they were read are in section 1.

#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/element/hex20.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/radiation.hpp>
#include <cfebi/mesh/shapes.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace cfebi;

// ---------------------------------------------------------------------------------------------
// 1. Hulme (1982): A/(ρ(2/3)πa³) and B/(ρ(2/3)πa³ω) at Ka = ω²a/g.
struct HulmeRow {
  double ka, heave_a, heave_b, surge_a, surge_b;
};
//
// Heave (Table 1) as transcribed in LHEEA/Hulme_Heaving_Sphere, comparison/HulmeResult.dat
// (Ecole Centrale de Nantes). Surge (Table 2) as transcribed in public Python code ("A and B of
// surging sphere, table2"); docs/validation.md §6 shows that this transcription is wrong at Ka = 0.7
// and 2.5, so neither is used here, and its damping is only read up to Ka = 1.4. NaN: no
// value taken. Both transcriptions agree with this program to 0.4 % or better at level 1
// (README.md), an independent check of the entries used.
constexpr double no_value = std::numeric_limits<double>::quiet_NaN();
constexpr HulmeRow hulme[] = {
    {0.2, 0.7938, 0.2793, 0.5515, 0.0082},
    {0.5, 0.5861, 0.3391, 0.6439, 0.0987},
    {1.0, 0.4284, 0.2484, 0.5740, 0.3535},
    {1.4, 0.3924, 0.1756, 0.4038, 0.4060},
    {2.0, 0.3884, 0.1031, 0.2493, no_value},
};

const HulmeRow* hulme_row(double ka)
{
  for (const auto& r : hulme)
    if (std::abs(r.ka - ka) < 1e-12) return &r;
  return nullptr;
}

// ---------------------------------------------------------------------------------------------
// 3. One frequency: heave and surge coefficients, non-dimensional.
struct Result {
  double ka;
  double a33, b33, a11, b11;
  double asym_a, asym_b;  // max |X_ij − X_ji| / max |X_ii| over the translations
  double seconds;
};

Result solve_one(const hydro::CoupledSystem<element::Hex20>& system, double ka)
{
  const auto t0 = std::chrono::steady_clock::now();
  const green::InfiniteDepthGreen g(ka);
  const auto r = hydro::radiation(system, g, ka, {0, 0, 0});
  const double m = 2.0 / 3.0 * pi;  // ρ(2/3)πa³ with ρ = a = 1
  Result out{ka, r.added_mass(2, 2) / m, r.damping(2, 2) / (m * r.omega), r.added_mass(0, 0) / m,
             r.damping(0, 0) / (m * r.omega), 0, 0, 0};
  const double sa = std::max({std::abs(r.added_mass(0, 0)), std::abs(r.added_mass(2, 2))});
  const double sb = std::max({std::abs(r.damping(0, 0)), std::abs(r.damping(2, 2))});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      out.asym_a = std::max(out.asym_a, std::abs(r.added_mass(i, j) - r.added_mass(j, i)) / sa);
      out.asym_b = std::max(out.asym_b, std::abs(r.damping(i, j) - r.damping(j, i)) / sb);
    }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<double> parse_list(const char* s)
{
  std::vector<double> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) v.push_back(std::stod(item));
  return v;
}

}  // namespace

int main(int argc, char** argv)
{
  int level = 1;
  bool csv = false;
  double check = -1;
  double box_size = 0;  // 0: bie::propose_box
  std::vector<double> kas{0.2, 0.5, 1.0, 1.4, 2.0};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--csv")) csv = true;
    else if (!std::strcmp(argv[i], "--level") && i + 1 < argc) level = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--ka") && i + 1 < argc) kas = parse_list(argv[++i]);
    else if (!std::strcmp(argv[i], "--check") && i + 1 < argc) check = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--box") && i + 1 < argc) box_size = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--level N] [--ka a,b,...] [--csv] [--check rel] [--box L]\n", argv[0]);
      return 2;
    }
  }

  // -------------------------------------------------------------------------------------------
  // 2. The box: least volume with every requested ka ≥ 5 % from every irregular frequency.
  const bie::BodyExtent body{0.0, 0.0, 1.0, 1.0, 1.0};
  bie::BoxProposalOptions bo;
  // The clearance 0.5 a dates from when the mesh's cube-sphere shell was one cell thick at the
  // cube's corners and the error stalled at 0.2-0.4 % in the box 1.25 (clearance 0.25 a). With
  // the mesher's shell rule both boxes converge and agree to 3e-5 at level 2 (docs/mesh.md,
  // docs/validation.md section 6); the larger box is kept as the default.
  bo.min_gap = 0.5;
  auto proposal = bie::propose_box(body, kas, bo);
  if (box_size > 0) {
    proposal.box = {0.0, 0.0, box_size, box_size, box_size, false};
    proposal.clear = true;
    for (double ka : kas) proposal.clear = proposal.clear && bie::near_irregular_frequencies(proposal.box, ka, bo.tolerance).empty();
  }
  const auto& box = proposal.box;
  double nearest = 0, nearest_rel = 1e300;
  for (const auto& f : bie::irregular_frequencies(box, 2.0 * kas.back() + 10.0))
    for (double ka : kas)
      if (std::abs(ka - f.nu) / f.nu < nearest_rel) {
        nearest_rel = std::abs(ka - f.nu) / f.nu;
        nearest = f.nu;
      }
  mesh::ShapeOptions options;
  options.level = level;
  options.box = {box.half_x, box.half_y, box.depth};
  const auto hemi = mesh::hemisphere<element::Hex20>(1.0, options);
  const auto t0 = std::chrono::steady_clock::now();
  const green::InfiniteDepthGreen g0(kas.front());
  const hydro::CoupledSystem<element::Hex20> system(hemi.mesh, bie::singular_model(g0));
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!csv) {
    std::printf("hemisphere a = 1, deep water, level %d: %d nodes, %d elements, %d S_J nodes (setup %.1f s)\n",
                level, hemi.mesh.n_nodes(), hemi.mesh.n_elements(), system.surface().n_potential(), setup);
    std::printf("box half-lengths %.4g x %.4g, depth %.4g: %s; nearest irregular frequency nu a = %.4f (%.1f %% from a requested ka)\n",
                box.half_x, box.half_y, box.depth, proposal.clear ? "clear of all requested ka" : "NOT CLEAR",
                nearest, 100 * nearest_rel);
  }

  // -------------------------------------------------------------------------------------------
  // 4. The table.
  double worst = 0;
  if (csv) std::printf("ka,mode,quantity,cfebi,hulme,rel_error\n");
  else
    std::printf("%5s %6s %5s %10s %10s %10s   (asym A, B; time)\n", "ka", "mode", "", "cfebi", "Hulme", "rel err");
  for (double ka : kas) {
    const Result r = solve_one(system, ka);
    const HulmeRow* h = hulme_row(ka);
    auto line = [&](const char* mode, const char* q, double v, double ref) {
      const bool known = h && !std::isnan(ref);
      const double e = known ? std::abs(v - ref) / std::abs(ref) : no_value;
      if (known) worst = std::max(worst, e);
      if (csv) std::printf("%.17g,%s,%s,%.17g,%.17g,%.17g\n", ka, mode, q, v, known ? ref : no_value, e);
      else if (known) std::printf("%5.2f %6s %5s %10.5f %10.4f %10.2e\n", ka, mode, q, v, ref, e);
      else std::printf("%5.2f %6s %5s %10.5f %10s %10s\n", ka, mode, q, v, "-", "-");  // no reference value
    };
    line("heave", "A", r.a33, h ? h->heave_a : 0);
    line("heave", "B", r.b33, h ? h->heave_b : 0);
    line("surge", "A", r.a11, h ? h->surge_a : 0);
    line("surge", "B", r.b11, h ? h->surge_b : 0);
    if (!csv) std::printf("%41s %.1e, %.1e; %.1f s\n", "", r.asym_a, r.asym_b, r.seconds);
  }
  if (check > 0) {
    std::printf("largest relative error %.3e (limit %.3e): %s\n", worst, check, worst <= check ? "PASS" : "FAIL");
    return worst <= check ? 0 : 1;
  }
  return 0;
}
