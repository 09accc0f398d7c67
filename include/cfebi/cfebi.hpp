#pragma once
/// \file Umbrella header: the whole toolkit. Each folder also has its own umbrella
/// (cfebi/core.hpp, cfebi/quadrature.hpp, …) for code that needs only a part.
#include <cfebi/core.hpp>
#include <cfebi/simd.hpp>  // early: xsimd before Eigen (GCC 12 note in simd/batch.hpp)
#include <cfebi/bie.hpp>
#include <cfebi/special.hpp>
#include <cfebi/green.hpp>
#include <cfebi/element.hpp>
#include <cfebi/quadrature.hpp>
#include <cfebi/mesh.hpp>
#include <cfebi/symmetry.hpp>
#include <cfebi/hydro.hpp>
#include <cfebi/io.hpp>
#include <cfebi/fem.hpp>
#include <cfebi/solver.hpp>
