#!/usr/bin/python3
"""Arrays of floating truncated vertical circular cylinders in water of finite depth: the exact
interaction theory of Kagemoto & Yue (1986, J. Fluid Mech. 166, 189-209), built on the
single-cylinder eigenfunction matching of truncated_cylinder_emm.py (Yeung 1981), imported from it.
Independent of the C++ code. Run: /usr/bin/python3 truncated_cylinder_array_ky.py [--quick]

Conventions of docs/theory.md (as truncated_cylinder_emm.py): e^{-iωt}, ν = ω²/g, body normal into the
fluid, p = iωρφ, F_ij = ω²A_ij + iωB_ij, X_i = -iωρ ∫ (φ0 + φ7) n_i dS per unit amplitude,
φ0 = -(igA/ω) f_0(z) e^{ik(x cos β + y sin β)}. Modes per body b: 1 surge, 2 sway, 3 heave, 4 roll,
5 pitch, 6 yaw (zero for a circle), rotations about (x_b, y_b, 0).

Partial waves about a cylinder (polar r, θ about its axis; u = z + d; k_0 = k, k_n evanescent):
  vertical      f_0 = cosh k_0 u / cosh k_0 d,   f_n = cos k_n u  (n ≥ 1, orthogonal on 0 < u < d)
  incident      ψ^I_nm = f_n(u) e^{imθ} J_|m|(k_0 r)/J_|m|(k_0 a)   (n = 0)
                                       I_|m|(k_n r)/I_|m|(k_n a)   (n ≥ 1)
  scattered     ψ^S_nm = f_n(u) e^{imθ} H_|m|(k_0 r)/H_|m|(k_0 a),  K_|m|(k_n r)/K_|m|(k_n a)
(normalised on r = a, so every coefficient is of the size of the field on the body).
Isolated body (eigenfunction matching, N exterior modes, emm.solve_order's matrix for order |m|
factorised once, one right-hand side per incident mode):
  diffraction transfer matrix  ψ^I_nm → Σ_n' B^(|m|)_n'n ψ^S_n'm  (n, n' ≤ Q; axisymmetry: diagonal in m)
  force integrals              D_i(n, m) = ∫_S (ψ^I_nm + its scattered field) n_i dS   (|m| ≤ 1)
  radiated partial waves       R^(i)_nm of the unit-velocity radiation potential ψ_i (|m| ≤ 1),
                               and its ∫_S ψ_i n_i' dS (the isolated cylinder's A, B).
Graf's addition theorem (Abramowitz & Stegun 9.1.79; checked numerically in this script): with
L, α the polar form of c_t - c_s (source s, target t) and r_t < L,
  H_m(k r_s) e^{imθ_s} = Σ_p H_{m-p}(kL) e^{i(m-p)α} J_p(k r_t) e^{ipθ_t}
  K_m(k r_s) e^{imθ_s} = Σ_p (-1)^p K_{m-p}(kL) e^{i(m-p)α} I_p(k r_t) e^{ipθ_t}
gives the translation T_ts from the scattered waves of s to the incident waves of t (vertical modes
do not mix). Interaction (Kagemoto & Yue eq. 2.12): for every body t the scattered coefficients
  A^t = B^t (a^t_ext + Σ_{s≠t} T_ts A^s),
forcing a^t_ext = the plane wave's partial waves (diffraction: C e^{ik(x_t cos β + y_t sin β)}
i^|m| e^{-imβ} J_|m|(ka) in mode n = 0, C = -ig/ω), or T_tj R^(i) for the unit-velocity radiation of
mode i of body j (the isolated radiated waves, others fixed). Then, with a^t the total incident:
  X_i(t)            = -iωρ Σ_nm a^t_nm D_i(n, m)
  ∫_{S_t} ψ n_i'   = Σ_nm a^t_nm D_i'(n, m) + δ_tj ∫_S ψ_i^iso n_i' dS,  A = -ρ Re ∫, B = -ρω Im ∫.
Truncation: |m| ≤ M angular orders, Q evanescent modes in the interaction; N exterior modes (and
N h/d interior) in each isolated matching. Checks (printed, asserted):
  1. Graf's theorems at a test point; with no neighbours the machinery reproduces
     truncated_cylinder_emm.py's coefficients; spacing → large reproduces the isolated cylinder,
     the interaction terms decaying like (kℓ)^{-1/2};
  2. reciprocity A_ij = A_ji, B_ij = B_ji over all bodies' modes;
  3. Haskind X_i = -iωρ Σ_t ∫_{r_t=a} (φ0 ∂_r ψ_i - ψ_i ∂_r φ0) dS (Green's identity moves the body
     surfaces to the cylinders r_t = a, 0 < u < d; only the propagating scattered waves of ψ_i
     survive: W[J, H] = 2i/(π x)) against the direct X;
  4. energy relation B_ij = k/(8πρgC_g) ∫_0^{2π} X_i(β) X_j*(β) dβ over 72 headings (trapezoidal).
Output: tests/data/truncated_cylinder_array_ky.csv (format in its header).
"""
import math
import os
import sys
import time

