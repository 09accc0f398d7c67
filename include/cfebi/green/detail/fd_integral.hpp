#pragma once
/// \file
/// Finite-depth Green's function for small horizontal distance R: the integral form, split
/// as in docs/theory.md ("Green's functions — finite depth"):
///
///   G − S = 2ν [L(R, a) + ln((r1 + a)/d)] + Q(R, z, ζ) + i π c_k J0(kR),
///
///   L = PV ∫₀^∞ e^{−aμ} J0(μR)/(μ − ν) dμ                      (the deep-water wave term),
///   Q = PV ∫₀^∞ h(μ) J0(μR) dμ,  h = f − e^{−aμ}(μ + ν)/(μ − ν)  (decays like e^{−dμ}),
///   f = 2(μ + ν) e^{−μd} cosh μ(z + d) cosh μ(ζ + d) / (μ sinh μd − ν cosh μd).
///
/// L is an angle integral of v(s) = e^{−s}Ei(s) − ln s (J0(x) = (1/π)∫₀^π e^{ix cos θ} dθ):
///   L + ln(ν(r1 + a)/2) = −(2/π) ∫₀^{π/2} Re v(ν(a − iR sin φ)) dφ,
///   M = PV ∫ e^{−aμ} J1(μR)/(μ − ν) dμ = −(2/π) ∫₀^{π/2} sin φ Im v(…) dφ + R/(r1 + a),
/// and ∂/∂a (2ν[L + ln(r1 + a)]) = −2ν² L, ∂/∂R (…) = −2ν² M.
/// Q is integrated on [0, 34/(2d − |z − ζ|)] (h ≤ e^{−(2d − |z−ζ|)μ}, e^{−34} ≈ 2e−15) by 12-point Gauss–Legendre
/// panels of width ≤ 1.5/d (h is analytic within π/(2d) of the real axis), with the poles at k and
/// ν subtracted (PV by subtraction); μ is carried as k + t so that
/// D(μ) = (μ − ν) − (μ + ν)e^{−2μd} = t(1 − e^{−2μd}) − (k − ν) expm1(−2td) has no cancellation
/// near its zero μ = k, also when k − ν = (k + ν)e^{−2kd} is far below ulp(k).

#include <cfebi/core/constants.hpp>
#include <cfebi/green/detail/bessel.hpp>
#include <cfebi/green/detail/exp_ei.hpp>
#include <cfebi/green/green_value.hpp>
#include <cfebi/quadrature/gauss_legendre.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <vector>

namespace cfebi::green::detail {

class FiniteDepthIntegral {
 public:
  using Rule = cfebi::quadrature::GaussLegendre<12>;

  FiniteDepthIntegral() = default;
  FiniteDepthIntegral(double nu, double depth, double k) : nu_(nu), depth_(depth), k_(k)
  {
    const double d = depth;
    delta_k_ = (k + nu) * std::exp(-2.0 * k * d);  // = k − ν, without cancellation
    const double mu_max = 34.0 / d;
    poles_ = k < mu_max;
    std::vector<double> breaks{0.0, mu_max};
    if (poles_) {
      breaks.push_back(k);
      if (nu > 0.0 && k - nu > 1e-12 * k) breaks.push_back(nu);
      // h varies on the scale k near μ = 0 when kd is small
      for (double q = 0.5 * k; q < 2.0 * k && q < mu_max; q += 0.5 * k) breaks.push_back(q);
      // then geometric panels up to the uniform width 1.5/d (the analytic radius grows with μ)
      for (double q = 2.0 * k; q < 1.5 / d && q < mu_max; q *= 2.0) breaks.push_back(q);
    }
    std::sort(breaks.begin(), breaks.end());
    breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    const double w_max = 1.5 / d;
    for (std::size_t p = 0; p + 1 < breaks.size(); ++p) {
      const double lo = breaks[p];
      const double hi = breaks[p + 1];
      if (hi - lo <= 1e-12 * k) continue;  // the gap between ν and k when they coincide in double
      const int n = static_cast<int>(std::ceil((hi - lo) / w_max));
      for (int j = 0; j < n; ++j) {
        // panel in t = μ − k, so that t is exact near the pole
        const double t_lo = (lo - k) + (hi - lo) * j / n;
        const double t_hi = (lo - k) + (hi - lo) * (j + 1) / n;
        const double half = 0.5 * (t_hi - t_lo);
        const double mid = 0.5 * (t_hi + t_lo);
        panel_lo_.push_back(k + t_lo);
        for (int i = 0; i < Rule::n_points; ++i) add_node(mid + half * Rule::nodes[i], half * Rule::weights[i]);
      }
    }
    // pole coefficients that do not depend on the point
    const double Dp = -std::expm1(-2.0 * k * d) + 2.0 * d * delta_k_;  // D'(k)
    g_k_ = (k + nu) / Dp;
    mu_max_ = mu_max;
  }

