"""The barrier decks (cases/demo, cases/full_scale) run from the repository root, shortened
with -var, on 1 and 2 ranks:
- the grains: the count that makes the deck's mass at the four sizes (cases/common/
  in.barrier_grading), that mass within one largest sphere, and the grading of Table 3
  (postprocess/grading.py: D10, D30, D60, D90 within 0.6 mm, Cu and Cc within 0.02) even for a
  few hundred spheres, because the counts per size group are exact;
- the same grains (sizes at the same positions) on 1 and 2 ranks;
- the net: the topology's counts for the full-scale net (3485 particles, 3835 bonds);
- a short run in which grains pass (30 kg, 105 mm mesh, the net 1 m below the tank): no grain
  lost or created (thermo_modify lost error stops a run that loses one; the final dump holds
  them all), passed plus retained mass equals the total in every row, P within [0, 100] % and
  non-decreasing, some grains passed, every passed grain crossed the counting plane in the
  crossings dump, and the postprocessing scripts read the output."""
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import dumps
from flexnet import runs
from flexnet import grading

ROOT = Path(__file__).resolve().parents[2]

DIAMETERS = 1.8 * np.array([0.02043, 0.02476, 0.03116, 0.03975])
FRACTIONS = np.array([0.1, 0.2, 0.3, 0.4])


def run_case(deck, out, variables, nprocs=1):
    exe = os.environ.get("LMP_AUTO", "lmp_auto")
    cmd = runs.mpirun_prefix(nprocs, oversubscribe=True) + [exe, "-in", deck, "-var", "out", str(out)]
    cmd += runs.var_args(variables)
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, errors="replace",
                          timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    return proc.stdout


def expected_count(mass):
    m = 2650.0 * math.pi / 6.0 * DIAMETERS**3
    return int(math.floor(mass * (FRACTIONS / m).sum() + 0.5))


SHORT = {"t_settle": 0.05, "t_flow": 0.05, "out_every": 500, "thermo_every": 5000,
         "snap_every": 0, "vtk_every": 2500}
PASSING = {"mass": 30, "x_tank": 0.3, "x_net": 1.5, "x_catch": 2.5, "t_settle": 0.5,
           "t_flow": 1.2, "mesh": 0.105, "snap_every": 0, "thermo_every": 50000,
           "crossings_every": 200}


@pytest.fixture(scope="module")
def demo_runs(tmp_path_factory):
    runs = {}
    for nprocs in (1, 2):
        out = tmp_path_factory.mktemp(f"demo_{nprocs}")
        runs[nprocs] = (out, run_case("cases/demo/in.barrier", out, SHORT, nprocs))
    return runs


def test_demo_grains_make_the_mass_and_the_grading(demo_runs):
    out, screen = demo_runs[1]
    atoms = dumps.read_last(out / "grains.initial.dump")
    assert len(atoms) == expected_count(120.0) == 611
    assert atoms["mass"].sum() == pytest.approx(120.0, abs=2650.0 * math.pi / 6 * DIAMETERS[3]**3)
    result = grading.grading(2.0 * atoms["radius"].to_numpy(), 2650.0, 1.8)
    for key, table in (("D10", 22.0), ("D30", 28.0), ("D60", 34.8), ("D90", 43.0)):
        assert result[key] == pytest.approx(table, abs=0.6), key
    assert result["Cu"] == pytest.approx(1.58, abs=0.02)
    assert result["Cc"] == pytest.approx(1.02, abs=0.02)
    assert "created 412 particles" in screen and "443 bonds created" in screen


def test_demo_same_grains_on_two_ranks(demo_runs):
    # the same sizes at the same places (each rank numbers its own sites, so IDs differ)
    columns = ["x", "y", "z", "type", "radius", "mass"]
    one = dumps.read_last(demo_runs[1][0] / "grains.initial.dump").sort_values(["z", "y", "x"])
    two = dumps.read_last(demo_runs[2][0] / "grains.initial.dump").sort_values(["z", "y", "x"])
    np.testing.assert_array_equal(one[columns].to_numpy(), two[columns].to_numpy())


@pytest.mark.parametrize("nprocs", [1, 2])
def test_demo_time_series(demo_runs, nprocs):
    series = pd.read_csv(demo_runs[nprocs][0] / "timeseries.csv")
    assert len(series) >= 10
    assert series["P_percent"].between(0.0, 100.0).all()
    assert list(series["door_open"].iloc[[0, -1]]) == [0, 1]
    assert (demo_runs[nprocs][0] / "restart.end").exists()


