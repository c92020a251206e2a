"""postprocess/crossings.py on a synthetic crossings dump with known answers: grains on straight
paths at known heights cross x_pass between two snapshots (the interpolated height and step are
checked), one through the basal gap, two through the net, one over its top, one that never
crosses and one first seen already past the plane; masses and shares by route; the command
line writes its CSV and plot."""
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from flexnet import crossings
from flexnet import dumps

ROOT = Path(__file__).resolve().parents[2]

X_PASS = 6.7
RADIUS = 0.03
# id: (z at x_pass, rise of z per snapshot, x at step 0, x per snapshot, y)
GRAINS = {1: (0.02, 0.0, 6.68, 0.008, 0.3),     # under the net, crosses between snapshots 2 and 3
          2: (0.70, -0.002, 6.675, 0.01, 0.7),  # through, falling while it crosses
          3: (1.20, 0.0, 6.69, 0.004, 1.0),     # through
          4: (1.80, 0.003, 6.672, 0.012, 1.2),  # over the top
          5: (0.50, 0.0, 6.671, 0.0, 0.5),      # at rest upstream of x_pass: never crosses
          6: (0.40, 0.0, 6.71, 0.005, 0.2)}     # already past x_pass when first seen
STEPS = [0, 200, 400, 600, 800]


def z_at(grain, x):
    z_cross, rise, x0, dx, _ = GRAINS[grain]
    return z_cross + (rise / dx * (x - X_PASS) if dx else 0.0)


def write_dump(path):
    lines = []
    for n, step in enumerate(STEPS):
        atoms = []
        for grain, (_, _, x0, dx, y) in GRAINS.items():
            x = x0 + n * dx
            atoms.append(f"{grain} 1 {RADIUS} {x:.9f} {y} {z_at(grain, x):.9f}")
        lines += ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(atoms)),
                  "ITEM: BOX BOUNDS ff ff ff", "0 8", "0 1.5", "0 5",
                  "ITEM: ATOMS id type radius x y z"] + atoms
    path.write_text("\n".join(lines) + "\n")


def expected_step(grain):
    _, _, x0, dx, _ = GRAINS[grain]
    return next(s for n, s in enumerate(STEPS) if x0 + n * dx >= X_PASS)


def test_first_crossings_interpolate_to_the_plane(tmp_path):
    write_dump(tmp_path / "crossings.dump")
    frames = dumps.read_frames(tmp_path / "crossings.dump")
    assert len(frames) == len(STEPS) * len(GRAINS) and set(frames["step"]) == set(STEPS)
    found = crossings.first_crossings(frames, X_PASS).set_index("id")
    assert sorted(found.index) == [1, 2, 3, 4, 6]
    for grain in (1, 2, 3, 4):
        assert found.loc[grain, "step"] == expected_step(grain)
        assert found.loc[grain, "z"] == pytest.approx(GRAINS[grain][0], abs=1e-9)
        assert found.loc[grain, "y"] == pytest.approx(GRAINS[grain][4])
    # no snapshot upstream: its first snapshot is taken as it is
    assert found.loc[6, "step"] == 0 and found.loc[6, "z"] == pytest.approx(0.40)


def test_routes_and_their_shares():
    frames = crossings.pd.DataFrame(
        {"id": [1, 2, 3, 4], "step": [200] * 4, "y": [0.5] * 4, "z": [0.01, 0.6, 1.49, 1.51],
         "radius": [0.02, 0.03, 0.03, 0.04], "type": [1] * 4})
    routed = crossings.with_mass(crossings.classify(frames, 0.05, 1.5), 2650.0)
    assert list(routed["route"]) == ["under", "through", "through", "over"]
    table = crossings.route_shares(routed, 100.0).set_index("route")
    mass = lambda r: 2650.0 * 4.0 / 3.0 * math.pi * r ** 3  # noqa: E731
    assert table.loc["through", "mass_kg"] == pytest.approx(2 * mass(0.03))
    assert table.loc["over", "count"] == 1 and table.loc["all", "count"] == 4
    assert table.loc["all", "percent_of_total"] == pytest.approx(
        (mass(0.02) + 2 * mass(0.03) + mass(0.04)) / 100.0 * 100.0)


