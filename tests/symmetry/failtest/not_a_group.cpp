// Must not compile: tables whose second character is no homomorphism (χ(e) = −1) in a slot
// constrained by SymmetryGroup; the slot's static_assert gives the sentence.
#include <cfebi/symmetry.hpp>

struct BrokenCharacters {
  static constexpr int order = 2;
  static constexpr std::array<cfebi::symmetry::Operation, 2> elements{
      cfebi::symmetry::identity, cfebi::symmetry::Operation{-1, 1}};
  static constexpr std::array<std::array<int, 2>, 2> characters{{{1, 1}, {-1, -1}}};
  static constexpr std::array<std::string_view, 2> irrep_names{"a", "b"};
};

template <class Symmetry>
struct Solver {
  static_assert(
      cfebi::symmetry::SymmetryGroup<Symmetry>,
      "Solver<Symmetry>: Symmetry must model cfebi::symmetry::SymmetryGroup (Trivial, ReflectionX, "
      "ReflectionY, "
      "TwoPlanes): identity first, closed, characters that are orthogonal homomorphisms onto ±1");
};

int main()
{
  Solver<BrokenCharacters> s;
  (void)s;
  return cfebi::symmetry::character<BrokenCharacters>(0, 0);
}