@pytest.mark.parametrize("nprocs", [1, 2])
def test_passing_run_conserves_mass_and_postprocesses(tmp_path, nprocs):
    run_case("cases/demo/in.barrier", tmp_path, PASSING, nprocs)
    n = expected_count(30.0)
    final = dumps.read_last(tmp_path / "grains.final.dump")
    assert len(final) == n and sorted(final["id"]) == list(range(1, n + 1))
    series = pd.read_csv(tmp_path / "timeseries.csv")
    total = series["retained_kg"].iloc[0]  # before anything passes
    assert total == pytest.approx(final["mass"].sum(), rel=1e-5)  # the dump prints 6 digits
    assert np.allclose(series["passed_kg"] + series["retained_kg"], total, rtol=1e-12, atol=0)
    assert series["P_percent"].between(0.0, 100.0).all()
    assert (np.diff(series["P_percent"]) >= -1e-9).all()  # sums over ranks round differently
    assert series["P_percent"].iloc[-1] > 1.0
    from flexnet import barrier_plots
    from flexnet import deposit_profile
    assert barrier_plots.main([str(tmp_path / "timeseries.csv"), "--out",
                               str(tmp_path / "plots")]) == 0
    assert deposit_profile.main([str(tmp_path / "grains.final.dump"), "--x-net", "1.5",
                                 "--out", str(tmp_path / "plots")]) == 0
    summary = pd.read_csv(tmp_path / "plots" / "summary.csv")
    assert summary["P_final_percent"].iloc[0] == pytest.approx(series["P_percent"].iloc[-1])
    # every grain past x_pass at the end crossed it in the crossings dump, with a route
    from flexnet import crossings
    routes = crossings.classify(crossings.first_crossings(
        dumps.read_frames(tmp_path / "crossings.dump"), 1.7), 0.05, 0.55)
    passed = set(final["id"][final["x"] >= 1.7].astype(int))
    assert passed and passed <= set(routes["id"])
    assert set(routes["route"]) <= set(crossings.ROUTES)


def test_flow_ends_at_rest_and_its_pieces_are_one_run(tmp_path):
    # -var rest_v: the flow runs in pieces of rest_check (0.1 s) and stops at the first check
    # at which the grains' rms speed sqrt(2 ke / m) is below rest_v, as at the check before,
    # with no grain passed between the two; those pieces are one trajectory: time series,
    # crossings and final dump equal those of one run command to the same step, byte for byte,
    # also with each piece's timer breakdown printed (-var timings yes)
    rest = dict(PASSING, t_flow=2.5, rest_v=0.5, rest_check=0.1, timings="yes")
    screen = run_case("cases/demo/in.barrier", tmp_path / "pieces", rest)
    assert "flow ended at rest at t = " in screen
    log = (tmp_path / "pieces" / "log.liggghts").read_text()
    assert log.count("Loop time of") == log.count("Pair  time (%)") >= 3   # the settling and each piece
    series = pd.read_csv(tmp_path / "pieces" / "timeseries.csv")
    after_door = series["time_s"] - PASSING["t_settle"]
    checks = series[np.isclose(after_door / 0.1, np.round(after_door / 0.1)) & (after_door > 0.05)]
    speed = np.sqrt(2.0 * checks["ke_J"] / (checks["passed_kg"] + checks["retained_kg"]))
    at_rest = ((speed < 0.5) & (speed.shift(1) < 0.5) &
               (checks["passed_kg"] == checks["passed_kg"].shift(1))).to_numpy()
    assert at_rest.any() and at_rest[-1] and not at_rest[:-1].any()
    t_stop = float(series["time_s"].iloc[-1])
    assert t_stop == pytest.approx(float(checks["time_s"].iloc[-1]))
    # ended at a check before the flow's full 2.5 s (the check times are 0.1 s apart)
    assert t_stop < PASSING["t_settle"] + 2.5 - 0.05 and series["P_percent"].iloc[-1] > 1.0
    one = dict(PASSING, t_flow=round(t_stop - PASSING["t_settle"], 6))
    run_case("cases/demo/in.barrier", tmp_path / "one", one)
    for name in ("timeseries.csv", "crossings.dump", "grains.final.dump"):
        assert (tmp_path / "pieces" / name).read_bytes() == (tmp_path / "one" / name).read_bytes(), name


