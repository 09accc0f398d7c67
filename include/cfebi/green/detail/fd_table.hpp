#pragma once
/// \file
/// Per-frequency tabulation of the finite-depth Green's function for R ≤ d (docs/theory.md,
/// "Green's functions — finite depth, tabulated small-R region"). With a = −(z + ζ), X = νR,
/// Y = νa, the integral form's split G − S = 2ν[L + ln((r1 + a)/d)] + Q + i Im G is rewritten as
///
///   Re(G − S) = 2ν[F + (1 − e^{−Y}) Λ − ln νd] + QA(R, z + ζ) + QB(R, z − ζ),   Λ = ln(ν(r1 + a)),
///   ∂/∂R:       −2ν²[m + R/(r1 + a)]            + ∂QA/∂R + ∂QB/∂R,
///   ∂/∂z, ∂/∂ζ:  2ν²[F − e^{−Y} Λ]               + ∂QA/∂s ± ∂QB/∂Z,        (s = z + ζ, Z = z − ζ)
///   Im G = π g_k (e^{−(4d+s)k} + e^{sk} + e^{−(2d−Z)k} + e^{−(2d+Z)k}) J0(kR)   (closed form, s = z + ζ,
///          Z = z − ζ; J0(kR) and ∂J0(kR)/∂R from one-dimensional tables in R),
///
/// where F = L + e^{−Y}Λ and m = M − R/(r1 + a) are *universal* bounded functions of (X, Y)
/// (frequency independent: one table per process), non-smooth only at X = Y = 0, and QA, QB are
/// analytic (per-frequency tables). Only function values are tabulated (no differentiated fits):
/// the gradient comes from F, m, the Q-derivative tables and closed forms.
///
/// Tables are tensor Chebyshev series of degree N − 1 on patches:
///  * F, m: polar rings ρ = √(X² + Y²) ∈ [ρ0 2^{−j−1}, ρ0 2^{−j}] (j < 42) in (ρ, c = Y/ρ) around
///    the singular point (F and m/(X/ρ) are analytic in c there), 2 × 2 cells elsewhere on
///    [0, 16] × [0, 32];
///  * QA on cells of (R, z + ζ) ∈ [0, d] × [−2d, 0], QB on (R, |z − ζ|) ∈ [0, d] × [0, d]
///    (even in z − ζ; its Z-derivative odd), cell width ≤ min(d/2, 2/k); J0(kR), −kJ1(kR) on the
///    same R cells (degree 15).
/// Cost: evaluate / smooth sum the tables one point at a time, FMAs on SIMD rows of coefficients
/// (≈ 130 8-lane FMAs, the eight sums reduced by one horizontal add); evaluate_lanes
/// (finite_depth_batch.hpp) sums each table on width<Arch> points at once, one broadcast FMA per
/// coefficient, once per distinct cell among the lanes. The closed forms (S, the logarithm, the
/// exponentials, the assembly) are written once for double and for xsimd batches.
/// Valid for νd ≤ max_nu_depth (F, m are tabulated for X ≤ 16, Y ≤ 32) and R ≤ d.
/// Node values come from detail/fd_integral.hpp (the angle integrals and the node sum).

#include <cfebi/core/constants.hpp>
#include <cfebi/green/detail/bessel.hpp>
#include <cfebi/green/detail/fd_integral.hpp>
#include <cfebi/green/detail/fd_integral_batch.hpp>
#include <cfebi/green/detail/fd_series.hpp>
#include <cfebi/green/detail/fd_series_batch.hpp>
#include <cfebi/green/green_value.hpp>
#include <cfebi/simd/batch.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

namespace cfebi::green::detail {

/// K functions of (u, v) as tensor Chebyshev series of degree NU − 1 in u and NV − 1 in v on
/// rectangular patches. Storage per patch: [i (degree in v)][k (function)][j (degree in u,
/// zero-padded to a multiple of the SIMD width)], so that the evaluation is NV broadcast-FMAs
/// of padded rows per function on xsimd batches.
template <int NU, int NV, int K>
class ChebyshevPatches {
 public:
  static constexpr int W = static_cast<int>(simd::width<simd::DefaultArch>);
  static constexpr int pad = (NU + W - 1) / W * W;

  explicit ChebyshevPatches(std::size_t n_patches = 0)
      : bounds_(n_patches), coef_(n_patches * static_cast<std::size_t>(K) * NV * pad)
  {
  }

