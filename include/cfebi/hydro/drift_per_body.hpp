#pragma once
/// \file
/// The far-field mean drift forces of DriftForces (hydro/drift.hpp), given per box, as the forces
/// on each body: when every box holds exactly one body, box k's surge, sway force and yaw moment
/// (the moment about box_reference[k], its body's reference point) are those of the body
/// box_bodies[k][0]. A box around several bodies gives only their sum, so that is an error.
///
///   const Eigen::MatrixXd far = hydro::far_field_per_body(d, n_bodies);
///   far(h, 3 * b + 2);   // yaw drift moment on body b, heading h, from its own box's flux

#include <cfebi/core/error.hpp>
#include <cfebi/hydro/drift.hpp>

#include <Eigen/Dense>

#include <vector>

namespace cfebi::hydro {

/// n_headings × 3 n_bodies: body b's far-field surge, sway force and yaw moment (columns 3b, 3b +
/// 1, 3b + 2) from the momentum flux through its own box. Throws cfebi::invalid_argument when a box
/// holds more or fewer than one body, or a body is in no box.
inline Eigen::MatrixXd far_field_per_body(const DriftForces& d, int n_bodies)
{
  const auto n_boxes = static_cast<int>(d.box_bodies.size());
  CFEBI_REQUIRE(d.far_field.cols() == 3 * n_boxes, "the far field has " << d.far_field.cols()
                                                                        << " columns for "
                                                                        << n_boxes << " boxes");
  Eigen::MatrixXd out = Eigen::MatrixXd::Constant(d.far_field.rows(), 3 * n_bodies, 0.0);
  std::vector<int> seen(static_cast<std::size_t>(n_bodies), 0);
  for (int k = 0; k < n_boxes; ++k) {
    const std::vector<int>& bodies = d.box_bodies[static_cast<std::size_t>(k)];
    CFEBI_REQUIRE(
        bodies.size() == 1,
        "box " << (k < static_cast<int>(d.box_ids.size()) ? d.box_ids[static_cast<std::size_t>(k)]
                                                          : k)
               << " holds " << bodies.size()
               << " bodies: the far field is then their sum, not each body's");
    const int b = bodies[0];
    CFEBI_REQUIRE(b >= 0 && b < n_bodies, "box " << k << " holds body " << b << " of " << n_bodies);
    ++seen[static_cast<std::size_t>(b)];
    out.middleCols(3 * b, 3) = d.far_field.middleCols(3 * k, 3);
  }
  for (int b = 0; b < n_bodies; ++b)
    CFEBI_REQUIRE(
        seen[static_cast<std::size_t>(b)] == 1,
        "body " << b << " is in " << seen[static_cast<std::size_t>(b)] << " boxes (one expected)");
  return out;
}

}  // namespace cfebi::hydro
