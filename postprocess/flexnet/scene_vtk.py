#!/usr/bin/env python3
"""The scene of a barrier run for ParaView, as legacy VTK files that ParaView and VTK read
directly: the net at each output step as lines (its bonds) between points (its particles),
and the channel's walls once, written into <run>/scene/. The grains are the run's own
particles_<step>.vtk (LIGGGHTS's dump custom/vtk). Needs the run made with -var vtk_every N,
which also writes the net's particles (net_vtk.<step>.dump) and, for a flexible net, the bonds'
local output (bonds.<step>.local); the geometry comes from the run's run.json.

  net_<step>.vtk  points: the net's particles (id); lines: every bond the net started with,
                  with cell data intact (1, 0 once broken), fn_N (normal force, tension
                  positive), sigma_Pa and tau_Pa (peak stresses, P&C 2004 Eq. 15), stretch_m;
                  a broken bond carries zeros. A rigid net (RNB) has points only.
  walls.vtk       polygons: bed, side walls, back wall, door (removed when the flow starts),
                  the catch zone's end, with cell data part (0 bed, 1 sides, 2 back, 3 door,
                  4 catch end); in the run's slope coordinates (x down the slope, z normal to
                  the bed), as the particles are: postprocess/paraview_scene.py turns them all.

  flexnet scene cases/demo/output
"""
import sys
from pathlib import Path

import numpy as np

from flexnet.dumps import snapshots, step_files
from flexnet.run_description import load
from flexnet.plotting import command_line, guarded

BOND_COLUMNS = ["id_lo", "id_hi", "length_m", "fn_N", "fs_N", "mt_Nm", "mb_Nm", "sigma_Pa", "tau_Pa", "stretch_m"]
WALL_PARTS = {"bed": 0, "sides": 1, "back": 2, "door": 3, "catch": 4}


def read_one(path):
    """The only snapshot of a dump file (one step per file) as (step, DataFrame)."""
    return next(iter(snapshots(path)))


def net_lines(particles, bonds, all_pairs):
    """Points, lines (index pairs into the points) and cell data of one output step: every pair of
    all_pairs (id_lo, id_hi) is a line, with this step's values where the bond is intact and
    zeros (intact 0) where it broke."""
    ids = particles["id"].to_numpy(dtype=int)
    index = {i: k for k, i in enumerate(ids)}
    now = {}
    if bonds is not None:
        for row in bonds.to_numpy():
            now[(int(row[0]), int(row[1]))] = row
    lines, cells = [], {"intact": [], "fn_N": [], "sigma_Pa": [], "tau_Pa": [], "stretch_m": []}
    for pair in all_pairs:
        if pair[0] not in index or pair[1] not in index:
            continue
        lines.append((index[pair[0]], index[pair[1]]))
        row = now.get(pair)
        cells["intact"].append(0 if row is None else 1)
        for name, column in (("fn_N", 3), ("sigma_Pa", 7), ("tau_Pa", 8), ("stretch_m", 9)):
            cells[name].append(0.0 if row is None else float(row[column]))
    points = particles[["x", "y", "z"]].to_numpy(dtype=float)
    return points, np.array(lines, dtype=int).reshape(-1, 2), {k: np.array(v) for k, v in cells.items()}, ids


def wall_polygons(description, height):
    """The walls as (points, polygons as point-index lists, part per polygon), slope coordinates."""
    hw = 0.5 * description["width_m"]
    x0, x_tank, x_end = 0.0, description["x_tank_m"], description["x_catch_m"]
    quads = [
        ("bed", [(-0.05, -hw, 0.0), (x_end, -hw, 0.0), (x_end, hw, 0.0), (-0.05, hw, 0.0)]),
        ("sides", [(x0, -hw, 0.0), (x_end, -hw, 0.0), (x_end, -hw, height), (x0, -hw, height)]),
        ("sides", [(x0, hw, 0.0), (x_end, hw, 0.0), (x_end, hw, height), (x0, hw, height)]),
        ("back", [(x0, -hw, 0.0), (x0, hw, 0.0), (x0, hw, height), (x0, -hw, height)]),
        ("door", [(x_tank, -hw, 0.0), (x_tank, hw, 0.0), (x_tank, hw, height), (x_tank, -hw, height)]),
        ("catch", [(x_end, -hw, 0.0), (x_end, hw, 0.0), (x_end, hw, height), (x_end, -hw, height)]),
    ]
    points = [p for _, quad in quads for p in quad]
    polygons = [[4 * k + c for c in range(4)] for k in range(len(quads))]
    return np.array(points), polygons, [WALL_PARTS[name] for name, _ in quads]


