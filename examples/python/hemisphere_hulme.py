"""Heave added mass and damping of a floating hemisphere from Python, against Hulme (1982).

Run:   PYTHONPATH=build/python /usr/bin/python3 examples/python/hemisphere_hulme.py [-o hemisphere.png]
           [--mesh-level 1] [--check 0.01]
What:  the notebook-style tour of the module cfebi (docs/python.md): a case as a dict, solved into
       a Capytaine-style xarray Dataset, its heave coefficients selected by name, plotted with
       matplotlib beside Hulme's values, and the dataset saved to netCDF.
Reference: A. Hulme, J. Fluid Mech. 121 (1982) 443–463, Table 1; the values used by
       examples/05-hemisphere (its section 1 says where they were read).
"""

# %% 1. Hulme's heave coefficients A33/(ρ(2/3)πa³) and B33/(ρ(2/3)πa³ω) at Ka = ω²a/g.
import argparse

import numpy as np

HULME = {  # Ka: (A33, B33), non-dimensional
    0.2: (0.7938, 0.2793),
    0.5: (0.5861, 0.3391),
    1.0: (0.4284, 0.2484),
    1.4: (0.3924, 0.1756),
    2.0: (0.3884, 0.1031),
}

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("-o", "--output", default="hemisphere_hulme.png", help="the PNG to write")
parser.add_argument("--netcdf", default="", help="also save the dataset to this netCDF file")
parser.add_argument("--mesh-level", type=int, default=1)
parser.add_argument("--check", type=float, default=0.0, help="exit 1 if a relative error exceeds this")
args = parser.parse_args()

# %% 2. The case: the hemisphere of radius a = 1 m in deep water, where k = ν = ω²/g, so ka = Ka.
import cfebi

a = 1.0
case = {
    "rho": 1025.0,
    "g": 9.81,
    "depth": "infinite",
    "bodies": [{"shape": "hemisphere", "radius": a, "center": [0.0, 0.0]}],
    "mesh_level": args.mesh_level,
    "frequencies": {"wavenumber": sorted(HULME)},
    "headings_deg": [0.0],
}

# %% 3. The solve: one Dataset, indexed by omega, with period and wavenumber along it.
ds = cfebi.solve(case, progress=True)
heave = dict(radiating_dof="body0:heave", influenced_dof="body0:heave")
scale = ds.attrs["rho"] * 2.0 / 3.0 * np.pi * a**3
A33 = ds.added_mass.sel(**heave) / scale
B33 = ds.radiation_damping.sel(**heave) / (scale * ds.omega)
ka = ds.wavenumber.values * a

# %% 4. The table and the plot.
worst = 0.0
print(f"{'ka':>5} {'A33':>8} {'Hulme':>8} {'rel err':>9} {'B33':>8} {'Hulme':>8} {'rel err':>9}")
for k, A, B in zip(ka, A33.values, B33.values):
    hA, hB = HULME[round(k, 6)]
    eA, eB = abs(A - hA) / hA, abs(B - hB) / hB
    worst = max(worst, eA, eB)
    print(f"{k:5.2f} {A:8.4f} {hA:8.4f} {eA:9.2e} {B:8.4f} {hB:8.4f} {eB:9.2e}")

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(ka, A33, "o-", label="A33 / (ρ 2/3 π a³), cfebi")
ax.plot(ka, B33, "s-", label="B33 / (ρ 2/3 π a³ ω), cfebi")
ax.plot(list(HULME), [v[0] for v in HULME.values()], "kx", markersize=9, label="Hulme (1982)")
ax.plot(list(HULME), [v[1] for v in HULME.values()], "kx", markersize=9)
ax.set_xlabel("ka = ω²a/g")
ax.set_title(f"Floating hemisphere in heave (mesh level {args.mesh_level})")
ax.legend()
ax.grid(True, alpha=0.3)
fig.tight_layout()
fig.savefig(args.output, dpi=120)
print(f"wrote {args.output}; largest relative error {worst:.2e}")

# %% 5. The dataset on disk (complex values split into re, im) — read it with cfebi.read_netcdf.
if args.netcdf:
    cfebi.to_netcdf(ds, args.netcdf)
    print(f"wrote {args.netcdf}")

if args.check and worst > args.check:
    raise SystemExit(f"a relative error {worst:.3e} exceeds {args.check}")