  /// The pole terms subtracted at every node (PV by subtraction): value, ∂/∂R, ∂/∂z, ∂/∂ζ
  /// numerators of the 1/(μ − k) and 1/(μ − ν) terms.
  struct PoleTerms {
    bool active;
    double k0, kR, kz, kzeta;
    double n0, nR, nz, nzeta;
  };

  /// The node arrays (structure of arrays, for the batch summation of detail/fd_integral_batch.hpp).
  struct NodeArrays {
    const double *mu, *w, *g, *g_eb, *inv_t, *inv_tn, *e2d, *e4d;
  };
  NodeArrays node_arrays() const noexcept
  {
    return {soa_[0].data(), soa_[1].data(), soa_[2].data(), soa_[3].data(),
            soa_[4].data(), soa_[5].data(), soa_[6].data(), soa_[7].data()};
  }

  /// Σ over nodes [begin, end) of the weighted integrand (value, ∂R, ∂z, ∂ζ), scalar.
  static void sum_nodes(const NodeArrays& n, std::size_t begin, std::size_t end, double R, double s, double Z2,
                        const PoleTerms& p, double q[4]) noexcept
  {
    for (std::size_t i = begin; i < end; ++i) {
      const double mu = n.mu[i];
      // two exponentials per node: e^{sμ} ≤ 1 and e^{Z2 μ} ≤ e^{34} (|Z2| ≤ d, μ ≤ 34/d); the
      // point-independent e^{−2dμ}, e^{−4dμ} are stored with the node
      const double eb = std::exp(s * mu);
      const double eZ = std::exp(Z2 * mu);
      const double ea = n.e4d[i] / eb;
      const double e1 = n.e2d[i] * eZ, e2 = n.e2d[i] / eZ;
      const double g = n.g[i], g_eb = n.g_eb[i];
      const double hA = g * ea + g_eb * eb;
      const double hA_s = mu * (-g * ea + g_eb * eb);
      const double hB = g * (e1 + e2);
      const double hB_Z = g * mu * (e1 - e2);
      const double J0 = bessel_j0(mu * R);
      const double J1 = bessel_j1(mu * R);
      double v0 = (hA + hB) * J0;
      double vR = -(hA + hB) * mu * J1;
      double vz = (hA_s + hB_Z) * J0;
      double vzeta = (hA_s - hB_Z) * J0;
      if (p.active) {
        const double it = n.inv_t[i], itn = n.inv_tn[i];
        v0 -= p.k0 * it + p.n0 * itn;
        vR -= p.kR * it + p.nR * itn;
        vz -= p.kz * it + p.nz * itn;
        vzeta -= p.kzeta * it + p.nzeta * itn;
      }
      const double w = n.w[i];
      q[0] += w * v0;
      q[1] += w * vR;
      q[2] += w * vz;
      q[3] += w * vzeta;
    }
  }

  /// G − S and its gradient at (R, z, ζ); R ≤ a fraction of d (the caller's switch).
  GreenValue<double> smooth(double R, double z, double zeta) const
  {
    return smooth_with(R, z, zeta, [](const NodeArrays& n, std::size_t count, double R_, double s_, double Z2_,
                                      const PoleTerms& p, double q[4]) { sum_nodes(n, 0, count, R_, s_, Z2_, p, q); });
  }

  /// smooth() with the node summation supplied (scalar: sum_nodes; SIMD: fd_integral_batch.hpp).
  template <class Sum>
  GreenValue<double> smooth_with(double R, double z, double zeta, const Sum& sum) const
  {
    const double nu = nu_;
    const double d = depth_;
    const double a = -(z + zeta);
    const double r1 = std::hypot(R, a);

    // --- deep-water part 2ν[L + ln((r1 + a)/d)]
    double Lp = 0.0, M = 0.0, m = 0.0;
    deep_part(R, a, Lp, M, m);
    const double L = Lp - std::log(nu * (r1 + a) / 2.0);
    const double P = 2.0 * nu * (Lp + std::log(2.0 / (nu * d)));
    const double P_R = -2.0 * nu * nu * M;
    const double P_z = 2.0 * nu * nu * L;

    double Q[4], Im[4];
    q_with(R, z, zeta, sum, Q, Im);
    GreenValue<double> g;
    g.value = {P + Q[0], Im[0]};
    g.d_dR = {P_R + Q[1], Im[1]};
    g.d_dz = {P_z + Q[2], Im[2]};
    g.d_dzeta = {P_z + Q[3], Im[3]};
    return g;
  }

