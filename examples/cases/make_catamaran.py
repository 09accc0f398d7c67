#!/usr/bin/env python3
"""Writes catamaran.json: the semisubmersible catamaran of examples/10-catamaran as a case file.

Two hulls (bodies 0 and 1, at y = -0.475 and +0.475), each a pontoon 2.26 x 0.30 x 0.15 m with
four circular columns of diameter 0.16 m, draft 0.30 m, in 3 m of fresh water. The deck that
joins them is a stiff coupling between the hulls' twelve rigid modes,

    K = k (I - T (T^T T)^-1 T^T),   k = 1e6 rho g A_w (A_w one hull's waterplane area),

with T (12 x 6) the hull motions of a rigid motion of the structure about the origin (the
combined modes below, docs/examples/10-catamaran.md): K costs nothing in a rigid motion and k in
any relative one, so the motions of the coupled hulls are those of the rigid catamaran to
O(1e-6). The combined modes give the structure's own A, B and X.

Run: /usr/bin/python3 examples/cases/make_catamaran.py > examples/cases/catamaran.json
"""
import json
import math

import numpy as np

rho, g, depth = 1000.0, 9.81, 3.0
y = [-0.475, 0.475]
column_radius = 0.08
hull = {"shape": "semisubmersible_hull", "length": 2.26, "beam": 0.30, "pontoon_height": 0.15, "draft": 0.30,
        "column_radius": column_radius, "column_positions": [-0.93, -0.31, 0.31, 0.93], "axial_cell_ratio": 3}

# T: columns surge, sway, heave, roll, pitch, yaw of the structure; rows the hulls' modes
# (body-major surge, sway, heave, roll, pitch, yaw). A rotation theta about the origin moves hull
# b's reference point (0, y_b, 0) by theta x r_b = (-theta_z y_b, 0, theta_x y_b).
T = np.zeros((12, 6))
for b in range(2):
    for k in range(6):
        T[6 * b + k, k] = 1.0
    T[6 * b + 2, 3] = y[b]   # roll of the structure heaves hull b by y_b
    T[6 * b + 0, 5] = -y[b]  # yaw of the structure surges hull b by -y_b
P = np.eye(12) - T @ np.linalg.solve(T.T @ T, T.T)
k = 1e6 * rho * g * 4 * math.pi * column_radius**2
K = k * 0.5 * (P + P.T)

names = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
combined = []
for c, name in enumerate(names):
    of = {}
    for b in range(2):
        for m in range(6):
            if T[6 * b + m, c] != 0:
                of[f"body{b}:{names[m]}"] = float(T[6 * b + m, c])
    combined.append({"name": name, "of": of})

bodies = []
for b in range(2):
    body = dict(hull)
    body["center"] = [0.0, y[b]]
    # example 10's box: the hull generator's automatic one (L/2 + B/2, B, T + B/2)
    body["box"] = {"half_x": 1.28, "half_y": 0.30, "depth": 0.45}
    bodies.append(body)

case = {
    "rho": rho, "g": g, "depth": depth,
    "bodies": bodies,
    "combined_modes": combined,
    "couplings": [{"bodies": [0, 1], "stiffness": [[float(f"{v:.17g}") for v in row] for row in K]}],
    "mesh_level": 1,
    "frequencies": {"period": [3.0]},
    "headings_deg": [90.0],
}
print(json.dumps(case, indent=1))
