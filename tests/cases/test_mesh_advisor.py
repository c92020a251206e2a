"""cases/parametric/mesh_advisor.py: the grading CSV's checks, the friction pair interpolated
in Table 1, the d90 of a four-group grading, the choice of the largest clogging mesh, and a
tiny advisor run with lmp_auto (two meshes, 75 and 150 mm, on the tiny channel of
test_run_sweep_runs.py) that writes advice.csv with the grading and friction it was given."""
import math
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from flexnet import mesh_advisor as ma

ROOT = Path(__file__).resolve().parents[2]


def write(path, sizes, fractions):
    pd.DataFrame({"diameter_mm": sizes, "mass_fraction": fractions}).to_csv(path, index=False)
    return path


def test_grading_csv(tmp_path):
    g = ma.read_grading(write(tmp_path / "g.csv", [30, 10, 20, 40], [0.3, 0.1, 0.2, 0.4]))
    assert g == [(0.01, 0.1), (0.02, 0.2), (0.03, 0.3), (0.04, 0.4)]     # sorted, in m
    with pytest.raises(ValueError, match="four size groups"):
        ma.read_grading(write(tmp_path / "three.csv", [10, 20, 30], [0.2, 0.3, 0.5]))
    with pytest.raises(ValueError, match="sum to 0.9"):
        ma.read_grading(write(tmp_path / "sum.csv", [10, 20, 30, 40], [0.1, 0.2, 0.3, 0.3]))
    bad = tmp_path / "cols.csv"
    pd.DataFrame({"d": [1, 2, 3, 4], "w": [0.25] * 4}).to_csv(bad, index=False)
    with pytest.raises(ValueError, match="missing columns"):
        ma.read_grading(bad)


def test_friction_pairs_of_table_1():
    table1 = ma.friction_pairs("paper")
    assert ma.friction_pair(30.0, table1) == pytest.approx((0.6, 0.068))
    assert ma.friction_pair(19.0, table1) == pytest.approx((0.233, 0.068))
    # halfway between 30 (0.6, 0.068) and 35 (0.8, 0.1)
    assert ma.friction_pair(32.5, table1) == pytest.approx((0.7, 0.084))
    with pytest.raises(ValueError, match="outside the pairs' 19-35 deg"):
        ma.friction_pair(40.0, table1)
    with pytest.raises(ValueError, match="unknown pairs 'edem'"):
        ma.friction_pairs("edem")


def test_friction_pairs_of_the_calibrated_sets():
    # the decks' sets (cases/common/in.materials): phi19 (0.3, 0.084), phi24 (0.364, 0.088),
    # phi30 (0.6, 0.125), phi35 (0.8, 0.158)
    sets = ma.friction_pairs()
    assert [p[0] for p in sets] == [19.0, 24.0, 30.0, 35.0]
    assert ma.friction_pair(30.0, sets) == pytest.approx((0.6, 0.125))
    assert ma.friction_pair(19.0, sets) == pytest.approx((0.3, 0.084))
    assert ma.friction_pair(32.5, sets) == pytest.approx((0.7, 0.1415))
    assert ma.friction_pair(27.0, sets) == pytest.approx((0.482, 0.1065))


def test_d90_and_advice():
    grading = [(0.01, 0.1), (0.02, 0.2), (0.03, 0.3), (0.04, 0.4)]
    assert ma.d90(grading, 1.8) == pytest.approx(0.072)           # 60 % below 30 mm
    assert ma.d90([(0.01, 0.5), (0.02, 0.4), (0.03, 0.05), (0.04, 0.05)], 1.0) == pytest.approx(0.02)
    rows = [{"mesh_mm": 75, "finished": True, "t_stable_s": 1.5, "P_final_percent": 2.0},
            {"mesh_mm": 105, "finished": True, "t_stable_s": 2.0, "P_final_percent": 4.0},
            {"mesh_mm": 135, "finished": True, "t_stable_s": 3.5, "P_final_percent": 7.0},
            {"mesh_mm": 150, "finished": True, "t_stable_s": math.nan, "P_final_percent": 3.0}]
    # one run per mesh: a best guess, never sure
    assert ma.advice(rows, 5.0) == (None, 105)     # 150 mm never stabilised, 135 passed too much
    assert ma.advice(rows, 10.0) == (None, 135)
    assert ma.advice(rows, 1.0) == (None, None)


def test_advice_says_how_sure_it_is():
    # three seeds per mesh: 75 mm P 2.0 +- 0.1 (interval 1.75-2.25), 105 mm 4.8 +- 0.3 (4.05-5.55)
    rows = [{"mesh_mm": m, "finished": True, "t_stable_s": 2.0, "P_final_percent": p + d}
            for m, p, s in ((75, 2.0, 0.1), (105, 4.8, 0.3)) for d in (-s, 0.0, s)]
    verdicts = ma.mesh_verdicts(rows, 5.0).set_index("mesh_mm")
    assert verdicts.loc[75, "verdict"] == "yes" and verdicts.loc[105, "verdict"] == "not sure"
    assert verdicts.loc[105, "P_ci_high"] == pytest.approx(4.8 + 4.302653 * 0.3 / math.sqrt(3), rel=1e-6)
    assert ma.advice(rows, 5.0) == (75, 105)
    assert ma.advice(rows, 6.0) == (105, 105)
    assert ma.mesh_verdicts(rows, 1.0)["verdict"].tolist() == ["no", "no"]


