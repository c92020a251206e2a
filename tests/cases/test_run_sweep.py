"""cases/parametric/run_sweep.py without simulations: the case decks' variables as LIGGGHTS
sets them (Table 5's settings, the halved mass and 2/3 net), the stabilisation time on
synthetic P(t) records with known answers, the resume decisions from the files a run leaves,
the progress estimate, the Slurm job script, the wall-time sum and the summary row."""
import math
import os
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import barrier_plots
from flexnet import run_sweep as rs
from flexnet import runs, slurm

ROOT = Path(__file__).resolve().parents[2]

# Table 5 with the sets calibrated to 35, 30, 24 and 19 deg (phi35, phi30, phi24, phi19),
# and the D_rm family: case -> (phi, mu_s, mu_r,
# mesh, rigid)
TABLE5 = {"1-1": (35, 0.8, 0.158, 0.075, 0), "1-2": (30, 0.6, 0.125, 0.075, 0),
          "1-3": (24, 0.364, 0.088, 0.075, 0), "1-4": (19, 0.3, 0.084, 0.075, 0),
          "2-2": (30, 0.6, 0.125, 0.105, 0), "2-3": (30, 0.6, 0.125, 0.135, 0),
          "150_flexible": (30, 0.6, 0.125, 0.150, 0), "150_rnb": (30, 0.6, 0.125, 0.150, 1),
          "drm_195": (30, 0.6, 0.125, 0.195, 0), "drm_240": (30, 0.6, 0.125, 0.240, 0),
          "drm_270": (30, 0.6, 0.125, 0.270, 0), "drm_270_rnb": (30, 0.6, 0.125, 0.270, 1)}


def test_the_drm_family_gives_our_grains_the_papers_d_rm():
    # the paper's D_rm (mesh / 43 mm) of 75, 105, 135, 150 mm, times our d90, to 15 mm
    meshes = [rs.drm_mesh_mm(d_rm) for d_rm in (1.74, 2.44, 3.14, 3.49)]
    assert meshes == [135.0, 195.0, 240.0, 270.0]
    for case, mesh in zip(rs.DRM_FAMILY, meshes + [270.0]):
        assert 1e3 * float(rs.deck_variables(rs.HERE / f"in.{case}")["mesh"]) == pytest.approx(mesh)
    assert [int(rs.deck_variables(rs.HERE / f"in.{c}")["rigid"]) for c in rs.DRM_FAMILY] == [0, 0, 0, 0, 1]


@pytest.mark.parametrize("case", rs.CASES)
def test_case_decks_are_table_5(case):
    v = rs.deck_variables(rs.HERE / f"in.{case}")
    phi, mu_s, mu_r, mesh, rigid = TABLE5[case]
    assert (float(v["phi_deg"]), float(v["mu_s"]), float(v["mu_r"]), float(v["mesh"]),
            int(v["rigid"])) == (phi, mu_s, mu_r, mesh, rigid)
    # Section 5: half the particles, the net 2/3 as high; the rest as the full-scale case
    assert float(v["mass"]) == pytest.approx(6025 / 2)
    assert float(v["net_h"]) == pytest.approx(1.45 * 2 / 3, abs=1e-4)
    full = rs.deck_variables(ROOT / "cases/full_scale/in.barrier")
    for key in ("slope_deg", "width", "x_net", "gap", "dt", "ampl", "E_scale"):
        assert v[key] == full[key]
    # the base and net friction is the material set's (phi30's 0.4, Table 4's 0.488 with paper*)
    assert float(v["mu_sc"]) == (0.4 if v["material"].startswith("phi") else 0.488)
    # every mesh is a whole number of particle spacings (the net generator's rule)
    assert abs(mesh / float(v["spacing"]) - round(mesh / float(v["spacing"]))) < 1e-9
    assert rs.output_dir(case, v) == ROOT / "cases/parametric/output" / case
    assert rs.t_end(v) == pytest.approx(9.6)


def test_overrides_come_first():
    v = rs.deck_variables(rs.HERE / "in.1-3", [("mu_s", "0.5"), ("t_flow", "2.0")])
    assert v["mu_s"] == "0.5" and rs.t_end(v) == pytest.approx(3.6)


