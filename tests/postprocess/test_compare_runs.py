"""postprocess/compare_runs.py on synthetic time series with known differences: a run whose P
is the reference's plus 0.2 points after contact, whose deflection is 1 % larger and whose
deposit is 5 % lower, and which reaches the net 0.1 s later (compared since first contact)."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import compare_runs as cr
from flexnet.stats import t_quantile

ROOT = Path(__file__).resolve().parents[2]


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


def test_mean_difference_by_hand():
    # samples 1, 2, 3 (mean 2, variance 1) and 4, 6 (mean 5, variance 2): difference 3,
    # se = sqrt(1/3 + 2/2), Welch dof = (4/3)^2 / ((1/3)^2/2 + 1^2/1) = 1.6842
    row = cr.mean_difference([1.0, 2.0, 3.0], [4.0, 6.0])
    se = (1.0 / 3.0 + 1.0) ** 0.5
    dof = (4.0 / 3.0) ** 2 / ((1.0 / 3.0) ** 2 / 2 + 1.0)
    assert row["difference"] == pytest.approx(3.0) and row["se"] == pytest.approx(se)
    assert row["dof"] == pytest.approx(dof)
    assert row["ci_high"] - row["difference"] == pytest.approx(t_quantile(dof) * se)
    with pytest.raises(ValueError):
        cr.mean_difference([1.0], [2.0, 3.0])


@pytest.mark.parametrize("low, high, expected", [(-0.2, 0.3, "equivalent"), (0.6, 0.9, "different"),
                                                 (-0.9, -0.6, "different"), (0.2, 0.7, "not resolved")])
def test_verdicts(low, high, expected):
    assert cr.verdict(low, high, 0.5) == expected


def ensemble(offsets, **kwargs):
    return [series(dp=dp, **kwargs) for dp in offsets]


def test_ensembles_of_the_same_setting_are_equivalent_and_shifted_ones_different():
    ref = ensemble([-0.3, 0.0, 0.3])
    same = cr.compare_ensembles(ref, ensemble([-0.25, 0.05, 0.2]), {"P_final_percent": 1.0})
    row = same.set_index("figure").loc["P_final_percent"]
    assert row["difference"] == pytest.approx(0.0, abs=1e-9) and row["verdict"] == "equivalent"
    shifted = cr.compare_ensembles(ref, ensemble([2.7, 3.0, 3.3], defl_scale=1.2),
                                   {"P_final_percent": 1.0, "deflection_max_m": 0.02})
    rows = shifted.set_index("figure")
    assert rows.loc["P_final_percent", "difference"] == pytest.approx(3.0)
    assert rows.loc["P_final_percent", "verdict"] == "different"
    # every run's deflection is 1.2 times the reference's (no spread): +20 %, outside 2 %
    assert rows.loc["deflection_max_m", "difference"] == pytest.approx(0.2)
    assert rows.loc["deflection_max_m", "verdict"] == "different"
    assert rows.loc["deposit_final_m", "verdict"] == ""


def test_ensemble_command_line(tmp_path, capsys):
    paths = []
    for k, dp in enumerate([-0.3, 0.0, 0.3, -0.2, 0.1, 0.4]):
        path = tmp_path / f"run{k}.csv"
        series(dp=dp).to_csv(path, index=False)
        paths.append(str(path))
    out = tmp_path / "ensemble.csv"
    assert cr.main(["--ensemble", "3"] + paths + ["--tolerance-P", "1.0", "--csv", str(out)]) == 0
    assert pd.read_csv(out)["verdict"].iloc[0] == "equivalent"
    assert cr.main(["--ensemble", "3"] + paths + ["--tolerance-P", "0.05"]) == 1
    with pytest.raises(SystemExit):
        cr.main(["--ensemble", "1"] + paths)