  /// Fits patch p on [u0, u1] × [v0, v1]; f(u, v, out) writes the K values.
  template <class F>
  void fit(std::size_t p, double u0, double u1, double v0, double v1, const F& f)
  {
    bounds_[p] = {0.5 * (u0 + u1), 2.0 / (u1 - u0), 0.5 * (v0 + v1), 2.0 / (v1 - v0)};
    auto cosine = [](int j, int m, int n) { return std::cos(pi * j * (m + 0.5) / n); };
    std::vector<double> values(static_cast<std::size_t>(K) * NV * NU);  // [k][iv][ju]
    double out[K];
    for (int iv = 0; iv < NV; ++iv)
      for (int ju = 0; ju < NU; ++ju) {
        f(0.5 * (u0 + u1) + 0.5 * (u1 - u0) * cosine(1, ju, NU), 0.5 * (v0 + v1) + 0.5 * (v1 - v0) * cosine(1, iv, NV),
          out);
        for (int k = 0; k < K; ++k) values[(static_cast<std::size_t>(k) * NV + iv) * NU + ju] = out[k];
      }
    double* c = coef_.data() + p * static_cast<std::size_t>(K) * NV * pad;
    std::vector<double> tmp(static_cast<std::size_t>(NV) * NU);
    for (int k = 0; k < K; ++k) {
      const double* val = values.data() + static_cast<std::size_t>(k) * NV * NU;
      // along u: tmp[iv][j] = Σ_ju val[iv][ju] cos_j(ju)
      for (int iv = 0; iv < NV; ++iv)
        for (int j = 0; j < NU; ++j) {
          double acc = 0.0;
          for (int ju = 0; ju < NU; ++ju) acc += val[iv * NU + ju] * cosine(j, ju, NU);
          tmp[static_cast<std::size_t>(iv) * NU + j] = acc * (j == 0 ? 1.0 : 2.0) / NU;
        }
      for (int i = 0; i < NV; ++i)
        for (int j = 0; j < NU; ++j) {
          double acc = 0.0;
          for (int iv = 0; iv < NV; ++iv) acc += tmp[static_cast<std::size_t>(iv) * NU + j] * cosine(i, iv, NV);
          c[(static_cast<std::size_t>(i) * K + k) * pad + j] = acc * (i == 0 ? 1.0 : 2.0) / NV;
        }
    }
  }

  std::size_t size() const noexcept { return bounds_.size(); }

  using Batch = simd::Batch<simd::DefaultArch>;

  /// The K values at (u, v) by patch p, each as a batch whose lane sum is the value (so that
  /// the caller reduces several functions, and several tables, with one horizontal add).
  [[gnu::always_inline]] inline void sums(std::size_t p, double u, double v, Batch out[K]) const noexcept
  {
    const Bounds& b = bounds_[p];
    alignas(64) double Tu[pad];
    double Tv[NV];
    chebyshev<pad>((u - b.uc) * b.us, Tu);
    chebyshev<NV>((v - b.vc) * b.vs, Tv);
    sums_T(p, Tu, Tv, out);
  }

  /// The same with the Chebyshev polynomials given: Tu[0..pad) (64-byte aligned) at the patch's
  /// u variable, Tv[0..NV) at its v variable (callers share them between patches on equal
  /// intervals).
  [[gnu::always_inline]] inline void sums_T(std::size_t p, const double* Tu, const double* Tv, Batch out[K]) const noexcept
  {
    using B = Batch;
    constexpr int H = pad / W;
    // independent partial sums over the NV rows: FMA chains of NV/P instead of NV (latency-bound otherwise)
    constexpr int P = K * H >= 8 ? 1 : (K * H >= 4 ? 2 : 4);
    const double* c = coef_.data() + p * static_cast<std::size_t>(K) * NV * pad;
    B acc[P][K][H];
    for (int q = 0; q < P; ++q)
      for (int k = 0; k < K; ++k)
        for (int h = 0; h < H; ++h) acc[q][k][h] = B(0.0);
#pragma GCC unroll 16
    for (int i0 = 0; i0 < NV; i0 += P)
#pragma GCC unroll 4
      for (int q = 0; q < P; ++q) {
        const int i = i0 + q;
        if (i >= NV) break;
        const B t(Tv[i]);
        const double* ci = c + static_cast<std::size_t>(i) * K * pad;
        for (int k = 0; k < K; ++k)
          for (int h = 0; h < H; ++h) acc[q][k][h] = fma(t, B::load_unaligned(ci + k * pad + h * W), acc[q][k][h]);
      }
    for (int k = 0; k < K; ++k) {
      B sum(0.0);
      for (int h = 0; h < H; ++h) {
        B row = acc[0][k][h];
        for (int q = 1; q < P; ++q) row += acc[q][k][h];
        sum = fma(row, B::load_aligned(Tu + h * W), sum);
      }
      out[k] = sum;
    }
  }

