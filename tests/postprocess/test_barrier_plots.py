"""postprocess/barrier_plots.py on a small synthetic time series with known answers: the
first contact is the first row after the door opens with a grain at the net, times are counted
from it, and the summary reads the final P and the largest deflection."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import barrier_plots as bp

ROOT = Path(__file__).resolve().parents[2]


def synthetic():
    t = np.round(np.arange(0.0, 3.0, 0.1), 10)
    door = (t >= 1.0).astype(int)
    near = np.where(t >= 1.5, 12, 0)
    near[3] = 5  # a grain near the net while the door is still shut does not count
    passing = np.where(t >= 1.5, 2.0 * (1.0 - np.exp(-(t - 1.5))), 0.0)
    return pd.DataFrame({"time_s": t, "P_percent": passing, "passed_kg": passing,
                         "deposit_m": np.where(t >= 1.5, 0.2, 0.0),
                         "deflection_m": np.where(t >= 1.5, 0.01 * (t - 1.5), 0.0),
                         "near_net": near, "ke_J": 1.0, "door_open": door})


def test_first_contact_and_time_since_it():
    frame = synthetic()
    assert bp.first_contact_time(frame) == pytest.approx(1.5)
    since = bp.since_contact(frame)
    assert since["t_impact_s"].iloc[0] == pytest.approx(0.0)
    assert since["t_impact_s"].iloc[-1] == pytest.approx(1.4)


def test_summary_row():
    row = bp.summary_row("x", synthetic())
    assert row["P_final_percent"] == pytest.approx(2.0 * (1.0 - np.exp(-1.4)))
    assert row["deflection_max_m"] == pytest.approx(0.014)
    assert row["deposit_final_m"] == pytest.approx(0.2)


def test_largest_deflection_prefers_the_every_step_peak():
    frame = synthetic()
    assert bp.largest_deflection(frame) == pytest.approx(0.014)   # sampled: no peak column
    # a 0.03 m peak between two output rows, then the net springs back
    frame["deflection_peak_m"] = np.where(frame["time_s"] >= 1.95, 0.03, frame["deflection_m"])
    assert bp.largest_deflection(frame) == pytest.approx(0.03)
    assert bp.summary_row("x", frame)["deflection_max_m"] == pytest.approx(0.03)


def test_never_reached():
    frame = synthetic()
    frame["near_net"] = 0
    assert np.isnan(bp.first_contact_time(frame))
    with pytest.raises(ValueError):
        bp.since_contact(frame)


def test_command_line_writes_plots(tmp_path):
    path = tmp_path / "run" / "timeseries.csv"
    path.parent.mkdir()
    synthetic().to_csv(path, index=False)
    assert bp.main([str(path), "--out", str(tmp_path / "plots"),
                    "--mark", "paper: simulation and test", "1.7"]) == 0
    for name in ("passing_ratio.png", "deposition.png", "summary.csv"):
        assert (tmp_path / "plots" / name).stat().st_size > 0


def test_a_resumed_run_replaces_the_rows_it_repeats(tmp_path):
    # the first run reached 2.9 s, its restart file was from 2.0 s: the resumed run appends
    # (after fix print's '#' line) the rows from 2.0 s on, which replace the first run's
    first = synthetic()
    resumed = first[first["time_s"] >= 2.0].copy()
    resumed["P_percent"] += 0.5
    path = tmp_path / "timeseries.csv"
    first.to_csv(path, index=False)
    with open(path, "a") as handle:
        handle.write("# Fix print output for fix series\n")
        resumed.to_csv(handle, index=False, header=False)
    frame = bp.read_timeseries(path)
    assert len(frame) == len(first)
    assert frame["time_s"].is_monotonic_increasing
    late = frame["time_s"] >= 2.0
    np.testing.assert_allclose(frame.loc[late, "P_percent"], first.loc[first["time_s"] >= 2.0, "P_percent"] + 0.5)
    np.testing.assert_allclose(frame.loc[~late, "P_percent"], first.loc[first["time_s"] < 2.0, "P_percent"])


def test_net_loads_in_the_summary_and_their_plot(tmp_path):
    frame = synthetic()
    row = bp.summary_row("x", frame)
    assert np.isnan(row["load_x_peak_N"])  # a time series from before the load columns
    impact = np.where(frame["time_s"] >= 1.5, 1.0, 0.0)
    frame["load_x_N"] = impact * 800.0 * (1 + np.exp(-(frame["time_s"] - 1.5)))
    frame["R_x_N"] = frame["load_x_N"] * 1.01
    frame["T_max_N"] = impact * 300.0
    row = bp.summary_row("x", frame)
    assert row["load_x_peak_N"] == pytest.approx(1600.0)
    assert row["R_x_peak_N"] == pytest.approx(1616.0)
    assert row["T_max_peak_N"] == pytest.approx(300.0)
    frame.to_csv(tmp_path / "timeseries.csv", index=False)
    assert bp.main([str(tmp_path / "timeseries.csv"), "--out", str(tmp_path / "plots")]) == 0
    assert (tmp_path / "plots" / "net_loads.png").stat().st_size > 10000
