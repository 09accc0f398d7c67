#pragma once
/// \file
/// What a body gets when its box and its mesh are not given (docs/case-file.md "Boxes", "Mesh
/// levels"; docs/theory.md "Irregular frequencies of a box"): the automatic box, which keeps the
/// box's irregular frequencies away from the frequencies of the study, and the mesh whose
/// elements are small enough for the shortest wave of the study.
///
/// Box: among clearances of min_gap … max_gap body sizes, bie::propose_box picks the smallest
/// box whose irregular frequencies ν_mn (all symmetry classes) stay `tolerance` (relative) from
/// every requested ν. The box is lifted above the seabed, or — in finite depth, when no lifted box
/// is clear or the body stands on the seabed — reaches it; of the two the one with fewer
/// conflicts is taken (the lifted one on a tie). From 0.5 body sizes on the mesh refines
/// everywhere with the level (docs/validation.md, the hemisphere's box study).
///
/// Mesh: mesh level L (1 … 5) asks for a largest element edge of λ_min / n_L (λ_min = 2π/k_max)
/// and, on a body with arcs, n_arc,L elements per quarter circumference, with
/// (n_L, n_arc,L) = (4, 6), (6, 6), (8, 10), (12, 14), (16, 18): mesh_for_wavelength raises the
/// generator's level (2·level + 1 cells per 45°) until both hold.
///
///   const auto box = hydro::automatic_box({0, 0, 1, 1, 1}, 3.0, nus);
///   const auto m = hydro::mesh_for_wavelength<element::Hex20>(
///       [&](int level) { o.level = level; return mesh::truncated_cylinder<element::Hex20>(1, 1, o); },
///       true, hydro::mesh_level_rule(2), lambda_min);

#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/core/error.hpp>
#include <cfebi/mesh/quality.hpp>
#include <cfebi/mesh/shapes.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace cfebi::hydro {

/// The box of a generated body mesh (mesh::BodyMesh::box, the whole box even for a half or quarter
/// mesh) as the irregular-frequency predictor and the boundary integral describe it.
inline bie::Box box_of(const mesh::BoxExtents& b)
{
  return {0.5 * (b.x_min + b.x_max), 0.5 * (b.y_min + b.y_max), 0.5 * (b.x_max - b.x_min),
          0.5 * (b.y_max - b.y_min), -b.bottom, b.on_seabed};
}

struct AutomaticBoxOptions {
  double min_gap = 0.5;     ///< smallest clearance box − body, in body sizes max(half_x, half_y, draft)
  double max_gap = 1.5;     ///< largest clearance tried
  double tolerance = 0.05;  ///< requested ν must stay this far (relative) from every ν_mn
};

struct AutomaticBox {
  bie::Box box;
  bool clear = true;  ///< every requested ν is `tolerance` away from every irregular frequency
};

/// The automatic box of a body with plan extent and draft `body` in water of depth `water_depth`
/// (infinite: deep water) for the frequencies ν = ω²/g of `nus`; `on_seabed`: the body stands on
/// the seabed (its box must reach it; body.draft is then the part of the depth it is sized by).
/// Throws cfebi::invalid_argument if no box fits between the body and the seabed.
inline AutomaticBox automatic_box(const bie::BodyExtent& body, double water_depth, const std::vector<double>& nus,
                                  bool on_seabed = false, const AutomaticBoxOptions& options = {})
{
  CFEBI_REQUIRE(!on_seabed || std::isfinite(water_depth), "a body standing on the seabed needs a finite water depth");
  bie::BoxProposalOptions o;
  o.min_gap = options.min_gap;
  o.max_gap = options.max_gap;
  o.tolerance = options.tolerance;
  o.water_depth = water_depth;
  const double size = std::max({body.half_x, body.half_y, body.draft});
  std::optional<bie::BoxProposal> lifted, seabed;
  if (!on_seabed && body.draft + o.min_gap * size < water_depth) lifted = bie::propose_box(body, nus, o);
  if (std::isfinite(water_depth) && (on_seabed || !lifted || !lifted->clear)) {
    o.to_seabed = true;
    seabed = bie::propose_box(body, nus, o);
  }
  const bie::BoxProposal* pick = nullptr;
  if (lifted && (lifted->clear || !seabed || lifted->conflicts.size() <= seabed->conflicts.size())) pick = &*lifted;
  else if (seabed) pick = &*seabed;
  CFEBI_REQUIRE(pick, "no box fits between the body (draft " << body.draft << ") and the seabed at " << water_depth
                                                             << "; give the box, reaching the seabed");
  return {pick->box, pick->clear};
}

/// The element sizes of a mesh level: elements per shortest wavelength and per quarter
/// circumference of a curved body.
struct WavelengthRule {
  int per_wavelength = 4;
  int per_quarter_circumference = 6;
};

/// The rule of mesh level 1 … 5.
inline WavelengthRule mesh_level_rule(int mesh_level)
{
  constexpr std::array<WavelengthRule, 5> rules{{{4, 6}, {6, 6}, {8, 10}, {12, 14}, {16, 18}}};
  CFEBI_REQUIRE(mesh_level >= 1 && mesh_level <= 5, "mesh level " << mesh_level << " must be 1, 2, 3, 4 or 5");
  return rules[static_cast<std::size_t>(mesh_level - 1)];
}

template <class E>
struct WavelengthMesh {
  mesh::BodyMesh<E> mesh;
  int generator_level = 1;  ///< the shape generator's level used
  double max_edge = 0;      ///< its longest element edge (mesh::max_edge)
  double target_edge = 0;   ///< λ_min / per_wavelength
};

/// The coarsest mesh of `generate(level)` (a shape generator at ShapeOptions::level = level)
/// whose longest element edge is at most λ_min / rule.per_wavelength and, if `curved`, with at least
/// rule.per_quarter_circumference elements per quarter circumference (2·(2·level + 1)). Each step
/// predicts the level from the longest edge (cells per length grow like 2·level + 1). Throws
/// cfebi::invalid_argument if that needs a generator level above `max_level`.
template <class E, class Generate>
WavelengthMesh<E> mesh_for_wavelength(Generate&& generate, bool curved, const WavelengthRule& rule, double lambda_min,
                                      int max_level = 24)
{
  CFEBI_REQUIRE(std::isfinite(lambda_min) && lambda_min > 0, "the shortest wavelength " << lambda_min << " must be positive");
  CFEBI_REQUIRE(rule.per_wavelength >= 1, "elements per wavelength " << rule.per_wavelength << " must be >= 1");
  WavelengthMesh<E> out;
  out.target_edge = lambda_min / rule.per_wavelength;
  int level = curved ? std::max(1, (rule.per_quarter_circumference / 2) / 2) : 1;
  while (curved && 2 * (2 * level + 1) < rule.per_quarter_circumference) ++level;
  for (;;) {
    CFEBI_REQUIRE(level <= max_level, "elements of at most " << out.target_edge << " m (lambda_min = " << lambda_min
                                                             << " m / " << rule.per_wavelength
                                                             << ") need a generator level above " << max_level
                                                             << ": lower the highest frequency or the mesh level");
    out.mesh = generate(level);
    out.generator_level = level;
    out.max_edge = mesh::max_edge(out.mesh.mesh);
    if (out.max_edge <= out.target_edge * (1 + 1e-9)) return out;
    const int next = static_cast<int>(std::ceil(((2 * level + 1) * out.max_edge / out.target_edge - 1) / 2));
    level = std::max(level + 1, next);
  }
}

}  // namespace cfebi::hydro