  /// The K values at width<Arch> points at once (lane i: (u_i, v_i)), all in patch p: the
  /// Chebyshev polynomials on batches, the coefficients broadcast (one FMA per coefficient
  /// for all lanes, no horizontal adds).
  template <class Arch>
  [[gnu::always_inline]] inline void lanes(std::size_t p, const simd::Batch<Arch>& u, const simd::Batch<Arch>& v,
                                           simd::Batch<Arch> out[K]) const noexcept
  {
    using B = simd::Batch<Arch>;
    const Bounds& b = bounds_[p];
    B Tu[NU], Tv[NV];
    chebyshev_lanes<NU>((u - B(b.uc)) * B(b.us), Tu);
    chebyshev_lanes<NV>((v - B(b.vc)) * B(b.vs), Tv);
    const double* c = coef_.data() + p * static_cast<std::size_t>(K) * NV * pad;
    B acc[K][2];
    for (int k = 0; k < K; ++k) acc[k][0] = acc[k][1] = B(0.0);
#pragma GCC unroll 16
    for (int i = 0; i < NV; ++i)
      for (int k = 0; k < K; ++k) {
        const double* ci = c + (static_cast<std::size_t>(i) * K + k) * pad;
        // Σ_j c_ij T_j(u) in two chains (even, odd j); T_0 = 1
        B even(ci[0]), odd(0.0);
#pragma GCC unroll 16
        for (int j = 1; j < NU; ++j) {
          if (j % 2 == 0)
            even = fma(B(ci[j]), Tu[j], even);
          else
            odd = fma(B(ci[j]), Tu[j], odd);
        }
        acc[k][i % 2] = fma(Tv[i], even + odd, acc[k][i % 2]);
      }
    for (int k = 0; k < K; ++k) out[k] = acc[k][0] + acc[k][1];
  }

  /// T_0..T_{n−1} at t (as sums uses).
  template <int n>
  [[gnu::always_inline]] static inline void chebyshev_polynomials(double t, double* T) noexcept
  {
    chebyshev<n>(t, T);
  }

  /// The scaled variables of patch p: t = (u − uc)·us ∈ [−1, 1] on the patch, likewise for v.
  double u_scaled(std::size_t p, double u) const noexcept { return (u - bounds_[p].uc) * bounds_[p].us; }
  double v_scaled(std::size_t p, double v) const noexcept { return (v - bounds_[p].vc) * bounds_[p].vs; }

  /// The K values at (u, v) by patch p.
  void evaluate(std::size_t p, double u, double v, double out[K]) const noexcept
  {
    Batch s[K];
    sums(p, u, v, s);
    for (int k = 0; k < K; ++k) out[k] = xsimd::hadd(s[k]);
  }

 private:
  // T_0..T_{n−1} at t: T_{2j} = 2T_j² − 1, T_{2j+1} = 2T_j T_{j+1} − T_1, a dependency chain of
  // depth log2(n) instead of n for the three-term recurrence
  template <int n>
  [[gnu::always_inline]] static inline void chebyshev(double t, double* T) noexcept
  {
    T[0] = 1.0;
    if constexpr (n > 1) T[1] = t;
#pragma GCC unroll 16
    for (int j = 2; j < n; ++j) T[j] = j % 2 == 0 ? 2.0 * T[j / 2] * T[j / 2] - 1.0 : 2.0 * T[j / 2] * T[j / 2 + 1] - t;
  }

  struct Bounds {
    double uc, us, vc, vs;  // centre and 2/width
  };
  template <int n, class B>
  static void chebyshev_lanes(const B& t, B* T) noexcept
  {
    T[0] = B(1.0);
    if constexpr (n > 1) T[1] = t;
    for (int j = 2; j < n; ++j) T[j] = j % 2 == 0 ? B(2.0) * T[j / 2] * T[j / 2] - B(1.0) : B(2.0) * T[j / 2] * T[j / 2 + 1] - t;
  }

  std::vector<Bounds> bounds_;
  std::vector<double> coef_;
};

/// The universal tables of F(X, Y) and m(X, Y) (file comment). Each patch is fitted on its
/// first use (thread-safe), so a process pays only for the region its frequencies reach.
class DeepWaveTable {
 public:
  static constexpr int N = 14;  // degree + 1 in v; 16 in u (the padded row length)
  static constexpr double x_max = 16.0, y_max = 32.0, cell = 2.0;
  static constexpr int nx = 8, ny = 16;
  static constexpr int n_rings = 42;
  static constexpr double rho0 = 2.8284271247461903;  // √8: the rings cover the cell [0, 2]²

  DeepWaveTable() : rings_(n_rings), cells_(nx * ny)
  {
    for (int j = 0; j < n_rings; ++j) ring_hi_[j] = std::ldexp(rho0, -j);
  }
  DeepWaveTable(const DeepWaveTable&) = delete;
  DeepWaveTable& operator=(const DeepWaveTable&) = delete;

  /// F and m at (X, Y), 0 ≤ X ≤ x_max, 0 ≤ Y ≤ y_max (m(0, 0) = 0).
  void evaluate(double X, double Y, double& F, double& m) const { evaluate(X, Y, std::sqrt(X * X + Y * Y), F, m); }

  /// The same with ρ = √(X² + Y²) supplied by the caller.
  void evaluate(double X, double Y, double rho, double& F, double& m) const
  {
    Batch out[2];
    sums(X, Y, rho, out);
    F = xsimd::hadd(out[0]);
    m = xsimd::hadd(out[1]);
  }

  using Batch = simd::Batch<simd::DefaultArch>;

