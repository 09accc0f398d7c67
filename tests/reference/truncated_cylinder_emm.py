#!/usr/bin/python3
"""Truncated floating vertical circular cylinder in water of finite depth: radiation (heave,
surge, pitch) and diffraction by eigenfunction matching (Yeung 1981, Appl. Ocean Res. 3(3) 119-133;
diffraction as Garrett 1971, J. Fluid Mech. 46, 129-139). Independent of the C++ code.

Geometry: radius a, draft T (bottom at z = -T), depth d, gap h = d - T. Conventions of
docs/theory.md (conventions): e^{-iωt}, ν = ω²/g, body normal n into the fluid, p = iωρφ, F_i = -∫ p n_i dS,
F_ij = ω²A_ij + iωB_ij, X_i = -iωρ ∫ (φ0 + φ7) n_i dS per unit amplitude, heading β = 0,
φ0 = -(igA/ω) cosh k(z+d)/cosh kd e^{ikx}. Rotations about (0, 0, 0) (pitch = mode 5, about +y:
n5 = z n_x - x n_z).

Method. Per unit VELOCITY, ψ_j with ∂ψ_j/∂n = n_j on the body (φ_j = -iω ψ_j per unit
displacement), so F_ij = -ω²ρ ∫ ψ_j n_i dS:  A_ij = -ρ Re ∫ψ_j n_i dS, B_ij = -ρω Im ∫ψ_j n_i dS.
With u = z + d, angular order m (heave m = 0; surge, pitch and the cos θ part of diffraction m = 1):
  exterior r > a, 0 < u < d:   ψ = [α J_m(k0 r) Z_0(u)] + Σ_n a_n R_n(r) Z_n(u),
      Z_n(u) = cos(κ_n u) (κ_0 = i k0, so Z_0 = cosh k0 u; κ_n = k_n, n ≥ 1),
      R_0 = H_m(k0 r)/H_m(k0 a) (outgoing), R_n = K_m(k_n r)/K_m(k_n a);
  interior r < a, 0 < u < h:  ψ = ψ_p + Σ_l b_l S_l(r) Y_l(u),  Y_l = cos(λ_l u), λ_l = lπ/h,
      S_l = I_m(λ_l r)/I_m(λ_l a), S_0 = (r/a)^m;
  particular solutions (they satisfy the bottom datum ∂ψ/∂u = n-datum at u = h, 0 at u = 0):
      heave  ψ_p = (u² - r²/2)/(2h)                          (∂ψ/∂z = 1 on z = -T: n3 = -1)
      pitch  ψ_p = -cos θ (r u²/(2h) - r³/(8h))              (∂ψ/∂z = -x on z = -T: n5 = x)
  side wall datum ∂ψ/∂r = g(z) on -T < z < 0: surge g = 1, pitch g = z, heave 0, diffraction 0.
Matching at r = a: φ continuous on 0 < u < h, projected on Y_l (N_i equations); ∂φ/∂r equal to
the interior's on 0 < u < h and to g on h < u < d, projected on Z_n (N_e equations).
Diffraction (m-th Fourier term of φ0 = C Σ ε_m i^m J_m(k0 r) cos mθ Z_0(u)/cosh k0d, C = -igA/ω,
ε_0 = 1, ε_m = 2): the J_m term is the known incident part, the body is fixed (g = 0, no ψ_p).

Haskind (derived in docs/validation.md "Truncated cylinder"): by Green's second identity for the
outgoing φ7 and ψ_i, ∫ φ7 n_i dS = ∫ φ7 ∂ψ_i/∂n dS = ∫ ψ_i ∂φ7/∂n dS = -∫ ψ_i ∂φ0/∂n dS, so
      X_i = -iωρ ∫_S (φ0 n_i - ψ_i ∂φ0/∂n) dS,
evaluated here by Gauss quadrature on the body surface; it is compared with the direct X.

Mode counts: N_e = N exterior, N_i = max(2, round(N h/d)) interior (equal vertical resolution on
both sides of the matching plane, the usual choice for the edge singularity). Convergence is
slow (the velocity is singular like ρ^{-1/3} at the edge); the script prints the table in N and
the values settle to the digits stated. The CSV values are from N = N_csv (default 800), with a
Richardson-type check against N/2 recorded as the last column's convergence estimate.

Output: tests/data/truncated_cylinder_emm.csv.   Run: /usr/bin/python3 truncated_cylinder_emm.py
"""
import math
import os
import sys

