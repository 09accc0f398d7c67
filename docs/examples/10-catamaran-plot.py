"""The figure of docs/examples/10-catamaran.md: heave RAO, A33, B33 and |X3| of the catamaran in
beam seas against the wave period, from the example's CSV.

    build/examples/10-catamaran/10-catamaran --csv > catamaran.csv        # level 1, about 8 minutes
    /usr/bin/python3 docs/examples/10-catamaran-plot.py catamaran.csv docs/examples/10-catamaran.png

Only periods up to 6 s are drawn (the long-wave period 20 s is in the page's table). Each level in
the CSV is one line; the heave natural period found by the example is marked when given (--tn).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--tn=")]
    tn = [float(a[5:]) for a in sys.argv[1:] if a.startswith("--tn=")]
    src, out = args[0], args[1]
    levels = {}
    with open(src) as f:
        for row in csv.DictReader(f):
            if float(row["period_s"]) <= 6.0:
                levels.setdefault(int(row["level"]), []).append(row)
    fig, ax = plt.subplots(2, 2, figsize=(9, 6.5), sharex=True)
    panels = [("rao_abs", "heave RAO |ξ3| (m/m)"), ("A33_kg", "heave added mass A33 (kg)"),
              ("B33_kg_s", "heave damping B33 (kg/s)"), ("X3_abs", "heave exciting force |X3| (N/m)")]
    for level, rows in sorted(levels.items()):
        rows.sort(key=lambda r: float(r["period_s"]))
        t = [float(r["period_s"]) for r in rows]
        for a, (key, label) in zip(ax.flat, panels):
            a.plot(t, [float(r[key]) for r in rows], "o-", label=f"cfebi level {level}")
            a.set_ylabel(label)
    for a in ax.flat:
        a.grid(True, alpha=0.3)
        for x in tn:
            a.axvline(x, color="grey", ls="--", lw=0.8)
    for a in ax[1]:
        a.set_xlabel("wave period (s)")
    ax[0, 0].set_yscale("log")
    ax[1, 0].set_yscale("log")
    ax[0, 0].legend()
    fig.suptitle("Catamaran (Eatock Taylor & Zietsman Fig 19, dimensions of the docs page), beam seas,\n"
                 "rigid structure from combined modes; dashed: heave natural period")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
