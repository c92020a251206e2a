"""postprocess/parametric_plots.py on a synthetic sweep: eight cases with known final P and
stabilisation times (one never stable, one without a run); the design table groups them as
Table 5 does, takes the D_rm asked for, and the command line writes the three plots; the
paper's Section 5 statements are judged against the synthetic numbers (agrees, disagrees, not
run)."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import parametric_plots as pp

ROOT = Path(__file__).resolve().parents[2]

# case: (phi, mesh mm, rigid, final P, stabilisation time)
CASES = {"1-1": (35, 75, 0, 0.8, 1.2), "1-2": (30, 75, 0, 1.5, 1.6), "1-3": (24, 75, 0, 4.0, 2.5),
         "1-4": (19, 75, 0, 5.5, 3.0), "2-2": (30, 105, 0, 2.5, 2.2), "2-3": (30, 135, 0, 6.0, 4.0),
         "150_flexible": (30, 150, 0, 15.0, np.nan), "150_rnb": (30, 150, 1, 9.0, 2.8)}


def sweep(tmp_path, leave_out=()):
    rows = []
    t = np.round(np.arange(0.0, 6.0, 0.01), 10)
    for case, (phi, mesh, rigid, p_final, t_stable) in CASES.items():
        if case in leave_out:
            continue
        rows.append({"case": case, "phi_deg": phi, "mesh_mm": mesh, "rigid": rigid,
                     "D_rm": mesh / 77.0, "D_rm_paper": mesh / 43.0, "P_final_percent": p_final,
                     "t_stable_s": t_stable})
        folder = tmp_path / case
        folder.mkdir()
        p = p_final * np.clip((t - 2.0) / 2.0, 0.0, 1.0)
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
    g2 = table[table["group"] == "2"].set_index("case")
    assert g2.loc["2-3", "D_rm"] == pytest.approx(135 / 77.0)
    assert np.isnan(g2.loc["150_flexible", "t_stable_s"]) and g2.loc["150_rnb", "rigid"] == 1
    paper = pp.design_table(summary, "paper").set_index(["group", "case"])
    assert paper.loc[("2", "2-3"), "D_rm"] == pytest.approx(3.14, abs=0.01)


def test_missing_cases_are_left_out(tmp_path):
    summary = pd.read_csv(sweep(tmp_path, leave_out=("1-4", "2-3")))
    table = pp.design_table(summary)
    assert "1-4" not in set(table["case"]) and "2-3" not in set(table["case"])
    assert len(table) == 4 + 5 - 2


def test_unfinished_runs_stay_off_the_charts(tmp_path):
    path = sweep(tmp_path)
    summary = pd.read_csv(path)
    summary["finished"] = summary["case"] != "1-4"
    table = pp.design_table(summary)
    assert "1-4" not in set(table["case"]) and len(table) == 4 + 5 - 1


def test_command_line(tmp_path):
    path = sweep(tmp_path)
    out = tmp_path / "plots"
    proc = subprocess.run([sys.executable, str(ROOT / "postprocess/parametric_plots.py"), str(path),
                           "--out-dir", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    for name in ("passing_group1.png", "passing_group2.png", "design_charts.png"):
        assert (out / name).stat().st_size > 10000, name
    table = pd.read_csv(out / "design_table.csv")
    assert len(table) == 9 and table["P_final_percent"].max() == 15.0
    assert (out / "statements.md").read_text().count("| agrees |") == 7
    assert "--d-rm" in subprocess.run([sys.executable, str(ROOT / "postprocess/parametric_plots.py"),
                                       "--help"], capture_output=True, text=True).stdout


def test_paper_statements_verdicts(tmp_path):
    summary = pd.read_csv(sweep(tmp_path))
    # the synthetic sweep is built to agree with every statement of Section 5
    table = pp.paper_statements(summary)
    assert len(table) == 7 and set(table["verdict"]) == {"agrees"}
    assert "19 deg: 5.50 %" in table.loc[2, "ours"]
    assert "never" in table.loc[5, "ours"]
    # 24 deg passing more than 19 deg breaks the friction trend and "around 5 %" (9 - 5 > 2)
    summary.loc[summary["case"] == "1-3", "P_final_percent"] = 9.0
    # a 150 mm flexible net that stabilises at 3.5 s contradicts "leaks continuously"
    summary.loc[summary["case"] == "150_flexible", "t_stable_s"] = 3.5
    verdicts = list(pp.paper_statements(summary)["verdict"])
    assert verdicts == ["disagrees", "agrees", "disagrees", "agrees", "agrees", "disagrees",
                        "agrees"]


def test_paper_statements_need_finished_runs(tmp_path):
    summary = pd.read_csv(sweep(tmp_path, leave_out=("2-3",)))
    summary["finished"] = True
    summary.loc[summary["case"] == "1-1", "finished"] = False   # still running
    table = pp.paper_statements(summary)
    assert list(table["verdict"]) == ["not run", "not run", "agrees", "agrees", "not run",
                                      "agrees", "not run"]
    assert table.loc[0, "ours"] == "1-1 unfinished" and table.loc[4, "ours"] == "2-3 not run"
    assert table.loc[6, "ours"] == "2-3 not run"
    text = pp.statements_markdown(table)
    assert text.count("\n") == 9 and "| lower friction gives a higher P |" in text
