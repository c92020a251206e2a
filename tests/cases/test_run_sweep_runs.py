"""cases/parametric/run_sweep.py with lmp_auto on a tiny two-case sweep, cases 1-3 (75 mm
flexible net, mu_s 0.364) and 150_rnb (150 mm rigid net, mu_s 0.6), each on a 0.3 m channel
and net with 8 kg of grains, the net 2.2 m down the slope, 0.7 s, run in two pieces of 17500
steps: the first invocation leaves both cases interrupted, the second continues them from
their restart files to the end, a third skips them; the time series are seamless and the
summary rows have the contact, P (split by where the grains passed the net), the deposit's
wedge, the runs' state and how often and from which step each was resumed."""
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import barrier_plots
from flexnet.dumps import read_last
from flexnet import run_statistics
from flexnet import run_sweep as rs

ROOT = Path(__file__).resolve().parents[2]

TINY = [("width", "0.3"), ("net_h", "0.3"), ("mass", "8"), ("x_net", "2.2"),
        ("t_settle", "0.1"), ("t_flow", "0.6"), ("snap_every", "0"), ("run_steps", "17500"),
        ("crossings_every", "200"), ("rest_v", "0")]   # the whole flow, not ended at rest (the decks' default)


CASES = ["1-3", "150_rnb"]


def sweep(base, summary):
    # each case's output folder under base: the decks' out is cases/parametric/output/${test}
    cmd = [sys.executable, str(ROOT / "cases/parametric/run_sweep.py"), *CASES, "--every", "2",
           "--exe", os.environ.get("LMP_AUTO", "lmp_auto"), "--summary", str(summary),
           "--var", "out", str(base) + "/${test}"]
    for key, value in TINY:
        cmd += ["--var", key, value]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    return proc.stdout


def test_sweep_resumes_and_summarises(tmp_path):
    summary = tmp_path / "summary.csv"
    outs = {case: tmp_path / case for case in CASES}
    values = {case: rs.deck_variables(rs.HERE / f"in.{case}", [("out", str(outs[case]))] + TINY)
              for case in CASES}
    first = sweep(tmp_path, summary)
    for case in CASES:
        assert f"{case}: starting" in first
        assert rs.case_state(outs[case], values[case]) == "interrupted"
    second = sweep(tmp_path, summary)
    for case in CASES:
        assert f"{case}: continuing" in second
        assert rs.case_state(outs[case], values[case]) == "done"
    third = sweep(tmp_path, summary)
    assert all(f"{case}: done before" in third for case in CASES)
    for case in CASES:
        frame = barrier_plots.read_timeseries(outs[case] / "timeseries.csv")
        steps = np.diff(frame["time_s"].to_numpy())
        assert np.allclose(steps, 0.01, atol=1e-9)                 # no gap, no overlap
        assert frame["time_s"].iloc[-1] == pytest.approx(0.7, abs=1e-9)
        total = frame["passed_kg"] + frame["retained_kg"]
        assert np.allclose(total, total.iloc[0], rtol=1e-9)
    rows = pd.read_csv(summary).set_index("case")
    assert list(rows.index) == CASES and rows["finished"].all()
    assert ((rows["t_contact_s"] > 0.1) & (rows["t_contact_s"] < 0.7)).all()
    assert ((rows["P_final_percent"] >= 0.0) & (rows["P_final_percent"] <= 100.0)).all()
    assert (rows["wall_s"] > 0.0).all()
    # each run was continued once, from the restart file of its first piece's end
    assert (rows["resumed"] == 1).all() and (rows["resumed_from_steps"].astype(str) == "17500").all()
    assert rows.loc["1-3", "mu_s"] == 0.364 and rows.loc["150_rnb", "rigid"] == 1
    # P split by route from the crossings dump, which the second piece appended to: the routes
    # add up to the grains past the plane at the end (none of those went back upstream)
    routes = rows[[f"P_{route}_percent" for route in ("under", "through", "over")]].sum(axis=1)
    assert np.allclose(routes, rows["P_final_percent"], rtol=1e-6, atol=1e-9)
    # the times to 95 and 99 % of P and the deposit's wedge and segregation, as
    # postprocess/run_statistics.py reads them from the run's own description
    for case in CASES:
        expected = run_statistics.run_row(outs[case])
        for column in ("t_P95_s", "t_P99_s", "wedge_net_m", "wedge_upstream_m", "wedge_angle_deg",
                       "small_low_minus_high_points"):
            assert rows.loc[case, column] == pytest.approx(expected[column], nan_ok=True), (case, column)
    assert rows["wedge_net_m"].notna().all() and (rows["t_P95_s"] <= rows["t_P99_s"]).all()
    # the rigid net does not move; the flexible one does
    assert rows.loc["150_rnb", "deflection_max_m"] == 0.0 < rows.loc["1-3", "deflection_max_m"]
    # cases/common/in.restart_to_dump writes from a restart file the dump the run ends with
    out = outs["1-3"]
    subprocess.run([os.environ.get("LMP_AUTO", "lmp_auto"), "-in", "cases/common/in.restart_to_dump",
                    "-var", "restart_file", str(out / "restart.end"), "-var", "dump",
                    str(out / "grains.restart.dump"), "-log", str(out / "log.restart_to_dump")],
                   cwd=ROOT, check=True, capture_output=True)
    a = read_last(out / "grains.final.dump").sort_values("id").reset_index(drop=True)
    b = read_last(out / "grains.restart.dump").sort_values("id").reset_index(drop=True)
    assert len(a) == len(b) > 0 and (a.to_numpy() == b.to_numpy()).all()
