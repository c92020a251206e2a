"""The openings of a rhombic wire mesh (fix wirenet) and how they change shape: the knots'
lattice rebuilt from the net's specification as src_plugin/fix_wirenet_kernel.cpp builds it
(the same particles in the same order, so a particle's index is its atom ID less the net's
first ID), and per rhombus its two diagonals from its four knots' positions.

A rhombus of the lattice has knots at (p, q), (p + n, q), (p, q + n) and (p + n, q + n),
n = mesh / spacing: its across diagonal joins (p, q) and (p + n, q + n), its up diagonal
(p + n, q) and (p, q + n). Its elongation is up over across (1 for the decks' square openings at
45 degrees; above 1: stretched along the net's height, as a deposit pressing on the net's
lower part and hanging from its top stretches it), its area half the cross product of the two.
"""
import math

import numpy as np
import pandas as pd

TOLERANCE = 1e-9


def lattice(width, height, mesh, spacing, angle_deg=45.0):
    """The net's particles in fix wirenet's order: a DataFrame of p, q, u, v (m, in the net's
    plane) and knot (both wires cross there)."""
    n = int(round(mesh / spacing))
    alpha = math.radians(angle_deg)
    du, dv = spacing * math.cos(alpha), spacing * math.sin(alpha)
    sum_max = int(math.floor(width / du + TOLERANCE))
    diff_max = int(math.floor(height / dv + TOLERANCE))
    rows = []
    for total in range(sum_max + 1):
        for diff in range(diff_max + 1):
            if (total + diff) % 2:
                continue
            p, q = (total + diff) // 2, (total - diff) // 2
            on_a, on_b = q % n == 0, p % n == 0
            if on_a or on_b:
                rows.append((p, q, du * total, dv * diff, on_a and on_b))
    return pd.DataFrame(rows, columns=["p", "q", "u", "v", "knot"]), n


def rhombi(table, n):
    """The rhombi of a lattice: per rhombus the indices (rows of table) of its corners (p, q),
    (p + n, q), (p, q + n), (p + n, q + n), as columns a, b, c, d."""
    index = {(int(p), int(q)): i for i, (p, q, knot) in enumerate(zip(table.p, table.q, table.knot)) if knot}
    rows = []
    for (p, q), a in index.items():
        b, c, d = index.get((p + n, q)), index.get((p, q + n)), index.get((p + n, q + n))
        if b is not None and c is not None and d is not None:
            rows.append((a, b, c, d))
    return pd.DataFrame(rows, columns=["a", "b", "c", "d"])


def opening_shapes(positions, corners):
    """Per rhombus (corners: rhombi()) from the particles' positions (an array of rows x, y, z
    in lattice order): across and up diagonals (m), elongation (up / across) and area (m^2)."""
    x = np.asarray(positions, dtype=float)
    across = x[corners.d.to_numpy()] - x[corners.a.to_numpy()]
    up = x[corners.c.to_numpy()] - x[corners.b.to_numpy()]
    d_across = np.linalg.norm(across, axis=1)
    d_up = np.linalg.norm(up, axis=1)
    area = 0.5 * np.linalg.norm(np.cross(across, up), axis=1)
    return pd.DataFrame({"across_m": d_across, "up_m": d_up, "elongation": d_up / d_across, "area_m2": area})


def summary(shapes, initial, heights, net_height):
    """The elongation's mean, largest and the means over the lower and upper third of the net's
    height, and the mean area over the initial one (shapes, initial: opening_shapes of the
    deformed and the made net; heights: each rhombus's centre height in the net's plane, m)."""
    heights = np.asarray(heights, dtype=float)
    low, high = heights < net_height / 3.0, heights > 2.0 * net_height / 3.0
    e = shapes["elongation"].to_numpy()
    return {"openings": len(e), "elongation_mean": float(e.mean()), "elongation_max": float(e.max()),
            "elongation_low_third": float(e[low].mean()) if low.any() else math.nan,
            "elongation_high_third": float(e[high].mean()) if high.any() else math.nan,
            "area_ratio_mean": float((shapes["area_m2"] / initial["area_m2"]).mean())}