  /// The real remainder Q = PV∫ h J0 dμ (file comment) and its gradient (∂/∂R, ∂/∂z, ∂/∂ζ) in
  /// Q[0..3], and Im G with its gradient in Im[0..3]. Q is a sum QA(R, z + ζ) + QB(R, z − ζ)
  /// (h splits so), which the per-frequency tables of detail/fd_table.hpp use.
  template <class Sum>
  void q_with(double R, double z, double zeta, const Sum& sum, double Q[4], double Im[4]) const
  {
    const double nu = nu_;
    const double d = depth_;
    const double k = k_;
    const double s = z + zeta;  // = −a
    const double Z2 = z - zeta;

    // --- pole coefficients at k (residue of f) and at ν (minus the residue of the deep part)
    const double ea_k = std::exp(-(4.0 * d + s) * k), eb_k = std::exp(s * k);
    const double e1_k = std::exp(-(2.0 * d - Z2) * k), e2_k = std::exp(-(2.0 * d + Z2) * k);
    const double ck0 = g_k_ * (ea_k + eb_k + e1_k + e2_k);
    const double ckz = g_k_ * k * (-ea_k + eb_k + e1_k - e2_k);
    const double ckzeta = g_k_ * k * (-ea_k + eb_k - e1_k + e2_k);
    const double J0k = bessel_j0(k * R), J1k = bessel_j1(k * R);

    double cn0 = 0.0, cnz = 0.0, J0n = 0.0, J1n = 0.0;
    if (poles_) {
      cn0 = -2.0 * nu * std::exp(s * nu);
      cnz = nu * cn0;
      J0n = bessel_j0(nu * R);
      J1n = bessel_j1(nu * R);
    }
    // h falls like e^{−(2d − |z − ζ|)μ}: stop at the first panel beyond 30/(2d − |z − ζ|) (and
    // beyond the poles, whose subtracted terms are integrated in closed form up to mu_end);
    // e^{−34} ≈ 1.7e−15
    const double mu_cut = 34.0 / (2.0 * d - std::abs(Z2));
    std::size_t n_used = soa_[0].size();
    double mu_end = mu_max_;
    for (std::size_t p = 0; p < panel_lo_.size(); ++p) {
      if (panel_lo_[p] >= mu_cut && (!poles_ || panel_lo_[p] > k)) {
        n_used = p * Rule::n_points;
        mu_end = panel_lo_[p];
        break;
      }
    }
    const double log_k = poles_ ? std::log((mu_end - k) / k) : 0.0;
    const double log_nu = poles_ ? std::log((mu_end - nu) / nu) : 0.0;
    const PoleTerms pt{poles_,
                       ck0 * J0k, -ck0 * k * J1k, ckz * J0k, ckzeta * J0k,
                       cn0 * J0n, -cn0 * nu * J1n, cnz * J0n, cnz * J0n};
    double q[4] = {0.0, 0.0, 0.0, 0.0};
    sum(node_arrays(), n_used, R, s, Z2, pt, q);
    if (poles_) {
      q[0] += ck0 * J0k * log_k + cn0 * J0n * log_nu;
      q[1] += -ck0 * k * J1k * log_k - cn0 * nu * J1n * log_nu;
      q[2] += ckz * J0k * log_k + cnz * J0n * log_nu;
      q[3] += ckzeta * J0k * log_k + cnz * J0n * log_nu;
    }
    for (int c = 0; c < 4; ++c) Q[c] = q[c];
    Im[0] = pi * ck0 * J0k;
    Im[1] = -pi * ck0 * k * J1k;
    Im[2] = pi * ckz * J0k;
    Im[3] = pi * ckzeta * J0k;
  }

  /// Lp = L + ln(ν(r1 + a)/2), M, and m = M − R/(r1 + a) (the bounded, at r1 → 0 vanishing
  /// part of M) by the angle integral (file comment). Functions of νR and νa only.
  void deep_part(double R, double a, double& Lp, double& M, double& m) const
  {
    deep_sums(nu_, R, a, Lp, m);
    const double r1 = std::hypot(R, a);
    M = m + (R > 0.0 ? R / (r1 + a) : 0.0);
  }

