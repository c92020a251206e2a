#!/usr/bin/env python3
"""How the net's openings changed shape at the end of a barrier run (issue 41): from the run's
net.final.dump (written by every barrier deck at its end) and its run.json (the net's size,
mesh and spacing), each rhombus's elongation (its diagonal along the net's height over the one
across it; 1 when made) and area (flexnet.openings). Writes openings.csv (one row per opening:
its centre across and up the net, diagonals, elongation, area over the made one) and
openings.png (the elongation over the net, as seen from upstream), and prints the summary
(mean, largest, lower and upper third, area). The rigid netting barrier does not deform.

  flexnet openings cases/parametric/output/150_flexible_seed1000003
"""
import sys
from pathlib import Path

import numpy as np

from flexnet.dumps import read_last
from flexnet import files, openings, run_description
from flexnet.plotting import command_line, guarded, pyplot, save


def run_openings(folder):
    """(per-opening table, summary) of the run in folder."""
    folder = Path(folder)
    description = run_description.load(folder)
    table, n = openings.lattice(description["width_m"], description["net_h_m"], description["mesh_m"],
                                description["spacing_m"])
    atoms = read_last(folder / "net.final.dump").sort_values("id")
    if len(atoms) != len(table):
        raise ValueError(f"{folder / 'net.final.dump'}: {len(atoms)} net particles, the net of run.json has "
                         f"{len(table)}")
    corners = openings.rhombi(table, n)
    # the net as made: the plane x = x_net, u across (y from -width/2), v up from the gap (z)
    made = np.column_stack([np.full(len(table), description["x_net_m"]), table.u - 0.5 * description["width_m"],
                            table.v + description["gap_m"]])
    initial = openings.opening_shapes(made, corners)
    shapes = openings.opening_shapes(atoms[["x", "y", "z"]].to_numpy(), corners)
    centre_u = 0.5 * (table.u.to_numpy()[corners.a] + table.u.to_numpy()[corners.d]) - 0.5 * description["width_m"]
    centre_v = 0.5 * (table.v.to_numpy()[corners.b] + table.v.to_numpy()[corners.c])
    shapes.insert(0, "centre_up_m", centre_v)
    shapes.insert(0, "centre_across_m", centre_u)
    shapes["area_ratio"] = shapes["area_m2"] / initial["area_m2"]
    return shapes, openings.summary(shapes, initial, centre_v, description["net_h_m"])


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("run", type=Path, help="a barrier run's output folder")
    parser.add_argument("--out", "--out-dir", dest="out_dir", metavar="FOLDER", type=Path, help="where openings.csv and openings.png go (default: the run's)")
    args = parser.parse_args(argv)
    try:
        shapes, numbers = run_openings(args.run)
    except (ValueError, FileNotFoundError, KeyError) as error:
        print(f"openings: {error}", file=sys.stderr)
        return 1
    out = args.out_dir or args.run
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / "openings.csv.tmp"
    files.write_csv(shapes, tmp, index=False, float_format="%.6g")
    tmp.replace(out / "openings.csv")
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 5))
    points = ax.scatter(shapes.centre_across_m, shapes.centre_up_m, c=shapes.elongation, cmap="viridis", s=40,
                        marker="D")
    fig.colorbar(points, ax=ax, label="opening elongation (up / across diagonal; 1 as made)")
    ax.set_xlabel("across the channel (m)")
    ax.set_ylabel("up the net from its bottom edge (m)")
    ax.set_aspect("equal")
    ax.set_title(f"Openings at the end of {args.run.name}")
    save(fig, out / "openings.png")
    for key, value in numbers.items():
        print(f"{key}: {value:.4g}" if isinstance(value, float) else f"{key}: {value}")
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