import numpy as np
import scipy.linalg as sla
from scipy import special as sp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import truncated_cylinder_emm as emm  # noqa: E402

RHO = 1.0
G = 1.0


# ---------------------------------------------------------------- the isolated cylinder
def angular_weights(m):
    """∫_0^{2π} e^{imθ} × (angular factor of n_i) for modes 1..6 as coefficients of the wall/bottom
    integrals W1 = ∫ G(a,z) dz, Wz = ∫ G(a,z) z dz, B0 = ∫ G(r,-T) r dr, B1 = ∫ G(r,-T) r² dr of a field
    G(r, z) e^{imθ}: returns a function (W1, Wz, B0, B1, a) → 6-vector."""
    def f(W1, Wz, B0, B1, a):
        out = np.zeros(6, dtype=complex)
        if m == 0:
            out[2] = -2 * math.pi * B0                          # n3 = -1 on the bottom
        elif abs(m) == 1:
            out[0] = math.pi * a * W1                           # n1 = cos θ on the wall
            out[1] = 1j * m * math.pi * a * W1                  # n2 = sin θ
            out[3] = -1j * m * math.pi * (a * Wz + B1)          # n4 = -z sin θ (wall), -r sin θ (bottom)
            out[4] = math.pi * (a * Wz + B1)                    # n5 = z cos θ, r cos θ
        return out                                              # n6 = 0 on a circle
    return f


class Isolated:
    """One cylinder's response at one frequency: B^(|m|) (Q+1 × Q+1), D_i(n, m), R^(i), ∫ψ_i n_i'."""

    def __init__(self, geo, nu, N, M, Q):
        self.geo, self.nu, self.N, self.M, self.Q = geo, nu, N, M, Q
        a, T, d, h = geo.a, geo.T, geo.d, geo.h
        cache = {}
        Ne, Ni = N, max(2, int(round(N * h / d)))
        k0 = emm.k0_root(nu, d)
        kn = emm.evanescent_roots(nu, d, Ne - 1)
        cache[(nu, Ne)] = (k0, kn)
        assert Q <= Ne - 1
        self.k0, self.kn = k0, kn[:Q]
        self.omega = math.sqrt(nu * G)
        kappa = np.concatenate([[1j * k0], kn]).astype(complex)
        lam = np.arange(Ni) * math.pi / h
        Zn2 = 0.5 * (d + np.sin(2 * kappa * d) / (2 * kappa))
        self.N0 = Zn2[0].real                                   # ∫_0^d cosh² k0 u du
        Yl2 = np.full(Ni, 0.5 * h)
        Yl2[0] = h
        L = emm.cos_cos(kappa, lam, h)
        ch = math.cosh(k0 * d)
        # wall integrals of Z_n (emm's vertical functions) and of f_n
        w1 = emm.int_cos(kappa, h, d)
        wz = emm.int_u_cos(kappa, h, d) - d * w1
        fscale = np.ones(Ne, dtype=complex)
        fscale[0] = 1.0 / ch                                    # f_0 = Z_0 / cosh k0 d
        self.B = {}
        self.D = {}
        for m in range(0, M + 1):
            dR = emm.exterior_log_derivative(m, k0, kn, a)
            dS = emm.interior_log_derivative(m, lam, a)
            Mat = np.zeros((Ne + Ni, Ne + Ni), dtype=complex)
            Mat[:Ne, :Ne] = np.diag(dR * Zn2)
            Mat[:Ne, Ne:] = -L * dS[None, :]
            Mat[Ne:, :Ne] = L.T
            Mat[Ne:, Ne:] = -np.diag(Yl2)
            col = np.ones(Ne + Ni)
            col[0] = 1.0 / ch
            Ms = Mat * col[None, :]
            rs = 1.0 / np.max(np.abs(Ms), axis=1)
            lu = sla.lu_factor(Ms * rs[:, None])
            # incident log-derivatives of the normalised radial functions at r = a
            dI = np.empty(Q + 1)
            x = k0 * a
            dI[0] = k0 * sp.jvp(m, x) / sp.jv(m, x)
            x = self.kn * a
            dI[1:] = self.kn * (sp.ive(m + 1, x) / sp.ive(m, x) + m / x)
            rhs = np.zeros((Ne + Ni, Q + 1), dtype=complex)
            for n in range(Q + 1):
                rhs[n, n] = -dI[n] * Zn2[n] * fscale[n]          # minus the incident flux
                rhs[Ne:, n] = -L[n, :] * fscale[n]               # minus the incident value
            c = sla.lu_solve(lu, rhs * rs[:, None]) * col[:, None]
            aext, bint = c[:Ne], c[Ne:]
            self.B[m] = aext[:Q + 1, :] / fscale[:Q + 1, None]   # in the f_n basis
            if m <= 1:
                # force integrals of the total field for each incident mode, e^{±iθ} for m = 1
                for n in range(Q + 1):
                    W1 = np.dot(aext[:, n], w1) + fscale[n] * w1[n]
                    Wz = np.dot(aext[:, n], wz) + fscale[n] * wz[n]
                    sol = dict(lam=lam, b=bint[:, n], m=m, kind='diffraction')
                    Bb = emm.bottom_integral(geo, sol)
                    for sm in ((m, -m) if m else (0,)):
                        self.D[(n, sm)] = angular_weights(sm)(W1, Wz, Bb if m == 0 else 0, Bb if m == 1 else 0, a)
        # radiation: heave (m = 0), surge and pitch (m = 1); sway and roll by rotation
        s3 = emm.solve_order(geo, nu, 0, N, 'heave', cache)
        s1 = emm.solve_order(geo, nu, 1, N, 'surge', cache)
        s5 = emm.solve_order(geo, nu, 1, N, 'pitch', cache)
        # angular coefficients of e^{imθ}: ψ1 = S cos θ, ψ2 = S sin θ, ψ4 = -P sin θ, ψ5 = P cos θ
        modes = {0: (s1, {1: 0.5, -1: 0.5}), 1: (s1, {1: 0.5 / 1j, -1: -0.5 / 1j}), 2: (s3, {0: 1.0}),
                 3: (s5, {1: -0.5 / 1j, -1: 0.5 / 1j}), 4: (s5, {1: 0.5, -1: 0.5})}
        self.R = {}
        self.Iso = np.zeros((6, 6), dtype=complex)              # Iso[i', i] = ∫ ψ_i n_i' dS
        for i, (s, coef) in modes.items():
            W1 = np.dot(s['a'], w1)
            Wz = np.dot(s['a'], wz)
            Bb = emm.bottom_integral(geo, s)
            self.R[i] = {sm: cm * s['a'][:Q + 1] / fscale[:Q + 1] for sm, cm in coef.items()}
            for sm, cm in coef.items():
                self.Iso[:, i] += cm * angular_weights(sm)(W1, Wz, Bb if s['m'] == 0 else 0, Bb if s['m'] == 1 else 0, a)


