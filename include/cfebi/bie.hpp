#pragma once
/// \file Umbrella header of cfebi/bie: the boundary integral on the boxes S_J — surfaces,
/// collocation operators U, V, W and K2, the singular models of the Green's functions,
/// irregular-frequency prediction, the exact solutions used to verify the DtN map, and the
/// operators of a symmetric problem irrep by irrep (symmetrized.hpp).
#include <cfebi/bie/green_models.hpp>
#include <cfebi/bie/irregular_frequencies.hpp>
#include <cfebi/bie/operators.hpp>
#include <cfebi/bie/surface.hpp>
#include <cfebi/bie/symmetrized.hpp>
#include <cfebi/bie/verification.hpp>
