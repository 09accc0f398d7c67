#!/usr/bin/python3
"""Mean drift force on a fixed bottom-mounted vertical circular cylinder (radius a, depth d) in
regular waves of unit amplitude, from the exact linear solution of MacCamy & Fuchs (1954).

Conventions of cfebi (docs/theory.md, "Mean drift forces"): e^{-i omega t}, incident wave toward
+x, phi = -(i g/omega) f(z) Psi(r, theta), f = cosh k(z+d)/cosh kd,
    Psi = sum_n eps_n i^n [J_n(kr) - J_n'(ka)/H_n'(ka) H_n(kr)] cos n theta,   (dPsi/dr = 0 at r = a)
eta = (i omega/g) phi(z=0) = Psi. Means of products: <a b> = Re(a b*)/2.

The force is computed two independent ways from the same exact potential:
  near field (on the cylinder r = a, u_r = 0):
    F = (rho/4) int |grad phi|^2 n_x dS - (rho g/4) oint |eta|^2 n_x dl
  far field (momentum flux through the cylinder r = R > a, n = e_r):
    F = int [(rho/4)|grad phi|^2 n_x - (rho/2) Re(phi_x phi_r*)] dS - (rho g/4) oint |eta|^2 n_x dl
with dS = R dtheta dz; the z integrals are closed forms (I1 = int f^2, I2 = int f'^2), the theta
integrals the trapezoidal rule on 4N + 64 points (exact for the trigonometric polynomials of
degree 2N + 1 of the truncated series). They agree to 1e-25 relative for R = a, 2a, 5a: the check
of the momentum-flux formula and its signs. N = ka + 40 terms (the terms fall like (ka/2)^n/n!
beyond n ~ ka); N + 10 changes nothing at 40 digits.
Checks: short waves F -> (2/3) rho g a (the lit half reflects the incident momentum flux);
long waves F -> 0.

Inputs: d/a in {1, 5, 10}, ka = 0.2, 0.3, ..., 2.5 (the double nearest j/10).
Writes tests/data/maccamy_fuchs_drift.csv: d_over_a, ka, nu_a, drift_x (F / (rho g a A^2)), 17 digits.
Run: /usr/bin/python3 tests/reference/maccamy_fuchs_drift.py
"""
import os
import mpmath as mp

mp.mp.dps = 40
out = os.path.join(os.path.dirname(__file__), "..", "data", "maccamy_fuchs_drift.csv")


def momentum_flux(d, ka, s, R):
    """Mean drift F / (rho g a A^2) (a = 1) from the momentum flux through the cylinder r = R of
    the field Psi = sum_n eps_n i^n [J_n(kr) + s_n H_n(kr)] cos n theta (s_n the scattering
    coefficients of the outgoing waves, n = 0 .. len(s) - 1), f(z) the propagating depth profile.
    R = a with u_r = 0 there is the near field; any R gives the same value (conservation)."""
    k = mp.mpf(ka)
    N = len(s) - 1
    eps = [1] + [2] * N
    if d == mp.inf:
        I1, I2, gw2 = 1 / (2 * k), k / 2, 1 / k
    else:
        d = mp.mpf(d)
        c2 = mp.cosh(k * d) ** 2
        I1 = (d / 2 + mp.sinh(2 * k * d) / (4 * k)) / c2
        I2 = k**2 * (-d / 2 + mp.sinh(2 * k * d) / (4 * k)) / c2
        gw2 = 1 / (k * mp.tanh(k * d))  # (g/omega)^2, g = 1
    M = 4 * N + 64
    R = mp.mpf(R)
    a_n, b_n = [], []  # radial functions and their r-derivatives at r = R
    for n in range(N + 1):
        c = eps[n] * (1j) ** n
        hn = mp.besselj(n, k * R) + 1j * mp.bessely(n, k * R)
        hnp = mp.besselj(n, k * R, derivative=1) + 1j * mp.bessely(n, k * R, derivative=1)
        a_n.append(c * (mp.besselj(n, k * R) + s[n] * hn))
        b_n.append(c * k * (mp.besselj(n, k * R, derivative=1) + s[n] * hnp))
    total = mp.mpf(0)
    for m in range(M):
        th = 2 * mp.pi * m / M
        cs = [mp.cos(n * th) for n in range(N + 1)]
        sn = [mp.sin(n * th) for n in range(N + 1)]
        psi = mp.fsum(a_n[n] * cs[n] for n in range(N + 1))
        psi_r = mp.fsum(b_n[n] * cs[n] for n in range(N + 1))
        psi_t = mp.fsum(-n * a_n[n] * sn[n] for n in range(N + 1))
        psi_x = mp.cos(th) * psi_r - mp.sin(th) * psi_t / R
        grad2_h = abs(psi_r) ** 2 + abs(psi_t) ** 2 / R**2
        body = gw2 * (mp.mpf(1) / 4 * (I1 * grad2_h + I2 * abs(psi) ** 2) * mp.cos(th)
                      - mp.mpf(1) / 2 * I1 * mp.re(psi_x * mp.conj(psi_r)))
        line = -mp.mpf(1) / 4 * abs(psi) ** 2 * mp.cos(th)
        total += (body + line) * R
    return total * 2 * mp.pi / M


def drift(d, ka, radii=(1, 2, 5)):
    """The bottom-mounted cylinder: s_n = -J_n'(ka)/H_n'(ka); the flux through each of radii."""
    k = mp.mpf(ka)
    N = int(ka) + 40
    s = [-mp.besselj(n, k, derivative=1) / (mp.besselj(n, k, derivative=1) + 1j * mp.bessely(n, k, derivative=1))
         for n in range(N + 1)]
    return [momentum_flux(d, ka, s, R) for R in radii]


def main():
    # short-wave limit: (2/3) rho g a A^2
    short = drift(mp.inf, 40.0, radii=(1,))[0]
    assert abs(short - mp.mpf(2) / 3) < 0.03, short
    rows = []
    for d in (1, 5, 10):
        for j in range(2, 26):
            ka = j / 10
            fs = drift(d, ka)
            ref = fs[0]
            for x in fs[1:]:
                assert abs(x - ref) < mp.mpf(10) ** -25 * abs(ref), (d, ka, fs)
            nu_a = mp.mpf(ka) * mp.tanh(mp.mpf(ka) * d)
            rows.append((d, ka, nu_a, ref))
            print(f"d/a = {d:2d}  ka = {ka:.1f}  F/(rho g a A^2) = {mp.nstr(ref, 12)}")
    with open(out, "w") as fh:
        fh.write("d_over_a,ka,nu_a,drift_x\n")
        for d, ka, nu_a, f in rows:
            fh.write(f"{d},{ka!r},{mp.nstr(nu_a, 17)},{mp.nstr(f, 17)}\n")
    print("short-wave check ka = 40 (deep):", mp.nstr(short, 8), "vs 2/3")


if __name__ == "__main__":
    main()
