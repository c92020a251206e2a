"""postprocess/run_statistics.py on synthetic runs with known answers: P(t) rising linearly
after first contact (the 95 % and 99 % times by hand), a wedge whose surface falls at a known
angle, small grains only in its lower half, three seeds of one setting and one of another
(their means and t intervals by hand), and the command line."""
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import run_statistics as rs

ROOT = Path(__file__).resolve().parents[2]
X_NET, R = 6.5, 0.01
ANGLE = 20.0  # wedge surface, degrees from the bed


def timeseries(p_final, t_contact=1.0):
    # P rises linearly from first contact (near_net > 0) over 2 s, then stays
    t = np.round(np.arange(0.0, 6.0 + 1e-9, 0.01), 9)
    p = np.clip((t - t_contact) / 2.0, 0.0, 1.0) * p_final
    return pd.DataFrame({"time_s": t, "P_percent": p, "passed_kg": p, "retained_kg": 100.0 - p,
                         "deposit_m": 0.5 * (t >= t_contact), "deflection_m": 0.01,
                         "deflection_peak_m": 0.02, "near_net": (t >= t_contact).astype(int),
                         "ke_J": 1.0, "door_open": 1})


def wedge_dump(path):
    rows, k = [], 1
    for d in np.arange(0.025, 1.0, 0.05):
        top = 0.5 - math.tan(math.radians(ANGLE)) * d
        for z in np.arange(R, top - R + 1e-9, 2 * R):
            kind = 1 if z < 0.5 * top else 4
            rows.append(f"{k} {kind} {R} 1.0 {X_NET - d:.6f} 0.5 {z:.6f} 0 0 0")
            k += 1
    path.write_text("\n".join(["ITEM: TIMESTEP", "1000", "ITEM: NUMBER OF ATOMS", str(len(rows)),
                               "ITEM: BOX BOUNDS ff ff ff", "0 8", "0 1.5", "0 5",
                               "ITEM: ATOMS id type radius mass x y z vx vy vz"] + rows) + "\n")


def write_run(folder, seed, p_final, mesh=0.075):
    folder.mkdir(parents=True)
    (folder / "run.json").write_text(json.dumps({"format": "liggghts-flexnet run description 1", 
        "out": str(folder), "seed_grains": seed, "x_net_m": X_NET, "x_pass_m": X_NET + 0.2, "gap_m": 0.05,
        "net_h_m": 1.45, "rho_grain_kg_per_m3": 2650, "mesh_m": mesh, "material": "phi30",
        "grain_diameters_m": [0.03, 0.04]}))
    timeseries(p_final).to_csv(folder / "timeseries.csv", index=False)
    wedge_dump(folder / "grains.final.dump")


def test_times_to_a_share_of_the_final_p():
    frame = timeseries(4.0)
    assert rs.time_to_share(frame, 95.0) == pytest.approx(1.9, abs=1e-9)
    assert rs.time_to_share(frame, 99.0) == pytest.approx(1.98, abs=1e-9)
    assert rs.time_to_share(timeseries(0.0), 95.0) == 0.0


def test_one_run_row(tmp_path):
    write_run(tmp_path / "a", 1000003, 4.0)
    row = rs.run_row(tmp_path / "a")
    assert row["P_final_percent"] == pytest.approx(4.0) and row["t_contact_s"] == pytest.approx(1.0)
    assert row["deflection_max_m"] == 0.02 and row["setting_mesh_m"] == 0.075
    # the binned top of stacked spheres follows the surface to within a grain and a bin's fall
    assert row["wedge_angle_deg"] == pytest.approx(ANGLE, abs=1.5)
    assert row["wedge_net_m"] == pytest.approx(0.5 - math.tan(math.radians(ANGLE)) * 0.025, abs=2 * R)
    # small grains only below half of each column: low share 100 % for the lower half of the
    # wedge's height, about a quarter of the upper half's grains are still small
    assert row["small_low_minus_high_points"] > 40.0
    assert "P_through_percent" not in row  # no crossings.dump


def test_statistics_by_setting(tmp_path):
    finals = [3.0, 4.0, 5.5]
    for seed, p in zip((1, 2, 3), finals):
        write_run(tmp_path / f"s{seed}", seed, p)
    write_run(tmp_path / "other", 1, 10.0, mesh=0.15)
    table = pd.DataFrame([rs.run_row(tmp_path / name) for name in ("s1", "s2", "s3", "other")])
    result = rs.statistics(table)
    p = result[result["quantity"] == "P_final_percent"].set_index("runs")
    assert set(p.index) == {1, 3}
    mean, sd = np.mean(finals), np.std(finals, ddof=1)
    half = 4.302652729911275 * sd / math.sqrt(3)  # t(0.975, 2 dof)
    assert p.loc[3, "mean"] == pytest.approx(mean)
    assert (p.loc[3, "ci_low"], p.loc[3, "ci_high"]) == pytest.approx((mean - half, mean + half))
    assert p.loc[3, "seeds"] == "1 2 3" and math.isnan(p.loc[1, "ci_low"])


def test_command_line(tmp_path):
    for seed, p in ((1, 3.0), (2, 4.0)):
        write_run(tmp_path / f"s{seed}", seed, p)
    subprocess.run([sys.executable, str(ROOT / "postprocess/run_statistics.py"), str(tmp_path / "s1"),
                    str(tmp_path / "s2"), "--runs-csv", str(tmp_path / "runs.csv"), "--csv",
                    str(tmp_path / "stats.csv")], check=True, capture_output=True, text=True)
    assert len(pd.read_csv(tmp_path / "runs.csv")) == 2
    stats_table = pd.read_csv(tmp_path / "stats.csv")
    assert stats_table.loc[stats_table["quantity"] == "P_final_percent", "mean"].iloc[0] == pytest.approx(3.5)
    help_text = subprocess.run([sys.executable, str(ROOT / "postprocess/run_statistics.py"), "--help"],
                               capture_output=True, text=True, check=True).stdout
    assert "95 % interval" in help_text


def test_committed_copy_keeps_the_routes(tmp_path, monkeypatch):
    # a committed run has its run.json and time series but not its dumps: write_routes keeps
    # the P by route beside them, and run_row reads them back as the dump gave them
    write_run(tmp_path / "live", 1000003, 4.0)
    (tmp_path / "live" / "crossings.dump").write_text("stands in for the dump\n")
    routes = {"P_under_percent": 0.5, "P_through_percent": 3.0, "P_over_percent": 0.5}
    monkeypatch.setattr(rs.crossings, "route_percentages", lambda *args: dict(routes))
    committed = tmp_path / "committed"
    committed.mkdir()
    for name in ("run.json", "timeseries.csv"):
        (committed / name).write_bytes((tmp_path / "live" / name).read_bytes())
    assert rs.write_routes(tmp_path / "live", committed) == routes
    row = rs.run_row(committed)
    assert {key: row[key] for key in routes} == routes
    assert rs.write_routes(committed, tmp_path) == routes   # read back, not from a dump
    (committed / "routes.csv").write_text("P_under_percent\n1\n2\n")
    with pytest.raises(ValueError, match="one row"):
        rs.run_row(committed)