def record(p_of_t, t_contact=2.0, t_end=8.0, dt=0.01):
    t = np.arange(0.0, t_end + dt / 2, dt)
    return pd.DataFrame({"time_s": t, "P_percent": [p_of_t(x) for x in t],
                         "deposit_m": 0.0, "deflection_m": 0.0,
                         "near_net": (t >= t_contact).astype(int), "door_open": 1})


def test_stabilisation_of_a_deposit_that_clogs():
    # P rises at 2 points/s for 1.5 s after contact, then stays: stable 1.5 s after contact,
    # less the window over which the last growth still shows (P(t + 0.5) - P(t) < 0.05 from
    # t = 3.5 - 0.025 s on)
    frame = record(lambda t: 2.0 * min(max(t - 2.0, 0.0), 1.5))
    assert barrier_plots.stabilisation_time(frame) == pytest.approx(1.5 - 0.025, abs=0.011)


def test_stabilisation_of_an_exponential_approach():
    # P = 5 (1 - exp(-(t - 2)/0.4)): growth rate 12.5 exp(-s/0.4) points/s; the window's
    # growth 5 exp(-s/0.4)(1 - exp(-1.25)) falls below 0.05 at s = 0.4 ln(100 (1 - e^-1.25))
    frame = record(lambda t: 5.0 * (1.0 - math.exp(-max(t - 2.0, 0.0) / 0.4)))
    expected = 0.4 * math.log(100.0 * (1.0 - math.exp(-1.25)))
    assert barrier_plots.stabilisation_time(frame) == pytest.approx(expected, abs=0.011)


def test_a_net_that_keeps_leaking_never_stabilises():
    frame = record(lambda t: 0.3 * max(t - 2.0, 0.0))      # 0.3 points/s to the end
    assert math.isnan(barrier_plots.stabilisation_time(frame))
    assert barrier_plots.stabilisation_time(frame, rate=0.5) == pytest.approx(0.0)
    no_contact = record(lambda t: 0.0, t_contact=99.0)
    assert math.isnan(barrier_plots.stabilisation_time(no_contact))


def write_series(out, times):
    out.mkdir(parents=True, exist_ok=True)
    frame = record(lambda t: 0.0, t_end=float(np.max(times)))
    frame = frame[frame["time_s"].round(6).isin(np.round(times, 6))]
    frame.to_csv(out / "timeseries.csv", index=False)


def test_resume_decisions(tmp_path):
    values = {"dt": "5e-6", "out_every": "2000", "t_settle": "1.6", "t_flow": "8.0"}
    out = tmp_path / "case"
    assert rs.case_state(out, values) == "new"
    write_series(out, np.arange(0.0, 3.0, 0.01))
    (out / "restart.a").write_text("a")
    assert rs.case_state(out, values) == "interrupted"
    assert runs.resume_file(out) == out / "restart.a"
    (out / "restart.end").write_text("end of a piece")        # run_steps pieces write it too
    os.utime(out / "restart.a", (1000, 1000))
    assert rs.case_state(out, values) == "interrupted"
    assert runs.resume_file(out) == out / "restart.end"
    write_series(out, np.arange(0.0, 6.0 + 0.005, 0.01))       # ended early (rest_v) ...
    (out / "log.liggghts").write_text("flow ended at rest at t = 6 s: grains rms speed ...\n")
    assert rs.case_state(out, values) == "done"                   # ... at rest: done
    (out / "log.liggghts").write_text("Loop time of 10 on 1 procs\n")
    assert rs.case_state(out, values) == "interrupted"
    # a run still flowing: its log echoes the deck's test, words of the mark but no time
    (out / "log.liggghts").write_text(
        "if \"${v_now} < ${rest_v}\" then \"print 'flow ended at rest at t = ${t} s: ...'\" \"jump SELF flow_done\"\n"
        "print 'flow ended at rest at t = ${t} s: grains rms speed'\n")
    assert not runs.ended_at_rest(out) and rs.case_state(out, values) == "interrupted"
    write_series(out, np.arange(0.0, 9.6 + 0.005, 0.01))
    assert rs.case_state(out, values) == "done"
    cmd = rs.case_command("1-3", 2, "lmp_auto", "new", out, [])
    assert cmd[:3] == ["mpirun", "-np", "2"] and "-var" not in cmd