  /// F and m at (X, Y) with ρ = √(X² + Y²) as batches whose lane sums are F and m (so that the
  /// caller reduces them together with other tables' sums).
  [[gnu::always_inline]] inline void sums(double X, double Y, double rho, Batch out[2]) const
  {
    if (rho <= rho0) {
      if (rho == 0.0) {
        // lane sum exactly ln 2 − γ (a power-of-two fraction in every lane)
        out[0] = Batch((ln2 - euler_gamma) / static_cast<double>(Batch::size));
        out[1] = Batch(0.0);
        return;
      }
      const double inv = 1.0 / rho;
      // ρ0/ρ ∈ [2^j, 2^{j+1}) ≥ 1: j from the exponent bits (ρ0/ρ = inf gives 1024, clamped)
      const int e = static_cast<int>((std::bit_cast<std::uint64_t>(rho0 * inv) >> 52) & 0x7ff) - 1023;
      const int j = std::clamp(e, 0, n_rings - 1);
      const double lo = 0.5 * ring_hi_[j];
      if (!ring_ready_[j].load(std::memory_order_acquire)) fit_ring(j);
      const double r = std::max(rho, lo);  // below the last ring: its inner edge (F, m vary by O(ρ) < 1e-12)
      rings_.sums(static_cast<std::size_t>(j), r, Y * inv, out);
      out[1] *= Batch(X * inv);
      return;
    }
    const int ix = std::min(static_cast<int>(X / cell), nx - 1), iy = std::min(static_cast<int>(Y / cell), ny - 1);
    const std::size_t p = static_cast<std::size_t>(iy * nx + ix);
    if (!cell_ready_[p].load(std::memory_order_acquire)) fit_cell(ix, iy);
    cells_.sums(p, X, Y, out);
  }

  /// The patch of sums/lanes: ring j (0 ≤ j < n_rings), cell n_rings + p, or −1 at ρ = 0.
  static int patch_id(double X, double Y, double rho) noexcept
  {
    if (rho <= rho0) {
      if (rho == 0.0) return -1;
      const int e = static_cast<int>((std::bit_cast<std::uint64_t>(rho0 * (1.0 / rho)) >> 52) & 0x7ff) - 1023;
      return std::clamp(e, 0, n_rings - 1);
    }
    const int ix = std::min(static_cast<int>(X / cell), nx - 1), iy = std::min(static_cast<int>(Y / cell), ny - 1);
    return n_rings + iy * nx + ix;
  }

  /// F and m at width<Arch> points at once, all in patch id ≥ 0 (patch_id).
  template <class Arch>
  [[gnu::always_inline]] inline void lanes(int id, const simd::Batch<Arch>& X, const simd::Batch<Arch>& Y,
                                           const simd::Batch<Arch>& rho, simd::Batch<Arch> out[2]) const
  {
    using B = simd::Batch<Arch>;
    if (id < n_rings) {
      const int j = id;
      if (!ring_ready_[j].load(std::memory_order_acquire)) fit_ring(j);
      const B inv = B(1.0) / rho;
      rings_.template lanes<Arch>(static_cast<std::size_t>(j), xsimd::max(rho, B(0.5 * ring_hi_[j])), Y * inv, out);
      out[1] *= X * inv;
    } else {
      const int p = id - n_rings;
      if (!cell_ready_[p].load(std::memory_order_acquire)) fit_cell(p % nx, p / nx);
      cells_.template lanes<Arch>(static_cast<std::size_t>(p), X, Y, out);
    }
  }

  static const DeepWaveTable& instance()
  {
    static const DeepWaveTable table;
    return table;
  }

 private:
  static constexpr double ln2 = 0.69314718055994530942;

  [[gnu::noinline]] void fit_ring(int j) const
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (ring_ready_[j].load(std::memory_order_relaxed)) return;
    const double hi = ring_hi_[j], lo = 0.5 * hi;
    rings_.fit(static_cast<std::size_t>(j), lo, hi, 0.0, 1.0, [](double r, double c, double o[2]) {
      const double Yn = r * c, Xn = r * std::sqrt((1.0 - c) * (1.0 + c));
      values(Xn, Yn, o);
      o[1] *= r / Xn;  // m/(X/ρ), analytic in c
    });
    ring_ready_[j].store(true, std::memory_order_release);
  }

  [[gnu::noinline]] void fit_cell(int ix, int iy) const
  {
    const std::size_t p = static_cast<std::size_t>(iy * nx + ix);
    const std::lock_guard<std::mutex> lock(mutex_);
    if (cell_ready_[p].load(std::memory_order_relaxed)) return;
    cells_.fit(p, ix * cell, (ix + 1) * cell, iy * cell, (iy + 1) * cell, values);
    cell_ready_[p].store(true, std::memory_order_release);
  }
  static constexpr double euler_gamma = 0.57721566490153286061;

  static void values(double X, double Y, double out[2])
  {
    double Lp = 0.0, m = 0.0;
    FiniteDepthIntegral::deep_sums(1.0, X, Y, Lp, m);
    out[0] = Lp + ln2 + std::expm1(-Y) * std::log(std::hypot(X, Y) + Y);
    out[1] = m;
  }

  mutable ChebyshevPatches<16, N, 2> rings_, cells_;
  std::array<double, n_rings> ring_hi_{};  ///< outer radius ρ0 2^{−j} of ring j
  // patches are fitted on first use: double-checked under one mutex (std::call_once costs a
  // non-inlined call per evaluation in libstdc++)
  mutable std::array<std::atomic<bool>, n_rings> ring_ready_{};
  mutable std::array<std::atomic<bool>, nx * ny> cell_ready_{};
  mutable std::mutex mutex_;
};

