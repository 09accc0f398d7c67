#pragma once
/// \file Umbrella header for the wave Green's functions (cfebi::green): finite depth (3D, with
/// the SIMD many-point evaluation), deep water (3D, tabulated, with its evaluate_many; and 2D),
/// the singular parts.
#include <cfebi/green/green_value.hpp>
#include <cfebi/green/rankine.hpp>
#include <cfebi/green/finite_depth.hpp>
#include <cfebi/green/finite_depth_batch.hpp>
#include <cfebi/green/infinite_depth.hpp>
#include <cfebi/green/green_2d.hpp>