import numpy as np
from scipy import special as sp
from scipy.optimize import brentq


# ---------------------------------------------------------------- dispersion
def k0_root(nu, d):
    """Real root of nu = k tanh(k d)."""
    f = lambda k: k * math.tanh(k * d) - nu
    hi = max(nu, math.sqrt(nu / d)) * 2 + 1.0
    return brentq(f, 1e-14, hi, xtol=1e-15, rtol=1e-15, maxiter=500)


def evanescent_roots(nu, d, n):
    """k_m, m = 1..n, with nu = -k tan(k d), k d in ((m - 1/2)π, mπ)."""
    out = np.empty(n)
    f = lambda k: k * math.sin(k * d) + nu * math.cos(k * d)
    for m in range(1, n + 1):
        lo, hi = (m - 0.5) * math.pi / d, m * math.pi / d
        out[m - 1] = brentq(f, lo * (1 + 1e-15), hi, xtol=1e-15, rtol=1e-15, maxiter=500)
    return out


# ---------------------------------------------------------------- integrals of cos(κu)
def int_cos(kappa, u0, u1):
    """∫_{u0}^{u1} cos(κu) du (κ complex, array)."""
    kappa = np.asarray(kappa, dtype=complex)
    out = np.empty(kappa.shape, dtype=complex)
    small = np.abs(kappa) < 1e-12
    k = kappa[~small]
    out[~small] = (np.sin(k * u1) - np.sin(k * u0)) / k
    out[small] = u1 - u0
    return out


def int_u_cos(kappa, u0, u1):
    """∫ u cos(κu) du."""
    kappa = np.asarray(kappa, dtype=complex)
    out = np.empty(kappa.shape, dtype=complex)
    small = np.abs(kappa) < 1e-12
    k = kappa[~small]
    F = lambda u: u * np.sin(k * u) / k + np.cos(k * u) / k**2
    out[~small] = F(u1) - F(u0)
    out[small] = 0.5 * (u1**2 - u0**2)
    return out


def int_u2_cos(kappa, u0, u1):
    """∫ u² cos(κu) du."""
    kappa = np.asarray(kappa, dtype=complex)
    out = np.empty(kappa.shape, dtype=complex)
    small = np.abs(kappa) < 1e-12
    k = kappa[~small]
    F = lambda u: u**2 * np.sin(k * u) / k + 2 * u * np.cos(k * u) / k**2 - 2 * np.sin(k * u) / k**3
    out[~small] = F(u1) - F(u0)
    out[small] = (u1**3 - u0**3) / 3
    return out


def cos_cos(kappa, lam, h):
    """L[n, l] = ∫_0^h cos(κ_n u) cos(λ_l u) du = ½[S(κ-λ) + S(κ+λ)], S(α) = sin(αh)/α."""
    K = np.asarray(kappa, dtype=complex)[:, None]
    Lm = np.asarray(lam, dtype=float)[None, :]

    def S(alpha):
        out = np.full(alpha.shape, h, dtype=complex)
        nz = np.abs(alpha) > 1e-10
        out[nz] = np.sin(alpha[nz] * h) / alpha[nz]
        return out

    return 0.5 * (S(K - Lm) + S(K + Lm))


# ---------------------------------------------------------------- radial functions
def exterior_log_derivative(m, k0, kn, a):
    """R_n'(a) for R_0 = H_m(k0 r)/H_m(k0 a), R_n = K_m(k_n r)/K_m(k_n a)."""
    x = k0 * a
    h = sp.hankel1(m, x)
    hp = sp.h1vp(m, x)
    d0 = k0 * hp / h
    x = kn * a
    # K_m'(x)/K_m(x) = -K_{m+1}(x)/K_m(x) + m/x  (scaled functions: same exponential factor)
    dn = kn * (-sp.kve(m + 1, x) / sp.kve(m, x) + m / x)
    return np.concatenate([[d0], dn])


