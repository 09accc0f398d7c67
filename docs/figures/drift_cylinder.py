#!/usr/bin/python3
"""The figure of docs/validation.md "Mean drift forces": the mean surge drift of a fixed
bottom-mounted cylinder (radius a = 1) in depth d/a = 1 and 5, cfebi's near field (pressure
integration) and far field (momentum flux through the box) against the closed form of the
MacCamy-Fuchs potential (tests/data/maccamy_fuchs_drift.csv, tests/reference/maccamy_fuchs_drift.py).

    /usr/bin/python3 docs/figures/drift_cylinder.py build/examples/cfebi-run/cfebi-run

runs cfebi-run on the two cases (ρ = g = 1, the runner's default mesh and automatic box, ka = 0.2 ... 2.5 of the
reference table, heading 0, output drift) in a temporary folder and writes drift_cylinder.png
beside this script: F̄/(ρ g a A²) against ka (top) and the relative errors (bottom).
"""
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
TABLE = os.path.join(HERE, "..", "..", "tests", "data", "maccamy_fuchs_drift.csv")


def reference(depth):
    rows = [r for r in csv.DictReader(open(TABLE)) if float(r["d_over_a"]) == depth]
    return [float(r["ka"]) for r in rows], [float(r["drift_x"]) for r in rows]


def run(binary, depth, kas, folder):
    case = {
        "rho": 1.0, "g": 1.0, "depth": depth,
        "bodies": [{"shape": "bottom_cylinder", "radius": 1.0, "fixed": True}],
        "frequencies": {"wavenumber": kas},
        "headings_deg": [0.0],
        "output": {"drift": True},
    }
    path = os.path.join(folder, f"cylinder_d{depth:g}.json")
    json.dump(case, open(path, "w"))
    out = os.path.join(folder, f"out_d{depth:g}")
    subprocess.run([binary, path, "-o", out], check=True)
    rows = list(csv.DictReader(open(os.path.join(out, "drift.csv"))))
    return rows


def main():
    binary = sys.argv[1] if len(sys.argv) > 1 else "build/examples/cfebi-run/cfebi-run"
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 7), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    with tempfile.TemporaryDirectory() as folder:
        for depth, colour in ((1.0, "C0"), (5.0, "C1")):
            kas, ref = reference(depth)
            rows = run(binary, depth, kas, folder)
            # match the runner's rows to the table by ω = sqrt(g k tanh kd)
            by_k = {}
            for r in rows:
                omega = float(r["omega"])
                by_k[omega] = (float(r["near_surge"]), float(r["far_surge"]))
            xs, near, far, e_near, e_far = [], [], [], [], []
            for ka, f in zip(kas, ref):
                omega = math.sqrt(ka * math.tanh(ka * depth))
                match = [v for w, v in by_k.items() if abs(w - omega) < 1e-9 * omega]
                if not match:
                    continue
                xs.append(ka)
                near.append(match[0][0])
                far.append(match[0][1])
                e_near.append(abs(match[0][0] / f - 1))
                e_far.append(abs(match[0][1] / f - 1))
            top.plot(kas, ref, "-", color=colour, label=f"closed form, d/a = {depth:g}")
            top.plot(xs, near, "o", color=colour, mfc="none", label=f"near field, d/a = {depth:g}")
            top.plot(xs, far, "x", color=colour, label=f"far field, d/a = {depth:g}")
            bottom.semilogy(xs, e_near, "o-", color=colour, mfc="none", label=f"near, d/a = {depth:g}")
            bottom.semilogy(xs, e_far, "x--", color=colour, label=f"far, d/a = {depth:g}")
            print(f"d/a = {depth:g}: {len(xs)} frequencies, max error near {max(e_near):.2e}, far {max(e_far):.2e}")
    top.axhline(2 / 3, color="grey", lw=0.8, ls=":")
    top.text(0.25, 2 / 3 + 0.02, "short-wave limit 2/3", color="grey", fontsize=8)
    top.set_ylabel("F̄ₓ / (ρ g a A²)")
    top.set_title("Mean drift of a fixed bottom-mounted cylinder (cfebi-run, its default mesh)")
    top.legend(fontsize=7, ncol=2)
    bottom.set_xlabel("ka")
    bottom.set_ylabel("relative error")
    bottom.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "drift_cylinder.png"), dpi=110)


if __name__ == "__main__":
    main()