def test_resume_command_names_the_newest_restart(tmp_path, monkeypatch):
    monkeypatch.setattr(rs, "ROOT", tmp_path)
    out = tmp_path / "cases/parametric/output/1-3"
    out.mkdir(parents=True)
    for i, name in enumerate(("restart.b", "restart.a")):
        (out / name).write_text(name)
        os.utime(out / name, (1000 + i, 1000 + i))
    cmd = rs.case_command("1-3", 1, "lmp_auto", "interrupted", out, [("mu_s", "0.5")])
    assert cmd == ["lmp_auto", "-in", "cases/parametric/in.1-3", "-var", "mu_s", "0.5",
                   "-var", "resume", "1", "-var", "restart_file",
                   "cases/parametric/output/1-3/restart.a"]


def test_wall_time_is_not_rounded_up_to_the_progress_interval(tmp_path, monkeypatch):
    # a 0.2 s "run" watched with progress lines every 60 s: its recorded wall time is its own
    monkeypatch.setattr(rs, "case_command", lambda *args: [sys.executable, "-c",
                                                            "import time; time.sleep(0.2)"])
    rs.run_local("1-3", 1, "lmp_auto", False, [("out", str(tmp_path / "${test}"))], 60.0)
    assert 0.2 <= runs.wall_seconds(tmp_path / "1-3") < 10.0


def test_wall_time_is_recorded_before_the_first_progress_line(tmp_path, monkeypatch):
    # a call killed before its first progress line (every 60 s) must still have its wall time
    # on record: the "run" fails unless wall.csv has a row 0.6 s into it
    wall = tmp_path / "1-3" / runs.WALL_FILE
    monkeypatch.setattr(rs, "WALL_EVERY", 0.1)
    monkeypatch.setattr(rs, "case_command", lambda *args: [
        sys.executable, "-c", "import pathlib, sys, time; time.sleep(0.6); "
        f"p = pathlib.Path({str(wall)!r}); sys.exit(0 if p.exists() and p.read_text().strip() else 3)"])
    rs.run_local("1-3", 1, "lmp_auto", False, [("out", str(tmp_path / "${test}"))], 60.0)
    assert 0.6 <= runs.wall_seconds(tmp_path / "1-3") < 10.0


def test_progress_estimate():
    # 1 s of simulated time in 10 min: 4.6 s left take 46 min
    line = runs.progress_line("1-3", 5.0, 9.6, 1.234, 600.0, 1.0 / 600.0)
    assert line == "1-3: t = 5.00 of 9.60 s, P = 1.23 %, 10.0 min so far, about 46 min left"
    assert "left" not in runs.progress_line("1-3", 4.0, 9.6, 0.0, 0.0, float("nan"))


def test_time_left_follows_the_recent_rate():
    # 3 s in the first 10 min (settling), then 0.5 s per 10 min once the flow loads the net:
    # the rate of the last 15 min is 0.75 s / 900 s, not the average 4 s / 1800 s
    samples = [(0.0, 0.0), (300.0, 1.5), (600.0, 3.0), (900.0, 3.25), (1200.0, 3.5),
               (1500.0, 3.75), (1800.0, 4.0)]
    assert runs.recent_rate(samples) == pytest.approx(0.75 / 900.0)
    assert runs.recent_rate(samples, window=1e9) == pytest.approx(4.0 / 1800.0)
    assert runs.recent_rate(samples[:2], window=10.0) == pytest.approx(1.5 / 300.0)
    assert math.isnan(runs.recent_rate(samples[:1]))
    line = runs.progress_line("1-2", 4.0, 9.6, 5.5, 1800.0, runs.recent_rate(samples))
    assert line.endswith("30.0 min so far, about 112 min left")


