"""postprocess/wedge_overlay.py on synthetic wedges with known answers: a surface falling
linearly from 0.5 m at the net to 0 at 2 m upstream ends (below 0.1 m) 1.6 m upstream; one
that stays above the threshold is as long as its profile."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import wedge_overlay as wo

ROOT = Path(__file__).resolve().parents[2]


def profile(height_at, length=3.0, bin_width=0.05):
    distance = np.arange(0.5 * bin_width, length, bin_width)
    return pd.DataFrame({"x_m": 6.5 - distance, "distance_to_net_m": distance,
                         "height_m": [height_at(d) for d in distance]})


def segregation(small_low, small_high):
    return pd.DataFrame({"z_m": [0.025, 0.075, 0.125, 0.175], "mass_kg": [1.0, 1.0, 3.0, 1.0],
                         "small_percent": [small_low, 30.0, 10.0, small_high],
                         "large_percent": [100 - small_low, 70.0, 90.0, 100 - small_high]})


def test_wedge_length_where_the_surface_falls_below_the_threshold():
    linear = profile(lambda d: max(0.5 * (1.0 - d / 2.0), 0.0))
    # 0.5 (1 - d / 2) < 0.1 from d = 1.6 m: the bin starting at 1.6 m is the first below
    assert wo.wedge_length(linear, 0.1) == pytest.approx(1.6, abs=1e-9)
    assert wo.wedge_length(profile(lambda d: 0.3, length=1.0), 0.1) == pytest.approx(1.0)
    assert wo.wedge_length(profile(lambda d: 0.0), 0.1) == pytest.approx(0.0)


def test_row_and_command_line(tmp_path):
    folders = []
    for k, (top, small) in enumerate([(0.5, 45.0), (0.7, 50.0)]):
        folder = tmp_path / f"run{k}"
        folder.mkdir()
        profile(lambda d: max(top * (1.0 - d / 2.0), 0.0)).to_csv(folder / "deposit_profile.csv",
                                                                  index=False)
        segregation(small, 8.0).to_csv(folder / "segregation.csv", index=False)
        folders.append(str(folder))
    row = wo.wedge_row("a", *wo.read_run(folders[1]), 0.1)
    assert row["height_at_net_m"] == pytest.approx(0.7 * (1.0 - 0.025 / 2.0))
    assert row["length_m"] == pytest.approx(1.70, abs=1e-9)  # below 0.1 from d = 1.71: bin 1.70-1.75
    assert row["small_lowest_bin_percent"] == 50.0
    # upper half: the bins at 0.125 and 0.175 m (above 0.0875), mass 3 and 1
    assert row["small_upper_half_percent"] == pytest.approx((3 * 10.0 + 1 * 8.0) / 4)
    assert wo.main(folders + ["--labels", "a", "b", "--out", str(tmp_path / "out")]) == 0
    table = pd.read_csv(tmp_path / "out" / "wedges.csv")
    assert list(table["run"]) == ["a", "b"] and table["length_m"].iloc[0] == pytest.approx(1.6)
    assert (tmp_path / "out" / "wedges.png").stat().st_size > 0
    assert wo.main(folders + ["--name", "group", "--out", str(tmp_path / "out")]) == 0
    assert list(pd.read_csv(tmp_path / "out" / "group.csv")["run"]) == ["run0", "run1"]
    with pytest.raises(SystemExit):
        wo.main(folders + ["--labels", "a", "--out", str(tmp_path / "out")])
