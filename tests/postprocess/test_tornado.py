"""postprocess/tornado.py on synthetic runs: a baseline of three seeds and three settings that
each change one input, with P values chosen so that the Welch intervals are known; the table's
changes, deltas, intervals, order and verdicts against the gap to the paper, and the command
line's chart and CSV."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import tornado

ROOT = Path(__file__).resolve().parents[2]


def runs_table():
    rows = []
    # baseline P 2.5 +- 0.1 (gap to the paper's 1.7: 0.8 points)
    settings = {"base": ({}, [2.4, 2.5, 2.6]), "wire": ({"setting_E_wire_Pa": 1e11}, [2.5, 2.6, 2.7]),
                "mu_sc": ({"setting_mu_sc": 0.3}, [4.4, 4.5, 4.6]), "one": ({"setting_e_grain": 0.6}, [1.0])}
    for name, (changed, values) in settings.items():
        for k, p in enumerate(values):
            row = {"run": f"{name}_seed{k}", "seed_grains": 1000003 + k, "P_final_percent": p,
                   "setting_material": "phi30", "setting_E_wire_Pa": 2e11, "setting_mu_sc": 0.4,
                   "setting_e_grain": 0.8}
            row.update(changed)
            rows.append(row)
    return pd.DataFrame(rows)


def test_table_deltas_intervals_and_verdicts():
    table = tornado.tornado_table(runs_table(), "base_seed0").set_index("change")
    assert list(table.index) == ["mu_sc 0.4 -> 0.3", "e_grain 0.8 -> 0.6", "E_wire_Pa 200000000000.0 -> 100000000000.0"]
    mu = table.loc["mu_sc 0.4 -> 0.3"]
    # two samples of sd 0.1, 3 each: se sqrt(2 * 0.01 / 3), 4 degrees of freedom (t 2.776)
    half = 2.776445 * np.sqrt(2 * 0.01 / 3)
    assert mu["delta"] == pytest.approx(2.0) and mu["ci_low"] == pytest.approx(2.0 - half, rel=1e-5)
    assert mu["gap"] == pytest.approx(0.8) and mu["verdict"] == "more than the gap"
    assert table.loc["E_wire_Pa 200000000000.0 -> 100000000000.0", "verdict"] == "less than the gap"
    one = table.loc["e_grain 0.8 -> 0.6"]
    assert one["runs"] == 1 and np.isnan(one["ci_low"]) and one["verdict"] == "not resolved"


def test_unknown_baseline_is_refused():
    with pytest.raises(ValueError, match="no run named"):
        tornado.tornado_table(runs_table(), "nobody")


def test_command_line(tmp_path):
    runs = tmp_path / "runs.csv"
    runs_table().to_csv(runs, index=False)
    proc = subprocess.run([sys.executable, str(ROOT / "postprocess/tornado.py"), str(runs), "--baseline", "base_seed1",
                           "--csv", str(tmp_path / "t.csv"), "--out", str(tmp_path / "t.png")],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert len(pd.read_csv(tmp_path / "t.csv")) == 3
    assert (tmp_path / "t.png").stat().st_size > 10000
    assert "--baseline" in subprocess.run([sys.executable, str(ROOT / "postprocess/tornado.py"), "--help"],
                                          capture_output=True, text=True).stdout


def test_relative_changes_against_the_nearest_of_two_baselines():
    # a stand-in deck (its own baseline, P 10 +- 1) beside the full scale (P 2.5, gap 0.8
    # points = 32 % of its P): its setting is compared with its own baseline, in per cent
    full = runs_table()
    rows = []
    for name, changed, values in (("demo", {}, [9.0, 10.0, 11.0]),
                                  ("demo_e", {"setting_e_grain": 0.6}, [6.0, 7.0, 8.0])):
        for k, p in enumerate(values):
            rows.append(dict({"run": f"{name}_seed{k}", "seed_grains": 1000003 + k, "P_final_percent": p,
                              "setting_material": "phi30", "setting_E_wire_Pa": 2e11, "setting_mu_sc": 0.4,
                              "setting_e_grain": 0.8, "setting_mass_kg": 120.0}, **changed))
    full["setting_mass_kg"] = 6025.0
    runs = pd.concat([full, pd.DataFrame(rows)], ignore_index=True)
    table = tornado.tornado_table(runs, ["base_seed0", "demo_seed0"], relative=True)
    demo = table[table["baseline"] == "demo_seed0"].iloc[0]
    assert demo["change"] == "e_grain 0.8 -> 0.6"
    # -3 points of 10 with sd 1 each, 3 and 3 runs: Welch half-width 2.776 sqrt(2/3), / 10 %
    half = 2.776445 * np.sqrt(2 / 3) * 10.0
    assert demo["delta"] == pytest.approx(-30.0) and demo["ci_high"] == pytest.approx(-30.0 + half, rel=1e-5)
    assert demo["gap"] == pytest.approx(32.0) and demo["verdict"] == "not resolved"
    mu = table.set_index("change").loc["mu_sc 0.4 -> 0.3"]
    assert mu["baseline"] == "base_seed0" and mu["delta"] == pytest.approx(80.0)
    assert mu["verdict"] == "more than the gap"
    assert len(table) == 4
