#!/usr/bin/python3
"""Added mass and damping per unit length of a floating rectangular section in water of finite depth,
sway, heave and roll, by eigenfunction matching (the classical method of e.g. Black & Mei 1970 and
Yeung's matching for the truncated cylinder, written here for the 2D rectangle from the equations below).

Section |x| <= c, -T <= z <= 0 (draft T), seabed z = -d, h' = d - T the gap under the body. z up,
time factor e^{-i omega t}, nu = omega^2/g, k the root of nu = k tanh kd, kappa_m (m >= 1) the roots of
nu = -kappa tan(kappa d). Potentials per unit velocity (d phi/dn^B = n^B_j, n^B out of the body):
  sway  n = (1, 0): d phi/dx = 1 on x = +-c (-T < z < 0), d phi/dz = 0 on the bottom      (odd in x)
  heave n = (0, 1): d phi/dz = 1 on z = -T (|x| < c)                                      (even in x)
  roll  about (0, z_r), n_3 = (z - z_r) n_x - x n_z: d phi/dx = z - z_r on x = +-c,
        d phi/dz = -x on z = -T                                                            (odd in x)
Exterior x > c: phi = sum_m a_m Z_m(z) E_m(x), Z_0 = cosh k(z+d)/N_0, Z_m = cos kappa_m (z+d)/N_m
(orthonormal on (-d, 0)), E_0 = e^{ik(x-c)}, E_m = e^{-kappa_m (x-c)}.
Under the body 0 < x < c, -d < z < -T: phi = phi_p + b_0 P_0(x) + sum_n b_n cos(l_n (z+d)) P_n(x), l_n = n pi/h',
  heave: phi_p = ((z+d)^2 - x^2)/(2h'), P_0 = 1, P_n = cosh(l_n x)/cosh(l_n c)
  sway:  phi_p = 0,                     P_0 = x/c, P_n = sinh(l_n x)/sinh(l_n c)
  roll:  phi_p = x^3/(6h') - x (z+d)^2/(2h'), P as for sway.
Matching at x = c: phi continuous on (-d, -T) (projected on cos(l_n (z+d)), n = 0 .. N-1), and d phi/dx
continuous on (-d, -T) and equal to the body condition on (-T, 0) (projected on Z_m, m = 0 .. M-1).
All overlap integrals are in closed form; M = N d/h' (rounded) exterior modes.

Forces: int phi n_j ds over the wetted surface, A = -rho Re, B = -omega rho Im of it (p = i omega rho phi,
force -int p n^B ds). With c = 1 and rho = g = 1 the table holds A_ij/(rho c^{2+p_i+p_j}) and
B_ij/(rho omega c^{2+p_i+p_j}) (p = 0 translations, 1 roll).

Checks (the script stops if one fails):
  1. convergence in the number of modes: N = 80, 160, 320 interior modes (M = N d/h' exterior); the
     body's corners make it algebraic and, entry by entry, not monotone (the smallest "order"
     log2(|v_160 - v_80| / |v_320 - v_160|) printed is negative for some small entries); the table
     holds N = 320, whose change from N = 160 is below 1e-4 of the largest entry (measured <= 6.4e-6);
  2. radiated energy: B_jj from the pressure equals 2 rho omega^2 C_g |a|^2 / g, a = a_0 cosh(kd)/N_0 the
     far-field amplitude of phi ~ a cosh k(z+d)/cosh kd e^{ik|x|} (both sides), to 1e-6 (it is an identity
     of the truncated system: measured 1e-13);
  3. symmetry of the sway-roll block of A and B to 1e-4 (it holds only at convergence).
Run: /usr/bin/python3 tests/reference/rectangle_emm.py > tests/data/rectangle_emm.csv
Columns: nu_c (= nu c), then A11 A13 A33 A22 B11 B13 B33 B22 with 1 = sway, 2 = heave, 3 = roll
(non-dimensional as above), for c = 1, T = 1, d = 2.5, z_r = 0.
"""
import sys
import numpy as np

C, T, D, ZR = 1.0, 1.0, 2.5, 0.0


def roots(nu, d, M):
    # k: nu = k tanh kd; kappa_m in ((m - 1/2) pi/d, m pi/d): nu = -kappa tan kappa d, by bisection + Newton
    lo, hi = 0.0, max(nu, np.sqrt(nu / d)) + 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid * np.tanh(mid * d) < nu:
            lo = mid
        else:
            hi = mid
    k = 0.5 * (lo + hi)
    kap = []
    for m in range(1, M):
        a, b = (m - 0.5) * np.pi / d + 1e-15, m * np.pi / d - 1e-15
        for _ in range(200):
            mid = 0.5 * (a + b)
            f = nu + mid * np.tan(mid * d)
            if f < 0:
                a = mid
            else:
                b = mid
        kap.append(0.5 * (a + b))
    return k, np.array(kap)


