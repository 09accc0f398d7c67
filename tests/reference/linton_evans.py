#!/usr/bin/python3
"""Exact linear diffraction by an array of N bottom-mounted, surface-piercing vertical circular
cylinders in water of depth d (Spring & Monkmeyer 1974; Linton & Evans 1990, J. Fluid Mech. 215,
"The interaction of waves with arrays of vertical circular cylinders"): surge and sway forces and
the roll and pitch overturning moments on each cylinder.

Conventions of cfebi (docs/theory.md (conventions), derivation in docs/theory.md "Arrays of bottom-mounted
cylinders"): e^{-i omega t}, outgoing H_n = H_n^(1), unit-amplitude incident wave of heading beta
    phi0 = -(i g/omega) f(z) e^{i k (x cos beta + y sin beta)},  f = cosh k(z+d)/cosh kd,
and, since the cylinders span the whole depth, phi = -(i g/omega) f(z) psi(x, y) with psi a 2-D
Helmholtz field, d psi/d r_j = 0 on r_j = a_j. Around cylinder j (centre c_j, polar r_j, theta_j)
    psi_s = sum_j sum_n A_n^j Z_n^j H_n(k r_j) e^{i n theta_j},  Z_n^j = J_n'(k a_j)/H_n'(k a_j),
Graf's addition theorem (|x - c_j| < |c_j - c_l|; R_lj, alpha_lj the polar form of c_j - c_l)
    H_n(k r_l) e^{i n theta_l} = sum_m H_{n-m}(k R_lj) e^{i (n-m) alpha_lj} J_m(k r_j) e^{i m theta_j}
and the boundary condition on cylinder j give, for every j and |m| <= M,
    A_m^j + sum_{l != j} sum_n Z_n^l H_{n-m}(k R_lj) e^{i (n-m) alpha_lj} A_n^l = -I_j i^m e^{-i m beta},
I_j = e^{i k (x_j cos beta + y_j sin beta)}. On r_j = a_j (Wronskian J_m' H_m - J_m H_m' = -2i/(pi k a))
    psi = -(2i/(pi k a_j)) sum_m A_m^j e^{i m theta_j} / H_m'(k a_j),
and with X_i = -i omega rho \int phi n_i dS (n out of the body), moments about (x_j, y_j, -d):
    X_surge = 2 i rho g tanh(kd) (A_1 - A_-1) / (k^2 H_1'(k a_j))   (a_j cancels)
    X_sway  = -2 rho g tanh(kd) (A_1 + A_-1) / (k^2 H_1'(k a_j))
    X_roll  = -X_sway * m_z / f_z,  X_pitch = X_surge * m_z / f_z,
f_z = \int_{-d}^0 f dz = tanh(kd)/k, m_z = \int_{-d}^0 (z+d) f dz = (kd sinh kd + 1 - cosh kd)/(k^2 cosh kd).
Heave and yaw vanish exactly (vertical walls; the normal of a circle passes through its axis).

Solved in double precision (scipy Bessel functions; the linear system by LU), truncation |n| <= M
with M raised in steps of 2 until every force moves by less than 1e-13 of the largest. Checks
(assertions; the script fails if one does not hold):
  1. N = 1 reproduces MacCamy & Fuchs (tests/reference/maccamy_fuchs.py, 40-digit mpmath) to 1e-12;
  2. the boundary condition d psi/d r_j = 0, evaluated on every cylinder from the cylinders' own
     Hankel series (no addition theorem), holds to 1e-10 with M + 10 terms (checks Graf's
     theorem and its signs; the pointwise field converges more slowly than the forces, which
     need only m = +-1);
  3. energy conservation (2-D optical theorem of the far-field pattern D(theta),
     psi_s ~ sqrt(2/(pi k r)) e^{i(kr - pi/4)} D(theta)):  \int |D|^2 dtheta = -2 pi Re D(beta);
  4. mirror symmetry: the pair reflected in x = 0 swaps its cylinders and maps beta -> pi - beta
     (surge, pitch change sign; sway, roll do not); the square reflected in y = x maps
     beta -> pi/2 - beta and swaps surge with sway (roll with -pitch);
  5. two cylinders far apart: each force, divided by the incident phase I_j, tends to the single
     cylinder's like (kR)^{-1/2};
  6. an independent evaluation with mpmath Bessel functions and mpmath's solver (30 digits) of
     one two-cylinder case agrees to 1e-12.

Configurations (radius a = 1 = rho = g, so X is X/(rho g A a^2) for forces and
X/(rho g A a^3) for moments):
  config 1: two cylinders at (-2, 0), (2, 0)   (centre distance 4a; boxes 3a x 3a 1a apart);
  config 2: four cylinders at (+-2, +-2), in the order (2,2), (-2,2), (-2,-2), (2,-2);
d/a in {1, 2}; headings 0 and pi/6; ka = j/10, j = 2, ..., 22 (each the double nearest j/10,
written with repr so that the C++ test reads the same double).
Writes tests/data/linton_evans.csv: config, n_cyl, d_over_a, ka, nu_a, heading, cyl, x, y,
surge_re, surge_im, sway_re, sway_im, roll_re, roll_im, pitch_re, pitch_im, and alone_surge_*,
alone_sway_*: the same cylinder at the same place without the others (MacCamy & Fuchs with the
incident phase I_j), to measure how much the array changes the forces (17 digits).
Run: /usr/bin/python3 tests/reference/linton_evans.py          (prints the table of |X|)
"""
import math
import os
import sys