/// The per-frequency tables (file comment).
class FiniteDepthTable {
 public:
  static constexpr int NR = 12, NZ = 8;  // degree + 1 in R and in z ± ζ
  static constexpr int NJ = 16;          // degree + 1 of the J0(kR), −kJ1(kR) tables in R
  static constexpr double max_nu_depth = 16.0;

  FiniteDepthTable(const FiniteDepthIntegral& integral, double nu, double depth, double k)
      : deep_(DeepWaveTable::instance()), nu_(nu), depth_(depth), k_(k), log_nu_d_(std::log(nu * depth))
  {
    const double d = depth;
    const double w = std::min(0.5 * d, 2.0 / k);
    n_R_ = static_cast<int>(std::ceil(d / w - 1e-12));
    // u = z ± ζ with degree 7 (one 8-lane row): cells a quarter as wide as in R
    n_s_ = static_cast<int>(std::ceil(8.0 * d / w - 1e-12));
    n_Z_ = static_cast<int>(std::ceil(4.0 * d / w - 1e-12));
    w_R_ = d / n_R_, w_s_ = 2.0 * d / n_s_, w_Z_ = d / n_Z_;
    inv_w_R_ = n_R_ / d, inv_w_s_ = n_s_ / (2.0 * d), inv_w_Z_ = n_Z_ / d;
    pi_gk_ = pi * integral.pole_coefficient();
    e2dk_ = std::exp(-2.0 * d * k);
    e4dk_ = std::exp(-4.0 * d * k);
    const BatchNodeSum<simd::DefaultArch> sum;
    qa_ = ChebyshevPatches<NZ, NR, 3>(static_cast<std::size_t>(n_s_ * n_R_));
    qb_ = ChebyshevPatches<NZ, NR, 3>(static_cast<std::size_t>(n_Z_ * n_R_));
    bessel_ = ChebyshevPatches<NJ, 1, 2>(static_cast<std::size_t>(n_R_));
    for (int is = 0; is < n_s_; ++is)
      for (int iR = 0; iR < n_R_; ++iR)
        qa_.fit(static_cast<std::size_t>(is * n_R_ + iR), -2.0 * d + is * w_s_, -2.0 * d + (is + 1) * w_s_, iR * w_R_,
                (iR + 1) * w_R_, [&](double s, double R, double out[3]) {
                  double Q[4], Im[4];
                  integral.q_with(R, 0.5 * s, 0.5 * s, sum, Q, Im);
                  out[0] = Q[0];
                  out[1] = 0.5 * (Q[2] + Q[3]);
                  out[2] = Q[1];
                });
    const double s0 = -d;
    for (int iZ = 0; iZ < n_Z_; ++iZ)
      for (int iR = 0; iR < n_R_; ++iR)
        qb_.fit(static_cast<std::size_t>(iZ * n_R_ + iR), iZ * w_Z_, (iZ + 1) * w_Z_, iR * w_R_, (iR + 1) * w_R_,
                [&](double Z, double R, double out[3]) {
          double Q[4], Q0[4], Im[4];
          integral.q_with(R, 0.5 * (s0 + Z), 0.5 * (s0 - Z), sum, Q, Im);
          integral.q_with(R, 0.5 * s0, 0.5 * s0, sum, Q0, Im);
          out[0] = Q[0] - Q0[0];
          out[1] = 0.5 * (Q[2] - Q[3]);
          out[2] = Q[1] - Q0[1];
        });
    for (int iR = 0; iR < n_R_; ++iR)
      bessel_.fit(static_cast<std::size_t>(iR), iR * w_R_, (iR + 1) * w_R_, 0.0, 1.0, [&](double R, double, double out[2]) {
        out[0] = bessel_j0(k * R);
        out[1] = -k * bessel_j1(k * R);
      });
  }

  /// Tabulated for R ≤ max_R().
  double max_R() const noexcept { return depth_; }
  std::size_t n_patches() const noexcept { return qa_.size() + qb_.size(); }

  /// G − S and its gradient at R ≤ max_R(), −d ≤ z, ζ ≤ 0, not R = 0 with z = ζ = 0.
  GreenValue<double> smooth(double R, double z, double zeta) const { return evaluate_impl<false>(R, z, zeta); }

  /// The full G = (G − S) + S and its gradient (S as in rankine.hpp, fused: r1 and the
  /// logarithm are shared); requires r > 0.
  GreenValue<double> evaluate(double R, double z, double zeta) const { return evaluate_impl<true>(R, z, zeta); }