# ---------------------------------------------------------------- the array
class ArraySolution:
    """Kagemoto & Yue interaction of identical cylinders at centres (x_b, y_b)."""

    def __init__(self, iso, centres, headings):
        self.iso, self.centres = iso, np.asarray(centres, dtype=float)
        M, Q = iso.M, iso.Q
        nb = len(centres)
        self.nb = nb
        ms = np.arange(-M, M + 1)
        nm = (Q + 1) * (2 * M + 1)
        self.nm = nm
        idx = lambda b, n, m: b * nm + n * (2 * M + 1) + (m + M)
        self.idx = idx
        k0, kn, a = iso.k0, iso.kn, iso.geo.a
        # translation matrices T[t][s]: incident coefficients at t from unit scattered at s
        T = {}
        for t in range(nb):
            for s in range(nb):
                if s == t:
                    continue
                bvec = self.centres[t] - self.centres[s]
                Ld, al = math.hypot(*bvec), math.atan2(bvec[1], bvec[0])
                Tm = np.zeros((nm, nm), dtype=complex)
                P, Mm = np.meshgrid(ms, ms, indexing='ij')            # row p (target), column m (source)
                sgn = lambda q: np.where(q < 0, (-1.0) ** np.abs(q), 1.0)
                blk = (sgn(Mm) * sgn(P) * sp.hankel1(Mm - P, k0 * Ld) * np.exp(1j * (Mm - P) * al)
                       * sp.jv(np.abs(P), k0 * a) / sp.hankel1(np.abs(Mm), k0 * a))
                Tm[0:2 * M + 1, 0:2 * M + 1] = blk
                for n in range(1, Q + 1):
                    x = kn[n - 1]
                    blk = ((-1.0) ** np.abs(P) * sp.kve(np.abs(Mm - P), x * Ld) * np.exp(1j * (Mm - P) * al)
                           * sp.ive(np.abs(P), x * a) / sp.kve(np.abs(Mm), x * a) * math.exp(-x * (Ld - 2 * a)))
                    o = n * (2 * M + 1)
                    Tm[o:o + 2 * M + 1, o:o + 2 * M + 1] = blk
                T[(t, s)] = Tm
        self.T = T
        # B per body (block diagonal in m, (Q+1)×(Q+1) in n)
        Bb = np.zeros((nm, nm), dtype=complex)
        for m in ms:
            Bm = iso.B[abs(m)]
            ii = [n * (2 * M + 1) + (m + M) for n in range(Q + 1)]
            Bb[np.ix_(ii, ii)] = Bm
        self.Bbody = Bb
        # system: A_t - B Σ_s T_ts A_s = B a_ext
        S = np.eye(nb * nm, dtype=complex)
        for (t, s), Tm in T.items():
            S[t * nm:(t + 1) * nm, s * nm:(s + 1) * nm] -= Bb @ Tm
        self.lu = sla.lu_factor(S)
        # forcing columns: radiation (body j, mode i) then headings
        nr = 5 * nb
        cols = []
        rad_R = []
        for j in range(nb):
            for i in range(5):
                Rj = np.zeros(nm, dtype=complex)
                for sm, v in iso.R[i].items():
                    for n in range(Q + 1):
                        Rj[n * (2 * M + 1) + sm + M] = v[n]
                rad_R.append((j, Rj))
                ext = np.zeros(nb * nm, dtype=complex)
                for t in range(nb):
                    if t != j:
                        ext[t * nm:(t + 1) * nm] = T[(t, j)] @ Rj
                cols.append(ext)
        Cinc = -1j * G / iso.omega
        inc_cols = []
        for beta in headings:
            ext = np.zeros(nb * nm, dtype=complex)
            for t in range(nb):
                xt, yt = self.centres[t]
                ph = np.exp(1j * k0 * (xt * math.cos(beta) + yt * math.sin(beta)))
                ext[t * nm + ms + M] = Cinc * ph * (1j ** np.abs(ms)) * np.exp(-1j * ms * beta) * sp.jv(np.abs(ms), k0 * a)
            cols.append(ext)
            inc_cols.append(ext)
        E = np.array(cols).T
        rhsB = np.zeros_like(E)
        for t in range(nb):
            rhsB[t * nm:(t + 1) * nm] = Bb @ E[t * nm:(t + 1) * nm]
        Asc = sla.lu_solve(self.lu, rhsB)
        # total incident at each body
        inc = E.copy()
        for (t, s), Tm in T.items():
            inc[t * nm:(t + 1) * nm] += Tm @ Asc[s * nm:(s + 1) * nm]
        # D as a matrix: rows modes 1..6, columns local (n, m)
        Dm = np.zeros((6, nm), dtype=complex)
        for (n, m), v in iso.D.items():
            Dm[:, n * (2 * M + 1) + m + M] = v
        # forces: F[t*6 + i', column]
        Fint = np.zeros((6 * nb, E.shape[1]), dtype=complex)
        for t in range(nb):
            Fint[6 * t:6 * t + 6] = Dm @ inc[t * nm:(t + 1) * nm]
        # radiation integrals ∫_{S_t} ψ_(j,i) n_i' dS → (6nb × 6nb) with zero yaw rows/columns
        I = np.zeros((6 * nb, 6 * nb), dtype=complex)
        for c in range(nr):
            j, i = divmod(c, 5)
            I[:, 6 * j + i] = Fint[:, c]
            I[6 * j:6 * j + 6, 6 * j + i] += iso.Iso[:, i]
        omega = iso.omega
        self.A = -RHO * I.real
        self.Bd = -RHO * omega * I.imag
        self.X = -1j * omega * RHO * Fint[:, nr:]              # (6 nb) × headings
        # Haskind: X_(j,i)(β) = -iωρ Σ_t Σ_m c^t_{-m} (A^t_0m + δ_tj R_0m) 2π (N0/cosh²) 2i/(π J H)
        ch = math.cosh(k0 * iso.geo.d)
        wr = 2 * math.pi * (iso.N0 / ch**2) * 2j / (math.pi * sp.jv(np.abs(ms), k0 * a) * sp.hankel1(np.abs(ms), k0 * a))
        XH = np.zeros((6 * nb, len(headings)), dtype=complex)
        for c in range(nr):
            j, i = divmod(c, 5)
            for t in range(nb):
                out = Asc[t * nm + ms + M, c].copy()
                if t == j:
                    out = out + rad_R[c][1][ms + M]
                for h in range(len(headings)):
                    cinc = inc_cols[h][t * nm + (-ms) + M]
                    XH[6 * j + i, h] += np.sum(cinc * out * wr)
        self.XH = -1j * omega * RHO * XH
        self.headings = headings