  std::size_t n_nodes() const noexcept { return soa_[0].size(); }

  /// g_k = (k + ν)/D'(k), the coefficient of the pole at k: Im G = π g_k (e^{−(4d+s)k} + e^{sk} +
  /// e^{−(2d−Z)k} + e^{−(2d+Z)k}) J0(kR), s = z + ζ, Z = z − ζ (as in q_with).
  double pole_coefficient() const noexcept { return g_k_; }

 private:
  void add_node(double t, double w)
  {
    const double d = depth_;
    const double nu = nu_;
    const double mu = k_ + t;
    // near k the cancellation-free form; elsewhere the direct one (e^{−2td} may overflow there)
    const double D = std::abs(t * d) < 1.0 ? t * (-std::expm1(-2.0 * mu * d)) - delta_k_ * std::expm1(-2.0 * t * d)
                                           : (mu - nu) - (mu + nu) * std::exp(-2.0 * mu * d);
    const double mu_minus_nu = std::abs(t * d) < 1.0 ? t + delta_k_ : mu - nu;
    const double g = (mu + nu) / D;
    const double g_eb = g * (mu + nu) * std::exp(-2.0 * mu * d) / mu_minus_nu;
    const double e2d = std::exp(-2.0 * mu * d);
    const double values[8] = {mu, w, g, g_eb, 1.0 / t, 1.0 / mu_minus_nu, e2d, e2d * e2d};
    for (int i = 0; i < 8; ++i) soa_[i].push_back(values[i]);
  }


 public:
  /// Lp and m of deep_part for wave number ν (any ν > 0: a function of νR and νa only).
  static void deep_sums(double nu, double R, double a, double& Lp, double& m)
  {
    using C = std::complex<double>;
    using Ang = cfebi::quadrature::GaussLegendre<12>;
    const double half_pi = 0.5 * pi;
    // panels in φ: graded towards φ = 0, where s = ν(a − iR sin φ) → νa may be a (near) log
    // singularity when a ≲ R; no panel spans more than 3 radians of the phase νR sin φ.
    double phi_lo = 0.0;
    double sum_L = 0.0, sum_M = 0.0;
    auto panel = [&](double lo, double hi) {
      const double max_w = nu * R > 0.0 ? 3.0 / (nu * R) : hi - lo;
      const int n = std::max(1, static_cast<int>(std::ceil((hi - lo) / max_w)));
      for (int j = 0; j < n; ++j) {
        const double pl = lo + (hi - lo) * j / n;
        const double ph = lo + (hi - lo) * (j + 1) / n;
        const double half = 0.5 * (ph - pl), mid = 0.5 * (ph + pl);
        for (int i = 0; i < Ang::n_points; ++i) {
          const double phi = mid + half * Ang::nodes[i];
          const double sp = std::sin(phi);
          const C v = exp_ei_minus_log(C(nu * a, -nu * R * sp));
          sum_L += half * Ang::weights[i] * v.real();
          sum_M += half * Ang::weights[i] * sp * v.imag();
        }
      }
    };
    if (R > 0.0 && a < R) {
      // geometric grading down to a fraction of a/R (the distance of the singularity), but no
      // further than φ = 1e-7: below it v = γ + O(νRφ ln φ) is integrated by one 12-point panel
      // to far below 1e-13 of the total
      const double target = std::max(a / R, 4e-7) * 0.25;
      double edge = half_pi;
      std::vector<double> edges{edge};
      while (edge > target) {
        edge *= 0.25;
        edges.push_back(edge);
      }
      edges.push_back(0.0);
      for (std::size_t i = edges.size() - 1; i > 0; --i) panel(edges[i], edges[i - 1]);
    } else {
      panel(phi_lo, half_pi);
    }
    Lp = -(2.0 / pi) * sum_L;
    m = -(2.0 / pi) * sum_M;
  }

 private:
  double nu_ = 0.0, depth_ = 0.0, k_ = 0.0, delta_k_ = 0.0;
  bool poles_ = false;
  double g_k_ = 0.0, mu_max_ = 0.0;
  std::array<std::vector<double>, 8> soa_;  ///< μ, w, g, g·e_b, 1/(μ − k), 1/(μ − ν), e^{−2dμ}, e^{−4dμ}
  std::vector<double> panel_lo_;  ///< lower edge μ of each panel (Rule::n_points nodes each)
};

}  // namespace cfebi::green::detail