def test_sbatch_command_runs_the_projects_job_script(tmp_path):
    # flexnet sweep --slurm submits the job script a plain sbatch uses, with the deck's own
    # command line (no mpirun: the script's srun starts the ranks) and the limits given
    cmd = slurm.sbatch_command("flexnet-2-3", 8, ["cases/parametric/in.2-3", "-var", "out", "x y"],
                               tmp_path / "slurm.out", tmp_path, "/opt/lmp_auto", time="02:00:00", account="geo")
    assert cmd[:2] == ["sbatch", "--parsable"] and "--ntasks=8" in cmd and "--job-name=flexnet-2-3" in cmd
    assert "--time=02:00:00" in cmd and "--account=geo" in cmd and not any(c.startswith("--partition") for c in cmd)
    assert f"--chdir={tmp_path}" in cmd and "--export=ALL,FLEXNET_LMP_AUTO=/opt/lmp_auto" in cmd
    assert cmd[-5:] == [slurm.JOB_SCRIPT, "cases/parametric/in.2-3", "-var", "out", "x y"]
    script = (ROOT / slurm.JOB_SCRIPT).read_text()
    assert "#SBATCH --time=" in script and 'exec srun --mpi="${FLEXNET_SRUN_MPI:-pmix}"' in script


def test_wall_time_of_an_appended_log(tmp_path):
    log = tmp_path / "log.liggghts"
    log.write_text("Loop time of 605.5 on 2 procs for 1000 steps with 10 atoms\n...\n"
                   "Loop time of 3600 on 2 procs for 9000 steps with 10 atoms\n")
    assert runs.wall_seconds(tmp_path) == pytest.approx(605.5 + 3600)
    assert runs.wall_seconds(tmp_path / "none") == 0.0


def test_wall_time_counts_a_killed_call(tmp_path):
    # two calls of the runner: the first killed after 300 s (no Loop time line), the second
    # ran 120 s to its end; the log's Loop time lines are then ignored
    (tmp_path / "log.liggghts").write_text("Loop time of 100 on 1 procs for 10 steps with 1 atoms\n")
    for call, elapsed in [(1000, 100.0), (1000, 200.0), (1000, 300.0), (5000, 60.0),
                          (5000, 120.0)]:
        runs.record_wall(tmp_path, call, elapsed)
    assert runs.wall_seconds(tmp_path) == pytest.approx(420.0)


def test_summary_row_uses_the_generated_d90():
    values = rs.deck_variables(rs.HERE / "in.2-3")
    frame = record(lambda t: 2.0 * min(max(t - 2.0, 0.0), 1.0), t_end=9.6)
    row = rs.summary_row("2-3", values, frame, 0.0774, 3600.0)
    assert row["mesh_mm"] == pytest.approx(135) and row["D_rm"] == pytest.approx(0.135 / 0.0774)
    assert row["D_rm_paper"] == pytest.approx(3.14, abs=0.01)     # the paper's value, Eq. 5
    assert row["P_final_percent"] == pytest.approx(2.0) and row["finished"]
    assert row["t_contact_s"] == pytest.approx(2.0)
    early = frame[frame["time_s"] <= 6.0]                       # a flow that ended at rest
    assert not rs.summary_row("2-3", values, early, 0.0774, 3600.0)["finished"]
    assert rs.summary_row("2-3", values, early, 0.0774, 3600.0, at_rest=True)["finished"]


def test_summary_keeps_cases_run_by_earlier_calls(tmp_path, monkeypatch):
    # 1-2 ran in an earlier call, 1-3 in this one, the others never: both rows are written
    ran = {"1-2": 5.6, "1-3": 7.1}
    monkeypatch.setattr(rs, "case_row", lambda case, overrides:
                        {"case": case, "P_final_percent": ran[case]} if case in ran else None)
    rs.main(["1-3", "--collect", "--summary", str(tmp_path / "summary.csv")])
    table = pd.read_csv(tmp_path / "summary.csv")
    assert list(table["case"]) == ["1-2", "1-3"] and list(table["P_final_percent"]) == [5.6, 7.1]