# ---------------------------------------------------------------- configurations and checks
def nondim(sol, a):
    """A/(ρa^p), B/(ρωa^p), p = 3 + number of rotational indices; X/(ρgAa^q), q = 2 + rotational."""
    nb = sol.nb
    rot = np.array([0, 0, 0, 1, 1, 1] * nb)
    pA = 3 + rot[:, None] + rot[None, :]
    A = sol.A / a**pA
    B = sol.Bd / sol.iso.omega / a**pA
    X = sol.X / a**(2 + rot[:, None])
    XH = sol.XH / a**(2 + rot[:, None])
    return A, B, X, XH


def active(nb):
    return [6 * b + i for b in range(nb) for i in range(5)]


def rel(x, ref, floor):
    return np.abs(x - ref) / np.maximum(np.abs(ref), floor)


def matrix_error(X, Y):
    """max |X - Y| / max(|Y|, 1 % of the largest |Y|) over the entries."""
    fl = 0.01 * np.max(np.abs(Y))
    return float(np.max(rel(X, Y, fl)))


def configurations():
    s = 4.0
    pair = [(-0.5 * s, 0.0), (0.5 * s, 0.0)]
    h = s * math.sqrt(3) / 2
    tri = [(-0.5 * s, -h / 3), (0.5 * s, -h / 3), (0.0, 2 * h / 3)]
    return {1: ('pair', pair), 2: ('triangle', tri)}


