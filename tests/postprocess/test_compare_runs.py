"""postprocess/compare_runs.py on synthetic time series with known differences: a run whose P
is the reference's plus 0.2 points after contact, whose deflection is 1 % larger and whose
deposit is 5 % lower, and which reaches the net 0.1 s later (compared since first contact)."""
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "postprocess"))
import compare_runs as cr  # noqa: E402


def series(delay=0.0, dp=0.0, defl_scale=1.0, deposit=0.4):
    t = np.round(np.arange(0.0, 3.0, 0.01), 10)
    t0 = 1.5 + delay
    after = t >= t0
    passing = np.where(after, 2.0 * (1.0 - np.exp(-(t - t0))) + dp, 0.0)
    return pd.DataFrame({"time_s": t, "P_percent": passing, "deposit_m": np.where(after, deposit, 0.0),
                         "deflection_m": np.where(after, defl_scale * 0.01 * (t - t0), 0.0),
                         "near_net": np.where(after, 10, 0), "door_open": (t >= 1.0).astype(int)})


def test_compare_reads_the_differences_since_contact():
    row = cr.compare(series(), series(delay=0.1, dp=0.2, defl_scale=1.01, deposit=0.38))
    assert row["dP_max_pp"] == pytest.approx(0.2, abs=1e-9)
    assert row["dP_final_pp"] == pytest.approx(0.2, abs=1e-9)
    # the later run is compared up to its own last time since contact (1.39 s)
    assert row["compared_until_s"] == pytest.approx(1.39)
    assert row["deposit_rel"] == pytest.approx(-0.05)
    # max deflection: reference 0.01 * 1.49, run 1.01 * 0.01 * 1.39
    assert row["deflection_rel"] == pytest.approx(1.01 * 1.39 / 1.49 - 1.0)


def test_identical_runs_differ_by_nothing():
    row = cr.compare(series(), series())
    assert row["dP_max_pp"] == 0.0 and row["deflection_rel"] == 0.0 and row["deposit_rel"] == 0.0
    assert cr.within(row, 0.3, 0.02)


def test_within_tolerances():
    row = {"dP_max_pp": 0.25, "deflection_rel": -0.03}
    assert cr.within(row, tolerance_p=0.3)
    assert not cr.within(row, tolerance_p=0.3, tolerance_deflection=0.02)
    assert not cr.within(row, tolerance_p=0.2)
    assert cr.within(row)


def test_command_line(tmp_path, capsys):
    series().to_csv(tmp_path / "ref.csv", index=False)
    series(dp=0.5).to_csv(tmp_path / "run.csv", index=False)
    code = cr.main([str(tmp_path / "ref.csv"), str(tmp_path / "run.csv"), "--labels", "ref", "run",
                    "--tolerance-P", "0.3", "--csv", str(tmp_path / "cmp.csv")])
    assert code == 1
    table = pd.read_csv(tmp_path / "cmp.csv")
    assert table["dP_max_pp"].iloc[0] == pytest.approx(0.5)
    assert "dP_max_pp" in capsys.readouterr().out