import mpmath as mp
import numpy as np
from scipy import special as sp

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, here)
import maccamy_fuchs  # noqa: E402  (the 40-digit single-cylinder closed form)

out = os.path.join(here, "..", "data", "linton_evans.csv")

CONFIGS = {
    1: [(-2.0, 0.0), (2.0, 0.0)],
    2: [(2.0, 2.0), (-2.0, 2.0), (-2.0, -2.0), (2.0, -2.0)],
}
DEPTHS = (1.0, 2.0)
HEADINGS = (0.0, math.pi / 6)
KAS = [j / 10 for j in range(2, 23)]


def hankel(n, x):
    return sp.hankel1(n, x)


def hankel_prime(n, x):
    return sp.h1vp(n, x)


def solve_coefficients(k, centres, radii, beta, M):
    """A_n^j, n = -M..M, as an array [j, n + M]."""
    N = len(centres)
    ns = np.arange(-M, M + 1)
    size = 2 * M + 1
    Z = [sp.jvp(ns, k * a) / hankel_prime(ns, k * a) for a in radii]
    S = np.eye(N * size, dtype=complex)
    rhs = np.empty(N * size, dtype=complex)
    for j, (xj, yj) in enumerate(centres):
        phase = np.exp(1j * k * (xj * math.cos(beta) + yj * math.sin(beta)))
        rhs[j * size:(j + 1) * size] = -phase * (1j ** ns) * np.exp(-1j * ns * beta)
        for l, (xl, yl) in enumerate(centres):
            if l == j:
                continue
            R = math.hypot(xj - xl, yj - yl)
            alpha = math.atan2(yj - yl, xj - xl)  # c_j - c_l
            nm = ns[None, :] - ns[:, None]        # n - m: row m, column n
            block = hankel(nm, k * R) * np.exp(1j * nm * alpha) * Z[l][None, :]
            S[j * size:(j + 1) * size, l * size:(l + 1) * size] = block
    # Diagonal scaling s_m = (ka/2)^|m| / |m|! (about |J_m(ka)|): unknowns s_n A_n^j, rows times
    # s_m. A_m^j grows like 1/s_m (the other cylinders' fields, expanded about c_j) and the
    # entries Z_n H_{n-m} span hundreds of decades; scaled, they fall like (2a/R)^{|m|+|n|}
    # and the double-precision LU settles to 1e-14 instead of drifting away as M grows.
    a_max = max(radii)
    scale = np.tile([(k * a_max / 2) ** abs(n) / math.factorial(abs(n)) for n in ns], N)
    v = np.linalg.solve(S * scale[:, None] / scale[None, :], rhs * scale)
    A = v / scale
    return A.reshape(N, size), Z


def depth_factors(k, d):
    fz = math.tanh(k * d) / k
    mz = (k * d * math.sinh(k * d) + 1 - math.cosh(k * d)) / (k * k * math.cosh(k * d))
    return fz, mz