@pytest.mark.parametrize("nprocs", [1, 2])
def test_resumed_run_finishes_the_settling_and_the_flow(tmp_path, nprocs):
    # a run stopped after 6000 steps (run_steps), in its settling, resumed from restart.end on
    # nprocs ranks: it settles up to step 10000, opens the door and flows to step 20000
    piece = {"dt": 5e-6, "t_settle": 0.05, "t_flow": 0.05, "out_every": 1000, "snap_every": 0,
             "thermo_every": 5000}
    first = run_case("cases/demo/in.barrier", tmp_path, dict(piece, run_steps=6000))
    assert "door removed" not in first
    series = pd.read_csv(tmp_path / "timeseries.csv")
    assert series["time_s"].iloc[-1] == pytest.approx(0.03) and series["door_open"].max() == 0
    screen = run_case("cases/demo/in.barrier", tmp_path,
                      dict(piece, resume=1, restart_file=tmp_path / "restart.end"), nprocs)
    assert "443 bonds restored from the restart file" in screen
    assert "door removed at t = 0.05 s" in screen
    from flexnet import barrier_plots
    series = barrier_plots.read_timeseries(tmp_path / "timeseries.csv")
    assert np.allclose(series["time_s"], np.arange(1, 21) * 0.005)   # one row per 1000 steps
    assert list(series["door_open"][series["time_s"] > 0.0501].unique()) == [1]
    assert (series["door_open"][series["time_s"] < 0.0499] == 0).all()
    final = dumps.read_last(tmp_path / "grains.final.dump")
    assert len(final) == 611


def test_full_scale_deck_starts(tmp_path):
    screen = run_case("cases/full_scale/in.barrier", tmp_path,
                      {"mass": 300, "t_settle": 2e-6, "t_flow": 2e-6, "thermo_every": 1})
    assert f"grains: {expected_count(300.0)} spheres" in screen
    assert "created 3485 particles (406 knots, 83 anchored" in screen
    assert "3835 bonds created" in screen


def test_rigid_netting_barrier_has_no_bonds(tmp_path):
    screen = run_case("cases/demo/in.barrier", tmp_path,
                      {"rigid": 1, "mesh": 0.15, "t_settle": 2e-6, "t_flow": 2e-6})
    assert "anchored in group mesh_anchored" in screen and "bond/parallel" not in screen


def test_demo_scene_and_pictures(demo_runs):
    # the scene for ParaView from the 2-rank run, read back by VTK: every particle (611 grains,
    # 412 net particles) at each of the 3 output steps, the net's 412 points and 443 intact
    # bonds, the 6 walls; and the front view with the net drawn (its dark particles)
    import vtk
    from flexnet import front_view
    from flexnet import scene_vtk
    out = demo_runs[2][0]
    written = scene_vtk.write_scene(out)
    assert len(written["net"]) == 3
    reader = vtk.vtkPolyDataReader()
    reader.SetFileName(str(written["net"][-1]))
    reader.ReadAllScalarsOn()
    reader.Update()
    net = reader.GetOutput()
    intact = net.GetCellData().GetArray("intact")
    assert (net.GetNumberOfPoints(), net.GetNumberOfLines()) == (412, 443)
    assert intact.GetRange() == (1.0, 1.0) and net.GetCellData().GetArray("fn_N") is not None
    particles = vtk.vtkGenericDataObjectReader()
    particles.SetFileName(str(list(dumps.step_files(out, r"particles_(\d+)\.vtk").values())[-1]))
    particles.Update()
    assert particles.GetOutput().GetNumberOfPoints() == 611 + 412
    assert particles.GetOutput().GetPointData().GetArray("radius") is not None
    walls = vtk.vtkPolyDataReader()
    walls.SetFileName(str(written["walls"]))
    walls.Update()
    assert walls.GetOutput().GetNumberOfPolys() == 6
    picture = front_view.render(out / "grains.final.dump", out / "front.png")
    rgb = (front_view.pyplot().imread(picture)[:, :, :3] * 255).round()
    assert (abs(rgb - [0x22, 0x22, 0x22]) < 4).all(axis=2).sum() > 5000