def interior_log_derivative(m, lam, a):
    """S_l'(a): S_0 = (r/a)^m, S_l = I_m(λ r)/I_m(λ a); I_m'/I_m = I_{m+1}/I_m + m/x."""
    out = np.empty(len(lam))
    out[0] = m / a
    x = lam[1:] * a
    out[1:] = lam[1:] * (sp.ive(m + 1, x) / sp.ive(m, x) + m / x)
    return out


# ---------------------------------------------------------------- one problem
class Geometry:
    def __init__(self, a, T, d):
        assert 0 < T < d and a > 0
        self.a, self.T, self.d, self.h = a, T, d, d - T


def solve_order(geo, nu, m, N, kind, cache=None):
    """Coefficients (a_n, b_l) for angular order m and a problem kind in
    {'heave', 'surge', 'pitch', 'diffraction'}; diffraction: incident amplitude α = 1 of
    J_m(k0 r) Z_0(u) (the caller scales). Returns a dict with the pieces for the integrals."""
    a, T, d, h = geo.a, geo.T, geo.d, geo.h
    Ni = max(2, int(round(N * h / d)))
    Ne = N
    if cache is None:
        cache = {}
    key = (nu, Ne)
    if key not in cache:
        k0 = k0_root(nu, d)
        kn = evanescent_roots(nu, d, Ne - 1)
        cache[key] = (k0, kn)
    k0, kn = cache[key]
    kappa = np.concatenate([[1j * k0], kn]).astype(complex)
    lam = np.arange(Ni) * math.pi / h
    Zn2 = 0.5 * (d + np.sin(2 * kappa * d) / (2 * kappa))      # ∫_0^d Z_n²
    Yl2 = np.full(Ni, 0.5 * h)
    Yl2[0] = h
    L = cos_cos(kappa, lam, h)                                   # Ne × Ni
    dR = exterior_log_derivative(m, k0, kn, a)                   # Ne
    dS = interior_log_derivative(m, lam, a)                      # Ni

    # right-hand sides: G (wall datum), P (∂ψ_p/∂r at a), Q (ψ_p at a), incident terms
    G = np.zeros(Ne, dtype=complex)
    P = np.zeros(Ne, dtype=complex)
    Q = np.zeros(Ni, dtype=complex)
    inc_flux = np.zeros(Ne, dtype=complex)
    inc_value = np.zeros(Ni, dtype=complex)
    if kind == 'heave':
        assert m == 0
        P = -a / (2 * h) * int_cos(kappa, 0, h)
        Q = (int_u2_cos(lam, 0, h) - 0.5 * a * a * int_cos(lam, 0, h)) / (2 * h)
    elif kind == 'surge':
        assert m == 1
        G = int_cos(kappa, h, d)
    elif kind == 'pitch':
        assert m == 1
        G = int_u_cos(kappa, h, d) - d * int_cos(kappa, h, d)          # z = u - d
        P = -(int_u2_cos(kappa, 0, h) / (2 * h) - 3 * a * a / (8 * h) * int_cos(kappa, 0, h))
        Q = -(a * int_u2_cos(lam, 0, h) / (2 * h) - a**3 / (8 * h) * int_cos(lam, 0, h))
    elif kind == 'diffraction':
        x = k0 * a
        Jm, Jmp = sp.jv(m, x), sp.jvp(m, x)
        inc_flux[0] = k0 * Jmp * Zn2[0]       # ∫_0^d ∂_r(J_m Z_0) Z_n du = δ_n0 k0 J_m' N_0
        inc_value = Jm * L[0, :]
    else:
        raise ValueError(kind)

    # unknowns [a (Ne), b (Ni)]
    M = np.zeros((Ne + Ni, Ne + Ni), dtype=complex)
    rhs = np.zeros(Ne + Ni, dtype=complex)
    # flux: a_n dR_n N_n - Σ_l b_l dS_l L[n,l] = G_n + P_n - inc_flux_n
    M[:Ne, :Ne] = np.diag(dR * Zn2)
    M[:Ne, Ne:] = -L * dS[None, :]
    rhs[:Ne] = G + P - inc_flux
    # value: Σ_n a_n L[n,l] - b_l ‖Y_l‖² = Q_l - inc_value_l
    M[Ne:, :Ne] = L.T
    M[Ne:, Ne:] = -np.diag(Yl2)
    rhs[Ne:] = Q - inc_value
    # scale rows and columns (the Z_0 column grows like cosh k0 d)
    col = np.ones(Ne + Ni)
    col[0] = 1.0 / abs(np.cosh(k0 * d))
    Ms = M * col[None, :]
    rs = 1.0 / np.max(np.abs(Ms), axis=1)
    c = np.linalg.solve(Ms * rs[:, None], rhs * rs) * col
    return dict(k0=k0, kappa=kappa, lam=lam, a=c[:Ne], b=c[Ne:], m=m, kind=kind, Ni=Ni, Ne=Ne)


