#!/usr/bin/python3
"""The figures of docs/examples/07-three-cylinders.md from the CSV output of example 07.

    07-three-cylinders --csv --ka 0.2,0.3,...,2 > separate.csv
    07-three-cylinders --csv --ka 0.2,0.3,...,2 --enclosing > enclosing.csv
    /usr/bin/python3 docs/examples/07-three-cylinders.py separate.csv enclosing.csv

writes, beside this script,
  07-three-cylinders.png         |X| (surge, sway, heave; heading 0) of each cylinder against ka:
                                 Kagemoto & Yue, separate boxes, one enclosing box; the boxes'
                                 irregular frequencies marked
  07-three-cylinders-errors.png  the largest relative error of X (3 headings), A and B per ka,
                                 separate against enclosing
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DEPTH = 3.0
HERE = os.path.dirname(os.path.abspath(__file__))


def read(path):
    rows = list(csv.DictReader(open(path)))
    for r in rows:
        for k in ("ka", "cfebi_re", "cfebi_im", "ky_re", "ky_im", "relative_error", "heading_deg"):
            r[k] = float(r[k])
        for k in ("body", "mode", "near_irregular"):
            r[k] = int(r[k])
    return rows


def wavenumber(nu, d=DEPTH):
    """The real root k of k tanh(kd) = nu (Newton from the deep-water value)."""
    k = max(nu, math.sqrt(nu / d))
    for _ in range(100):
        f = k * math.tanh(k * d) - nu
        k -= f / (math.tanh(k * d) + k * d / math.cosh(k * d) ** 2)
    return k


def irregular_ka(half_x, half_y, h, ka_max=2.05):
    """ka of the irregular frequencies nu_mn = K coth(K h) of a lifted box (a = 1)."""
    out = []
    for m in range(1, 12):
        for n in range(1, 12):
            K = math.pi * math.hypot(m / (2 * half_x), n / (2 * half_y))
            ka = wavenumber(K / math.tanh(K * h))
            if ka <= ka_max:
                out.append(ka)
    return sorted(out)


def main():
    separate, enclosing = read(sys.argv[1]), read(sys.argv[2])
    irr_sep = irregular_ka(1.5, 1.5, 1.5)
    irr_enc = irregular_ka(4.0, 2.0 * math.sqrt(3.0), 1.5)

    names = ["surge", "sway", "heave"]
    fig, axes = plt.subplots(3, 3, figsize=(11, 8.5), sharex=True)
    for b in range(3):
        for q in range(3):
            ax = axes[b][q]
            for ka in irr_enc:
                ax.axvline(ka, color="0.8", lw=0.8, ls=":")
            for ka in irr_sep:
                ax.axvline(ka, color="tab:blue", lw=0.8, ls=":")

            def pick(rows):
                sel = [r for r in rows if r["quantity"] == "X" and r["heading_deg"] == 0.0
                       and r["body"] == b and r["mode"] == q + 1]
                return sorted(sel, key=lambda r: r["ka"])

            s, e = pick(separate), pick(enclosing)
            ax.plot([r["ka"] for r in s], [math.hypot(r["ky_re"], r["ky_im"]) for r in s], "k-", lw=1.2,
                    label="Kagemoto & Yue")
            ax.plot([r["ka"] for r in s], [math.hypot(r["cfebi_re"], r["cfebi_im"]) for r in s], "o",
                    color="tab:blue", ms=4, mfc="none", label="separate boxes")
            ax.plot([r["ka"] for r in e], [math.hypot(r["cfebi_re"], r["cfebi_im"]) for r in e], "x",
                    color="tab:red", ms=5, label="one enclosing box")
            if b == 0:
                ax.set_title(f"|X| {names[q]}")
            if q == 0:
                ax.set_ylabel(f"cylinder {b}")
            if b == 2:
                ax.set_xlabel("ka")
    axes[0][0].legend(fontsize=7, loc="best")
    level, grading = separate[0]["level"], separate[0]["grading"]
    fig.suptitle("Three floating cylinders (a = T = 1, d = 3, triangle of side 4), heading 0, "
                 f"level {level}, edge grading {grading}\n"
                 "dotted: irregular frequencies of the enclosing box (grey) and of each separate box (blue)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "07-three-cylinders.png"), dpi=110)

    fig, axes = plt.subplots(1, 3, figsize=(11, 3.4), sharey=True)
    for ax, quantity in zip(axes, ["X", "A", "B"]):
        for ka in irr_enc:
            ax.axvline(ka, color="0.8", lw=0.8, ls=":")
        for ka in irr_sep:
            ax.axvline(ka, color="tab:blue", lw=0.8, ls=":")
        for rows, style, label in ((separate, "o-", "separate boxes"), (enclosing, "x-", "one enclosing box")):
            worst = {}
            for r in rows:
                if r["quantity"] == quantity:
                    worst[r["ka"]] = max(worst.get(r["ka"], 0.0), r["relative_error"])
            kas = sorted(worst)
            ax.semilogy(kas, [worst[k] for k in kas], style, ms=4, lw=0.8,
                        color="tab:blue" if style == "o-" else "tab:red", label=label)
        ax.set_title(f"largest relative error of {quantity}" + (" (3 headings)" if quantity == "X" else ""))
        ax.set_xlabel("ka")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "07-three-cylinders-errors.png"), dpi=110)


if __name__ == "__main__":
    main()