def forces_from_coefficients(k, d, radii, A, M):
    """Rows per cylinder: (surge, sway, roll, pitch), rho = g = 1."""
    fz, mz = depth_factors(k, d)
    out = []
    for j, a in enumerate(radii):
        hp = hankel_prime(1, k * a)
        a1, am1 = A[j, M + 1], A[j, M - 1]
        # X = -i omega rho (-(i g/omega)) a f_z \int psi n dtheta = -rho g a f_z \int psi n dtheta,
        # \int psi cos = -(2i/(k a H1'))(A_1 - A_-1), \int psi sin = (2/(k a H1'))(A_1 + A_-1)
        surge = -a * fz * (-(2j / (k * a * hp)) * (a1 - am1))
        sway = -a * fz * ((2 / (k * a * hp)) * (a1 + am1))
        out.append((surge, sway, -sway * mz / fz, surge * mz / fz))
    return np.array(out)


def solve(k, d, centres, beta, radii=None, tol=1e-13, M0=4):
    """Forces converged in the truncation: raise M by 2 until the change is < tol of the largest."""
    radii = radii or [1.0] * len(centres)
    M = M0
    A, _ = solve_coefficients(k, centres, radii, beta, M)
    X = forces_from_coefficients(k, d, radii, A, M)
    while True:
        M2 = M + 2
        A2, Z2 = solve_coefficients(k, centres, radii, beta, M2)
        X2 = forces_from_coefficients(k, d, radii, A2, M2)
        change = np.abs(X2 - X).max() / np.abs(X2).max()
        M, A, X = M2, A2, X2
        if change < tol:
            return X, A, M, change
        assert M < 50, "truncation did not settle"


# ------------------------------------------------------------------------------------------------
# checks


def check_maccamy_fuchs():
    worst = 0.0
    for d in (1, 5):
        for ka in (0.1, 0.5, 1.0, 2.0, 2.5):
            _, fx, my = maccamy_fuchs.forces(d, ka)
            X, _, _, _ = solve(ka, d, [(0.0, 0.0)], 0.0)
            worst = max(worst, abs(X[0, 0] - complex(fx)) / abs(complex(fx)),
                        abs(X[0, 3] - complex(my)) / abs(complex(my)), abs(X[0, 1]) / abs(complex(fx)))
            # heading pi/2: sway takes the surge force, roll = -(pitch)
            Xb, _, _, _ = solve(ka, d, [(0.0, 0.0)], math.pi / 2)
            worst = max(worst, abs(Xb[0, 1] - complex(fx)) / abs(complex(fx)),
                        abs(Xb[0, 2] + complex(my)) / abs(complex(my)))
    assert worst < 1e-12, worst
    return worst


def normal_derivative_residual(k, centres, beta, A, Z, M, radii):
    """max |d psi/d r_j| on r_j = a_j from the series of every cylinder, over k (max |d psi0/dr|)."""
    ns = np.arange(-M, M + 1)
    worst = 0.0
    for j, (xj, yj) in enumerate(centres):
        a = radii[j]
        for t in np.linspace(0, 2 * math.pi, 37)[:-1]:
            x, y = xj + a * math.cos(t), yj + a * math.sin(t)
            er = np.array([math.cos(t), math.sin(t)])
            # incident gradient
            inc = np.exp(1j * k * (x * math.cos(beta) + y * math.sin(beta)))
            grad = 1j * k * inc * np.array([math.cos(beta), math.sin(beta)])
            for l, (xl, yl) in enumerate(centres):
                r = math.hypot(x - xl, y - yl)
                th = math.atan2(y - yl, x - xl)
                c = A[l] * Z[l]
                e = np.exp(1j * ns * th)
                dr = np.sum(c * k * hankel_prime(ns, k * r) * e)
                dth = np.sum(c * hankel(ns, k * r) * 1j * ns * e) / r
                grad = grad + dr * np.array([math.cos(th), math.sin(th)]) + dth * np.array([-math.sin(th), math.cos(th)])
            worst = max(worst, abs(grad @ er) / k)
    return worst


def optical_theorem_error(k, centres, beta, A, Z, M):
    ns = np.arange(-M, M + 1)
    thetas = np.linspace(0, 2 * math.pi, 256, endpoint=False)

    def D(t):
        s = 0j
        for l, (xl, yl) in enumerate(centres):
            s += np.sum(A[l] * Z[l] * (-1j) ** ns * np.exp(1j * ns * t)) * np.exp(-1j * k * (xl * math.cos(t) + yl * math.sin(t)))
        return s

    integral = 2 * math.pi * np.mean([abs(D(t)) ** 2 for t in thetas])
    rhs = -2 * math.pi * D(beta).real
    return abs(integral - rhs) / integral


