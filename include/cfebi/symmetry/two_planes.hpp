#pragma once
/// \file
/// The group of both mirror planes x = 0 and y = 0 (the Klein four-group):
/// elements e, σ_x, σ_y, σ_xσ_y (the half turn about the z axis, det = +1). Irreps named by their
/// parities, x first — ee, oe, eo, oo — with χ(σ_x) = +1 for e(ven in x), −1 for o(dd), likewise
/// χ(σ_y), and χ(σ_xσ_y) = χ(σ_x)χ(σ_y). Rigid modes of a doubly symmetric body: heave ee,
/// surge and pitch oe, sway and roll eo, yaw oo. docs/theory.md, "Symmetry".

#include <cfebi/symmetry/group.hpp>

#include <array>
#include <string_view>

namespace cfebi::symmetry {

struct TwoPlanes {
  static constexpr int order = 4;
  static constexpr std::array<Operation, 4> elements{identity, Operation{-1, 1}, Operation{1, -1},
                                                     Operation{-1, -1}};
  static constexpr std::array<std::array<int, 4>, 4> characters{{
      {1, 1, 1, 1},    // ee
      {1, -1, 1, -1},  // oe
      {1, 1, -1, -1},  // eo
      {1, -1, -1, 1},  // oo
  }};
  static constexpr std::array<std::string_view, 4> irrep_names{"ee", "oe", "eo", "oo"};
  static constexpr int ee = 0, oe = 1, eo = 2, oo = 3;  ///< irrep indices
};

static_assert(SymmetryGroup<TwoPlanes>, "TwoPlanes must model SymmetryGroup");

}  // namespace cfebi::symmetry
