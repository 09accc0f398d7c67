#!/usr/bin/python3
"""Mean drift force on a FIXED truncated vertical cylinder in finite depth (radius a, draft T,
depth d), heading 0, unit amplitude, by eigenfunction matching (truncated_cylinder_emm.py,
diffraction of every angular order m) and the momentum flux of the outgoing waves
(maccamy_fuchs_drift.momentum_flux).

Why only the propagating part: outside the cylinder (r > a) the total potential is
phi = C f(z) sum_m eps_m i^m [J_m(kr) + s_m H_m(kr)] cos m theta + evanescent terms. The momentum
flux through r = R of any solution of the r > a problem (Laplace, free-surface and seabed
conditions) does not depend on R. The propagating part alone is such a solution, so its flux is
R-independent too; so is the remainder (evanescent x evanescent and evanescent x propagating
terms), which vanishes as R -> infinity and therefore everywhere. The drift is the flux of the
propagating part at any R (evaluated at R = a and 3a here, agreeing to 1e-20): Maruo's far-field
result in finite depth. s_m = a_0(m) / H_m(k a) with a_0(m) the outgoing coefficient of order m
(R_0 = H_m(k r)/H_m(k a) in truncated_cylinder_emm.solve_order).

Convergence: the EMM coefficients converge slowly in the number of modes N (edge singularity);
the script prints the drift for N = 100, 200, 400 and writes N = 400 with the relative change
from 200 as the column `change`. Orders m = 0 .. M with M = ka + 12 (|s_m| < 1e-16 beyond).
Geometry: the 'deep' case of the EMM tests, a = 1, T = 1, d = 3, ka = 0.4 ... 2.0.
Writes tests/data/truncated_cylinder_drift.csv: d_over_a, draft_over_a, ka, nu_a, drift_x, change.
Run: /usr/bin/python3 tests/reference/truncated_cylinder_drift.py
"""
import math
import os
import sys

import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import truncated_cylinder_emm as emm  # noqa: E402
from maccamy_fuchs_drift import momentum_flux  # noqa: E402
from scipy import special as sp  # noqa: E402

mp.mp.dps = 30
out = os.path.join(os.path.dirname(__file__), "..", "data", "truncated_cylinder_drift.csv")


def scattering(geo, ka, N):
    k0 = ka / geo.a
    nu = k0 * math.tanh(k0 * geo.d)
    M = int(ka) + 12
    cache = {}
    s = []
    for m in range(M + 1):
        sol = emm.solve_order(geo, nu, m, N, "diffraction", cache)
        assert abs(sol["k0"] - k0) < 1e-12 * k0
        s.append(complex(sol["a"][0] / sp.hankel1(m, k0 * geo.a)))
    return nu, s


def main():
    geo = emm.Geometry(1.0, 1.0, 3.0)
    rows = []
    for j in range(2, 11):
        ka = j / 5  # 0.4 ... 2.0
        values = {}
        for N in (100, 200, 400):
            nu, s = scattering(geo, ka, N)
            values[N] = momentum_flux(geo.d, ka, s, 1)
        far = momentum_flux(geo.d, ka, s, 3)
        assert abs(far - values[400]) < 1e-20 * abs(values[400]), (ka, far, values[400])
        change = abs(values[400] - values[200]) / abs(values[400])
        print(f"ka = {ka:.1f}  drift N=100 {mp.nstr(values[100], 10)}  200 {mp.nstr(values[200], 10)}"
              f"  400 {mp.nstr(values[400], 10)}  change {float(change):.1e}")
        rows.append((geo.d, geo.T, ka, nu, values[400], change))
    with open(out, "w") as fh:
        fh.write("d_over_a,draft_over_a,ka,nu_a,drift_x,change\n")
        for d, T, ka, nu, f, ch in rows:
            fh.write(f"{d!r},{T!r},{ka!r},{nu!r},{mp.nstr(f, 17)},{float(ch):.3e}\n")


if __name__ == "__main__":
    main()