def int_cc(p, q, lo, hi, hyper_p=True):
    """int_lo^hi cosh(p s) cos(q s) ds (q may be an array), s = z + d:
    [p sinh(ps) cos(qs) + q cosh(ps) sin(qs)]/(p^2 + q^2)."""
    F = lambda s: (p * np.sinh(p * s) * np.cos(q * s) + q * np.cosh(p * s) * np.sin(q * s)) / (p * p + q * q)
    return F(hi) - F(lo)


def solve(nu, N, mode):
    hp = D - T
    M = int(round(N * D / hp))
    k, kap = roots(nu, D, M)
    # exterior modes: wavenumbers (first hyperbolic) and norms on (0, d) in s = z + d
    N0 = np.sqrt((np.sinh(2 * k * D) / (2 * k) + D) / 2)
    Nm = np.sqrt((np.sin(2 * kap * D) / (2 * kap) + D) / 2)
    ln = np.arange(N) * np.pi / hp
    # overlap L[m, n] = int_0^{h'} Z_m cos(l_n s) ds
    L = np.zeros((M, N))
    L[0, :] = int_cc(k, ln, 0, hp, True) / N0
    P, Q = np.meshgrid(kap, ln, indexing="ij")
    # kappa_m never equals l_n here (kappa_m d is not a multiple of pi for nu > 0, l_n = n pi/h')
    F = lambda s: np.sin((P - Q) * s) / (2 * (P - Q)) + np.sin((P + Q) * s) / (2 * (P + Q))
    L[1:, :] = (F(hp) - F(0)) / Nm[:, None]
    # exterior x-derivatives at x = c: E_0' = ik, E_m' = -kappa_m
    dE = np.concatenate([[1j * k], -kap])
    # interior: P_n(c) = 1, P_n'(c)
    if mode == "heave":
        dP = np.concatenate([[0.0], ln[1:] * np.tanh(ln[1:] * C)])
    else:
        dP = np.concatenate([[1.0 / C], ln[1:] / np.tanh(ln[1:] * C)])
    norm_n = np.where(np.arange(N) == 0, hp, hp / 2)
    # particular solution at x = c: value phi_p(c, s) and d phi_p/dx (c, s), s in (0, h')
    # body condition on the side, s in (h', d): g(s)
    # enough points for the highest mode on each interval (the side's Z_m oscillate like cos(kappa_M s))
    s_q, w_q = np.polynomial.legendre.leggauss(max(200, 4 * (M + N)))
    s_in = hp / 2 * (s_q + 1)
    w_in = hp / 2 * w_q
    s_side = hp + T / 2 * (s_q + 1)
    w_side = T / 2 * w_q
    if mode == "heave":
        pp = lambda s: (s**2 - C**2) / (2 * hp)
        ppx = lambda s: -C / hp + 0 * s
        g = lambda s: 0 * s
    elif mode == "sway":
        pp = lambda s: 0 * s
        ppx = lambda s: 0 * s
        g = lambda s: 1 + 0 * s
    else:
        pp = lambda s: C**3 / (6 * hp) - C * s**2 / (2 * hp)
        ppx = lambda s: C**2 / (2 * hp) - s**2 / (2 * hp)
        g = lambda s: (s - D) - ZR
    Zs_in = np.vstack([np.cosh(k * s_in) / N0] + [np.cos(kap[m] * s_in) / Nm[m] for m in range(M - 1)])
    Zs_side = np.vstack([np.cosh(k * s_side) / N0] + [np.cos(kap[m] * s_side) / Nm[m] for m in range(M - 1)])
    cos_in = np.vstack([np.cos(ln[n] * s_in) for n in range(N)])
    # unknowns a (M), b (N)
    # (i) continuity on (0, h') projected on cos(l_n s): sum_m a_m L[m, n] = int phi_p cos + b_n norm_n
    # (ii) d/dx continuity + body condition projected on Z_m: a_m dE_m = int_in (phi_p_x + sum_n b_n dP_n cos) Z_m
    #      + int_side g Z_m
    A = np.zeros((M + N, M + N), dtype=complex)
    r = np.zeros(M + N, dtype=complex)
    for n in range(N):
        A[n, :M] = L[:, n]
        A[n, M + n] = -norm_n[n]
        r[n] = np.sum(w_in * pp(s_in) * cos_in[n])
    for m in range(M):
        A[N + m, m] = dE[m]
        A[N + m, M:] = -dP * L[m, :]
        r[N + m] = np.sum(w_in * ppx(s_in) * Zs_in[m]) + np.sum(w_side * g(s_side) * Zs_side[m])
    sol = np.linalg.solve(A, r)
    a, b = sol[:M], sol[M:]
    # phi on the side x = c (s in (h', d)) and on the bottom z = -T (s = h', 0 < x < c)
    phi_side = a @ Zs_side
    x_q = C / 2 * (s_q + 1)
    w_x = C / 2 * w_q
    if mode == "heave":
        Px = np.vstack([np.ones_like(x_q)] + [np.exp(ln[n] * (x_q - C)) * (1 + np.exp(-2 * ln[n] * x_q)) / (1 + np.exp(-2 * ln[n] * C)) for n in range(1, N)])
        pb = (hp**2 - x_q**2) / (2 * hp)
    else:
        Px = np.vstack([x_q / C] + [np.exp(ln[n] * (x_q - C)) * (1 - np.exp(-2 * ln[n] * x_q)) / (1 - np.exp(-2 * ln[n] * C)) for n in range(1, N)])
        pb = x_q**3 / (6 * hp) - x_q * hp**2 / (2 * hp) if mode == "roll" else 0 * x_q
    phi_bottom = pb + (b * np.cos(ln * hp)) @ Px
    # int phi n_j ds for j = sway, heave, roll (both halves)
    ints = {}
    if mode == "heave":  # even: sway and roll integrals vanish
        ints["heave"] = -2 * np.sum(w_x * phi_bottom)
    else:  # odd
        ints["sway"] = 2 * np.sum(w_side * phi_side)
        ints["roll"] = 2 * np.sum(w_side * phi_side * ((s_side - D) - ZR)) + 2 * np.sum(w_x * phi_bottom * x_q)
    # far-field amplitude: phi -> a_0 cosh k(z+d)/N0 e^{ik(x-c)}: per side flux, B = 2 rho omega^2 C_g |a0|^2 cosh^2 kd/(N0^2 g)
    amplitude = abs(a[0]) ** 2 * np.cosh(k * D) ** 2 / N0**2
    return ints, amplitude, k


