"""postprocess/parametric_plots.py on a synthetic sweep: eight cases with known final P and
stabilisation times (one never stable, one without a run), each run with three seeds whose
values spread by +-SPREAD around the case's; the design table groups them as Table 5 does,
gives each case's mean and 95 % interval and takes the D_rm asked for, and the command line
writes the three plots; the paper's Section 5 statements are judged by the intervals (agrees,
disagrees, not resolved with the seeds that would resolve it, not run)."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import parametric_plots as pp

ROOT = Path(__file__).resolve().parents[2]

# case: (phi, mesh mm, rigid, final P, stabilisation time)
CASES = {"1-1": (35, 75, 0, 0.8, 1.2), "1-2": (30, 75, 0, 1.5, 1.6), "1-3": (24, 75, 0, 4.8, 2.5),
         "1-4": (19, 75, 0, 5.2, 3.0), "2-2": (30, 105, 0, 2.5, 2.2), "2-3": (30, 135, 0, 6.0, 4.0),
         "150_flexible": (30, 150, 0, 15.0, np.nan), "150_rnb": (30, 150, 1, 9.0, 2.5),
         "drm_195": (30, 195, 0, 20.0, np.nan), "drm_240": (30, 240, 0, 22.0, np.nan),
         "drm_270": (30, 270, 0, 24.0, np.nan), "drm_270_rnb": (30, 270, 1, 25.0, 3.5)}


# the seeds' offsets from a case's value, times SPREAD: mean 0, standard deviation SPREAD
OFFSETS = (-1.0, 0.0, 1.0)
SPREAD = 0.1


def sweep(tmp_path, leave_out=(), seeds=OFFSETS):
    rows = []
    t = np.round(np.arange(0.0, 6.0, 0.01), 10)
    for case, (phi, mesh, rigid, p_final, t_stable) in CASES.items():
        if case in leave_out:
            continue
        for k, offset in enumerate(seeds):
            rows.append({"case": case, "seed_grains": 1000003 + k, "phi_deg": phi, "mesh_mm": mesh,
                         "rigid": rigid, "D_rm": mesh / 77.0, "D_rm_paper": mesh / 43.0,
                         "P_final_percent": p_final + SPREAD * offset,
                         "t_stable_s": t_stable + SPREAD * offset,
                         "deposit_final_m": 1.0 - 0.002 * (mesh - 75) + 0.01 * offset})
            # each seed's run in its own folder, as run_sweep.py names them
            folder = tmp_path / f"{case}_seed{1000003 + k}"
            folder.mkdir()
            p = (p_final + SPREAD * offset) * np.clip((t - 2.0) / 2.0, 0.0, 1.0)
            pd.DataFrame({"time_s": t, "P_percent": p, "deposit_m": 0.1, "deflection_m": 0.01,
                          "near_net": (t >= 2.0).astype(int), "door_open": 1}).to_csv(
                folder / "timeseries.csv", index=False)
    path = tmp_path / "summary.csv"
    pd.DataFrame(rows).to_csv(path, index=False)
    return path


def test_design_table_groups_and_d_rm(tmp_path):
    summary = pd.read_csv(sweep(tmp_path))
    table = pp.design_table(summary)
    assert list(table[table["group"] == "1"]["case"]) == ["1-1", "1-2", "1-3", "1-4"]
    # 1-2 is also Table 5's 2-1: the 75 mm member of the mesh-size group
    assert list(table[table["group"] == "2"]["case"]) == ["1-2", "2-2", "2-3", "150_flexible",
                                                          "150_rnb"]
    # the D_rm family: 2-3 (135 mm) and the cases run of it
    assert list(table[table["group"] == "drm"]["case"]) == ["2-3", "drm_195", "drm_240", "drm_270", "drm_270_rnb"]
    g2 = table[table["group"] == "2"].set_index("case")
    assert g2.loc["2-3", "D_rm"] == pytest.approx(135 / 77.0)
    assert np.isnan(g2.loc["150_flexible", "t_stable_s"]) and g2.loc["150_rnb", "rigid"] == 1
    assert g2.loc["150_flexible", "never_stable"] == 3 and set(table["runs"]) == {3}
    # three values m - s, m, m + s: mean m, interval m +- t(2 dof) s / sqrt(3) = m +- 4.303 s / sqrt(3)
    half = 4.302653 * SPREAD / np.sqrt(3.0)
    assert g2.loc["2-3", "P_final_percent"] == pytest.approx(6.0)
    assert g2.loc["2-3", "P_ci_high"] == pytest.approx(6.0 + half, rel=1e-6)
    assert g2.loc["2-3", "t_ci_low"] == pytest.approx(4.0 - half, rel=1e-6)
    # the deposit at the net: 1 m - 2 mm per mm of mesh over 75 (0.88 m at 135 mm), +-0.01 m
    assert g2.loc["2-3", "deposit_m"] == pytest.approx(0.88)
    assert g2.loc["2-3", "deposit_ci_high"] == pytest.approx(0.88 + 4.302653 * 0.01 / np.sqrt(3.0), rel=1e-6)
    assert pp.net_top_m() == pytest.approx(0.05 + 0.9667)
    paper = pp.design_table(summary, "paper").set_index(["group", "case"])
    assert paper.loc[("2", "2-3"), "D_rm"] == pytest.approx(3.14, abs=0.01)


def test_missing_cases_are_left_out(tmp_path):
    summary = pd.read_csv(sweep(tmp_path, leave_out=("1-4", "2-3")))
    table = pp.design_table(summary)
    assert "1-4" not in set(table["case"]) and "2-3" not in set(table["case"])
    assert len(table) == 4 + 5 - 2 + 4


def test_unfinished_runs_stay_off_the_charts(tmp_path):
    path = sweep(tmp_path)
    summary = pd.read_csv(path)
    summary["finished"] = summary["case"] != "1-4"
    table = pp.design_table(summary)
    assert "1-4" not in set(table["case"]) and len(table) == 4 + 5 - 1 + 5


def test_command_line(tmp_path):
    path = sweep(tmp_path)
    out = tmp_path / "plots"
    proc = subprocess.run([sys.executable, str(ROOT / "postprocess/parametric_plots.py"), str(path),
                           "--out", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    for name in ("passing_group1.png", "passing_group2.png", "design_charts.png", "drm_chart.png"):
        assert (out / name).stat().st_size > 10000, name
    table = pd.read_csv(out / "design_table.csv")
    assert len(table) == 14 and table["P_final_percent"].max() == 25.0
    assert (out / "statements.md").read_text().count("| agrees |") == 9
    assert len(pd.read_csv(out / "statements.csv")) == 15
    assert (out / "cases.md").read_text().count("\n") == len(CASES) + 2
    assert "--d-rm" in subprocess.run([sys.executable, str(ROOT / "postprocess/parametric_plots.py"),
                                       "--help"], capture_output=True, text=True).stdout


def test_command_line_without_the_run_folders(tmp_path):
    # a summary copied away from its runs' folders: tables and statements as before, the P(t)
    # curves left out with a message that says why
    alone = tmp_path / "alone"
    alone.mkdir()
    path = alone / "summary.csv"
    path.write_text(sweep(tmp_path).read_text())
    out = tmp_path / "plots"
    proc = subprocess.run([sys.executable, str(ROOT / "postprocess/parametric_plots.py"), str(path),
                           "--out", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "no time series" in proc.stderr and "_seed" in proc.stderr
    assert not (out / "passing_group1.png").exists()
    assert (out / "statements.md").read_text().count("| agrees |") == 9


def test_paper_statements_verdicts(tmp_path):
    summary = pd.read_csv(sweep(tmp_path))
    # the synthetic sweep is built to agree with every statement of Section 5 and the design rule
    table = pp.paper_statements(summary)
    assert len(table) == 9 and set(table["verdict"]) == {"agrees"}
    assert "1-4: 5.10, 5.20, 5.30 %" in table.loc[2, "ours"]
    assert "3 of 3 never" in table.loc[5, "ours"]
    parts = pp.paper_statements_parts(summary).set_index("comparison")
    # P(19) - P(24): 0.4 points, Welch's interval with sd 0.1 on both sides (4 dof)
    friction = parts.loc["P(1-4) - P(1-3) > 0"]
    assert friction["mean"] == pytest.approx(0.4)
    half = 2.776445 * np.sqrt(2 * SPREAD ** 2 / 3)
    assert friction["ci_low"] == pytest.approx(0.4 - half, rel=1e-6) and friction["runs"] == 3
    # the largest P of 75-135 mm is 2-3's
    assert "P(150_rnb) - P(2-3, the largest of 75-135 mm) > 0" in parts.index
    # 24 deg passing more than 19 deg breaks the friction trend and "around 5 %" (9.8 - 5 > 0.5)
    summary.loc[summary["case"] == "1-3", "P_final_percent"] += 5.0
    # a 150 mm flexible net that stabilises at 3.5 s contradicts "leaks continuously"
    summary.loc[summary["case"] == "150_flexible", "t_stable_s"] = 3.5
    # a 240 mm net (3.1 d90) passing 60 % breaks "a mesh of 3 d90 traps the majority"; a 270 mm
    # net of which one run of three stabilised leaves "3.5 d90 leaks continuously" open
    summary.loc[summary["case"] == "drm_240", "P_final_percent"] = [59.0, 60.0, 61.0]
    summary.loc[(summary["case"] == "drm_270") & (summary["seed_grains"] == 1000003), "t_stable_s"] = 4.0
    verdicts = list(pp.paper_statements(summary)["verdict"])
    assert verdicts == ["disagrees", "agrees", "disagrees", "agrees", "agrees", "disagrees",
                        "agrees", "disagrees", "not resolved"]


def test_paper_statements_not_resolved_says_how_many_seeds(tmp_path):
    summary = pd.read_csv(sweep(tmp_path))
    # 1-2's stabilisation at 1.95 s +- 0.1: its interval (1.70 to 2.20) straddles 2 s; resolving
    # it needs the fewest n with t(n - 1) 0.1 / sqrt(n) < 0.05: n = 18 (t(17) = 2.110, 0.0497)
    summary.loc[summary["case"] == "1-2", "t_stable_s"] += 1.95 - 1.6
    table = pp.paper_statements(summary)
    assert table.loc[1, "verdict"] == "not resolved" and table.loc[1, "seeds_to_resolve"] == 18
    assert table.loc[3, "verdict"] == "agrees"      # 1.95 s is within 2.5 s
    # one run of a case: nothing to judge it by
    (tmp_path / "one").mkdir()
    one = pd.read_csv(sweep(tmp_path / "one", seeds=(0.0,)))
    assert set(pp.paper_statements(one)["verdict"]) == {"not resolved"}
    text = pp.statements_markdown(table)
    assert "| not resolved | 18 |" in text


def test_paper_statements_need_finished_runs(tmp_path):
    summary = pd.read_csv(sweep(tmp_path, leave_out=("2-3",)))
    summary["finished"] = True
    summary.loc[summary["case"] == "1-1", "finished"] = False   # still running
    table = pp.paper_statements(summary)
    assert list(table["verdict"]) == ["not run", "not run", "agrees", "agrees", "not run",
                                      "agrees", "not run", "agrees", "agrees"]
    assert "1-1 unfinished" in table.loc[0, "ours"] and "2-3 not run" in table.loc[4, "ours"]
    assert "2-3 not run" in table.loc[6, "ours"]
    text = pp.statements_markdown(table)
    assert text.count("\n") == 11 and "| lower friction gives a higher P |" in text


def test_case_statistics(tmp_path):
    # three seeds per case at value +- SPREAD: mean the case's value, sd SPREAD, the interval
    # t(0.975, 2) SPREAD / sqrt(3) either side; 150_flexible never stabilises
    summary = pd.read_csv(sweep(tmp_path, leave_out=("1-4",)))
    summary.loc[summary["case"] == "2-2", "finished"] = False
    summary["finished"] = summary["finished"].fillna(True).astype(bool)
    table = pp.case_statistics(summary).set_index(["case", "quantity"])
    assert "1-4" not in table.index.get_level_values("case") and "2-2" not in table.index.get_level_values("case")
    row = table.loc[("1-3", "P_final_percent")]
    assert (row["runs"], row["mean"], row["sd"]) == pytest.approx((3, 4.8, SPREAD))
    assert row["ci_high"] - 4.8 == pytest.approx(4.302653 * SPREAD / np.sqrt(3.0), rel=1e-6)
    assert table.loc[("150_rnb", "t_stable_s"), "mean"] == pytest.approx(2.5)
    never = table.loc[("150_flexible", "t_stable_s")]
    assert never["runs"] == 0 and never["never_stable"] == 3 and np.isnan(never["mean"])
    assert table.loc[("150_flexible", "P_final_percent"), "never_stable"] == 0
    assert table.loc[("1-1", "t_stable_s"), "never_stable"] == 0
    assert pp.case_statistics(summary[summary["case"] == "none"]).empty


def test_run_series_reads_each_seeds_folder(tmp_path):
    path = sweep(tmp_path)
    # seed 1000005 is 1-3's third run, at 4.8 + SPREAD % in its own folder
    frame = pp.run_series(path, {"case": "1-3", "seed_grains": 1000005.0})
    assert frame["P_percent"].iloc[-1] == pytest.approx(4.8 + SPREAD)
    # a summary row from before seeds (no seed) is the case's own folder
    (tmp_path / "1-3_seed1000005").rename(tmp_path / "1-3")
    assert pp.run_series(path, {"case": "1-3", "seed_grains": np.nan})["P_percent"].iloc[-1] == pytest.approx(4.9)
    with pytest.raises(FileNotFoundError):
        pp.run_series(path, {"case": "1-3", "seed_grains": 1000005})


def test_case_table_markdown(tmp_path):
    summary = pd.read_csv(sweep(tmp_path))
    summary.loc[(summary["case"] == "2-2") & (summary["seed_grains"] == 1000003), "t_stable_s"] = np.nan
    text = pp.case_table_markdown(pp.case_statistics(summary), summary)
    rows = {line.split(" | ")[0][2:]: line for line in text.splitlines()[2:]}
    assert len(rows) == len(CASES) and text.count("\n") == len(CASES) + 2
    # 1-3: P 4.8 +- t(2) 0.1 / sqrt(3) = [4.55, 5.05], three runs; no routes in this summary
    assert rows["1-3"].startswith("| 1-3 | 24 | 75 | flexible | 3 | 4.80 [4.55, 5.05] | - |")
    assert "| never (3) |" in rows["150_flexible"] and "| RNB |" in rows["150_rnb"]
    # one run of three never stabilised: the other two's mean and interval (2.2, 2.3 s), and the one
    half = 12.706205 * 0.1 / np.sqrt(2) / np.sqrt(2)
    assert f"| 2.25 [{2.25 - half:.2f}, {2.25 + half:.2f}]; never (1) |" in rows["2-2"]


def test_about_4_s_disagrees_when_every_run_is_outside(tmp_path):
    # flexnet.paper's rule: a run that never stabilised lies beyond every time, and "about 4 s"
    # disagrees when every run lies outside 4 +- 0.5 s, whatever the mean of the others (the
    # committed 135 mm runs: 2.41 s, never, 2.37 s); with one run inside it stays open
    summary = pd.read_csv(sweep(tmp_path))
    rows = summary["case"] == "2-3"
    summary.loc[rows, "t_stable_s"] = [2.41, np.nan, 2.37]
    part = pp.paper_statements_parts(summary).set_index("comparison").loc["t_stable(2-3) in 4 +- 0.5 s"]
    assert part["verdict"] == "disagrees"
    summary.loc[rows, "t_stable_s"] = [2.41, np.nan, 4.2]
    part = pp.paper_statements_parts(summary).set_index("comparison").loc["t_stable(2-3) in 4 +- 0.5 s"]
    assert part["verdict"] == "not resolved"
