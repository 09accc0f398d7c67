#pragma once
/// The unit floating hemisphere (a = 1, Hex20, level 1) in the box of the given S_J: the cheap
/// body of the coupled tests (tests/coupled).
#include <cfebi/bie/irregular_frequencies.hpp>  // bie::Box
#include <cfebi/element/hex20.hpp>
#include <cfebi/mesh/shapes.hpp>

namespace cfebi::test {

inline mesh::BodyMesh<element::Hex20> unit_hemisphere(const bie::Box& box)
{
  mesh::ShapeOptions options;
  options.level = 1;
  options.box = {box.half_x, box.half_y, box.depth};
  return mesh::hemisphere<element::Hex20>(1.0, options);
}

}  // namespace cfebi::test