def table_row(nu, N, check_energy=False):
    out = {}
    amp = {}
    for mode in ("sway", "heave", "roll"):
        ints, amplitude, k = solve(nu, N, mode)
        for j, v in ints.items():
            out[(j, mode)] = v
        amp[mode] = amplitude
    # rho = g = 1, omega = sqrt(nu)
    omega = np.sqrt(nu)
    cg = omega / (2 * k) * (1 + 2 * k * D / np.sinh(2 * k * D))
    A = {key: -v.real for key, v in out.items()}
    B = {key: -omega * v.imag for key, v in out.items()}
    for mode in ("sway", "heave", "roll"):
        b_far = 2 * omega**2 * cg * amp[mode]  # rho = g = 1
        if check_energy and abs(B[(mode, mode)] - b_far) > 1e-6 * max(abs(b_far), 1e-3):
            sys.exit(f"energy check failed at nu = {nu}, {mode}: {B[(mode, mode)]} vs far field {b_far}")
    return A, B, omega


def main():
    nus = [0.1 * i for i in range(1, 21)]
    N = 80
    print("nu_c,A11,A13,A33,A22,B11,B13,B33,B22")
    worst_order = 99.0
    for nu in nus:
        rows = [table_row(nu, n, n == 4 * N) for n in (N, 2 * N, 4 * N)]
        keys = [("sway", "sway"), ("sway", "roll"), ("roll", "roll"), ("heave", "heave")]
        vals = []
        for res in rows:
            A, B, omega = res
            vals.append([A[k] for k in keys] + [B[k] / omega for k in keys])
        vals = np.array(vals)
        scale = np.max(np.abs(vals[2]))
        d1, d2 = np.abs(vals[1] - vals[0]), np.abs(vals[2] - vals[1])
        if np.max(d2) > 1e-4 * scale:
            sys.exit(f"not converged at nu = {nu}: changes {d2}")
        big = d1 > 1e-7 * scale
        if np.any(big):
            worst_order = min(worst_order, float(np.min(np.log2(d1[big] / np.maximum(d2[big], 1e-300)))))
        A, B, omega = rows[2]
        if abs(A[("sway", "roll")] - A[("roll", "sway")]) > 1e-4 * scale or abs(B[("sway", "roll")] - B[("roll", "sway")]) > 1e-4 * scale * omega:
            sys.exit(f"sway-roll symmetry fails at nu = {nu}: {A[('sway', 'roll')]} {A[('roll', 'sway')]}")
        print(f"{nu!r}," + ",".join(f"{v:.10g}" for v in vals[2]))
        print(f"nu={nu:.2f} changes 2N->4N max {np.max(d2) / scale:.2e}", file=sys.stderr)
    print(f"smallest log2 ratio of successive changes over the entries (not monotone): {worst_order:.2f}", file=sys.stderr)


if __name__ == "__main__":
    main()
