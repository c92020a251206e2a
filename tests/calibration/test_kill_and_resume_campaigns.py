"""Campaigns killed and resumed (issue 44, item 2), beside test_kill_and_resume.py's sweep: a
tiny calibration grid (two sand piles of a 0.15 m tube) and a tiny sensitivity study (two
settings of the demo deck on a 0.3 m channel, in pieces of 5000 steps) are each killed with
SIGKILL, runner and lmp_auto, at three random moments (in a run, or while the runner collects
and writes its tables) and then run to their end. Every run appears once in the campaign's
table, each row recomputes from its own run folder, and the columns that do not depend on the
flow after a restart (the friction pair, the seed, the settings, the material) equal those of
the same campaign run without a kill. A pile killed while it wrote its dump is run again, not
read half written (flexnet.calibration_runs.is_done)."""
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from flexnet import repose_angle, run_statistics, sand_pile_runs
from flexnet.dumps import read_last

ROOT = Path(__file__).resolve().parents[2]
EXE = os.environ.get("LMP_AUTO", "lmp_auto")
PILE = [("tube_d", "0.15"), ("tube_l", "0.15"), ("ampl", "1.0"), ("t_fill", "0.2"), ("t_max", "1.0"),
        ("base_w", "0.4"), ("box_half", "0.4"), ("lift_v", "0.2")]
CHANNEL = [("width", "0.3"), ("net_h", "0.3"), ("mass", "8"), ("x_net", "2.2"), ("t_settle", "0.1"),
           ("t_flow", "0.4"), ("snap_every", "0"), ("run_steps", "5000"), ("rest_v", "0")]
SETTINGS = ["demo_base", "demo_e_grain0.6"]


def grid_command(out):
    cmd = [sys.executable, str(ROOT / "calibration/run_calibration.py"), "grid", "--grid-mu-s", "0.4", "0.8",
           "--grid-mu-r", "0.1", "--seeds", "15485863", "--np", "1", "--exe", EXE, "--out", str(out)]
    for key, value in PILE:
        cmd += ["--var", key, value]
    return cmd


def sensitivity_command(out):
    cmd = [sys.executable, str(ROOT / "cases/sensitivity/run_sensitivity.py"), *SETTINGS, "--seeds", "1000003",
           "--np", "1", "--exe", EXE, "--out", str(out), "--collect"]
    for key, value in CHANNEL:
        cmd += ["--var", key, value]
    return cmd


def kill_three_times(command, seed):
    rng = random.Random(seed)
    for _ in range(3):
        proc = subprocess.Popen(command, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True)
        time.sleep(rng.uniform(0.5, 6.0))
        os.killpg(proc.pid, signal.SIGKILL)   # the runner and its lmp_auto
        proc.wait()


def run(command):
    proc = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr[-2000:]


def test_killed_calibration_grid_resumes_to_the_same_piles(tmp_path):
    whole, killed = tmp_path / "whole", tmp_path / "killed"
    run(grid_command(whole))
    kill_three_times(grid_command(killed), 20261225)
    run(grid_command(killed))
    keys = ["mu_r", "mu_s", "seed", "settings"]
    reference = pd.read_csv(whole / "sand_pile" / "grid.csv", dtype={"settings": str})
    rows = pd.read_csv(killed / "sand_pile" / "grid.csv", dtype={"settings": str})
    assert len(rows) == 2 and not rows.duplicated(subset=keys).any()
    assert rows.sort_values(keys)[keys].values.tolist() == reference.sort_values(keys)[keys].values.tolist()
    # each row is its own pile's, measured again from the folder's dump
    for row in rows.itertuples():
        folder = next((killed / "sand_pile").glob(f"mur{row.mu_r}_mus{row.mu_s}_seed{row.seed}_*"))
        assert (folder / "run.done").exists()
        variables = dict(PILE)
        base_z, bin_width, _ = sand_pile_runs.pile_geometry(dict(sand_pile_runs.pile_map.AMPLIFIED_PILE, **variables))
        angles = repose_angle.repose_angles(read_last(folder / "pile.dump"), bin_width=bin_width, base_z=base_z)
        assert angles["repose_deg"] == pytest.approx(row.repose_deg, rel=1e-12)   # a CSV round trip


def sensitivity_to_end(out):
    for _ in range(20):   # pieces of 5000 steps until both runs have ended
        run(sensitivity_command(out))
        if all((out / f"{s}_seed1000003" / "restart.end").exists() for s in SETTINGS):
            return
    raise AssertionError("the sensitivity study did not finish")


def test_killed_sensitivity_study_resumes_to_the_same_runs(tmp_path):
    whole, killed = tmp_path / "whole", tmp_path / "killed"
    sensitivity_to_end(whole)
    kill_three_times(sensitivity_command(killed), 20261226)
    sensitivity_to_end(killed)
    reference = pd.read_csv(whole / "runs.csv").set_index("run")
    rows = pd.read_csv(killed / "runs.csv").set_index("run")
    mine = [f"{s}_seed1000003" for s in SETTINGS]
    assert set(mine) <= set(rows.index) and rows.index.is_unique
    for column in ("seed_grains", "setting_material", "setting_e_grain", "setting_mass_kg", "setting_width_m"):
        assert (rows.loc[mine, column] == reference.loc[mine, column]).all(), column
    for run_name in mine:
        again = run_statistics.run_row(killed / run_name)
        assert again["P_final_percent"] == pytest.approx(rows.loc[run_name, "P_final_percent"], rel=1e-12)
