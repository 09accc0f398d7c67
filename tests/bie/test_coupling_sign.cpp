// Signs of K2 = −W V⁻¹ U (docs/theory.md "The exterior integral equation on S_J"): with q pointing out of V1 the exterior must add
// positive stiffness, and with the time factor e^{−iωt} an outgoing field carries energy away,
// which makes the anti-Hermitian part of K2 negative semi-definite. A sign error in U, V, W, in
// the normal or in the Green's function's radiation term flips one of these.
#include <cfebi/bie/green_models.hpp>
#include <cfebi/element/quad8.hpp>

#include "support/tolerance.hpp"

#include <Eigen/Eigenvalues>

using namespace cfebi;

namespace {
// 1/r + 1/r1: the rigid-lid (ν → 0) limit of the deep-water Green's function.
struct RigidLidGreen {
  green::GreenValue<double> evaluate(double R, double z, double zeta) const
  {
    const double dz = z - zeta, Z = z + zeta;
    const double r = std::sqrt(R * R + dz * dz), r1 = std::sqrt(R * R + Z * Z);
    const double r3 = r * r * r, r13 = r1 * r1 * r1;
    return {1 / r + 1 / r1, -R / r3 - R / r13, -dz / r3 - Z / r13, dz / r3 - Z / r13};
  }
  green::GreenValue<double> singular(double R, double z, double zeta) const { return evaluate(R, z, zeta); }
  green::GreenValue<double> smooth(double, double, double) const { return {}; }
};

template <class Green>
Eigen::MatrixXcd k2(const bie::Box& box, double h, const Green& g, const bie::SingularModel& m, double nu)
{
  const auto s = bie::box_surface<element::Quad8>(box, h);
  const auto op = bie::static_operators(s, m);
  return bie::coupling_block(op, bie::frequency_operators(s, op, g, nu));
}
}  // namespace

TEST_CASE("The exterior map adds positive stiffness (rigid-lid limit)", "[bie][property]")
{
  const bie::Box box{0.0, 0.0, 0.6, 0.4, 0.5, false};
  const Eigen::MatrixXcd K2 = k2(box, 0.25, RigidLidGreen{}, {true, std::numeric_limits<double>::infinity(), false}, 1.0);
  const Eigen::MatrixXd sym = 0.5 * (K2.real() + K2.real().transpose());
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(sym).eigenvalues();
  INFO("eigenvalues of sym(K2) in [" << ev.minCoeff() << ", " << ev.maxCoeff() << "]");
  // Exactly positive semi-definite in the continuum (energy in V2); collocation perturbs the
  // symmetric part by the discretisation error, a few per cent of the largest eigenvalue here.
  CHECK(ev.maxCoeff() > 0);
  CHECK(ev.minCoeff() > -0.05 * ev.maxCoeff());
  // φ = 1 on S_J: the exterior of a box under a rigid lid draws energy from a constant.
  const Eigen::VectorXcd one = Eigen::VectorXcd::Ones(K2.rows());
  CHECK(one.dot(K2 * one).real() > 0);
}

TEST_CASE("Outgoing waves carry energy away: the symmetric part of Im K2 is negative semi-definite", "[bie][property]")
{
  const bie::Box box{0.0, 0.0, 0.6, 0.4, 0.5, false};
  const double nu = 1.2;
  REQUIRE(bie::near_irregular_frequencies(box, nu, 0.05).empty());
  const green::InfiniteDepthGreen g(nu);
  const Eigen::MatrixXcd K2 = k2(box, 0.25, g, bie::singular_model(g), nu);
  // For a real φ, Im(φᵀ K2 φ) = φᵀ sym(Im K2) φ = −Im ∫ φ q dS: a field ∝ e^{ikR} has
  // q ≈ ik φ far out, so the radiated power makes sym(Im K2) negative semi-definite. (The
  // skew part of Re K2, an artefact of collocation, is left out: it is not an energy.)
  const Eigen::MatrixXd im_sym = 0.5 * (K2.imag() + K2.imag().transpose());
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(im_sym).eigenvalues();
  INFO("eigenvalues of sym(Im K2) in [" << ev.minCoeff() << ", " << ev.maxCoeff() << "]");
  CHECK(ev.minCoeff() < 0);
  CHECK(ev.maxCoeff() < 0.01 * std::abs(ev.minCoeff()));  // measured 5e-4 at h = 0.25
}
