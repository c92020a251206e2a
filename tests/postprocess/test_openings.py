"""flexnet.openings and postprocess/openings.py on nets with known answers: the lattice has fix
wirenet's counts (the Table 4 net: 3485 particles, 406 knots, tests/unit), a net stretched
along its height by 20 % has openings 1.2 times as long as wide and 1.2 times the area, and the
command reads a synthetic run folder and refuses a dump of another net."""
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from flexnet import openings

ROOT = Path(__file__).resolve().parents[2]


def test_lattice_counts_of_the_paper_net():
    table, n = openings.lattice(1.5, 1.45, 0.075, 0.015)
    assert n == 5 and len(table) == 3485 and int(table.knot.sum()) == 406
    corners = openings.rhombi(table, n)
    assert len(corners) > 300


def test_a_stretch_along_the_height_elongates_every_opening():
    table, n = openings.lattice(0.6, 0.6, 0.075, 0.015)
    corners = openings.rhombi(table, n)
    made = np.column_stack([np.zeros(len(table)), table.u, table.v])
    stretched = made * np.array([1.0, 1.0, 1.2])
    initial = openings.opening_shapes(made, corners)
    shapes = openings.opening_shapes(stretched, corners)
    assert initial["elongation"].to_numpy() == pytest.approx(1.0)
    assert initial["up_m"].to_numpy() == pytest.approx(0.075 * math.sqrt(2))
    assert shapes["elongation"].to_numpy() == pytest.approx(1.2)
    numbers = openings.summary(shapes, initial, 0.5 * (table.v[corners.b].to_numpy() + table.v[corners.c].to_numpy()), 0.6)
    assert numbers["area_ratio_mean"] == pytest.approx(1.2)
    assert numbers["elongation_low_third"] == pytest.approx(1.2)


def write_run(folder, stretch, particles=None):
    folder.mkdir()
    description = {"width_m": 0.3, "net_h_m": 0.3, "mesh_m": 0.075, "spacing_m": 0.015, "x_net_m": 2.0, "gap_m": 0.05}
    (folder / "run.json").write_text(json.dumps({"format": "liggghts-flexnet run description 1", **description}))
    table, _ = openings.lattice(0.3, 0.3, 0.075, 0.015)
    rows = table if particles is None else table.iloc[:particles]
    lines = ["ITEM: TIMESTEP", "100", "ITEM: NUMBER OF ATOMS", str(len(rows)), "ITEM: BOX BOUNDS ff ff ff",
             "0 3", "-1 1", "0 1", "ITEM: ATOMS id type radius x y z"]
    for i, (u, v) in enumerate(zip(rows.u, rows.v)):
        lines.append(f"{1001 + i} 5 0.005 2.0 {u - 0.15} {0.05 + stretch * v}")
    (folder / "net.final.dump").write_text("\n".join(lines) + "\n")


def test_command_line_on_a_run_folder(tmp_path):
    write_run(tmp_path / "run", 1.1)
    proc = subprocess.run([sys.executable, str(ROOT / "postprocess" / "openings.py"), str(tmp_path / "run")],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "elongation_mean: 1.1" in proc.stdout
    assert (tmp_path / "run" / "openings.png").exists() and (tmp_path / "run" / "openings.csv").exists()
    write_run(tmp_path / "short", 1.0, particles=50)
    bad = subprocess.run([sys.executable, str(ROOT / "postprocess" / "openings.py"), str(tmp_path / "short")],
                         capture_output=True, text=True)
    assert bad.returncode == 1 and "net.final.dump" in bad.stderr and "Traceback" not in bad.stderr
