#pragma once
/// \file Umbrella header of cfebi::hydro: hydrostatics and restoring matrices, the coupled
/// FE/BIE system, radiation (added mass and damping) and diffraction (exciting forces) of rigid
/// bodies, and the wave field (potential, velocity, elevation) anywhere in the fluid.
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/hydro/field.hpp>
#include <cfebi/hydro/hydrostatics.hpp>
#include <cfebi/hydro/radiation.hpp>
