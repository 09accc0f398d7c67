#pragma once
/// \file
/// The groups of one mirror plane: ReflectionX = {e, σ_x} (the mirror x = 0,
/// σ_x(x, y, z) = (−x, y, z)) and ReflectionY = {e, σ_y} (y = 0). Irreps: `even` (χ(σ) = +1, the
/// natural condition ∂φ/∂n = 0 on the plane) and `odd` (χ(σ) = −1, φ = 0 on the plane).
/// docs/theory.md, "Symmetry".

#include <cfebi/symmetry/group.hpp>

#include <array>
#include <string_view>

namespace cfebi::symmetry {

/// The group {e, σ} of the mirror plane normal to `Axis` (0: x = 0, 1: y = 0).
template <int Axis>
struct Reflection {
  static_assert(Axis == 0 || Axis == 1,
                "Reflection<Axis>: the mirror is x = 0 (Axis 0) or y = 0 (Axis 1)");
  static constexpr int axis = Axis;
  static constexpr int order = 2;
  static constexpr Operation mirror = Axis == 0 ? Operation{-1, 1} : Operation{1, -1};
  static constexpr std::array<Operation, 2> elements{identity, mirror};
  static constexpr std::array<std::array<int, 2>, 2> characters{{{1, 1}, {1, -1}}};
  static constexpr std::array<std::string_view, 2> irrep_names{"even", "odd"};
  static constexpr int even = 0, odd = 1;  ///< irrep indices
};

using ReflectionX = Reflection<0>;
using ReflectionY = Reflection<1>;

static_assert(SymmetryGroup<ReflectionX>, "ReflectionX must model SymmetryGroup");
static_assert(SymmetryGroup<ReflectionY>, "ReflectionY must model SymmetryGroup");

}  // namespace cfebi::symmetry