def nu_of_ka(geo, ka):
    k0 = ka / geo.a
    return k0 * math.tanh(k0 * geo.d)


def check_graf():
    Os, Ot = np.array([0.3, -0.2]), np.array([2.5, 1.7])
    P = Ot + np.array([0.4, -0.5])
    k, b = 1.3, Ot - Os
    Ld, al = math.hypot(*b), math.atan2(b[1], b[0])
    rs, rt = P - Os, P - Ot
    ps = np.arange(-40, 41)
    worst = 0
    for m in (-3, 0, 2, 5):
        ths, tht = math.atan2(rs[1], rs[0]), math.atan2(rt[1], rt[0])
        lhs = sp.hankel1(m, k * math.hypot(*rs)) * np.exp(1j * m * ths)
        rhs = np.sum(sp.hankel1(m - ps, k * Ld) * np.exp(1j * (m - ps) * al) * sp.jv(ps, k * math.hypot(*rt)) * np.exp(1j * ps * tht))
        worst = max(worst, abs(lhs - rhs) / abs(lhs))
        lhs = sp.kv(m, k * math.hypot(*rs)) * np.exp(1j * m * ths)
        rhs = np.sum((-1.0) ** ps * sp.kv(m - ps, k * Ld) * np.exp(1j * (m - ps) * al) * sp.iv(ps, k * math.hypot(*rt)) * np.exp(1j * ps * tht))
        worst = max(worst, abs(lhs - rhs) / abs(lhs))
    print('check 1a: Graf addition theorems (H and K) at a test point: max rel error %.1e' % worst)
    assert worst < 1e-12
    return worst


def check_isolated(geo, N, M, Q):
    """No neighbours: A, B, X (β = 0) equal truncated_cylinder_emm.coefficients at the same N."""
    worst = hk = 0
    for ka in (0.5, 1.5):
        nu = nu_of_ka(geo, ka)
        iso = Isolated(geo, nu, N, M, Q)
        sol = ArraySolution(iso, [(0.0, 0.0)], [0.0])
        c = emm.coefficients(geo, nu, N)
        w = iso.omega
        pairs = [('A11', sol.A[0, 0]), ('A33', sol.A[2, 2]), ('A15', sol.A[0, 4]), ('A55', sol.A[4, 4]),
                 ('B11', sol.Bd[0, 0]), ('B33', sol.Bd[2, 2]), ('B15', sol.Bd[0, 4]), ('B55', sol.Bd[4, 4]),
                 ('A22', sol.A[1, 1], 'A11'), ('A44', sol.A[3, 3], 'A55'), ('B24', -sol.Bd[1, 3], 'B15')]
        for p in pairs:
            ref = c[p[2] if len(p) > 2 else p[0]]
            worst = max(worst, abs(p[1] - ref) / abs(ref))
        for i, name in ((0, 'X1'), (2, 'X3'), (4, 'X5')):
            worst = max(worst, abs(sol.X[i, 0] - c[name]) / abs(c[name]))
            hk = max(hk, abs(sol.XH[i, 0] - c[name]) / abs(c[name]))
    print('check 1b: one cylinder through the array machinery = truncated_cylinder_emm.py (N = %d): '
          'A, B, X max rel difference %.1e (Haskind from the radiated waves: %.1e)' % (N, worst, hk))
    assert worst < 1e-12
    return worst


