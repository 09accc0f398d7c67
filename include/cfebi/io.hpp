#pragma once
/// \file Umbrella header of cfebi::io: VTK (.vtu) output, gmsh (MSH 4.1) input, WAMIT-format output.
#include <cfebi/io/gmsh.hpp>
#include <cfebi/io/vtk.hpp>
#include <cfebi/io/wamit.hpp>
