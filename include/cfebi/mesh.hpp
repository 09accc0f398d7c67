#pragma once
/// \file Umbrella header of cfebi::mesh: the Mesh container, the block mesher, the canonical
/// body-in-box generators (with the semisubmersible hull) and the mesh checks.
#include <cfebi/mesh/block_mesher.hpp>
#include <cfebi/mesh/mesh.hpp>
#include <cfebi/mesh/quality.hpp>
#include <cfebi/mesh/section_mesh.hpp>
#include <cfebi/mesh/semisubmersible.hpp>
#include <cfebi/mesh/shapes.hpp>
