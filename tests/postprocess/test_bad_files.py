"""Bad files to the postprocessing (issue 44): a truncated or empty dump, an empty or
NaN-holding time series, a run.json that is missing, of another format or of another net: every
script ends with one line on standard error naming the file and what is wrong, exit status 1,
never a traceback, and writes nothing that looks complete."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

from flexnet import openings

ROOT = Path(__file__).resolve().parents[2]
FORMAT = "liggghts-flexnet run description 1"
RUN = {"format": FORMAT, "width_m": 0.3, "net_h_m": 0.3, "mesh_m": 0.075, "spacing_m": 0.015, "x_net_m": 2.0,
       "gap_m": 0.05, "x_pass_m": 2.2, "rho_grain_kg_per_m3": 2650, "seed_grains": 1000003}
SERIES = ("time_s,P_percent,passed_kg,retained_kg,deposit_m,deflection_m,deflection_peak_m,near_net,ke_J,door_open\n"
          "0.0,0,0,10,0,0,0,0,1,0\n0.1,0,0,10,0,0,0,0,1,1\n0.2,1,0.1,9.9,0.1,0.001,0.001,3,1,1\n"
          "0.3,2,0.2,9.8,0.2,0.002,0.002,3,0.5,1\n")


def net_dump(rows=None):
    table, _ = openings.lattice(0.3, 0.3, 0.075, 0.015)
    n = len(table)
    lines = ["ITEM: TIMESTEP", "100", "ITEM: NUMBER OF ATOMS", str(n), "ITEM: BOX BOUNDS ff ff ff", "0 3", "-1 1",
             "0 1", "ITEM: ATOMS id type radius x y z"]
    lines += [f"{101 + i} 5 0.005 2.0 {u - 0.15} {0.05 + v}" for i, (u, v) in enumerate(zip(table.u, table.v))]
    return "\n".join(lines[: len(lines) if rows is None else 9 + rows]) + "\n"


def grains_dump(rows=None):
    lines = ["ITEM: TIMESTEP", "100", "ITEM: NUMBER OF ATOMS", "4", "ITEM: BOX BOUNDS ff ff ff", "0 3", "-1 1", "0 1",
             "ITEM: ATOMS id type radius mass x y z vx vy vz"]
    lines += [f"{i} {1 + i % 4} 0.02 0.1 {1.5 + 0.1 * i} 0 {0.02 + 0.04 * i} 0 0 0" for i in range(1, 5)]
    return "\n".join(lines[: len(lines) if rows is None else 9 + rows]) + "\n"


def make_run(folder, run=RUN, series=SERIES, net=None, grains=None):
    folder.mkdir()
    if run is not None:
        (folder / "run.json").write_text(run if isinstance(run, str) else json.dumps(run))
    (folder / "timeseries.csv").write_text(series)
    (folder / "net.final.dump").write_text(net_dump() if net is None else net)
    (folder / "grains.final.dump").write_text(grains_dump() if grains is None else grains)
    return folder


def script(name, *args):
    return subprocess.run([sys.executable, str(ROOT / "postprocess" / name)] + [str(a) for a in args],
                          capture_output=True, text=True)


def assert_one_line(proc, *words):
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr
    lines = [line for line in proc.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, proc.stderr
    for word in words:
        assert word in lines[0], lines[0]


CASES = {
    "truncated net dump": (dict(net=net_dump(rows=20)), "openings.py", ["net.final.dump", "truncated"]),
    "empty net dump": (dict(net=""), "openings.py", ["net.final.dump"]),
    "run.json missing": (dict(run=None), "openings.py", ["run.json"]),
    "run.json half written": (dict(run='{"format": "liggghts-flexnet run de'), "openings.py", ["run.json", "not a run description"]),
    "run.json of another format": (dict(run=dict(RUN, format="liggghts-flexnet run description 0")), "openings.py",
                                   ["run.json", "format"]),
    "run.json of another net": (dict(run=dict(RUN, width_m=0.6)), "openings.py", ["net.final.dump", "run.json"]),
    "empty time series": (dict(series=""), "barrier_plots.py", ["timeseries.csv", "empty"]),
    "time series without rows": (dict(series=SERIES.splitlines()[0] + "\n"), "barrier_plots.py", ["timeseries.csv", "no rows"]),
    "time series with NaN": (dict(series=SERIES.replace("0.2,1,0.1", "0.2,,0.1")), "barrier_plots.py",
                             ["timeseries.csv", "NaN", "P_percent"]),
    "time series with NaN to run_statistics": (dict(series=SERIES.replace("0.2,1,0.1", "0.2,nan,0.1")),
                                               "run_statistics.py", ["timeseries.csv", "NaN"]),
    "truncated grains dump": (dict(grains=grains_dump(rows=2)), "deposit_profile.py", ["grains.final.dump", "truncated"]),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_file_ends_in_one_line(case, tmp_path):
    options, name, words = CASES[case]
    folder = make_run(tmp_path / "run", **options)
    out = tmp_path / "out"
    if name == "openings.py":
        proc = script(name, folder, "--out", out)
    elif name == "barrier_plots.py":
        proc = script(name, folder / "timeseries.csv", "--out", out)
    elif name == "run_statistics.py":
        proc = script(name, folder, "--csv", out / "statistics.csv")
    else:
        proc = script(name, folder / "grains.final.dump", "--x-net", 2.0, "--out", out)
    assert_one_line(proc, *words)
    assert not out.exists() or not any(out.iterdir())  # nothing that looks complete


def test_the_good_run_passes(tmp_path):
    folder = make_run(tmp_path / "run")
    assert script("openings.py", folder, "--out", tmp_path / "o").returncode == 0
    assert script("barrier_plots.py", folder / "timeseries.csv", "--out", tmp_path / "b").returncode == 0
