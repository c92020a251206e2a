"""postprocess/deposit_profile.py on a synthetic wedge: grains stacked so that the surface falls
linearly from 0.4 m at the net to 0 at 1 m upstream, small grains in the lower half and large
ones in the upper half (perfect reverse segregation), one moving grain that is not deposit."""
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet import deposit_profile as dp

ROOT = Path(__file__).resolve().parents[2]

X_NET, R = 5.0, 0.01


def wedge():
    rows = []
    for x in np.arange(X_NET - 0.975, X_NET, 0.05):
        height = 0.4 * (1.0 - (X_NET - x) / 1.0)
        for z in np.arange(R, height - R + 1e-9, 2 * R):
            kind = 1 if z < 0.2 else 4
            rows.append({"type": kind, "radius": R, "mass": 1.0, "x": x, "y": 0.0, "z": z,
                         "vx": 0.0, "vy": 0.0, "vz": 0.0})
    rows.append({"type": 4, "radius": R, "mass": 1.0, "x": X_NET - 0.5, "y": 0.0, "z": 0.9,
                 "vx": 3.0, "vy": 0.0, "vz": 0.0})  # a flying grain
    return pd.DataFrame(rows)


def test_profile_follows_the_wedge():
    atoms = dp.at_rest(wedge(), 0.05)
    profile = dp.wedge_profile(atoms, X_NET, 1.0, 0.05)
    expected = 0.4 * (1.0 - profile["distance_to_net_m"])
    assert np.abs(profile["height_m"] - expected).max() < 2 * R + 0.4 * 0.05


def test_segregation_small_low_large_high():
    seg = dp.segregation(dp.at_rest(wedge(), 0.05), X_NET, 1.0, 0.05)
    low, high = seg[seg["z_m"] < 0.2], seg[seg["z_m"] > 0.2]
    assert (low["small_percent"] == 100.0).all() and (high["large_percent"] == 100.0).all()
    assert seg["mass_kg"].sum() == len(dp.at_rest(wedge(), 0.05))


def test_command_line(tmp_path):
    dump = tmp_path / "grains.final.dump"
    atoms = wedge()
    atoms.insert(0, "id", range(1, len(atoms) + 1))
    header = ("ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n{n}\nITEM: BOX BOUNDS ff ff ff\n"
              "0 6\n-1 1\n0 2\nITEM: ATOMS {cols}\n").format(n=len(atoms), cols=" ".join(atoms.columns))
    dump.write_text(header + atoms.to_csv(sep=" ", header=False, index=False))
    assert dp.main([str(dump), "--x-net", str(X_NET), "--out", str(tmp_path / "out")]) == 0
    assert (tmp_path / "out" / "deposit_profile.png").stat().st_size > 0
