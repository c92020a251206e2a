"""postprocess/repose_angle.py on synthetic piles with known angles: a cone of small spheres
at 30 and at 20 degrees gives phi1 = phi2 = phi3 = the cone's angle within 1 degree; a grain
that rolled far away does not change the base radius."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import repose_angle as ra

ROOT = Path(__file__).resolve().parents[2]

R = 0.004


def cone(angle_deg, base=0.5, step=2 * R):
    """Spheres filling a cone standing on z = 0 (their tops follow the surface)."""
    height = base * np.tan(np.radians(angle_deg))
    rows = []
    for x in np.arange(-base, base + 1e-9, step):
        for y in np.arange(-base, base + 1e-9, step):
            rho = np.hypot(x, y)
            if rho > base - R:
                continue
            surface = height * (1.0 - rho / base)
            for z in np.arange(R, max(surface - R, R) + 1e-9, 4 * R):
                rows.append((x, y, z))
            rows.append((x, y, max(surface - R, R)))
    frame = pd.DataFrame(rows, columns=["x", "y", "z"])
    frame["radius"] = R
    frame["mass"] = 1.0
    return frame


@pytest.mark.parametrize("angle", [30.0, 20.0])
def test_cone_angles(angle):
    result = ra.repose_angles(cone(angle), "x", 0.02)
    for key in ("phi1_deg", "phi2_deg", "phi3_deg", "repose_deg"):
        assert result[key] == pytest.approx(angle, abs=1.0), key


def test_runaway_grain_is_an_outlier():
    atoms = cone(30.0)
    runaway = pd.DataFrame([{"x": 1.4, "y": 0.0, "z": R, "radius": R, "mass": 1.0}])
    with_it = pd.concat([atoms, runaway], ignore_index=True)
    assert ra.base_radius(with_it)[0] == pytest.approx(ra.base_radius(atoms)[0], rel=0.01)


def test_command_line(tmp_path):
    atoms = cone(30.0)
    atoms.insert(0, "id", range(1, len(atoms) + 1))
    atoms.insert(1, "type", 1)
    dump = tmp_path / "pile.dump"
    dump.write_text(f"ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n{len(atoms)}\n"
                    "ITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n0 1\n"
                    f"ITEM: ATOMS {' '.join(atoms.columns)}\n"
                    + atoms.to_csv(sep=" ", header=False, index=False))
    assert ra.main([str(dump), str(dump), "--bin", "0.02", "--csv", str(tmp_path / "a.csv"),
                    "--plot", str(tmp_path / "a.png")]) == 0
    table = pd.read_csv(tmp_path / "a.csv")
    assert len(table) == 2 and (tmp_path / "a.png").stat().st_size > 0
