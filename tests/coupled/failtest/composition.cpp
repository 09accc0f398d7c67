// Must-not-compile test of the composition slots (docs/solver.md "Composition at compile time"):
// built with CFEBI_FAILTEST_CASE = 1 (a 2-D rule as the FE volume rule) or 2 (a type that is
// not a symmetry group in the Symmetry slot) it must fail with the static_assert's sentence.
#include <cfebi/element/hex20.hpp>
#include <cfebi/hydro/diffraction.hpp>

using namespace cfebi;

#if CFEBI_FAILTEST_CASE == 1
using Composed = hydro::CoupledSystem<element::Hex20, quadrature::TensorRule<quadrature::GaussLegendre<3>, 2>>;
#elif CFEBI_FAILTEST_CASE == 2
struct TwoPlanes {};  // a look-alike without the group tables
using Composed = hydro::CoupledSolver<element::Hex20, fem::DefaultRule<element::Hex20>, green::InfiniteDepthGreen, TwoPlanes>;
#endif

int main() { return sizeof(Composed) > 0 ? 0 : 1; }
