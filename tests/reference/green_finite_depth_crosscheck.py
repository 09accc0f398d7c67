"""Cross-check of tests/data/green_finite_depth.csv by the *other* form.

green_finite_depth.py computes each row by one form (column `form`: 1 = series, 2 = integral
form) and only 252 rows (form 3) by both. This script takes the stored rows of forms 1 and 2
where the other form is tractable in mpmath at 30 digits, evaluates that other form
independently (the same functions of green_finite_depth.py: the series `series_smooth` for
form-2 rows, the integral form `integral` for form-1 rows) and records the agreement with the
stored 17-digit values (same measure as the column `agree`: max relative difference of the
eight numbers against max(|.|, nu, 1/d) resp. max(|.|, nu^2, 1/d^2)).

Where the other form is not tractable (so not cross-checked here):
  * form-2 rows with R/d < 0.01 and R = 0: the series needs ~38 d/(pi R) evanescent terms
    (each a K0/K1 by quadrature), > 30 s a point at R/d = 0.006 and divergent at R = 0;
  * form-1 rows with R/d > 30 or nu R > 60: the integral form's J0(mu R) and the angle
    integral of the deep-water term oscillate ~R/d resp. nu R times (minutes a point).
Rows are done cheapest first (form 2 by decreasing R/d, form 1 by increasing R/d).

Output tests/data/green_finite_depth_crosscheck.csv: row (0-based data row of
green_finite_depth.csv), nu, depth, R, z, zeta, stored_form, other_form, agree.
Run: /usr/bin/python3 tests/reference/green_finite_depth_crosscheck.py [--resume] [--budget SECONDS]
"""
import csv
import os
import sys
import time

import mpmath as mp

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import green_finite_depth as gfd  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
table = os.path.join(here, "..", "data", "green_finite_depth.csv")
out = os.path.join(here, "..", "data", "green_finite_depth_crosscheck.csv")


def candidates(rows):
    two, one = [], []
    for i, r in enumerate(rows):
        nu, d, R = float(r["nu"]), float(r["depth"]), float(r["R"])
        if r["form"] == "2" and R / d >= 0.01:
            two.append((-R / d, i))
        elif r["form"] == "1" and R / d <= 30 and nu * R <= 60:
            one.append((R / d + nu * R / 60, i))
    two.sort()
    one.sort()
    # interleave so that an interrupted run covers both kinds
    order = []
    for k in range(max(len(two), len(one))):
        if k < len(two):
            order.append(two[k][1])
        if k < len(one):
            order.append(one[k][1])
    return order


def main():
    budget = float("inf")
    if "--budget" in sys.argv:
        budget = float(sys.argv[sys.argv.index("--budget") + 1])
    mp.mp.dps = 30
    with open(table) as fh:
        rows = list(csv.DictReader(fh))
    order = candidates(rows)
    done = {}
    if "--resume" in sys.argv and os.path.exists(out):
        with open(out) as fh:
            for r in csv.DictReader(fh):
                done[int(r["row"])] = r
    cols = ["row", "nu", "depth", "R", "z", "zeta", "stored_form", "other_form", "agree"]
    start = time.time()
    worst = max((float(r["agree"]) for r in done.values()), default=0.0)
    with open(out, "w") as fh:
        fh.write(",".join(cols) + "\n")
        for i in sorted(done):
            fh.write(",".join(done[i][c] for c in cols) + "\n")
        fh.flush()
        n_new = 0
        for i in order:
            if i in done:
                continue
            if time.time() - start > budget:
                break
            r = rows[i]
            args = tuple(mp.mpf(float(r[k])) for k in ("nu", "depth", "R", "z", "zeta"))
            stored = [mp.mpc(mp.mpf(r[a + "_re"]), mp.mpf(r[a + "_im"])) for a in ("H", "HR", "Hz", "Hzeta")]
            if r["form"] == "2":
                other, other_form = gfd.series_smooth(*args), 1
            else:
                other, other_form = gfd.integral(*args), 2
            agree = float(gfd.agreement(args[0], args[1], other, stored))
            assert agree < 1e-15, (i, r["nu"], r["depth"], r["R"], r["z"], r["zeta"], agree)
            worst = max(worst, agree)
            fh.write(",".join([str(i), r["nu"], r["depth"], r["R"], r["z"], r["zeta"], r["form"], str(other_form),
                               "%.2g" % agree]) + "\n")
            fh.flush()
            n_new += 1
            if n_new % 10 == 0:
                print(n_new, "new rows, worst agreement", worst, flush=True)
    total = len(done) + n_new
    print("cross-checked", total, "of", len(order), "candidate rows; worst agreement", worst)


if __name__ == "__main__":
    main()