  /// G (with_singular) or G − S and the gradients at simd::width<Arch> points (R, z, zeta: arrays
  /// of that many points in the table's domain, as for evaluate / smooth) into out (offset 0):
  /// each table summed on all lanes at once when they share its cell (else point by point), the
  /// closed forms on batches. Same values as evaluate / smooth to round-off.
  template <class Arch, bool with_singular = true>
  void evaluate_lanes(const double* R_in, const double* z_in, const double* zeta_in, const GreenArrays& out) const
  {
    using B = simd::Batch<Arch>;
    constexpr std::size_t W = simd::width<Arch>;
    const double nu = nu_, d = depth_;
    const B R = simd::load<Arch>(R_in), z = simd::load<Arch>(z_in), zeta = simd::load<Arch>(zeta_in);
    const B a = -(z + zeta), aZ = xsimd::abs(z - zeta);
    const B r1 = sqrt(R * R + a * a);
    // the cells of every lane; a table is summed on all lanes at once (ChebyshevPatches::lanes)
    // once per distinct cell among the lanes (grouped), point by point if there are more than
    // three
    alignas(64) double as[W], aZs[W];
    a.store_aligned(as), aZ.store_aligned(aZs);
    int iR[W], iA[W], iB[W];
    for (std::size_t i = 0; i < W; ++i) {
      iR[i] = std::min(static_cast<int>(R_in[i] * inv_w_R_), n_R_ - 1);
      iA[i] = std::clamp(static_cast<int>((2.0 * d - as[i]) * inv_w_s_), 0, n_s_ - 1) * n_R_ + iR[i];
      iB[i] = std::min(static_cast<int>(aZs[i] * inv_w_Z_), n_Z_ - 1) * n_R_ + iR[i];
    }
    Sums<B> t;
    alignas(64) double buf[3][W];
    auto from_buffer = [&](B v[3], int n) {
      for (int k = 0; k < n; ++k) v[k] = B::load_aligned(buf[k]);
    };
    B A[3], Q[3], J[2], FM[2];
    const B X = nu * R, Y = nu * a, rho = nu * r1;
    const B none(0.0);
    auto qa = [&](int p, const B& u, const B& v, const B&, B o[3]) { qa_.template lanes<Arch>(static_cast<std::size_t>(p), u, v, o); };
    auto qb = [&](int p, const B& u, const B& v, const B&, B o[3]) { qb_.template lanes<Arch>(static_cast<std::size_t>(p), u, v, o); };
    auto bj = [&](int p, const B& u, const B&, const B&, B o[2]) { bessel_.template lanes<Arch>(static_cast<std::size_t>(p), u, B(0.5), o); };
    auto fm = [&](int p, const B& u, const B& v, const B& w, B o[2]) { deep_.template lanes<Arch>(p, u, v, w, o); };
    if (!grouped<Arch, 3>(iA, -a, R, none, qa, A)) {
      for (std::size_t i = 0; i < W; ++i) {
        double o[3];
        qa_.evaluate(static_cast<std::size_t>(iA[i]), -as[i], R_in[i], o);
        for (int k = 0; k < 3; ++k) buf[k][i] = o[k];
      }
      from_buffer(A, 3);
    }
    if (!grouped<Arch, 3>(iB, aZ, R, none, qb, Q)) {
      for (std::size_t i = 0; i < W; ++i) {
        double o[3];
        qb_.evaluate(static_cast<std::size_t>(iB[i]), aZs[i], R_in[i], o);
        for (int k = 0; k < 3; ++k) buf[k][i] = o[k];
      }
      from_buffer(Q, 3);
    }
    if (!grouped<Arch, 2>(iR, R, none, none, bj, J)) {
      for (std::size_t i = 0; i < W; ++i) {
        double o[2];
        bessel_.evaluate(static_cast<std::size_t>(iR[i]), R_in[i], 0.5, o);
        for (int k = 0; k < 2; ++k) buf[k][i] = o[k];
      }
      from_buffer(J, 2);
    }
    alignas(64) double xs[W], ys[W], rs[W];
    X.store_aligned(xs), Y.store_aligned(ys), rho.store_aligned(rs);
    int iF[W];
    for (std::size_t i = 0; i < W; ++i) iF[i] = DeepWaveTable::patch_id(xs[i], ys[i], rs[i]);
    if (!grouped<Arch, 2>(iF, X, Y, rho, fm, FM)) {
      for (std::size_t i = 0; i < W; ++i) deep_.evaluate(xs[i], ys[i], rs[i], buf[0][i], buf[1][i]);
      from_buffer(FM, 2);
    }
    t.Q = A[0] + Q[0], t.Q_R = A[2] + Q[2], t.QA_s = A[1], t.QB_Z = Q[1];
    t.J0 = J[0], t.J0_R = J[1], t.F = FM[0], t.m = FM[1];
    Parts<B> g;
    assemble<with_singular>(R, z, zeta, t, g);
    simd::store(out.value_re, g.v_re), simd::store(out.value_im, g.v_im);
    simd::store(out.dR_re, g.R_re), simd::store(out.dR_im, g.R_im);
    simd::store(out.dz_re, g.z_re), simd::store(out.dz_im, g.z_im);
    simd::store(out.dzeta_re, g.zeta_re), simd::store(out.dzeta_im, g.zeta_im);
  }

