"""postprocess/flexibility.py's tables and plot on synthetic runs with known answers: two nets
over the same three seeds, one never stable in one run, and a rigid net; and a bad folder."""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import flexibility

ROOT = Path(__file__).resolve().parents[2]


def runs():
    rows = []
    for group, shift, deflection in (("bars", 0.0, 0.02), ("wire_mesh", 1.5, 0.2), ("RNB", 0.5, 0.0)):
        for seed, base in ((11, 10.0), (13, 16.0), (17, 13.0)):
            stable = math.nan if (group == "wire_mesh" and seed == 13) else 2.0 + shift
            rows.append({"group": group, "run": f"{group}_{seed}", "seed_grains": seed, "P_final_percent": base + shift,
                         "t_stable_s": stable, "deflection_max_m": deflection + 0.001 * seed,
                         "deflection_final_m": deflection, "deposit_final_m": 0.9, "load_x_peak_N": 1e3,
                         "R_x_peak_N": 1.1e3, "T_max_peak_N": 5e2})
    return pd.DataFrame(rows)


def test_groups_and_paired_comparisons():
    table = flexibility.group_table(runs()).set_index(["group", "quantity"])
    assert table.loc[("wire_mesh", "P_final_percent"), "mean"] == pytest.approx(14.5)
    assert table.loc[("wire_mesh", "t_stable_s"), "never_stable"] == 1
    assert table.loc[("wire_mesh", "t_stable_s"), "runs"] == 2
    compared = flexibility.comparisons(runs()).set_index(["group", "quantity"])
    p = compared.loc[("wire_mesh", "P_final_percent")]
    assert p["pairs"] == 3 and p["paired_mean"] == pytest.approx(1.5)
    assert p["paired_low"] == pytest.approx(1.5) and p["verdict"] == "higher"  # the same shift every seed
    assert p["unpaired_low"] < 0  # the seeds' scatter hides it from the unpaired comparison
    assert compared.loc[("RNB", "deflection_max_m"), "verdict"] == "lower"


def test_plot_and_a_bad_folder(tmp_path):
    flexibility.plot(flexibility.group_table(runs()), "synthetic", tmp_path / "flexibility.png")
    assert (tmp_path / "flexibility.png").stat().st_size > 10000
    (tmp_path / "empty_run").mkdir()
    proc = subprocess.run([sys.executable, str(ROOT / "postprocess" / "flexibility.py"), "--group", "x",
                           str(tmp_path / "empty_run"), "--out", str(tmp_path / "out")], capture_output=True, text=True)
    assert proc.returncode == 1 and "empty_run" in proc.stderr and "Traceback" not in proc.stderr
    assert not (tmp_path / "out" / "runs.csv").exists()
    assert np.isfinite(flexibility.group_table(runs())["mean"]).all()