def test_tiny_advisor_run(tmp_path):
    grading = write(tmp_path / "g.csv", [20, 25, 31, 40], [0.1, 0.2, 0.3, 0.4])
    label = f"test{os.getpid()}"
    cmd = [sys.executable, str(ROOT / "cases/parametric/mesh_advisor.py"), str(grading),
           "--phi", "27", "--target", "50", "--meshes", "0.15", "0.075", "--label", label,
           "--every", "5", "--exe", os.environ.get("LMP_AUTO", "lmp_auto"),
           "--var", "out", str(tmp_path) + "/${test}"]
    for key, value in [("width", "0.3"), ("net_h", "0.3"), ("mass", "8"), ("x_net", "2.2"),
                       ("t_settle", "0.1"), ("t_flow", "0.6"), ("snap_every", "0")]:
        cmd += ["--var", key, value]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=900)
    advice = ROOT / "cases/parametric/output" / f"advisor_{label}" / "advice.csv"
    try:
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
        table = pd.read_csv(advice)
        assert list(table["mesh_mm"]) == [75, 150]
        mu_s, mu_r = ma.friction_pair(27.0, ma.friction_pairs())
        assert table["mu_s"].tolist() == pytest.approx([mu_s] * 2)
        assert table["mu_r"].tolist() == pytest.approx([mu_r] * 2)
        assert table["d90_mm"].tolist() == pytest.approx([1.8 * 40] * 2)
        assert table["finished"].all() and (table["t_contact_s"] > 0).all()
        # the grains are the CSV's: four groups 1.8 x 20, 25, 31, 40 mm
        log = (tmp_path / f"advisor_{label}_mesh75" / "log.liggghts").read_text()
        assert "of 0.036, 0.045, 0.0558, 0.072 m" in log
        assert "advice:" in proc.stdout
        # one seed per mesh: no verdict can be sure
        verdicts = pd.read_csv(advice.parent / "verdicts.csv")
        assert list(verdicts["runs"]) == [1, 1] and "yes" not in set(verdicts["verdict"])
    finally:
        advice.unlink(missing_ok=True)
        (advice.parent / "verdicts.csv").unlink(missing_ok=True)
        advice.parent.rmdir()


def test_advice_from_a_sweep_summary(tmp_path):
    # three seeds of 75 and 105 mm flexible nets at 30 deg (P 2.0 +- 0.1 and 4.8 +- 0.3, as
    # above); the RNB, the 35 deg case and a run still going must be left out
    rows = [{"case": c, "seed_grains": 1000003 + k, "phi_deg": 30.0, "mesh_mm": m, "rigid": 0, "D_rm": m / 77.4,
             "finished": True, "t_stable_s": 2.0, "P_final_percent": p + d, "deflection_max_m": 0.01, "wall_s": 1.0}
            for c, m, p, s in (("1-2", 75, 2.0, 0.1), ("2-2", 105, 4.8, 0.3)) for k, d in enumerate((-s, 0.0, s))]
    rows += [dict(rows[0], case="150_rnb", mesh_mm=150, rigid=1, P_final_percent=1.0),
             dict(rows[0], case="1-1", phi_deg=35.0, mesh_mm=135, P_final_percent=1.0),
             dict(rows[0], case="2-3", mesh_mm=135, finished=False, P_final_percent=1.0)]
    summary = tmp_path / "summary.csv"
    pd.DataFrame(rows).to_csv(summary, index=False)
    assert [r["mesh_mm"] for r in ma.summary_runs(pd.read_csv(summary), 30.0)] == [75] * 3 + [105] * 3
    label = f"test{os.getpid()}"
    script = str(ROOT / "cases/parametric/mesh_advisor.py")
    folder = ROOT / "cases/parametric/output" / f"advisor_{label}"
    proc = subprocess.run([sys.executable, script, "--from-summary", str(summary), "--phi", "30", "--target", "5",
                           "--label", label], cwd=ROOT, capture_output=True, text=True, timeout=120)
    try:
        assert proc.returncode == 0, proc.stderr
        verdicts = pd.read_csv(folder / "verdicts.csv")
        assert verdicts["mesh_mm"].tolist() == [75, 105] and verdicts["verdict"].tolist() == ["yes", "not sure"]
        assert "is 105 mm by the mean, not sure; sure at 95 %: 75 mm" in proc.stdout
    finally:
        for name in ("advice.csv", "verdicts.csv"):
            (folder / name).unlink(missing_ok=True)
        if folder.exists():
            folder.rmdir()
    # a grading and a summary, neither, or no run at the angle: a usage error naming the option
    for extra in (["g.csv", "--from-summary", str(summary)], [], ["--from-summary", str(summary), "--phi", "24"]):
        args = extra + (["--phi", "30"] if "--phi" not in extra else []) + ["--target", "5"]
        proc = subprocess.run([sys.executable, script] + args, cwd=ROOT, capture_output=True, text=True, timeout=120)
        assert proc.returncode == 2 and ("--from-summary" in proc.stderr), proc.stderr
