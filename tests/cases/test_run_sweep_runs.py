"""cases/parametric/run_sweep.py with lmp_auto on a tiny version of case 1-3 (a 0.3 m channel
and net, 8 kg of grains, the net 2.2 m down the slope, 0.7 s), run in two pieces of 70000
steps: the first invocation leaves the case interrupted, the second continues it from its
restart file to the end, a third skips it; the time series is seamless and the summary row has
the contact, P and the run's state."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "cases/parametric"))
sys.path.insert(0, str(ROOT / "postprocess"))
import barrier_plots  # noqa: E402
import run_sweep as rs  # noqa: E402

TINY = [("width", "0.3"), ("net_h", "0.3"), ("mass", "8"), ("x_net", "2.2"),
        ("t_settle", "0.1"), ("t_flow", "0.6"), ("snap_every", "0"), ("run_steps", "70000")]


def sweep(out, summary):
    cmd = [sys.executable, str(ROOT / "cases/parametric/run_sweep.py"), "1-3", "--every", "2",
           "--exe", os.environ.get("LMP_AUTO", "lmp_auto"), "--summary", str(summary),
           "--var", "out", str(out)]
    for key, value in TINY:
        cmd += ["--var", key, value]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc.stdout


def test_sweep_resumes_and_summarises(tmp_path):
    out, summary = tmp_path / "1-3", tmp_path / "summary.csv"
    values = rs.deck_variables(rs.HERE / "in.1-3", [("out", str(out))] + TINY)
    first = sweep(out, summary)
    assert "1-3: starting" in first
    assert rs.case_state(out, values) == "interrupted"
    second = sweep(out, summary)
    assert "1-3: continuing" in second and "restart_file" in second
    assert rs.case_state(out, values) == "done"
    assert "1-3: done before" in sweep(out, summary)
    frame = barrier_plots.read_timeseries(out / "timeseries.csv")
    steps = np.diff(frame["time_s"].to_numpy())
    assert np.allclose(steps, 0.01, atol=1e-9)                     # no gap, no overlap
    assert frame["time_s"].iloc[-1] == pytest.approx(0.7, abs=1e-9)
    assert np.allclose(frame["passed_kg"] + frame["retained_kg"], frame["passed_kg"].iloc[0]
                       + frame["retained_kg"].iloc[0], rtol=1e-9)
    row = pd.read_csv(summary).iloc[0]
    assert row["case"] == "1-3" and bool(row["finished"])
    assert 0.1 < row["t_contact_s"] < 0.7
    assert 0.0 <= row["P_final_percent"] <= 100.0
    assert row["wall_s"] > 0.0 and row["mu_s"] == 0.364
