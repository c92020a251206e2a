"""A campaign killed and resumed (issue 44): a tiny two-run sweep (test_run_sweep_runs.py's
cases and sizes, 0.7 s of flow in pieces) is killed with SIGKILL, runner and lmp_auto, at three
random moments (in a run, or while it collects and writes its summary), and then run to its end; every run appears
once in the summary, each row recomputes from its own run folder, and the columns that do not
depend on the flow after a restart (case, seed, material, the net) equal those of an
uninterrupted sweep. And a run resumed twice from the same restart file gives the same time
series both times, byte for byte: resumption is deterministic given the file."""
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd

from flexnet import run_sweep as rs

ROOT = Path(__file__).resolve().parents[2]
TINY = [("width", "0.3"), ("net_h", "0.3"), ("mass", "8"), ("x_net", "2.2"), ("t_settle", "0.1"),
        ("t_flow", "0.6"), ("snap_every", "0"), ("run_steps", "5000"), ("rest_v", "0")]
CASES = ["1-3", "150_rnb"]
EXE = os.environ.get("LMP_AUTO", "lmp_auto")


def sweep_command(base, summary):
    cmd = [sys.executable, str(ROOT / "cases/parametric/run_sweep.py"), *CASES, "--every", "1", "--exe", EXE,
           "--summary", str(summary), "--var", "out", str(base) + "/${test}"]
    for key, value in TINY:
        cmd += ["--var", key, value]
    return cmd


def run_to_end(base, summary):
    for _ in range(40):  # pieces of 5000 steps
        subprocess.run(sweep_command(base, summary), cwd=ROOT, capture_output=True, text=True, timeout=600,
                       check=True)
        rows = pd.read_csv(summary)
        if len(rows) == len(CASES) and rows["finished"].all():
            return rows
    raise AssertionError("the sweep did not finish")


def test_killed_sweep_resumes_to_the_same_rows(tmp_path):
    reference = run_to_end(tmp_path / "whole", tmp_path / "whole.csv").set_index("case")
    base, summary = tmp_path / "killed", tmp_path / "killed.csv"
    rng = random.Random(20261224)
    for _ in range(3):
        proc = subprocess.Popen(sweep_command(base, summary), cwd=ROOT, stdout=subprocess.DEVNULL,
                                stderr=subprocess.DEVNULL, start_new_session=True)
        time.sleep(rng.uniform(0.5, 4.0))
        os.killpg(proc.pid, signal.SIGKILL)  # the runner and its lmp_auto
        proc.wait()
    rows = run_to_end(base, summary)
    assert sorted(rows["case"]) == sorted(CASES) and rows["case"].is_unique
    rows = rows.set_index("case")
    for column in ("seed_grains", "material", "mu_s", "mesh_mm", "rigid"):
        assert (rows[column] == reference[column]).all(), column
    # each row is its own folder's, recomputed
    for case in CASES:
        row = rs.case_row(case, [("out", str(base / case))] + TINY)
        assert row["P_final_percent"] == rows.loc[case, "P_final_percent"]
        assert row["resumed"] == rows.loc[case, "resumed"] >= 1


def test_resuming_from_one_restart_file_twice_gives_the_same_bits(tmp_path):
    first = tmp_path / "first"
    deck = "cases/parametric/in.1-3"
    common = []
    for key, value in TINY:
        if key != "run_steps":
            common += ["-var", key, value]
    subprocess.run([EXE, "-in", deck, "-var", "out", str(first), "-var", "run_steps", "15000"] + common,
                   cwd=ROOT, check=True, capture_output=True)
    series = []
    for name in ("again_a", "again_b"):
        out = tmp_path / name
        shutil.copytree(first, out)
        subprocess.run([EXE, "-in", deck, "-var", "out", str(out), "-var", "resume", "1", "-var", "restart_file",
                        str(out / "restart.end"), "-var", "run_steps", "10000"] + common,
                       cwd=ROOT, check=True, capture_output=True)
        series.append((out / "timeseries.csv").read_bytes())
    assert series[0] == series[1] and len(series[0]) > len((first / "timeseries.csv").read_bytes())