def vtk_text(title, points, lines=(), polygons=(), point_data=None, cell_data=None):
    """A legacy ASCII VTK POLYDATA file's text."""
    out = ["# vtk DataFile Version 3.0", title[:250], "ASCII", "DATASET POLYDATA",
           f"POINTS {len(points)} double"]
    out += [f"{x:.9g} {y:.9g} {z:.9g}" for x, y, z in points]
    if len(lines):
        out.append(f"LINES {len(lines)} {3 * len(lines)}")
        out += [f"2 {a} {b}" for a, b in lines]
    if len(polygons):
        out.append(f"POLYGONS {len(polygons)} {sum(len(p) + 1 for p in polygons)}")
        out += [" ".join(str(v) for v in [len(p)] + list(p)) for p in polygons]

    def fields(data):
        text = []
        for name, values in data.items():
            kind = "int" if np.issubdtype(np.asarray(values).dtype, np.integer) else "double"
            text += [f"SCALARS {name} {kind} 1", "LOOKUP_TABLE default"]
            text += [f"{v:.9g}" if kind == "double" else str(int(v)) for v in values]
        return text

    if point_data:
        out.append(f"POINT_DATA {len(points)}")
        out += fields(point_data)
    if cell_data:
        out.append(f"CELL_DATA {len(lines) + len(polygons)}")
        out += fields(cell_data)
    return "\n".join(out) + "\n"


def write_scene(run, height=None):
    """Writes <run>/scene/walls.vtk and net_<step>.vtk for every output step; returns
    {"walls": path, "net": [paths]}."""
    run = Path(run)
    description = load(run)
    scene = run / "scene"
    scene.mkdir(exist_ok=True)
    height = height or 1.2 * (description["gap_m"] + description["net_h_m"])
    points, polygons, parts = wall_polygons(description, height)
    walls = scene / "walls.vtk"
    walls.write_text(vtk_text("liggghts-flexnet walls (slope coordinates)", points, polygons=polygons,
                              cell_data={"part": np.array(parts, dtype=int)}))
    nets = step_files(run, r"net_vtk\.(\d+)\.dump")
    bonds = step_files(run, r"bonds\.(\d+)\.local")
    if not nets:
        raise FileNotFoundError(f"{run}: no net_vtk.<step>.dump: run the deck with -var vtk_every N")
    all_pairs = []
    if bonds:
        first = read_one(next(iter(bonds.values())))[1]
        all_pairs = sorted({(int(a), int(b)) for a, b in first[first.columns[:2]].to_numpy()})
    written = []
    for step, path in nets.items():
        particles = read_one(path)[1]
        table = read_one(bonds[step])[1] if step in bonds else None
        pts, lines, cells, ids = net_lines(particles, table, all_pairs)
        out = scene / f"net_{step}.vtk"
        out.write_text(vtk_text(f"liggghts-flexnet net at step {step}", pts, lines=lines,
                                point_data={"id": ids}, cell_data=cells if len(lines) else None))
        written.append(out)
    return {"walls": walls, "net": written}


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("run", type=Path, help="a barrier run's output folder (run with -var vtk_every N)")
    parser.add_argument("--wall-height", type=float, default=None,
                        help="height of the drawn walls (m; default 1.2 x (gap + net height))")
    args = parser.parse_args(argv)
    written = write_scene(args.run, args.wall_height)
    print(f"scene: {written['walls']} and {len(written['net'])} net files in {args.run / 'scene'}")
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