def wall_integral(geo, sol, weight):
    """∫_{-T}^0 ψ_e(a, z) w(z) dz, weight 'one' or 'z'."""
    h, d = geo.h, geo.d
    k = sol['kappa']
    if weight == 'one':
        I = int_cos(k, h, d)
        inc = (int_cos(np.array([k[0]]), h, d))[0]
    else:
        I = int_u_cos(k, h, d) - d * int_cos(k, h, d)
        inc = (int_u_cos(np.array([k[0]]), h, d) - d * int_cos(np.array([k[0]]), h, d))[0]
    s = np.dot(sol['a'], I)
    if sol['kind'] == 'diffraction':
        s += sp.jv(sol['m'], sol['k0'] * geo.a) * inc
    return s


def bottom_integral(geo, sol):
    """m = 0: ∫_0^a ψ_i(r, -T) r dr;  m = 1: ∫_0^a ψ_i(r, -T) r² dr (the cos θ coefficient)."""
    a, h = geo.a, geo.h
    lam, b, m = sol['lam'], sol['b'], sol['m']
    sign = (-1.0) ** np.arange(len(lam))                      # Y_l(h) = cos(lπ)
    x = lam[1:] * a
    if m == 0:
        rad = np.concatenate([[a * a / 2], a * (sp.ive(1, x) / sp.ive(0, x)) / lam[1:]])
        part = (h * h * a * a / 2 - a**4 / 8) / (2 * h) if sol['kind'] == 'heave' else 0.0
    else:
        rad = np.concatenate([[a**3 / 4], a * a * (sp.ive(2, x) / sp.ive(1, x)) / lam[1:]])
        part = -(h * a**4 / 8 - a**6 / (48 * h)) if sol['kind'] == 'pitch' else 0.0
    return part + np.dot(b * sign, rad)


def interior_value(geo, sol, r, u):
    a, h = geo.a, geo.h
    lam, b, m = sol['lam'], sol['b'], sol['m']
    val = b[0] * (r / a) ** m
    x = lam[1:]
    # I_m(λr)/I_m(λa) = ive(λr)/ive(λa) e^{λ(r-a)}
    val += np.sum(b[1:] * sp.ive(m, x * r) / sp.ive(m, x * a) * np.exp(x * (r - a)) * np.cos(x * u))
    if sol['kind'] == 'heave':
        val += (u * u - r * r / 2) / (2 * h)
    elif sol['kind'] == 'pitch':
        val += -(r * u * u / (2 * h) - r**3 / (8 * h))
    return val


def exterior_value(geo, sol, u):
    """ψ_e(a, u) (cos mθ coefficient)."""
    v = np.dot(sol['a'], np.cos(sol['kappa'] * u))
    if sol['kind'] == 'diffraction':
        v += sp.jv(sol['m'], sol['k0'] * geo.a) * np.cosh(sol['k0'] * u)
    return v


