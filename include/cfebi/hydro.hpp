#pragma once
/// \file Umbrella header of cfebi::hydro: the water and one frequency (waves), modes of motion
/// (rigid, generalised, combined), hydrostatics and restoring matrices, the coupled FE/BIE
/// system, radiation (added mass and damping) and diffraction (exciting forces), the mean drift
/// forces (per box and per body), the equations of motion, the wave field (potential, velocity, elevation) anywhere in the fluid, and the
/// study of several bodies over a frequency sweep.
#include <cfebi/hydro/automatic_mesh.hpp>
#include <cfebi/hydro/checks.hpp>
#include <cfebi/hydro/coupled_system.hpp>
#include <cfebi/hydro/diffraction.hpp>
#include <cfebi/hydro/drift.hpp>
#include <cfebi/hydro/drift_per_body.hpp>
#include <cfebi/hydro/field.hpp>
#include <cfebi/hydro/hydrostatics.hpp>
#include <cfebi/hydro/modes.hpp>
#include <cfebi/hydro/motions.hpp>
#include <cfebi/hydro/radiation.hpp>
#include <cfebi/hydro/section.hpp>
#include <cfebi/hydro/study.hpp>
#include <cfebi/hydro/symmetric_system.hpp>
#include <cfebi/hydro/waves.hpp>
