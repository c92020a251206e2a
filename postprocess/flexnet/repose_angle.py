#!/usr/bin/env python3
"""Angle of repose of a sand pile (Section 3.1 of the paper), from a dump of the grains at rest
(calibration/sand_pile/in.sand_pile writes output/pile.dump: id type radius mass x y z ...).

As in the paper, from a side view of the pile:
- phi1, phi2: the angles of the two shoulders. The side view's silhouette is the highest grain
  top (z + radius) in bins of the horizontal coordinate; each shoulder is a straight line fitted
  to the silhouette where it lies between 20 % and 80 % of the pile's height;
- phi3 = atan(H / B), H the pile's height (highest grain top), B its base radius: the 95th
  percentile of the distances from the pile's axis of the grains that touch the base (bottom
  within 20 % of their radius of it), plus their radius; grains that rolled away are outliers
  that the percentile leaves out;
- the angle of repose is the mean of the three.
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet.dumps import read_last
from flexnet.plotting import command_line, guarded, pyplot, save
from flexnet import files


def silhouette(atoms, along, bin_width):
    """(bin centres, highest grain top per bin) of the side view that shows `along` (x or y)."""
    u = atoms[along].to_numpy()
    top = (atoms["z"] + atoms["radius"]).to_numpy()
    edges = np.arange(u.min() - 1e-9, u.max() + bin_width, bin_width)
    which = np.digitize(u, edges) - 1
    centres, heights = [], []
    for k in range(len(edges) - 1):
        mask = which == k
        if mask.any():
            centres.append(0.5 * (edges[k] + edges[k + 1]))
            heights.append(top[mask].max())
    return np.array(centres), np.array(heights)


def shoulder_fits(centres, heights, lo=0.2, hi=0.8):
    """The left and right shoulders' straight lines, fitted where the silhouette is between lo
    and hi of its maximum: [(slope, intercept, u_first, u_last)] for the two."""
    peak = int(np.argmax(heights))
    h = heights.max()
    fits = []
    for side in (slice(0, peak + 1), slice(peak, len(heights))):
        u, z = centres[side], heights[side]
        keep = (z >= lo * h) & (z <= hi * h)
        if keep.sum() < 2:
            raise ValueError("a shoulder has fewer than 2 silhouette points between "
                             f"{lo:.0%} and {hi:.0%} of the height: use a smaller bin")
        slope, intercept = np.polyfit(u[keep], z[keep], 1)
        fits.append((float(slope), float(intercept), float(u[keep][0]), float(u[keep][-1])))
    return fits


def shoulder_angles(centres, heights, lo=0.2, hi=0.8):
    """Angles (degrees) of the left and right shoulders (shoulder_fits)."""
    left, right = (float(np.degrees(np.arctan(abs(f[0])))) for f in
                   shoulder_fits(centres, heights, lo, hi))
    return left, right


def base_radius(atoms, percentile=95.0):
    """Base radius B (m) about the pile's axis (the mass centre in x, y)."""
    cx = np.average(atoms["x"], weights=atoms["mass"])
    cy = np.average(atoms["y"], weights=atoms["mass"])
    on_base = atoms[atoms["z"] - atoms["radius"] < 0.2 * atoms["radius"]]
    if on_base.empty:
        raise ValueError("no grain touches the base")
    reach = np.hypot(on_base["x"] - cx, on_base["y"] - cy) + on_base["radius"]
    return float(np.percentile(reach, percentile)), cx, cy


def above_base(atoms, base_z):
    """The grains above the base's top base_z (the others are the base), heights from it."""
    return atoms[atoms["z"] > base_z].assign(z=lambda a: a["z"] - base_z)


def repose_angles(atoms, along="x", bin_width=0.05, base_z=0.0):
    """phi1, phi2, phi3 (degrees), their mean, H and B (m), heights measured from base_z (the
    top of the base)."""
    atoms = above_base(atoms, base_z)
    centres, heights = silhouette(atoms, along, bin_width)
    phi1, phi2 = shoulder_angles(centres, heights)
    height = float((atoms["z"] + atoms["radius"]).max())
    radius, _, _ = base_radius(atoms)
    phi3 = float(np.degrees(np.arctan(height / radius)))
    return {"phi1_deg": phi1, "phi2_deg": phi2, "phi3_deg": phi3,
            "repose_deg": (phi1 + phi2 + phi3) / 3.0, "H_m": height, "B_m": radius}


def plot(atoms, along, bin_width, result, path):
    """Side view: the grains, the silhouette, the two fitted shoulder lines (phi1, phi2) and
    the cone of height H and base radius B about the pile's axis (phi3)."""
    plt = pyplot()
    centres, heights = silhouette(atoms, along, bin_width)
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.scatter(atoms[along], atoms["z"], s=4, c="tan")
    ax.plot(centres, heights, "k.-", lw=0.8, label="silhouette")
    for k, (slope, intercept, u0, u1) in enumerate(shoulder_fits(centres, heights)):
        u = np.array([u0, u1])
        ax.plot(u, slope * u + intercept, "-", color="tab:red", lw=2.0,
                label="shoulder fits (phi1, phi2)" if k == 0 else None)
    axis = np.average(atoms[along], weights=atoms["mass"])
    ax.plot([axis - result["B_m"], axis, axis + result["B_m"]], [0.0, result["H_m"], 0.0], "--",
            color="tab:blue", lw=1.0, label="H and B (phi3)")
    ax.set_aspect("equal")
    ax.set_xlabel(f"{along} (m)")
    ax.set_ylabel("z (m)")
    ax.set_title("phi1 {phi1_deg:.1f}, phi2 {phi2_deg:.1f}, phi3 {phi3_deg:.1f}, "
                 "repose {repose_deg:.1f} deg".format(**result))
    ax.legend(fontsize=7, loc="upper right")
    save(fig, path)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("dumps", nargs="+", type=Path, help="pile dumps (one per run)")
    parser.add_argument("--along", choices=["x", "y"], default="x",
                        help="horizontal axis of the side view (default x)")
    parser.add_argument("--bin", type=float, default=0.05, help="silhouette bin (m, 0.05)")
    parser.add_argument("--base-z", type=float, default=0.0,
                        help="height of the base's top (m): grains below it are the base")
    parser.add_argument("--csv", type=Path, help="write the angles of every run here")
    parser.add_argument("--plot", type=Path, help="side-view plot of the first run")
    args = parser.parse_args(argv)
    rows = []
    for path in args.dumps:
        atoms = read_last(path)
        row = {"dump": str(path)}
        row.update(repose_angles(atoms, args.along, args.bin, args.base_z))
        rows.append(row)
        if args.plot and len(rows) == 1:
            plot(above_base(atoms, args.base_z), args.along, args.bin, row, args.plot)
    table = pd.DataFrame(rows)
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    if len(rows) > 1:
        print(f"mean angle of repose {table['repose_deg'].mean():.2f} deg, "
              f"spread (sample std) {table['repose_deg'].std():.2f} deg over {len(rows)} runs")
    if args.csv:
        files.write_csv(table, args.csv, index=False)
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