def coefficients(geo, nu, N, rho=1.0, g=1.0, haskind=False):
    """All outputs at one ν (ρ = g = 1 unless given): dict of A, B, X (β = 0, unit amplitude)."""
    cache = {}
    a, d, T = geo.a, geo.d, geo.T
    omega = math.sqrt(nu * g)
    s3 = solve_order(geo, nu, 0, N, 'heave', cache)
    s1 = solve_order(geo, nu, 1, N, 'surge', cache)
    s5 = solve_order(geo, nu, 1, N, 'pitch', cache)
    k0 = s3['k0']
    # ∫ ψ_j n_i dS
    I33 = -2 * math.pi * bottom_integral(geo, s3)
    I11 = math.pi * a * wall_integral(geo, s1, 'one')
    I15 = math.pi * a * wall_integral(geo, s5, 'one')
    I51 = math.pi * a * wall_integral(geo, s1, 'z') + math.pi * bottom_integral(geo, s1)
    I55 = math.pi * a * wall_integral(geo, s5, 'z') + math.pi * bottom_integral(geo, s5)
    out = dict(k0=k0, nu=nu, omega=omega, Ne=s3['Ne'], Ni=s3['Ni'])
    for name, I in (('33', I33), ('11', I11), ('15', I15), ('51', I51), ('55', I55)):
        out['A' + name] = -rho * I.real
        out['B' + name] = -rho * omega * I.imag
    # diffraction, direct: φ0 + φ7 in the exterior = C ε_m i^m / cosh(k0 d) [J_m Z_0 + Σ a_n R_n Z_n]
    C = -1j * g / omega / np.cosh(k0 * d)
    d0 = solve_order(geo, nu, 0, N, 'diffraction', cache)
    d1 = solve_order(geo, nu, 1, N, 'diffraction', cache)
    c0, c1 = C, C * 2 * 1j
    X3 = -1j * omega * rho * c0 * (-2 * math.pi * bottom_integral(geo, d0))
    X1 = -1j * omega * rho * c1 * (math.pi * a * wall_integral(geo, d1, 'one'))
    X5 = -1j * omega * rho * c1 * (math.pi * a * wall_integral(geo, d1, 'z') + math.pi * bottom_integral(geo, d1))
    out.update(X1=X1, X3=X3, X5=X5)
    if haskind:
        out.update(haskind_X(geo, nu, k0, omega, rho, g, {1: s1, 3: s3, 5: s5}))
    return out


def haskind_X(geo, nu, k0, omega, rho, g, sols, nq=200):
    """X_i = -iωρ ∫_S (φ0 n_i - ψ_i ∂φ0/∂n) dS, β = 0, by quadrature on the body surface.
    ψ_i = ψ_i(r, z) cos(m θ); φ0 = C cosh(k0 u) e^{ik0 r cos θ}, C = -ig/(ω cosh k0 d)."""
    a, h, d, T = geo.a, geo.h, geo.d, geo.T
    C = -1j * g / omega / np.cosh(k0 * d)
    xt, wt = np.polynomial.legendre.leggauss(nq)
    th = math.pi * (xt + 1)
    wth = math.pi * wt
    # graded radial / vertical rules toward the edge (r = a, z = -T): u = 1 - (1 - s)^3 clusters at s = 1
    xs, ws = np.polynomial.legendre.leggauss(nq)
    s = 0.5 * (xs + 1)
    w = 0.5 * ws
    rr = a * (1 - (1 - s) ** 3)
    wr = a * 3 * (1 - s) ** 2 * w
    zz = -T * (1 - s) ** 3           # clusters at z = -T (s = 0): (1-s)^3 → 1
    wz = T * 3 * (1 - s) ** 2 * w
    res = {}
    for i, sol in sols.items():
        m = sol['m']
        total = 0j
        # side wall r = a: n = e_r, dS = a dθ dz; ∂φ0/∂n = ∂φ0/∂r
        for z, wzz in zip(zz, wz):
            u = z + d
            psi = exterior_value(geo, sol, u)
            e = np.exp(1j * k0 * a * np.cos(th))
            phi0 = C * np.cosh(k0 * u) * e
            dphi0 = C * np.cosh(k0 * u) * 1j * k0 * np.cos(th) * e
            if i == 1:
                ni = np.cos(th)
            elif i == 3:
                ni = 0 * th
            else:
                ni = z * np.cos(th)
            total += a * wzz * np.sum(wth * (phi0 * ni - psi * np.cos(m * th) * dphi0))
        # bottom z = -T: n = -e_z, dS = r dr dθ; ∂φ0/∂n = -∂φ0/∂z
        for r, wrr in zip(rr, wr):
            psi = interior_value(geo, sol, r, h)
            e = np.exp(1j * k0 * r * np.cos(th))
            phi0 = C * np.cosh(k0 * h) * e
            dphi0 = -C * k0 * np.sinh(k0 * h) * e
            if i == 1:
                ni = 0 * th
            elif i == 3:
                ni = -1 + 0 * th
            else:
                ni = r * np.cos(th)
            total += r * wrr * np.sum(wth * (phi0 * ni - psi * np.cos(m * th) * dphi0))
        res['XH%d' % i] = -1j * omega * rho * total
    return res