def check_field_identities():
    worst_bc = worst_energy = 0.0
    for cfg, centres in CONFIGS.items():
        for ka in (0.2, 1.0, 2.0):
            for beta in HEADINGS:
                radii = [1.0] * len(centres)
                _, _, M, _ = solve(ka, 1.0, centres, beta)
                # the forces need only m = +-1, the pointwise field every m: 10 more terms
                M += 10
                A, Z = solve_coefficients(ka, centres, radii, beta, M)
                worst_bc = max(worst_bc, normal_derivative_residual(ka, centres, beta, A, Z, M, radii))
                worst_energy = max(worst_energy, optical_theorem_error(ka, centres, beta, A, Z, M))
    # an unequal, irregular triple as well (Graf's theorem in every direction)
    centres = [(0.0, 0.0), (3.1, 1.2), (-1.7, 3.9)]
    radii = [1.0, 0.6, 1.3]
    for ka in (0.4, 1.7):
        _, _, M, _ = solve(ka, 1.0, centres, 0.7, radii)
        M += 10
        A, Z = solve_coefficients(ka, centres, radii, 0.7, M)
        worst_bc = max(worst_bc, normal_derivative_residual(ka, centres, 0.7, A, Z, M, radii))
        worst_energy = max(worst_energy, optical_theorem_error(ka, centres, 0.7, A, Z, M))
    assert worst_bc < 1e-10, worst_bc
    assert worst_energy < 1e-11, worst_energy
    return worst_bc, worst_energy


def check_mirror_symmetry():
    worst = 0.0
    pair = CONFIGS[1]
    for ka in (0.3, 1.1, 1.9):
        for beta in (0.0, math.pi / 6, 1.0):
            X, _, _, _ = solve(ka, 1.0, pair, beta)
            Y, _, _, _ = solve(ka, 1.0, pair, math.pi - beta)
            # x -> -x: cylinder 0 <-> 1; surge, pitch flip; sway, roll unchanged
            for j in (0, 1):
                mirrored = Y[1 - j] * np.array([-1, 1, 1, -1])
                worst = max(worst, np.abs(X[j] - mirrored).max() / np.abs(X).max())
    square = CONFIGS[2]
    for ka in (0.3, 1.1, 1.9):
        for beta in (0.0, math.pi / 6):
            X, _, _, _ = solve(ka, 1.0, square, beta)
            Y, _, _, _ = solve(ka, 1.0, square, math.pi / 2 - beta)
            # y = x reflection: (2,2) and (-2,-2) fixed, (-2,2) <-> (2,-2); (X1, X2) -> (X2, X1),
            # roll = -(m/f) sway, pitch = (m/f) surge -> (roll, pitch) -> (-pitch, -roll)
            image = {0: 0, 1: 3, 2: 2, 3: 1}
            for j in range(4):
                y = Y[image[j]]
                mirrored = np.array([y[1], y[0], -y[3], -y[2]])
                worst = max(worst, np.abs(X[j] - mirrored).max() / np.abs(X).max())
    assert worst < 1e-12, worst
    return worst


def check_far_apart():
    """|X_j / I_j - X_single| (kR)^{1/2} stays bounded while the difference falls."""
    ka, d, beta = 1.0, 1.0, math.pi / 6
    single, _, _, _ = solve(ka, d, [(0.0, 0.0)], beta)
    diffs = []
    for R in (10.0, 100.0, 1000.0):
        centres = [(0.0, 0.0), (R * math.cos(0.3), R * math.sin(0.3))]
        X, _, _, _ = solve(ka, d, centres, beta)
        diff = 0.0
        for j, (x, y) in enumerate(centres):
            phase = np.exp(1j * ka * (x * math.cos(beta) + y * math.sin(beta)))
            diff = max(diff, np.abs(X[j] / phase - single[0]).max() / np.abs(single).max())
        diffs.append((R, diff))
    for (r0, d0), (r1, d1) in zip(diffs, diffs[1:]):
        ratio = d1 / d0
        assert 0.5 * math.sqrt(r0 / r1) < ratio < 2 * math.sqrt(r0 / r1), (r0, r1, ratio)
    return diffs