def test_route_percentages_of_a_dump(tmp_path):
    write_dump(tmp_path / "crossings.dump")
    shares = crossings.route_shares(crossings.routed_crossings(tmp_path / "crossings.dump", X_PASS, 0.05, 1.5, 2650.0),
                                    10.0).set_index("route")
    found = crossings.route_percentages(tmp_path / "crossings.dump", X_PASS, 0.05, 1.5, 2650.0, 10.0)
    assert found == {f"P_{r}_percent": shares.loc[r, "percent_of_total"] for r in crossings.ROUTES}
    assert found["P_over_percent"] > 0 and found["P_under_percent"] > 0


def test_cumulative_shares_by_time():
    frames = crossings.pd.DataFrame({"time_s": [0.05, 0.12, 0.18, 0.31], "mass_kg": [1.0, 2.0, 3.0, 4.0],
                                     "route": ["through", "over", "through", "under"]})
    table = crossings.cumulative_by_time(frames, 50.0, 0.1)
    assert list(table["time_s"].round(9)) == [0.0, 0.1, 0.2, 0.3, 0.4]
    assert list(table["P_through_percent"]) == [0.0, 2.0, 8.0, 8.0, 8.0]
    assert list(table["P_over_percent"]) == [0.0, 0.0, 4.0, 4.0, 4.0]
    assert list(table["P_under_percent"]) == [0.0, 0.0, 0.0, 0.0, 8.0]


def write_run_description(folder, dt):
    """A run.json as a barrier deck writes it, with the fields crossings.py reads."""
    (folder / "run.json").write_text(json.dumps({"format": "liggghts-flexnet run description 1", 
        "dt_s": dt, "x_pass_m": 99.0, "gap_m": 0.05, "net_h_m": 1.45, "width_m": 1.5,
        "rho_grain_kg_per_m3": 2650, "mass_kg": 6025}))


def test_command_line(tmp_path):
    # the time step and the net come from the run's run.json; --x-pass and --total-kg override it
    write_dump(tmp_path / "crossings.dump")
    write_run_description(tmp_path, 2e-5)
    result = subprocess.run(
        [sys.executable, str(ROOT / "postprocess/crossings.py"), str(tmp_path / "crossings.dump"),
         "--x-pass", str(X_PASS), "--total-kg", "10", "--csv", str(tmp_path / "c.csv"),
         "--plot", str(tmp_path / "c.png"), "--by-time", str(tmp_path / "t.csv"), "--interval", "0.001"],
        capture_output=True, text=True, check=True)
    assert "through" in result.stdout and "over" in result.stdout
    table = crossings.pd.read_csv(tmp_path / "c.csv")
    assert sorted(table["route"]) == ["over", "through", "through", "through", "under"]
    assert table.loc[table["id"] == 1, "time_s"].iloc[0] == pytest.approx(expected_step(1) * 2e-5)
    assert (tmp_path / "c.png").stat().st_size > 0
    by_time = crossings.pd.read_csv(tmp_path / "t.csv")
    shares = crossings.route_shares(crossings.with_mass(table, 2650.0), 10.0).set_index("route")
    for route in crossings.ROUTES:
        assert by_time[f"P_{route}_percent"].iloc[-1] == pytest.approx(shares.loc[route, "percent_of_total"])
    help_text = subprocess.run([sys.executable, str(ROOT / "postprocess/crossings.py"), "--help"],
                               capture_output=True, text=True, check=True).stdout
    assert "basal gap" in help_text


def test_without_run_description_names_the_option(tmp_path):
    write_dump(tmp_path / "crossings.dump")
    proc = subprocess.run([sys.executable, str(ROOT / "postprocess/crossings.py"), str(tmp_path / "crossings.dump"),
                           "--x-pass", str(X_PASS)], capture_output=True, text=True)
    assert proc.returncode == 2
    assert "--net-bottom is needed: no run.json next to" in proc.stderr, proc.stderr