# ---------------------------------------------------------------- outputs
QUANTITIES = ['A11', 'B11', 'A33', 'B33', 'A15', 'B15', 'A55', 'B55']


def nondim(geo, c):
    """A/(ρa³), B/(ρωa³) (translation), ρa⁴ (coupling), ρa⁵ (rotation); X/(ρgAa²), X5/(ρgAa³)."""
    a = geo.a
    out = {}
    for q in QUANTITIES:
        p = 3 + (q[1:] == '15') + 2 * (q[1:] == '55')
        scale = a**p * (c['omega'] if q[0] == 'B' else 1.0)
        out[q] = c[q] / scale
    out['X1'] = c['X1'] / a**2
    out['X3'] = c['X3'] / a**2
    out['X5'] = c['X5'] / a**3
    return out


def convergence_table(geo, ka, Ns):
    nu = None
    # ν from k0 a
    k0 = ka / geo.a
    nu = k0 * math.tanh(k0 * geo.d)
    rows = []
    for N in Ns:
        c = nondim(geo, coefficients(geo, nu, N))
        rows.append((N, c))
    return rows


def fmt(v):
    return '%.7g' % v


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out_csv = os.path.join(here, '..', 'data', 'truncated_cylinder_emm.csv')
    quick = '--quick' in sys.argv
    N_csv = 200 if quick else 800
    geometries = [('deep', Geometry(1.0, 1.0, 3.0)), ('shallow', Geometry(1.0, 0.5, 1.5))]

    # ---------------- convergence in the number of modes
    Ns = [10, 20, 40, 80, 160, 320, 640, 1280] if not quick else [10, 20, 40, 80]
    print('Convergence in N (exterior modes; interior N h/d), nondimensional (see header)')
    settled = {}
    for gname, geo in geometries:
        for ka in (0.5, 1.5):
            rows = convergence_table(geo, ka, Ns)
            print('\n%s: a=%g T=%g d=%g, ka=%g' % (gname, geo.a, geo.T, geo.d, ka))
            keys = ['A11', 'B11', 'A33', 'B33', 'A55', 'B55']
            print('%6s ' % 'N' + ' '.join('%13s' % k for k in keys) + ' %13s %13s' % ('|X1|', '|X3|'))
            for N, c in rows:
                print('%6d ' % N + ' '.join('%13.8f' % c[k] for k in keys)
                      + ' %13.8f %13.8f' % (abs(c['X1']), abs(c['X3'])))
            # digits settled: relative change between the last two N
            last, prev = rows[-1][1], rows[-2][1]
            ch = {k: abs(last[k] - prev[k]) / max(abs(last[k]), 1e-300) for k in keys}
            ch['X1'] = abs(last['X1'] - prev['X1']) / abs(last['X1'])
            ch['X3'] = abs(last['X3'] - prev['X3']) / abs(last['X3'])
            print('relative change %d -> %d: ' % (rows[-2][0], rows[-1][0])
                  + ', '.join('%s %.1e' % (k, v) for k, v in ch.items()))
            settled[(gname, ka)] = ch

    # ---------------- symmetry and Haskind checks
    print('\nChecks at N = 400 (A15 vs A51 symmetry, Haskind vs direct X):')
    for gname, geo in geometries:
        for ka in (0.5, 1.5):
            k0 = ka / geo.a
            nu = k0 * math.tanh(k0 * geo.d)
            c = coefficients(geo, nu, 400, haskind=True)
            print('%s ka=%g: A15 %.8f A51 %.8f  B15 %.8f B51 %.8f' % (gname, ka, c['A15'], c['A51'], c['B15'], c['B51']))
            for i in (1, 3, 5):
                print('   X%d direct %s  Haskind %s  rel diff %.2e'
                      % (i, c['X%d' % i], c['XH%d' % i], abs(c['X%d' % i] - c['XH%d' % i]) / abs(c['X%d' % i])))
            # energy relation for an axisymmetric body (one heading suffices):
            # B_ii = k/(8πρgCg) ∫ |X_i(β)|² dβ = k/(8 ρ g Cg) |X_i|²·(2 for m=0 ... ) -> print the ratio
            kd = k0 * geo.d
            Cg = 0.5 * math.sqrt(nu) / k0 * (1 + 2 * kd / math.sinh(2 * kd)) * (1.0)  # ω/k · ½(1 + 2kd/sinh 2kd), g = 1
            Cg = (math.sqrt(nu) / k0) * 0.5 * (1 + 2 * kd / math.sinh(2 * kd))
            # heave: |X3| independent of β: ∫ = 2π|X3|²; surge: |X1(β)|² = |X1|² cos²β: ∫ = π|X1|²
            e3 = k0 / (8 * math.pi * Cg) * 2 * math.pi * abs(c['X3'])**2 / c['B33']
            e1 = k0 / (8 * math.pi * Cg) * math.pi * abs(c['X1'])**2 / c['B11']
            e5 = k0 / (8 * math.pi * Cg) * math.pi * abs(c['X5'])**2 / c['B55']
            print('   energy relation k/(8πρgCg)∫|X|²dβ / B: heave %.8f surge %.8f pitch %.8f' % (e3, e1, e5))

    # ---------------- the sweep
    kas = np.round(np.concatenate([np.arange(0.1, 1.0, 0.1), np.arange(1.0, 2.51, 0.25)]), 4)
    lines = []
    lines.append('# Truncated floating vertical cylinder in finite depth, eigenfunction matching '
                 '(tests/reference/truncated_cylinder_emm.py), N = %d exterior modes (interior N h/d).' % N_csv)
    lines.append('# Radius a, draft T, depth d; rho = g = 1 units scaled out: A_ij/(rho a^p), '
                 'B_ij/(rho omega a^p), p = 3 (11, 33), 4 (15), 5 (55); X_i/(rho g A a^q), q = 2 (1, 3), 3 (5).')
    lines.append('# Conventions (docs/theory.md): e^{-i omega t}, heading 0, phi0 = -(igA/omega) cosh k(z+d)/cosh kd e^{ikx}, '
                 'X_i = -i omega rho int (phi0+phi7) n_i dS; modes 1 surge, 3 heave, 5 pitch about (0,0,0).')
    lines.append('# ka = k0 a, k0 tanh(k0 d) = nu = omega^2/g; nua = nu a. phase_deg = arg X in degrees. '
                 'conv = max relative change of A, B, |X| from N/2 to N (an upper bound of the error).')
    cols = ['case', 'a', 'T', 'd', 'ka', 'nua'] + QUANTITIES + \
        ['X1_re', 'X1_im', 'X3_re', 'X3_im', 'X5_re', 'X5_im', 'X1_abs', 'X1_phase_deg',
         'X3_abs', 'X3_phase_deg', 'X5_abs', 'X5_phase_deg', 'conv']
    lines.append(','.join(cols))
    for gname, geo in geometries:
        for ka in kas:
            k0 = ka / geo.a
            nu = k0 * math.tanh(k0 * geo.d)
            c = nondim(geo, coefficients(geo, nu, N_csv))
            ch = nondim(geo, coefficients(geo, nu, N_csv // 2))
            conv = max([abs(c[q] - ch[q]) / max(abs(c[q]), 1e-12) for q in QUANTITIES if q[1:] != '15']
                       + [abs(c[x] - ch[x]) / abs(c[x]) for x in ('X1', 'X3', 'X5')])
            vals = [gname, fmt(geo.a), fmt(geo.T), fmt(geo.d), fmt(ka), '%.10g' % (nu * geo.a)]
            vals += ['%.9g' % c[q] for q in QUANTITIES]
            for x in ('X1', 'X3', 'X5'):
                vals += ['%.9g' % c[x].real, '%.9g' % c[x].imag]
            for x in ('X1', 'X3', 'X5'):
                vals += ['%.9g' % abs(c[x]), '%.8g' % math.degrees(np.angle(c[x]))]
            vals.append('%.2e' % conv)
            lines.append(','.join(vals))
            print('sweep', gname, ka, 'conv %.1e' % conv, flush=True)
    if not quick:
        with open(out_csv, 'w') as f:
            f.write('\n'.join(lines) + '\n')
        print('wrote', out_csv)
    else:
        print('\n'.join(lines))


if __name__ == '__main__':
    main()