def test_summary_keeps_rows_whose_output_has_gone(tmp_path, monkeypatch):
    # 1-1 and 2-2 are in the summary of an earlier machine, only 2-2 and 2-3 have output here:
    # 1-1 keeps its old row, 2-2's row comes from its output, 2-3 is added
    path = tmp_path / "summary.csv"
    pd.DataFrame({"case": ["1-1", "2-2"], "P_final_percent": [4.1, 9.9]}).to_csv(path, index=False)
    here = {"2-2": 9.3, "2-3": 12.0}
    monkeypatch.setattr(rs, "case_row", lambda case, overrides:
                        {"case": case, "P_final_percent": here[case]} if case in here else None)
    rs.main(["--collect", "--summary", str(path)])
    table = pd.read_csv(path, dtype={"case": str})
    assert list(table["case"]) == ["1-1", "2-2", "2-3"]
    assert list(table["P_final_percent"]) == [4.1, 9.3, 12.0]


def test_seeds_get_their_own_folders_and_rows(tmp_path, monkeypatch):
    # seed 11 ran in an earlier call (its row in the summary, its folder gone), seed 12 in
    # this one: both rows are kept, one per case and seed, with their own output folders
    assert rs.seed_variables([("rest_v", "0.02")], 12) == [
        ("rest_v", "0.02"), ("out", "cases/parametric/output/${test}_seed12"), ("seed_grains", "12")]
    assert rs.seed_variables([("out", "runs/${test}")], 5)[0] == ("out", "runs/${test}_seed5")
    path = tmp_path / "summary.csv"
    pd.DataFrame({"case": ["1-2"], "seed_grains": [11], "P_final_percent": [4.0]}).to_csv(path, index=False)

    def case_row(case, variables):
        values = dict(variables)
        if case == "1-2" and values.get("seed_grains") == "12":
            assert values["out"] == "cases/parametric/output/${test}_seed12"
            return {"case": case, "seed_grains": 12, "P_final_percent": 5.0}
        return None

    monkeypatch.setattr(rs, "case_row", case_row)
    rs.main(["1-2", "--summary-only", "--seeds", "12", "--summary", str(path)])
    table = pd.read_csv(path, dtype={"case": str})
    assert list(zip(table["seed_grains"], table["P_final_percent"])) == [(12, 5.0), (11, 4.0)]


def test_an_out_folder_without_the_case_name_is_refused(capsys):
    with pytest.raises(SystemExit):
        rs.main(["1-2", "--var", "out", "/somewhere/1-2"])
    assert "--var out needs ${test}" in capsys.readouterr().err


def test_runs_fill_the_cores_by_themselves(monkeypatch):
    """--jobs 2 has two runs going at once (each waits at a barrier for the other: one after
    the other, the first would wait in vain), --jobs 1 one after the other in order, and the
    defaults give one rank per run when the runs are as many as the cores."""
    import argparse
    import threading
    barrier, order = threading.Barrier(2, timeout=20), []

    def concurrent_run(case, nprocs, exe, redo, variables, every):
        barrier.wait()
        order.append((case, nprocs))

    monkeypatch.setattr(rs, "run_local", concurrent_run)
    args = argparse.Namespace(jobs=2, np=1, exe="lmp_auto", redo=False, var=[], every=60)
    rs.run_all([("1-3", None), ("150_rnb", None)], args)
    assert sorted(order) == [("1-3", 1), ("150_rnb", 1)]
    order.clear()
    monkeypatch.setattr(rs, "run_local", lambda case, nprocs, *rest: order.append(case))
    rs.run_all([("1-3", None), ("150_rnb", None), ("2-3", None)], argparse.Namespace(
        jobs=1, np=2, exe="lmp_auto", redo=False, var=[], every=60))
    assert order == ["1-3", "150_rnb", "2-3"]


def test_a_failed_run_stops_no_other(monkeypatch):
    import argparse
    ran = []

    def fake(case, *rest):
        ran.append(case)
        if case == "1-3":
            raise RuntimeError("1-3 failed")

    monkeypatch.setattr(rs, "run_local", fake)
    with pytest.raises(RuntimeError, match="1-3 failed"):
        rs.run_all([("1-3", None), ("150_rnb", None)], argparse.Namespace(jobs=2, np=1, exe="x", redo=False,
                                                                         var=[], every=60))
    assert sorted(ran) == ["1-3", "150_rnb"]