def check_mpmath():
    """One pair, solved again with mpmath Bessel functions and mpmath's LU at 30 digits."""
    mp.mp.dps = 30
    k, d, beta, M = mp.mpf(1.3), mp.mpf(1), mp.mpf(math.pi / 6), 14
    centres = [(mp.mpf(-2), mp.mpf(0)), (mp.mpf(2), mp.mpf(0.5))]
    h = lambda n, x: mp.besselj(n, x) + 1j * mp.bessely(n, x)
    hp = lambda n, x: mp.besselj(n, x, derivative=1) + 1j * mp.bessely(n, x, derivative=1)
    ns = range(-M, M + 1)
    size = 2 * M + 1
    Z = {n: mp.besselj(n, k, derivative=1) / hp(n, k) for n in ns}
    S = mp.eye(2 * size)
    rhs = mp.matrix(2 * size, 1)
    for j, (xj, yj) in enumerate(centres):
        ph = mp.exp(1j * k * (xj * mp.cos(beta) + yj * mp.sin(beta)))
        l = 1 - j
        xl, yl = centres[l]
        R = mp.hypot(xj - xl, yj - yl)
        alpha = mp.atan2(yj - yl, xj - xl)
        for im, m in enumerate(ns):
            rhs[j * size + im] = -ph * mp.mpc(0, 1) ** m * mp.exp(-1j * m * beta)
            for i_n, n in enumerate(ns):
                S[j * size + im, l * size + i_n] = Z[n] * h(n - m, k * R) * mp.exp(1j * (n - m) * alpha)
    A = mp.lu_solve(S, rhs)
    fz = mp.tanh(k * d) / k
    worst = 0.0
    X, _, _, _ = solve(float(k), 1.0, [(-2.0, 0.0), (2.0, 0.5)], math.pi / 6)
    for j in range(2):
        a1, am1 = A[j * size + M + 1], A[j * size + M - 1]
        surge = -fz * (-(2j / (k * hp(1, k))) * (a1 - am1))
        sway = -fz * ((2 / (k * hp(1, k))) * (a1 + am1))
        worst = max(worst, abs(complex(surge) - X[j, 0]) / abs(X).max(), abs(complex(sway) - X[j, 1]) / abs(X).max())
    assert worst < 1e-12, worst
    return worst


def main():
    print("checks:")
    print(f"  N = 1 against MacCamy & Fuchs (40 digits): {check_maccamy_fuchs():.1e}")
    bc, en = check_field_identities()
    print(f"  boundary condition on the cylinders (no addition theorem): {bc:.1e}; optical theorem: {en:.1e}")
    print(f"  mirror symmetry (pair in x = 0, square in y = x): {check_mirror_symmetry():.1e}")
    print("  far apart, max |X_j/I_j - X_single|/max|X_single|: " +
          ", ".join(f"R = {R:g}: {e:.2e}" for R, e in check_far_apart()))
    print(f"  mpmath (30 digits) against the double-precision solve: {check_mpmath():.1e}")

    rows = []
    largest_m = 0
    worst_change = 0.0
    for cfg, centres in CONFIGS.items():
        for d in DEPTHS:
            for ka in KAS:
                nu = ka * math.tanh(ka * d)
                for beta in HEADINGS:
                    X, _, M, change = solve(ka, d, centres, beta)
                    largest_m, worst_change = max(largest_m, M), max(worst_change, change)
                    for j, (x, y) in enumerate(centres):
                        alone, _, _, _ = solve(ka, d, [(x, y)], beta)
                        rows.append((cfg, len(centres), d, ka, nu, beta, j, x, y, *X[j], alone[0, 0], alone[0, 1]))
    print(f"truncation: M <= {largest_m}, last change {worst_change:.1e} of the largest force")
    print("config n d/a ka heading cyl |surge| |sway| |roll| |pitch|")
    for r in rows:
        print(f"{r[0]} {r[1]} {r[2]:g} {r[3]:g} {r[5]:.4f} {r[6]} " + " ".join(f"{abs(v):.6f}" for v in r[9:13]))
    with open(out, "w") as f:
        f.write("config,n_cyl,d_over_a,ka,nu_a,heading,cyl,x,y,surge_re,surge_im,sway_re,sway_im,"
                "roll_re,roll_im,pitch_re,pitch_im,alone_surge_re,alone_surge_im,alone_sway_re,alone_sway_im\n")
        for r in rows:
            fields = [repr(v) for v in r[:9]]
            for v in r[9:]:
                fields += [f"{v.real:.17g}", f"{v.imag:.17g}"]
            f.write(",".join(fields) + "\n")
    print("wrote", out, len(rows), "rows")


if __name__ == "__main__":
    main()
