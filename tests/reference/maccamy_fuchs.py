#!/usr/bin/python3
"""MacCamy & Fuchs (1954): wave force and overturning moment on a bottom-mounted
surface-piercing vertical circular cylinder (radius a, water depth d), linear theory.

Conventions of cfebi (docs/theory.md (conventions)): time dependence e^{-i omega t}, incident wave of unit
amplitude travelling toward +x,
    phi0 = -(i g / omega) cosh k(z+d)/cosh kd  e^{i k x},  omega^2 = g k tanh kd,
force X_1 = -i omega rho \int phi n_x dS (n into the fluid), moment about the seabed point
(0, 0, -d): X_5 = -i omega rho \int phi (z + d) n_x dS (pitch, about +y).

With the Wronskian J_1 Y_1' - J_1' Y_1 = 2/(pi ka), the total potential on r = a is
    phi = -(i g/omega) f(z) sum_n eps_n i^n 2i/(pi ka H_n'(ka)) cos n theta,
and only n = 1 contributes to X_1 and X_5:
    X_1 / (rho g a^2) = 4 tanh(kd) / ((ka)^2 H_1'(ka)),
    X_5 / (rho g a^3) = 4 (kd sinh kd + 1 - cosh kd) / ((ka)^3 cosh(kd) H_1'(ka)),
H_1' = J_1' + i Y_1' (derivation in docs/theory.md, "Diffraction and exciting forces").
The script also integrates the n = 1 term numerically over z (mpmath.quad) as a check of the
depth integrals, and checks the long-wave limit X_1 -> -2 pi i rho g a^2 tanh kd.

Inputs: d/a in {1, 5}, ka = 0.1, 0.2, ..., 2.5, each the double nearest j/10 (written with
repr, so the C++ test reads the same double; mpmath takes that double exactly).
Writes tests/data/maccamy_fuchs.csv: d_over_a, ka, nu_a (nu a = ka tanh(ka d/a)),
force_re, force_im, moment_re, moment_im (a = rho = g = 1), 17 significant digits.
Run: /usr/bin/python3 tests/reference/maccamy_fuchs.py
"""
import os
import mpmath as mp

mp.mp.dps = 40
out = os.path.join(os.path.dirname(__file__), "..", "data", "maccamy_fuchs.csv")


def h1_prime(x):
    return mp.besselj(1, x, derivative=1) + 1j * mp.bessely(1, x, derivative=1)


def forces(d, ka):
    k = mp.mpf(ka)  # a = 1; ka a Python float: exact
    d = mp.mpf(d)
    hp = h1_prime(k)
    fx = 4 * mp.tanh(k * d) / (k**2 * hp)
    my = 4 * (k * d * mp.sinh(k * d) + 1 - mp.cosh(k * d)) / (k**3 * mp.cosh(k * d) * hp)
    # the same from the depth integrals of f(z) = cosh k(z+d)/cosh kd and of (z+d) f(z):
    # X = -i omega rho (-(i g/omega)) * 2i * 2i/(pi k H1') * pi * int(...) = 4 int(...)/(k H1')
    f = lambda z: mp.cosh(k * (z + d)) / mp.cosh(k * d)
    fx_q = 4 * mp.quad(f, [-d, 0]) / (k * hp)
    my_q = 4 * mp.quad(lambda z: (z + d) * f(z), [-d, 0]) / (k * hp)
    assert abs(fx - fx_q) < mp.mpf(10)**-30 * abs(fx)
    assert abs(my - my_q) < mp.mpf(10)**-20 * abs(my)  # 1 - cosh kd cancels at small kd
    return k * mp.tanh(k * d), fx, my


def main():
    # long-wave check: X_1 -> -2 pi i tanh(kd) (inertia coefficient 2) as ka -> 0
    _, fx, _ = forces(1, mp.mpf(10)**-6)
    assert abs(fx / (-2j * mp.pi * mp.tanh(mp.mpf(10)**-6)) - 1) < 1e-5
    rows = []
    for d in (1, 5):
        for j in range(1, 26):
            ka = j / 10
            nu, fx, my = forces(d, ka)
            rows.append((d, ka, nu, fx.real, fx.imag, my.real, my.imag))
    with open(out, "w") as f:
        f.write("d_over_a,ka,nu_a,force_re,force_im,moment_re,moment_im\n")
        for r in rows:
            f.write(",".join((repr(v) if isinstance(v, (int, float)) else mp.nstr(v, 17)) for v in r) + "\n")
    print("wrote", out, len(rows), "rows")


if __name__ == "__main__":
    main()