 private:
  /// Sums a table on the lanes: kernel(id, u, v, w, out) once for each distinct cell id among
  /// the lanes (at most three; the other lanes' arguments replaced by those of the group's
  /// first lane, so that nothing is extrapolated, and the results merged by select). Returns
  /// false (out untouched) for more than three distinct ids or a negative one.
  template <class Arch, int K, class Kernel>
  [[gnu::always_inline]] static inline bool grouped(const int* id, const simd::Batch<Arch>& u, const simd::Batch<Arch>& v,
                                                    const simd::Batch<Arch>& w, const Kernel& kernel,
                                                    simd::Batch<Arch> out[K])
  {
    using B = simd::Batch<Arch>;
    constexpr std::size_t W = simd::width<Arch>;
    constexpr int max_groups = 3;
    int ids[max_groups];
    std::size_t first[max_groups];
    int n = 0;
    for (std::size_t i = 0; i < W; ++i) {
      if (id[i] < 0) return false;
      bool found = false;
      for (int g = 0; g < n; ++g) found = found || ids[g] == id[i];
      if (found) continue;
      if (n == max_groups) return false;
      ids[n] = id[i], first[n] = i, ++n;
    }
    if (n == 1) {
      kernel(ids[0], u, v, w, out);
      return true;
    }
    alignas(64) double us[W], vs[W], ws[W], idd[W];
    u.store_aligned(us), v.store_aligned(vs), w.store_aligned(ws);
    for (std::size_t i = 0; i < W; ++i) idd[i] = id[i];
    const B idb = B::load_aligned(idd);
    for (int g = 0; g < n; ++g) {
      const auto mask = idb == B(static_cast<double>(ids[g]));
      const std::size_t f = first[g];
      B tmp[K];
      kernel(ids[g], simd::select(mask, u, B(us[f])), simd::select(mask, v, B(vs[f])), simd::select(mask, w, B(ws[f])), tmp);
      for (int k = 0; k < K; ++k) out[k] = g == 0 ? tmp[k] : simd::select(mask, tmp[k], out[k]);
    }
    return true;
  }

  /// The tabulated quantities at one point: Q = QA + QB, ∂Q/∂R, ∂QA/∂s, ∂QB/∂|Z|, J0(kR),
  /// ∂J0(kR)/∂R, F, m.
  template <class T>
  struct Sums {
    T Q, Q_R, QA_s, QB_Z, J0, J0_R, F, m;
  };
  /// G (or G − S) and its gradient, real and imaginary parts.
  template <class T>
  struct Parts {
    T v_re, v_im, R_re, R_im, z_re, z_im, zeta_re, zeta_im;
  };

  /// The eight table sums at (R, z, ζ) in the order of Sums: every table's partial sums reduced
  /// by one horizontal add (xsimd::haddp over simd::width rows at a time).
  void table_sums(double R, double z, double zeta, double out[8]) const
  {
    using Batch = simd::Batch<simd::DefaultArch>;
    constexpr int W = static_cast<int>(Batch::size);
    static_assert(8 % W == 0, "the eight sums are reduced width rows at a time");
    const double nu = nu_, d = depth_;
    const double a = -(z + zeta), aZ = std::abs(z - zeta);
    const double r1 = std::sqrt(R * R + a * a);
    Batch rows[8], A[3], Bq[3];
    deep_.sums(nu * R, nu * a, nu * r1, rows + 6);
    const int iR = std::min(static_cast<int>(R * inv_w_R_), n_R_ - 1);
    const int is = std::clamp(static_cast<int>((2.0 * d - a) * inv_w_s_), 0, n_s_ - 1);
    const int iZ = std::min(static_cast<int>(aZ * inv_w_Z_), n_Z_ - 1);
    // QA, QB and the Bessel table share the R cell iR (equal bounds): its T_j(R) once
    const std::size_t pA = static_cast<std::size_t>(is * n_R_ + iR), pB = static_cast<std::size_t>(iZ * n_R_ + iR);
    alignas(64) double TR[NJ], TA[QTable::pad], TB[QTable::pad];
    static_assert(NJ >= NR && NJ % 8 == 0, "T_j(R) of the Bessel table serve the Q tables' rows");
    QTable::chebyshev_polynomials<NJ>(bessel_.u_scaled(static_cast<std::size_t>(iR), R), TR);
    QTable::chebyshev_polynomials<QTable::pad>(qa_.u_scaled(pA, -a), TA);
    QTable::chebyshev_polynomials<QTable::pad>(qb_.u_scaled(pB, aZ), TB);
    const double T1[1] = {1.0};
    qa_.sums_T(pA, TA, TR, A);
    qb_.sums_T(pB, TB, TR, Bq);
    bessel_.sums_T(static_cast<std::size_t>(iR), TR, T1, rows + 4);
    rows[0] = A[0] + Bq[0];
    rows[1] = A[2] + Bq[2];
    rows[2] = A[1];
    rows[3] = Bq[1];
    for (int c = 0; c < 8; c += W) xsimd::haddp(rows + c).store_unaligned(out + c);
  }

