#!/usr/bin/python3
"""Added mass and damping per unit length of a half-immersed circular cylinder in deep water,
heave and sway, by Ursell's multipole method (F. Ursell, "On the heaving motion of a circular
cylinder on the surface of a fluid", Q. J. Mech. Appl. Math. 2 (1949) 218-231; the sway
multipoles are the antisymmetric counterparts). Implemented here from the equations below.

Coordinates: x horizontal, y = -z depth (down), polar x = r sin t, y = r cos t, t measured from the
downward vertical, the wetted half circle r = a, |t| < pi/2. K = omega^2/g, time factor e^{-i omega t}.
Free-surface condition K phi + d phi/dy = 0 on y = 0. Lengths in units of a (a = 1).

Basis (each satisfies Laplace, the free-surface condition and, for the first, radiation):
  heave (even in x)
    source  phi_s = PV int_0^inf e^{-ky} cos(kx)/(k - K) dk + pi i e^{-Ky} cos Kx
                  = Re F(w) + pi i e^{-Ky} cos Kx,   F(w) = -e^{-Kw} Ei(Kw),  w = y - i|x|
            (far field pi i e^{-Ky} e^{iK|x|}: outgoing)
    phi_m = cos(2m t)/r^{2m} + K/(2m-1) cos((2m-1) t)/r^{2m-1},  m >= 1
  sway (odd in x)
    dipole  chi_0 = d phi_s/dx   (far field -pi K sgn(x) e^{-Ky} e^{iK|x|})
    psi_m = sin((2m+1) t)/r^{2m+1} + K/(2m) sin(2m t)/r^{2m},  m >= 1
with F' = -K F - 1/w and F'' = -K F' + 1/w^2 for the derivatives. The closed form of the principal
value is checked against direct quadrature (subtracting the pole) at a few points.

Body condition for unit velocity: heave (up, +z) d phi/dr = -cos t, sway (+x) d phi/dr = sin t. It is
imposed in the least-squares sense on 0 < t < pi/2 (Gauss-Legendre in t, 4N + 32 points), N + 1 unknowns.

Forces (p = i omega rho phi per unit velocity, force on the body -int p n ds, n into the fluid):
  int phi n_j ds = 2 a int_0^{pi/2} phi n_j dt (n_z = -cos t, n_x = sin t),
  A = -rho Re int phi n_j ds,  B = -omega rho Im int phi n_j ds,
printed non-dimensionally as A/(rho pi a^2/2) and B/(rho omega pi a^2/2).

Checks (the script stops if one fails):
  1. convergence in the number of multipoles N (least squares in the body condition): the values for
     N = 32, 64, 128 give the observed order (about 3: the body meets the free surface at a right
     angle, where the potential is not analytic, so the convergence is algebraic) and the table holds
     N = 128, whose change from N = 64 is below 1e-6 (absolute, values are O(1); mostly about 5e-8);
  2. radiated energy: B from the pressure equals B from the far-field amplitude C
     (phi ~ C e^{-Ky} e^{iK|x|}: B = omega rho |C|^2 for both sides together) to 1e-7;
  3. limits: heave A -> 1 for Ka -> oo (phi = 0 on y = 0, the odd image makes a rigid full circle);
     sway A -> 1 for Ka -> 0 (rigid wall, even image; Ka = 1e-4 within 1e-3); sway A for Ka -> oo
     equals the series of the odd-image problem (phi = 0 on y = 0), computed here independently by
     Fourier series (0.405285, i.e. 4/pi^2); the Ka -> oo values are extrapolated linearly in 1/Ka
     from Ka = 40 and 80 and must be within 5e-3 (measured 1.3e-4 heave, 7.1e-4 sway).
  No published table was at hand to compare with (Ursell 1949 and Vugts 1968 give figures and few
  numbers); the checks above are independent of the method's own truncation.
Run: /usr/bin/python3 tests/reference/ursell_circle.py > tests/data/ursell_circle.csv
Columns: Ka, A33, B33, A11, B11 (non-dimensional as above; 1 = sway/x, 3 = heave/z), 12 digits.
"""
import sys
import mpmath as mp
import numpy as np

mp.mp.dps = 25


def rule(n):
    x, w = np.polynomial.legendre.leggauss(n)
    t = [mp.mpf(float(v)) * mp.pi / 4 + mp.pi / 4 for v in x]
    return t, [mp.mpf(float(v)) * mp.pi / 4 for v in w]


