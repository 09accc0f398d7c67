#pragma once
/// \file
/// FiniteDepthGreen at many points at once: the points served by the per-frequency tables
/// (R ≤ tabulated_distance()) and those where the series is used (R ≥ switch_distance()) are
/// evaluated simd::width<Arch> at a time, the tables' closed forms (S, logarithm, exponentials)
/// and the series on xsimd batches (detail/fd_table.hpp, detail/fd_series_batch.hpp); the others
/// by the integral form with its node sum on batches (detail/fd_integral_batch.hpp). Same values
/// as FiniteDepthGreen::evaluate to round-off (tests/green, "lane by lane").
///
///   std::vector<GreenValue<double>> out(n);
///   cfebi::green::evaluate_many(g, R, z, zeta, out);    // spans of equal length n

#include <cfebi/green/detail/fd_integral_batch.hpp>
#include <cfebi/green/detail/fd_series_batch.hpp>
#include <cfebi/green/finite_depth.hpp>

#include <array>
#include <complex>
#include <limits>
#include <span>

namespace cfebi::green {

template <class Arch = simd::DefaultArch>
void evaluate_many(const FiniteDepthGreen& g, std::span<const double> R, std::span<const double> z,
                   std::span<const double> zeta, std::span<GreenValue<double>> out)
{
  CFEBI_REQUIRE(R.size() == z.size() && R.size() == zeta.size() && R.size() == out.size(),
                "R, z, zeta and out must have the same length (" << R.size() << ", " << z.size() << ", "
                                                                 << zeta.size() << ", " << out.size() << ")");
  constexpr std::size_t W = simd::width<Arch>;
  std::array<std::array<double, W>, 8> res{};
  const detail::GreenArrays arrays{res[0].data(), res[1].data(), res[2].data(), res[3].data(),
                                   res[4].data(), res[5].data(), res[6].data(), res[7].data()};
  // lanes waiting for the series (R ≥ R_s) and for the tables (R ≤ d): each kind is flushed
  // when width<Arch> points have gathered (the last, partial, group padded with its last point)
  struct Lanes {
    std::array<double, W> R{}, z{}, zeta{};
    std::array<std::size_t, W> index{};
    std::size_t n = 0;
  };
  Lanes series_lanes, table_lanes;
  auto flush = [&](Lanes& l, bool tabulated) {
    for (std::size_t i = l.n; i < W; ++i) {
      l.R[i] = l.R[l.n - 1];
      l.z[i] = l.z[l.n - 1];
      l.zeta[i] = l.zeta[l.n - 1];
    }
    if (tabulated)
      g.table()->template evaluate_lanes<Arch>(l.R.data(), l.z.data(), l.zeta.data(), arrays);
    else
      detail::series_batch<Arch>(g.series(), g.wavenumber(), g.depth(), l.R.data(), l.z.data(), l.zeta.data(), arrays, 0);
    for (std::size_t i = 0; i < l.n; ++i) {
      GreenValue<double>& o = out[l.index[i]];
      o.value = {res[0][i], res[1][i]};
      o.d_dR = {res[2][i], res[3][i]};
      o.d_dz = {res[4][i], res[5][i]};
      o.d_dzeta = {res[6][i], res[7][i]};
    }
    l.n = 0;
  };
  auto push = [&](Lanes& l, bool tabulated, std::size_t p) {
    l.R[l.n] = R[p];
    l.z[l.n] = z[p];
    l.zeta[l.n] = zeta[p];
    l.index[l.n] = p;
    if (++l.n == W) flush(l, tabulated);
  };
  const double Rs = g.switch_distance();
  const double Rt = g.tabulated_distance();
  if (Rt >= 0.0) g.table();  // built before the loop (on first use)
  // FiniteDepthGreen::check for all points in one branch-free pass (NaN fails every comparison);
  // only if it finds a bad point, check point by point, which throws naming the argument
  bool valid = true;
  const double depth = g.depth();
  for (std::size_t p = 0; p < R.size(); ++p) {
    const double r = R[p], zp = z[p], zq = zeta[p];
    valid &= (r >= 0.0) & (r <= std::numeric_limits<double>::max()) & (zp <= 0.0) & (zp >= -depth) & (zq <= 0.0) &
             (zq >= -depth) & !((r == 0.0) & (zp == zq));
  }
  if (!valid)
    for (std::size_t p = 0; p < R.size(); ++p) g.check(R[p], z[p], zeta[p]);
  for (std::size_t p = 0; p < R.size(); ++p) {
    if (R[p] <= Rt) {
      push(table_lanes, true, p);
    } else if (R[p] < Rs) {
      out[p] = g.integral().smooth_with(R[p], z[p], zeta[p], detail::BatchNodeSum<Arch>{}) +
               finite_depth_singular(g.nu(), g.depth(), R[p], z[p], zeta[p]);
    } else {
      push(series_lanes, false, p);
    }
  }
  if (table_lanes.n > 0) flush(table_lanes, true);
  if (series_lanes.n > 0) flush(series_lanes, false);
}

}  // namespace cfebi::green
