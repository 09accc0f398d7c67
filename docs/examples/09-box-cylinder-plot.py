#!/usr/bin/python3
"""The figures of docs/examples/09-box-cylinder.md from the CSV of example 09.

    build/examples/09-box-cylinder/09-box-cylinder --level 2 --csv-file level2.csv > level2.txt
    build/examples/09-box-cylinder/09-box-cylinder --level 2 --no-enclosing --omegas 2 --headings 1 \
        --response-omegas 4.40,4.42,...,4.70 --refine 0 --csv-file dense.csv    # the peaks, densely
    /usr/bin/python3 docs/examples/09-box-cylinder-plot.py level2.csv dense.csv --resonance=4.2327 --resonance=4.5936

(the CSVs are merged: the responses of both are drawn, the coefficients of the first's layouts)

writes, beside this script,
  09-box-cylinder-coefficients.png  the paper's Fig 16 kind: non-dimensional added mass and damping
                                    of the paper's six modes (diagonal) and four cross-body terms
                                    against omega, separate boxes (lines) and the enclosing box
                                    (open circles)
  09-box-cylinder-forces.png        Fig 17 kind: |X| (non-dimensional) of the six modes, heading 0,
                                    direct (lines) and Haskind (crosses)
  09-box-cylinder-responses.png     Fig 18 kind: the six RAOs in 1 m of water, translations |xi|/A,
                                    pitch |xi|/(kA); the box's pitch roots dashed (--resonance, repeated:
                                    surge held, surge free)
Modes: 0 cylinder surge, 2 cylinder heave, 4 cylinder pitch, 6 box surge, 8 box heave, 10 box pitch.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PAPER = [0, 2, 4, 6, 8, 10]
NAMES = {0: "cylinder surge", 2: "cylinder heave", 4: "cylinder pitch",
         6: "box surge", 8: "box heave", 10: "box pitch"}
CROSS = [(0, 6), (2, 8), (0, 8), (6, 10)]  # cross-body and one box surge-pitch coupling


def read(paths):
    out = {}
    for path in paths:
        for r in csv.DictReader(open(path)):
            key = (r["layout"], r["quantity"], int(r["mode_i"]), int(r["mode_j"]), float(r["heading_deg"]))
            out.setdefault(key, []).append((float(r["omega"]), complex(float(r["nondim_re"]), float(r["nondim_im"]))))
    for v in out.values():
        v.sort(key=lambda p: p[0])
    return out


def series(data, layout, q, i, j=-1, h=-1.0, part=lambda z: z.real):
    rows = data.get((layout, q, i, j, h), [])
    return [w for w, _ in rows], [part(z) for _, z in rows]


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    resonance = [float(a.split("=")[1]) for a in sys.argv[1:] if a.startswith("--resonance=")]
    data = read(args)

    fig, ax = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    for col, q in enumerate(["A", "B"]):
        for i in PAPER:
            w, v = series(data, "separate", q, i, i)
            line, = ax[0, col].plot(w, v, "-", label=NAMES[i])
            w, v = series(data, "enclosing", q, i, i)
            ax[0, col].plot(w, v, "o", mfc="none", color=line.get_color())
        for i, j in CROSS:
            w, v = series(data, "separate", q, i, j)
            line, = ax[1, col].plot(w, v, "-", label=f"{NAMES[i]} - {NAMES[j]}")
            w, v = series(data, "enclosing", q, i, j)
            ax[1, col].plot(w, v, "o", mfc="none", color=line.get_color())
    ax[0, 0].set_ylabel("A_ii (non-dimensional)")
    ax[0, 1].set_ylabel("B_ii (non-dimensional)")
    ax[1, 0].set_ylabel("A_ij")
    ax[1, 1].set_ylabel("B_ij")
    ax[0, 0].legend(fontsize=7)
    ax[1, 0].legend(fontsize=7)
    for a in ax.flat:
        a.grid(True, alpha=0.3)
    for a in ax[1]:
        a.set_xlabel("omega (rad/s)")
    fig.suptitle("Box and cylinder, depth 2.2 m: added mass and damping (lines separate boxes, circles one enclosing box)")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "09-box-cylinder-coefficients.png"), dpi=100)

    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for k, body in enumerate(["cylinder", "box"]):
        for i in PAPER[3 * k:3 * k + 3]:
            w, v = series(data, "separate", "X", i, -1, 0.0, abs)
            line, = ax[k].plot(w, v, "-", label=NAMES[i])
            w, v = series(data, "separate", "XH", i, -1, 0.0, abs)
            ax[k].plot(w, v, "x", color=line.get_color())
        ax[k].set_title(body)
        ax[k].set_xlabel("omega (rad/s)")
        ax[k].set_ylabel("|X| (non-dimensional)")
        ax[k].grid(True, alpha=0.3)
        ax[k].legend(fontsize=8)
    fig.suptitle("Exciting forces, heading 0 (lines direct, crosses Haskind)")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "09-box-cylinder-forces.png"), dpi=100)

    fig, ax = plt.subplots(2, 3, figsize=(11, 6), sharex=True)
    for n, i in enumerate(PAPER):
        a = ax[n // 3, n % 3]
        w, v = series(data, "responses", "RAO", i, -1, 0.0, abs)
        a.plot(w, v, "o-", ms=3)
        a.set_title(NAMES[i])
        a.grid(True, alpha=0.3)
        for x in resonance:
            a.axvline(x, color="grey", ls="--", lw=0.8)
        a.set_ylabel("|xi|/(kA)" if i % 6 == 4 else "|xi|/A")
    for a in ax[1]:
        a.set_xlabel("omega (rad/s)")
    fig.suptitle("Free responses in 1 m of water, heading 0; dashed: the box's pitch roots (surge held, surge free)")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "09-box-cylinder-responses.png"), dpi=100)


if __name__ == "__main__":
    main()