  static double unit_sign(double Z) noexcept { return Z < 0.0 ? -1.0 : 1.0; }
  template <class Arch>
  static simd::Batch<Arch> unit_sign(const simd::Batch<Arch>& Z) noexcept
  {
    return simd::select(Z < simd::Batch<Arch>(0.0), simd::Batch<Arch>(-1.0), simd::Batch<Arch>(1.0));
  }

  /// The closed forms around the table sums (file comment), for T = double or an xsimd batch.
  template <bool with_singular, class T>
  void assemble(const T& R, const T& z, const T& zeta, const Sums<T>& t, Parts<T>& g) const
  {
    using std::exp, std::expm1, std::log, std::sqrt;
    const double nu = nu_, d = depth_, k = k_;
    const T s = z + zeta, a = -s, Z = z - zeta;
    const T Y = nu * a;
    const T r1 = sqrt(R * R + a * a);
    const T sZ = unit_sign(Z);
    const T Lam = log(nu * (r1 + a));
    const T e = exp(-Y);
    const double nu2 = 2.0 * nu * nu;
    const T dz_common = nu2 * (t.F - e * Lam) + t.QA_s;
    const T R_term = R / (r1 + a);  // r1 + a > 0 in the domain (R = 0 = z + ζ is excluded)
    // Im G (file comment): e^{sk}, e^{Zk} and the three images by products
    const T eb = exp(k * s), eZ = exp(k * Z);
    const T ea = e4dk_ / eb, e1 = e2dk_ * eZ, e2 = e2dk_ / eZ;
    const T c0 = pi_gk_ * (ea + eb + e1 + e2);
    const T cz = (pi_gk_ * k) * ((eb - ea) + (e1 - e2)), czeta = (pi_gk_ * k) * ((eb - ea) - (e1 - e2));
    g.v_im = c0 * t.J0;
    g.R_im = c0 * t.J0_R;
    g.z_im = cz * t.J0;
    g.zeta_im = czeta * t.J0;
    g.R_re = -nu2 * (t.m + R_term) + t.Q_R;
    if constexpr (with_singular) {
      // S = 1/r + 1/r1 + 1/r2 − 2ν(Λ − ln νd): the logarithms combine to 2ν(F − e^{−Y}Λ)
      const T h2 = 2.0 * d - a;
      const T r = sqrt(R * R + Z * Z), r2 = sqrt(R * R + h2 * h2);
      const T i0 = 1.0 / r, i1 = 1.0 / r1, i2 = 1.0 / r2;
      const T i03 = i0 * i0 * i0, i13 = i1 * i1 * i1, i23 = i2 * i2 * i2;
      // ∂/∂z of 1/r1 (h = z + ζ = −a) and 1/r2 (h = z + ζ + 2d), and of −2ν ln(r1 + a)
      const T S_zc = a * i13 - h2 * i23 + 2.0 * nu * i1;
      const T S_Z = -Z * i03;  // ∂(1/r)/∂z; ∂(1/r)/∂ζ = −S_Z
      g.v_re = 2.0 * nu * (t.F - e * Lam) + t.Q + i0 + i1 + i2;
      g.R_re = g.R_re - R * (i03 + i13 + i23) - 2.0 * nu * R_term * i1;
      g.z_re = dz_common + sZ * t.QB_Z + S_zc + S_Z;
      g.zeta_re = dz_common - sZ * t.QB_Z + S_zc - S_Z;
    } else {
      const T em = -expm1(-Y);
      g.v_re = 2.0 * nu * (t.F + em * Lam - log_nu_d_) + t.Q;
      g.z_re = dz_common + sZ * t.QB_Z;
      g.zeta_re = dz_common - sZ * t.QB_Z;
    }
  }

  template <bool with_singular>
  GreenValue<double> evaluate_impl(double R, double z, double zeta) const
  {
    double s8[8];
    table_sums(R, z, zeta, s8);
    const Sums<double> t{s8[0], s8[1], s8[2], s8[3], s8[4], s8[5], s8[6], s8[7]};
    Parts<double> p;
    assemble<with_singular>(R, z, zeta, t, p);
    GreenValue<double> g;
    g.value = {p.v_re, p.v_im};
    g.d_dR = {p.R_re, p.R_im};
    g.d_dz = {p.z_re, p.z_im};
    g.d_dzeta = {p.zeta_re, p.zeta_im};
    return g;
  }

  const DeepWaveTable& deep_;
  double nu_, depth_, k_, log_nu_d_;
  double pi_gk_ = 0.0, e2dk_ = 0.0, e4dk_ = 0.0;  // π g_k, e^{−2dk}, e^{−4dk} (Im G)
  int n_R_ = 1, n_s_ = 1, n_Z_ = 1;
  double w_R_ = 0.0, w_s_ = 0.0, w_Z_ = 0.0;
  double inv_w_R_ = 0.0, inv_w_s_ = 0.0, inv_w_Z_ = 0.0;  // cell index = coordinate × inverse width
  using QTable = ChebyshevPatches<NZ, NR, 3>;
  QTable qa_, qb_;
  ChebyshevPatches<NJ, 1, 2> bessel_;
};

}  // namespace cfebi::green::detail