def emm_table(geo, ka):
    """The row of tests/data/truncated_cylinder_emm.csv for this geometry and ka."""
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'data', 'truncated_cylinder_emm.csv')
    cols = None
    for line in open(path):
        if line.startswith('#'):
            continue
        f = line.strip().split(',')
        if cols is None:
            cols = f
            continue
        v = dict(zip(cols, f))
        if (float(v['a']), float(v['T']), float(v['d'])) == (geo.a, geo.T, geo.d) and abs(float(v['ka']) - ka) < 1e-9:
            out = {q: float(v[q]) for q in emm.QUANTITIES}
            for x in ('X1', 'X3', 'X5'):
                out[x] = complex(float(v[x + '_re']), float(v[x + '_im']))
            return out
    raise KeyError(ka)


def check_large_spacing(geo, N, M, Q):
    """Two cylinders ℓ apart along x: the interaction terms decay like (kℓ)^{-1/2} and the
    isolated values (tests/data/truncated_cylinder_emm.csv) are recovered."""
    print('check 1c: two cylinders at spacing l (along x), beta = 0: interaction terms x sqrt(kl)')
    print('%5s %9s %14s %14s %14s %14s' % ('ka', 'l/a', '|dX1(0)|sqrt', '|dX1(1)|sqrt', '|F12_11|sqrt', '|dF11| kl'))
    out = {}
    for ka in (0.5, 1.0):
        nu = nu_of_ka(geo, ka)
        iso = Isolated(geo, nu, N, M, Q)
        k0 = iso.k0
        single = ArraySolution(iso, [(0.0, 0.0)], [0.0])
        Fi = single.iso.omega**2 * single.A + 1j * single.iso.omega * single.Bd
        rows = []
        for ell in (100.0, 400.0, 1600.0, 6400.0):
            sol = ArraySolution(iso, [(-ell / 2, 0.0), (ell / 2, 0.0)], [0.0])
            F = iso.omega**2 * sol.A + 1j * iso.omega * sol.Bd
            s = math.sqrt(k0 * ell)
            dX0 = abs(sol.X[0, 0] - single.X[0, 0] * np.exp(-1j * k0 * ell / 2)) * s
            dX1 = abs(sol.X[6, 0] - single.X[0, 0] * np.exp(1j * k0 * ell / 2)) * s
            F12 = abs(F[0, 6]) * s
            dF = np.max(np.abs(F[:6, :6] - Fi[:6, :6])) * k0 * ell
            # all self terms and X against the isolated values
            dev = max(matrix_error(sol.A[:6, :6], single.A[:6, :6]), matrix_error(sol.Bd[:6, :6], single.Bd[:6, :6]))
            rows.append((ell, dX0, dX1, F12, dF, dev))
            print('%5.2f %9.0f %14.6e %14.6e %14.6e %14.6e   self A,B vs isolated %.1e' % (ka, ell, dX0, dX1, F12, dF, dev))
        # (kl)^{1/2}-scaled terms settle: ratio of the last two within 5 %
        for col in (1, 2, 3):
            r = rows[-1][col] / rows[-2][col]
            assert abs(r - 1) < 0.05, ('interaction not decaying like (kl)^-1/2', ka, col, r)
        # the self terms approach the isolated cylinder like 1/(kl): |dF| kl settles
        r = rows[-1][4] / rows[-2][4]
        assert abs(r - 1) < 0.05, ('self terms not decaying like 1/(kl)', ka, r)
        # against the single-cylinder table (tests/data/truncated_cylinder_emm.csv, N = 800) at l = 6400a
        tab = emm_table(geo, ka)
        w = iso.omega
        got = dict(A11=sol.A[0, 0], B11=sol.Bd[0, 0] / w, A33=sol.A[2, 2], B33=sol.Bd[2, 2] / w,
                   A55=sol.A[4, 4], B55=sol.Bd[4, 4] / w, A15=sol.A[0, 4], B15=sol.Bd[0, 4] / w,
                   X1=sol.X[6, 0] * np.exp(-1j * k0 * ell / 2), X3=sol.X[8, 0] * np.exp(-1j * k0 * ell / 2),
                   X5=sol.X[10, 0] * np.exp(-1j * k0 * ell / 2))
        errs = {q: abs(v - tab[q]) / abs(tab[q]) for q, v in got.items()}
        print('   ka %.1f, l = 6400a, downstream cylinder against truncated_cylinder_emm.csv: ' % ka
              + ', '.join('%s %.1e' % (q, e) for q, e in errs.items()))
        out[ka] = (rows, max(errs.values()))
        assert max(errs.values()) < 5e-3
    print('   (kl)^{1/2}|dX| and (kl)^{1/2}|F12| settle (change < 5 %% from l = 1600 to 6400), the self terms '
          'approach the isolated ones like 1/(kl) (|dF| kl settles); at l = 6400a the table is reproduced to %.1e'
          % max(out[k][1] for k in out))
    return out