def source(K, x, y):
    """phi_s, its gradient (d/dx, d/dy) and the gradient of chi_0 = d phi_s/dx, x >= 0."""
    w = y - 1j * x
    F = -mp.exp(-K * w) * mp.ei(K * w)
    F1 = -K * F - 1 / w
    F2 = -K * F1 + 1 / w**2
    e = mp.exp(-K * y)
    c, s = mp.cos(K * x), mp.sin(K * x)
    phi = mp.re(F) + 1j * mp.pi * e * c
    phi_y = mp.re(F1) - 1j * mp.pi * K * e * c
    phi_x = mp.re(-1j * F1) - 1j * mp.pi * K * e * s
    chi = phi_x
    chi_y = mp.re(-1j * F2) + 1j * mp.pi * K**2 * e * s
    chi_x = mp.re(-F2) - 1j * mp.pi * K**2 * e * c
    return phi, phi_x, phi_y, chi, chi_x, chi_y


def check_principal_value(K, x, y):
    f = lambda k: mp.exp(-k * y) * mp.cos(k * x)
    # PV int_0^{2K} dk/(k - K) = 0, so the pole's part is subtracted on [0, 2K]; the oscillatory tail by quadosc
    pv = mp.quad(lambda k: (f(k) - f(K)) / (k - K), [0, K, 2 * K])
    pv += mp.quadosc(lambda k: f(k) / (k - K), [2 * K, mp.inf], omega=x) if x > 0 else mp.quad(lambda k: f(k) / (k - K), [2 * K, mp.inf])
    closed = mp.re(-mp.exp(-K * (y - 1j * x)) * mp.ei(K * (y - 1j * x)))
    if abs(pv - closed) > 1e-15 * max(1, abs(pv)):
        sys.exit(f"principal value check failed at K={K}, x={x}, y={y}: {pv} vs {closed}")


def solve(K, N, n_points):
    """Least squares in the body condition: min int_0^{pi/2} |d phi/dr - g|^2 dt over the N + 1
    coefficients (numpy, double precision; only the source's Ei in mpmath)."""
    x, w = np.polynomial.legendre.leggauss(n_points)
    t = np.pi / 4 * (x + 1)
    wt = np.pi / 4 * w
    src = [source(mp.mpf(K), mp.sin(mp.mpf(v)), mp.cos(mp.mpf(v))) for v in t]
    src = np.array([[complex(c) for c in row] for row in src])
    st, ct = np.sin(t), np.cos(t)
    m = np.arange(1, N + 1)[None, :]
    tt = t[:, None]
    res = {}
    for mode in ("heave", "sway"):
        if mode == "heave":
            vals = np.hstack([src[:, 0:1], np.cos(2 * m * tt) + K / (2 * m - 1) * np.cos((2 * m - 1) * tt)])
            drs = np.hstack([(st * src[:, 1] + ct * src[:, 2])[:, None],
                             -2 * m * np.cos(2 * m * tt) - K * np.cos((2 * m - 1) * tt)])
            g, nj = -ct, -ct
        else:
            vals = np.hstack([src[:, 3:4], np.sin((2 * m + 1) * tt) + K / (2 * m) * np.sin(2 * m * tt)])
            drs = np.hstack([(st * src[:, 4] + ct * src[:, 5])[:, None],
                             -(2 * m + 1) * np.sin((2 * m + 1) * tt) - K * np.sin(2 * m * tt)])
            g, nj = st, st
        sw = np.sqrt(wt)[:, None]
        c = np.linalg.lstsq(sw * drs, sw[:, 0] * g, rcond=None)[0]
        integral = 2 * np.sum(wt * (vals @ c) * nj)
        A = -integral.real / (np.pi / 2)
        B = -integral.imag / (np.pi / 2)
        amplitude = np.pi * c[0] if mode == "heave" else np.pi * K * c[0]
        res[mode] = (A, B, abs(amplitude) ** 2 / (np.pi / 2))
    return res


def odd_image_sway_limit_closed():
    """Sway of the half circle with phi = 0 on y = 0 (Ka -> oo): the odd image gives the full-circle
    data d phi/dr = sin(t) sgn(cos t) = sum_m b_m sin(2m t), b_m = (4/pi) s_m,
    s_m = int_0^{pi/2} sin t sin 2mt dt = 2m (-1)^{m+1}/(4m^2 - 1), so phi = -sum b_m sin(2m t)/(2m r^{2m})
    and int_wetted phi n_x ds = -2 sum b_m s_m/(2m)."""
    s = mp.nsum(lambda m: 2 * (4 / mp.pi) * (2 * m * (-1) ** (m + 1) / (4 * m**2 - 1)) ** 2 / (2 * m), [1, mp.inf])
    return s / (mp.pi / 2)


