"""postprocess/compare_settings.py on small tables with answers by hand: two settings of three
runs each whose difference and Welch interval are computed below, one that does not resolve,
a setting of one run, a quantity one side lacks, and the command line."""
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from flexnet import compare_settings as cs

ROOT = Path(__file__).resolve().parents[2]
# Welch, a = (1, 2, 3), b = (4, 5, 6): difference 3, standard error sqrt(1/3 + 1/3), 4 degrees
# of freedom, t(0.975, 4) = 2.776445; each mean's interval: 2 +- t(0.975, 2) / sqrt(3) = 2 +- 2.484138
HALF_WELCH = 2.776445 * (2.0 / 3.0) ** 0.5
HALF_MEAN = 4.302653 / 3.0 ** 0.5


def table(p, deflection=None):
    frame = pd.DataFrame({"run": [f"r{i}" for i in range(len(p))], "P_final_percent": p})
    if deflection is not None:
        frame["deflection_max_m"] = deflection
    return frame


def test_difference_and_welch_interval_by_hand():
    rows = cs.compare(table([1.0, 2.0, 3.0], [0.02, 0.021, 0.022]), table([4.0, 5.0, 6.0]), "ref")
    assert list(rows["quantity"]) == ["P_final_percent"]   # deflection only in the reference
    r = rows.iloc[0]
    assert r["difference"] == pytest.approx(3.0)
    assert r["difference_ci_low"] == pytest.approx(3.0 - HALF_WELCH, rel=1e-6)
    assert r["difference_ci_high"] == pytest.approx(3.0 + HALF_WELCH, rel=1e-6)
    assert r["reference_ci_low"] == pytest.approx(2.0 - HALF_MEAN, rel=1e-6)
    assert r["ci_high"] == pytest.approx(5.0 + HALF_MEAN, rel=1e-6)
    assert r["verdict"] == "higher" and not r["mean_within_reference_interval"]
    assert cs.compare(table([4.0, 5.0, 6.0]), table([1.0, 2.0, 3.0]), "ref").iloc[0]["verdict"] == "lower"


def test_overlapping_and_single_run_settings_do_not_resolve():
    r = cs.compare(table([1.0, 2.0, 3.0]), table([1.5, 2.5, 3.5]), "ref").iloc[0]
    assert r["verdict"] == "not resolved" and r["mean_within_reference_interval"]
    one = cs.compare(table([1.0, 2.0, 3.0]), table([7.0]), "ref").iloc[0]
    assert one["difference"] == pytest.approx(5.0) and one["verdict"] == "not resolved"
    assert pd.isna(one["difference_ci_low"]) and pd.isna(one["ci_low"])


def test_command_line_writes_one_block_per_reference(tmp_path):
    table([4.0, 5.0, 6.0]).to_csv(tmp_path / "b.csv", index=False)
    table([1.0, 2.0, 3.0]).to_csv(tmp_path / "a.csv", index=False)
    table([4.5, 5.0, 5.5]).to_csv(tmp_path / "c.csv", index=False)
    script = str(ROOT / "postprocess/compare_settings.py")
    done = subprocess.run([sys.executable, script, str(tmp_path / "b.csv"), "--reference", str(tmp_path / "a.csv"),
                           "--label", "a", "--reference", str(tmp_path / "c.csv"), "--label", "c",
                           "--csv", str(tmp_path / "out.csv")], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    out = pd.read_csv(tmp_path / "out.csv")
    assert list(out["reference"]) == ["a", "c"] and list(out["verdict"]) == ["higher", "not resolved"]
    # one file holding two settings: --select takes one of them out
    pd.concat([table([1.0, 2.0, 3.0]).assign(run=["x_1", "x_2", "x_3"]),
               table([9.0, 9.5]).assign(run=["y_1", "y_2"])]).to_csv(tmp_path / "both.csv", index=False)
    picked = subprocess.run([sys.executable, script, str(tmp_path / "b.csv"), "--reference", str(tmp_path / "both.csv"),
                             "--select", "x_*", "--select", "r*", "--csv", str(tmp_path / "picked.csv")],
                            capture_output=True, text=True)
    assert picked.returncode == 0, picked.stderr
    row = pd.read_csv(tmp_path / "picked.csv").iloc[0]
    assert (row["reference_runs"], row["reference_mean"], row["runs"]) == (3, 2.0, 3)
    bad = subprocess.run([sys.executable, script, str(tmp_path / "b.csv"), "--reference", str(tmp_path / "a.csv"),
                          "--label", "a", "--label", "x"], capture_output=True, text=True)
    assert bad.returncode == 2 and "1 --reference but 2 --label" in bad.stderr
    missing = subprocess.run([sys.executable, script, str(tmp_path / "none.csv"), "--reference",
                              str(tmp_path / "a.csv")], capture_output=True, text=True)
    assert missing.returncode == 2 and "no such file" in missing.stderr
    helped = subprocess.run([sys.executable, script, "--help"], capture_output=True, text=True)
    assert helped.returncode == 0 and "Welch" in helped.stdout