def identities(sol, a):
    """Reciprocity, Haskind and the energy relation (the headings must cover 0..2π uniformly)."""
    A, B, X, XH = nondim(sol, a)
    act = active(sol.nb)
    A, B = A[np.ix_(act, act)], B[np.ix_(act, act)]
    X, XH = X[act], XH[act]
    recA = np.max(np.abs(A - A.T)) / np.max(np.abs(A))
    recB = np.max(np.abs(B - B.T)) / np.max(np.abs(B))
    # Haskind against direct, relative to max(|X|, 1 % of the largest |X| of the heading)
    hk = 0
    for h in range(X.shape[1]):
        hk = max(hk, matrix_error(XH[:, h], X[:, h]))
    # energy: B_ij (dimensional) = k/(8πρgCg) ∫ X_i X_j* dβ (same nondimensionalisation: B/ω a^p ↔ X/a^q)
    iso = sol.iso
    k0, d, w = iso.k0, iso.geo.d, iso.omega
    Cg = (w / k0) * 0.5 * (1 + 2 * k0 * d / math.sinh(2 * k0 * d))
    nh = X.shape[1]
    Xd = sol.X[act]
    Be = (k0 / (8 * math.pi * RHO * G * Cg)) * (2 * math.pi / nh) * (Xd @ Xd.conj().T)
    Bdim = sol.Bd[np.ix_(act, act)]
    en = np.max(np.abs(Be - Bdim)) / np.max(np.abs(Bdim))
    return recA, recB, hk, en