def main():
    for K, x, y in ((0.3, 0.7, 0.4), (2.0, 0.99, 0.05), (0.05, 0.2, 0.98)):
        check_principal_value(mp.mpf(K), mp.mpf(x), mp.mpf(y))

    # the closed form of int_0^{pi/2} sin t sin 2mt dt against quadrature for a few m
    for m in (1, 2, 5):
        q = mp.quad(lambda v: mp.sin(v) * mp.sin(2 * m * v), [0, mp.pi / 2])
        if abs(q - mp.mpf(2 * m * (-1) ** (m + 1)) / (4 * m**2 - 1)) > 1e-20:
            sys.exit(f"closed form of the sway limit integral fails at m = {m}: {q}")
    sway_oo = odd_image_sway_limit_closed()

    N = 64
    kas = [0.05 * i for i in range(1, 41)]
    rows = []
    worst_order = [99]
    for ka in kas:
        ka_exact = float(mp.mpf(ka))
        r0 = solve(ka_exact, N // 2, 2 * N + 32)
        r1 = solve(ka_exact, N, 4 * N + 32)
        r2 = solve(ka_exact, 2 * N, 8 * N + 32)
        for mode in ("heave", "sway"):
            for i in range(2):
                # the coefficients converge algebraically (the body meets the free surface at a right
                # angle, where the potential is not analytic): observed order ~3 per doubling of N
                d1, d2 = abs(r1[mode][i] - r0[mode][i]), abs(r2[mode][i] - r1[mode][i])
                order = mp.log(d1 / d2, 2) if d2 > 0 else 99
                worst_order[0] = min(worst_order[0], order)
                if d2 > 1e-6 * max(1, abs(r2[mode][i])) or (d1 > 1e-7 and order < 2):
                    sys.exit(f"not converged in the multipoles at Ka = {ka}, {mode}: {r1[mode]} vs {r2[mode]}")
            A, B, B_far = r2[mode]
            if abs(B - B_far) > 1e-7 * max(1, abs(B)):
                sys.exit(f"energy check failed at Ka = {ka}, {mode}: B = {B}, from the far field {B_far}")
        rows.append((ka_exact, r2["heave"][0], r2["heave"][1], r2["sway"][0], r2["sway"][1]))
        print(f"Ka={ka_exact:.2f} heave A={mp.nstr(r2['heave'][0], 10)} B={mp.nstr(r2['heave'][1], 10)} "
              f"sway A={mp.nstr(r2['sway'][0], 10)} B={mp.nstr(r2['sway'][1], 10)}", file=sys.stderr)

    print(f"smallest observed order in N over the table: {mp.nstr(worst_order[0], 3)}", file=sys.stderr)
    # limits
    # Ka -> oo: the values approach the limits like 1/Ka; extrapolated linearly in 1/Ka from 40 and 80
    h40, h80 = solve(40.0, 128, 544), solve(80.0, 128, 544)
    heave_oo = 2 * h80["heave"][0] - h40["heave"][0]
    sway_oo_multipoles = 2 * h80["sway"][0] - h40["sway"][0]
    lo = solve(1e-4, 128, 512)
    print(f"limits: heave A(Ka -> oo) = {mp.nstr(heave_oo, 8)} (-> 1), sway A(Ka -> oo) = "
          f"{mp.nstr(sway_oo_multipoles, 8)} (-> {mp.nstr(sway_oo, 8)}), sway A(Ka=1e-4) = {mp.nstr(lo['sway'][0], 8)} (-> 1)",
          file=sys.stderr)
    if abs(heave_oo - 1) > 0.005 or abs(sway_oo_multipoles - sway_oo) > 0.005 or abs(lo["sway"][0] - 1) > 0.001:
        sys.exit("a limit check failed")

    print("Ka,A33,B33,A11,B11")
    for r in rows:
        print(f"{r[0]!r},{r[1]:.12g},{r[2]:.12g},{r[3]:.12g},{r[4]:.12g}")


if __name__ == "__main__":
    main()
