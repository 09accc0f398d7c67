#pragma once
/// \file Umbrella header of cfebi/symmetry: the groups of mirror planes x = 0, y = 0 (Trivial,
/// ReflectionX, ReflectionY, TwoPlanes), their characters, projections, the action on points and
/// rigid modes, the conditions on the planes and the mirror-twin combinations; the mirror
/// completion of a fundamental mesh, mirror-plane detection and the fundamental part of a mesh.
#include <cfebi/symmetry/group.hpp>
#include <cfebi/symmetry/mirror_mesh.hpp>
#include <cfebi/symmetry/reflection.hpp>
#include <cfebi/symmetry/two_planes.hpp>