# ---------------------------------------------------------------- main
def main():
    quick = '--quick' in sys.argv
    here = os.path.dirname(os.path.abspath(__file__))
    out_csv = os.path.join(here, '..', 'data', 'truncated_cylinder_array_ky.csv')
    geo = emm.Geometry(1.0, 1.0, 3.0)
    a = geo.a
    N = 200 if quick else 800
    M, Q = 14, 10
    t0 = time.time()
    check_graf()
    check_isolated(geo, N, M, Q)
    check_large_spacing(geo, 200 if quick else 400, M, Q)
    configs = configurations()

    # ---------------- convergence in M, Q and N (ka = 0.5, 1.0, 2.0; both configurations)
    print('\nconvergence: max relative change of A, B, X (floors 1 %% of the largest entry) against (N, M, Q) = (%d, %d, %d)' % (N, M, Q))
    heads3 = [0.0, math.pi / 6, math.pi / 2]
    conv = {}
    for ka in (0.5, 1.0, 2.0):
        nu = nu_of_ka(geo, ka)
        ref_iso = Isolated(geo, nu, N, M, Q)
        refs = {c: ArraySolution(ref_iso, cen, heads3) for c, (_, cen) in configs.items()}
        for label, (n_, m_, q_) in (('M-4', (N, M - 4, Q)), ('M-6', (N, M - 6, Q)), ('Q/2', (N, M, Q // 2)),
                                    ('Q=2', (N, M, 2)), ('N/2', (N // 2, M, Q))):
            iso = Isolated(geo, nu, n_, m_, q_)
            for c, (_, cen) in configs.items():
                s = ArraySolution(iso, cen, heads3)
                r = refs[c]
                e = max(matrix_error(s.A, r.A), matrix_error(s.Bd, r.Bd),
                        max(matrix_error(s.X[:, h], r.X[:, h]) for h in range(3)))
                conv[(ka, c, label)] = e
                print('  ka %.1f config %d %-4s (N %d, M %d, Q %d): %.1e' % (ka, c, label, n_, m_, q_, e), flush=True)
    conv_M = max(v for (k, c, l), v in conv.items() if l == 'M-4')
    conv_Q = max(v for (k, c, l), v in conv.items() if l == 'Q/2')
    conv_N = max(v for (k, c, l), v in conv.items() if l == 'N/2')

    # ---------------- the sweep, with the identities at every ka
    kas = [round(0.2 + 0.1 * j, 4) for j in range(19)] if not quick else [0.5, 1.0, 2.0]
    nh = 72
    heads_all = [2 * math.pi * j / nh for j in range(nh)]
    out_heads = [0.0, 30.0, 90.0]
    out_idx = [int(round(b / 360 * nh)) for b in out_heads]
    worst = dict(recA=0, recB=0, haskind=0, energy=0)
    rows = []
    print('\nsweep: reciprocity (A, B), Haskind vs direct X, energy relation (72 headings)')
    for ka in kas:
        nu = nu_of_ka(geo, ka)
        iso = Isolated(geo, nu, N, M, Q)
        for c, (name, cen) in configs.items():
            sol = ArraySolution(iso, cen, heads_all)
            recA, recB, hk, en = identities(sol, a)
            for k_, v in zip(('recA', 'recB', 'haskind', 'energy'), (recA, recB, hk, en)):
                worst[k_] = max(worst[k_], v)
            print('  ka %.1f %-8s recip A %.1e B %.1e  Haskind %.1e  energy %.1e' % (ka, name, recA, recB, hk, en), flush=True)
            A, B, X, _ = nondim(sol, a)
            nb = sol.nb
            for gi in range(5 * nb):
                for gj in range(gi, 5 * nb):
                    bi, i = divmod(gi, 5)
                    bj, j = divmod(gj, 5)
                    I, J = 6 * bi + i, 6 * bj + j
                    rows.append((c, nb, ka, nu * a, 0, bi, i + 1, bj, j + 1, -1, A[I, J], 0.0))
                    rows.append((c, nb, ka, nu * a, 1, bi, i + 1, bj, j + 1, -1, B[I, J], 0.0))
            for hd, hi in zip(out_heads, out_idx):
                for b in range(nb):
                    for i in range(5):
                        x = X[6 * b + i, hi]
                        rows.append((c, nb, ka, nu * a, 2, b, i + 1, -1, -1, hd, x.real, x.imag))
    print('\nworst over the sweep: reciprocity A %.1e, B %.1e; Haskind %.1e; energy %.1e'
          % (worst['recA'], worst['recB'], worst['haskind'], worst['energy']))
    assert worst['recA'] < 1e-6 and worst['recB'] < 1e-6, 'reciprocity'
    assert worst['haskind'] < 1e-4, 'Haskind'
    assert worst['energy'] < 1e-6, 'energy relation'

    cen_txt = '; '.join('config %d (%s): ' % (c, n) + ' '.join('(%.17g, %.17g)' % p for p in cen)
                        for c, (n, cen) in configs.items())
    lines = [
        '# Arrays of floating truncated vertical cylinders, finite depth: Kagemoto & Yue (1986) interaction theory',
        '# on Yeung (1981) eigenfunction matching; tests/reference/truncated_cylinder_array_ky.py. rho = g = 1.',
        '# Geometry: radius a = 1, draft T = 1, depth d = 3 (as truncated_cylinder_emm.csv "deep"); centre spacing 4.',
        '# Centres: ' + cen_txt + '.',
        '# Config 2 (equilateral triangle, side 4) is our choice: the dimensions in Kagemoto & Yue\'s figure of three',
        '# floating cylinders are not readable.',
        '# Truncation: |m| <= M = %d angular orders, Q = %d evanescent modes in the interaction; N = %d exterior' % (M, Q, N),
        '# (and N h/d interior) modes in each single-cylinder matching. Convergence estimate (max relative change of',
        '# A, B, X against the table, floor 1 %% of the largest entry; ka = 0.5, 1, 2): M - 4: %.1e, Q/2: %.1e, N/2: %.1e.' % (conv_M, conv_Q, conv_N),
        '# Checks (script): reciprocity %.1e; Haskind vs direct X %.1e; energy relation (72 headings) %.1e.'
        % (max(worst['recA'], worst['recB']), worst['haskind'], worst['energy']),
        '# Columns: kind 0 = A_ij/(rho a^p), 1 = B_ij/(rho omega a^p) (p = 3 + number of rotational modes of i, j),',
        '# for i = (body, mode) <= j = (body2, mode2) in the order body*5 + mode (the matrices are symmetric);',
        '# kind 2 = X/(rho g A a^q) (q = 2 forces, 3 moments) on (body, mode) for heading_deg (re, im; phase referred',
        '# to the origin, phi0 as docs/theory.md). Modes 1 surge 2 sway 3 heave 4 roll 5 pitch, rotations about (x_b, y_b, 0);',
        '# yaw (6) is zero. Conventions: e^{-i omega t}, F_ij = omega^2 A_ij + i omega B_ij, X_i = -i omega rho int (phi0+phi7) n_i dS.',
        'config,n_bodies,ka,nu_a,kind,body,mode,body2,mode2,heading_deg,re,im',
    ]
    for r in rows:
        lines.append('%d,%d,%.10g,%.17g,%d,%d,%d,%d,%d,%.10g,%.12g,%.12g' % r)
    if not quick:
        with open(out_csv, 'w') as f:
            f.write('\n'.join(lines) + '\n')
        print('wrote', out_csv, len(rows), 'rows')
    print('total %.0f s' % (time.time() - t0))


if __name__ == '__main__':
    main()
