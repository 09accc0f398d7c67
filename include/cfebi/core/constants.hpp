#pragma once
/// \file
/// Mathematical constants and the physical defaults (docs/theory.md, conventions).

#include <numbers>

namespace cfebi {

inline constexpr double pi = std::numbers::pi;
inline constexpr double two_pi = 2.0 * std::numbers::pi;
inline constexpr double euler_gamma = std::numbers::egamma;

/// Default gravitational acceleration g [m/s²]; every API that uses it takes it as a parameter.
inline constexpr double default_gravity = 9.81;

}  // namespace cfebi
