"""calibration/run_calibration.py's summary: rows of a new run replace the rows of the same
quantity and deck (settings included) and keep the others, and the Markdown table lists them
all (no simulation is run here)."""
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import calibration_runs
from flexnet import run_calibration as rc
from flexnet import sand_pile_runs

ROOT = Path(__file__).resolve().parents[2]


def at(monkeypatch, root):
    """The calibration's repository root (decks, output and reference folders) moved to root."""
    for module in (rc, calibration_runs, sand_pile_runs):
        monkeypatch.setattr(module, "ROOT", root)


def row(deck, ours):
    return {"quantity": "angle of repose, mu_r 0.068, mu_s 0.6 (deg)", "paper": 30.0,
            "ours": ours, "spread": 1.0, "runs": 2, "deck": deck, "seeds": "1 2"}


def test_summary_merges_by_quantity_and_deck(tmp_path, monkeypatch):
    at(monkeypatch, tmp_path)
    rc.write_summary([row("pile", 13.0), row("pile ampl=1.0", 29.0)], 1)
    rc.write_summary([row("pile ampl=1.0", 27.5)], 1)
    table = pd.read_csv(tmp_path / "calibration" / "output" / "summary.csv")
    assert list(zip(table["deck"], table["ours"])) == [("pile", 13.0), ("pile ampl=1.0", 27.5)]
    # a replaced row keeps its place; a new one goes at the end
    rc.write_summary([row("pile", 14.0), row("pile E_scale=0.1", 30.0)], 1)
    table = pd.read_csv(tmp_path / "calibration" / "output" / "summary.csv")
    assert list(zip(table["deck"], table["ours"])) == [("pile", 14.0), ("pile ampl=1.0", 27.5),
                                                       ("pile E_scale=0.1", 30.0)]
    text = (tmp_path / "calibration" / "output" / "summary.md").read_text()
    assert "| 27.5 |" in text and "| 14.0 |" in text and "29.0" not in text and "13.0" not in text


def test_bisection_finds_the_friction_of_a_target_angle():
    # a smooth increasing angle(mu_s) = 20 + 15 mu_s: 29 deg at mu_s = 0.6
    result = rc.invert_increasing(lambda x: 20.0 + 15.0 * x, 29.0, 0.1, 1.0, tolerance=0.05,
                                  max_runs=20)
    assert result["converged"] and result["bracketed"]
    assert abs(result["value"] - 29.0) <= 0.05
    assert abs(result["x"] - 0.6) <= 0.05 / 15.0
    xs = [x for x, _ in result["history"]]
    assert xs[:3] == [0.1, 1.0, 0.55]          # the ends, then halves


def test_bisection_reports_a_target_out_of_reach():
    # the measured piles stood at 26-30 deg whatever mu_s: 19 deg is not bracketed
    result = rc.invert_increasing(lambda x: 26.0 + 4.0 * x, 19.0, 0.1, 1.0, tolerance=1.0)
    assert not result["bracketed"] and not result["converged"]
    assert result["x"] == 0.1 and len(result["history"]) == 2


def test_bisection_stops_after_its_budget():
    calls = []

    def noisy(x):
        calls.append(x)
        return 20.0 + 10.0 * x + (0.7 if len(calls) % 2 else -0.7)   # +-0.7 deg of scatter

    result = rc.invert_increasing(noisy, 25.0, 0.0, 1.0, tolerance=0.1, max_runs=6)
    assert len(calls) == 6 and not result["converged"] and result["bracketed"]
    best = min(abs(v - 25.0) for _, v in result["history"])
    assert abs(result["value"] - 25.0) == best


def test_amplification_cases_are_table_2():
    assert [t for t, *_ in rc.TABLE2] == ["C1-1", "C1-2", "C2-1", "C2-2", "C2-3", "C2-4"]
    # the 50 mm mesh is 4 spacings of 12.5 mm; 75 mm is 5 of the default 15 mm
    v = rc.amplification_variables(0.05, 100, 1.0)
    assert v["spacing"] == 0.0125 and round(v["mesh"] / v["spacing"], 9) == 4
    v = rc.amplification_variables(0.075, 120, 1.8)
    assert v["spacing"] == 0.015 and v["mass"] == 120 and v["ampl"] == 1.8


def test_closest_amplified_case_to_the_original_system():
    final_p = {"C1-1": 4.0, "C1-2": 5.0, "C2-1": 9.0, "C2-2": 6.5, "C2-3": 5.4, "C2-4": 3.0}
    differences, best = rc.closest_to_original(final_p)
    assert differences["C2-1"] == 4.0 and differences["C2-3"] == pytest.approx(0.4)
    assert differences["C2-4"] == -1.0        # 100 kg: against C1-1
    assert best == "C2-3"                     # of the 120 kg cases


def test_inverse_sliding_calibration_finds_mu_sc(tmp_path, monkeypatch):
    # a fake column sliding test: the column slides at 5 + 32 mu_sc deg, and not at all (NaN)
    # for mu_sc above 0.7 (it would pass theta_max)
    at(monkeypatch, tmp_path)
    seen = []

    def fake_run(opts, mu_r, mu_sc, seed):
        seen.append((mu_r, mu_sc, seed))
        angle = float("nan") if mu_sc > 0.7 else 5.0 + 32.0 * mu_sc
        return {"sliding_deg": angle, "first_slip_deg": angle, "slid_m": 0.2, "mu_r": mu_r,
                "mu_sc": mu_sc, "seed": seed, "settings": ""}

    monkeypatch.setattr(rc, "sliding_run", fake_run)
    result = rc.invert(rc.RunOptions(seeds=2), rc.Search("sliding", 21.0, 0.068, 0.2, 1.0, 0.1, 20))
    assert result["converged"] and abs(result["x"] - 0.5) <= 0.1 / 32.0
    # the upper end never slid: counted as too steep, so the bisection went down from it
    assert result["history"][1][1] == float("inf")
    assert {s for _, _, s in seen} == set(rc.SEEDS[:2]) and all(m == 0.068 for m, _, _ in seen)
    runs = pd.read_csv(tmp_path / "calibration/column_sliding/output/inverse.csv")
    assert len(runs) == len(seen) and (runs["target_deg"] == 21.0).all()


def test_stiffer_settings_scale_the_moduli_and_the_step_as_the_contact_time():
    stiff = dict(rc.stiffer_variables([["ampl", "1.0"], ["dt", "4e-6"]], 10.0))
    # the deck's E_scale (0.01) times 10; the step times 10**-0.4 (Hertz: t_c ~ E**-0.4)
    deck = rc.deck_variables(rc.ROOT / rc.SAND_PILE_DECK)
    assert float(stiff["E_scale"]) == pytest.approx(10 * float(deck["E_scale"]))
    assert float(stiff["dt"]) == pytest.approx(4e-6 / 10 ** 0.4, rel=2e-3)
    assert stiff["ampl"] == "1.0"
    with pytest.raises(KeyError):
        deck["no_such_variable"]


@pytest.mark.parametrize("shift, verdict", [(1.5, "within"), (2.5, "NOT within")])
def test_stiffness_part_compares_the_mean_angles(tmp_path, monkeypatch, capsys, shift, verdict):
    # a fake sand pile: 28 deg at the deck's stiffness and 28 + shift at the stiffer one, with a
    # seed-dependent scatter of +-1 deg that cancels in the means
    at(monkeypatch, tmp_path)
    (tmp_path / "calibration/sand_pile/output").mkdir(parents=True)
    scatter = dict(zip(rc.SEEDS, [-1.0, 1.0, 0.0]))

    def fake_pile(opts, mu_r, mu_s, seed, variables):
        stiff = "E_scale" in dict(variables)
        return {"repose_deg": 28.0 + (shift if stiff else 0.0) + scatter[seed], "mu_r": mu_r,
                "mu_s": mu_s, "seed": seed, "settings": rc.variables_label(variables)}

    monkeypatch.setattr(rc, "pile_angles", fake_pile)
    monkeypatch.setattr(rc, "deck_variables", lambda deck, settings=(): dict(
        {"E_scale": "0.01", "dt": "5e-6"}, **dict(settings)))
    for _ in range(2):   # the second call replaces the first one's piles in angles.csv
        rows = rc.stiffness(rc.RunOptions(variables=[("ampl", "1.0")]), 0.068, 0.6, 10.0, 2.0)
    soft, stiff, difference = rows
    assert soft["ours"] == pytest.approx(28.0) and soft["paper"] == 30.0 and soft["runs"] == 3
    assert stiff["ours"] == pytest.approx(28.0 + shift) and "E_scale=0.1" in stiff["deck"]
    assert difference["ours"] == pytest.approx(shift) and "tolerance 2" in difference["quantity"]
    assert f"{shift:+.2f} deg, {verdict} the tolerance of 2.0 deg" in capsys.readouterr().out
    # all six piles are kept with the others, once each
    piles = pd.read_csv(tmp_path / "calibration/sand_pile/output/angles.csv")
    assert len(piles) == 6 and set(piles["settings"]) == {"ampl=1.0",
                                                          "ampl=1.0 E_scale=0.1 dt=1.99e-06"}


def test_amplification_part_averages_the_grain_seeds(tmp_path, monkeypatch, capsys):
    # a fake scale-down run: final P of each Table 2 case plus a seed-dependent -1/+1/0 points
    at(monkeypatch, tmp_path)
    final = {"C1-1": 17.0, "C1-2": 14.0, "C2-1": 18.0, "C2-2": 12.0, "C2-3": 13.5, "C2-4": 16.0}
    offset = dict(zip(rc.GRAIN_SEEDS, [-1.0, 1.0, 0.0]))
    seen = []

    def fake_run(opts, deck, out, marker, what, variables):
        seen.append((out.name, variables["seed_grains"], variables["ampl"]))
        test = out.name.split("_seed")[0]
        t = np.round(np.arange(0.0, 3.0, 0.01), 10)
        p = (final[test] + offset[variables["seed_grains"]]) * np.clip(t - 1.0, 0.0, 1.0)
        out.mkdir(parents=True)
        pd.DataFrame({"time_s": t, "P_percent": p, "deposit_m": 0.1, "deflection_m": 0.01,
                      "near_net": (t >= 1.0).astype(int), "door_open": 1}).to_csv(
            out / "timeseries.csv", index=False)

    monkeypatch.setattr(rc, "run_unless_done", fake_run)
    rows = {r["quantity"].split()[3]: r for r in rc.amplification(rc.RunOptions(seeds=3))}
    assert len(seen) == 18 and ("C2-3_seed1000037", 1000037, 1.8) in seen
    assert rows["C2-3"]["ours"] == pytest.approx(13.5) and rows["C2-3"]["spread"] == pytest.approx(1.0)
    assert rows["C1-1"]["runs"] == 3 and rows["C1-1"]["seeds"] == "1000003 1000033 1000037"
    assert (tmp_path / "calibration/amplification/output/passing_ratio.png").stat().st_size > 10000
    out = capsys.readouterr().out
    # C2-3 (13.5) is the 120 kg case closest to the original 120 kg system (C1-2, 14.0)
    assert "C2-3 mean final P differs from the original system's by -0.50 points" in out
    assert "closest to the original 120 kg system: C2-3" in out


def test_amplification_runs_with_other_settings_get_their_own_folders(tmp_path, monkeypatch):
    # a run with --var dt 5e-6 must not be taken for the default run of the same case and seed
    at(monkeypatch, tmp_path)
    seen = []

    def fake_run(opts, deck, out, marker, what, variables):
        seen.append((out.name, variables["dt"]))
        t = np.round(np.arange(0.0, 2.0, 0.01), 10)
        out.mkdir(parents=True)
        pd.DataFrame({"time_s": t, "P_percent": 10.0 * np.clip(t - 1.0, 0.0, 1.0),
                      "deposit_m": 0.1, "deflection_m": 0.01, "near_net": (t >= 1.0).astype(int),
                      "door_open": 1}).to_csv(out / "timeseries.csv", index=False)

    monkeypatch.setattr(rc, "run_unless_done", fake_run)
    rows = rc.amplification(rc.RunOptions(seeds=1, variables=[("dt", "5e-6")]))
    assert ("C2-3_seed1000003_dt5e-6", "5e-6") in seen and len(seen) == 6
    assert all(r["deck"] == "cases/demo/in.barrier dt=5e-6" for r in rows)


def test_a_pile_whose_folder_has_gone_comes_from_angles_csv(tmp_path, monkeypatch):
    # the pile of seed 1 ran on an earlier machine: its angles are in the committed
    # reference/angles.csv, its folder is gone, so it is not run again; seed 2 has no record
    # and runs
    at(monkeypatch, tmp_path)
    (tmp_path / "calibration/sand_pile/reference").mkdir(parents=True)
    settings = [("ampl", "1.0")]
    pd.DataFrame([{"phi1_deg": 27.0, "phi2_deg": 28.0, "phi3_deg": 29.0, "repose_deg": 28.0,
                   "H_m": 0.2, "B_m": 0.36, "mu_r": 0.068, "mu_s": 0.6, "seed": rc.SEEDS[0],
                   "settings": "ampl=1.0"},
                  {"phi1_deg": 20.0, "phi2_deg": 20.0, "phi3_deg": 20.0, "repose_deg": 20.0,
                   "H_m": 0.1, "B_m": 0.3, "mu_r": 0.068, "mu_s": 0.6, "seed": rc.SEEDS[0],
                   "settings": ""}]).to_csv(tmp_path / "calibration/sand_pile/reference/angles.csv",
                                            index=False)
    ran = []
    monkeypatch.setattr(sand_pile_runs, "run_unless_done", lambda *args: ran.append(args[2].name))
    monkeypatch.setattr(sand_pile_runs, "read_last", lambda path: pd.DataFrame({"x": [0.3], "y": [0.4], "z": [0.01]}))
    monkeypatch.setattr(sand_pile_runs, "pile_geometry", lambda variables: (0.0, 0.03, 0.8))
    monkeypatch.setattr(sand_pile_runs.repose_angle, "repose_angles",
                        lambda atoms, bin_width, base_z: {"repose_deg": 31.0})
    opts = rc.RunOptions(variables=settings)
    first = rc.pile_angles(opts, 0.068, 0.6, rc.SEEDS[0])
    assert first["repose_deg"] == 28.0 and ran == []     # the row of these settings
    second = rc.pile_angles(opts, 0.068, 0.6, rc.SEEDS[1])
    assert second["repose_deg"] == 31.0 and ran == [f"mur0.068_mus0.6_seed{rc.SEEDS[1]}_ampl1.0"]
    assert second["r99_m"] == pytest.approx(0.5) and second["base_half_m"] == 0.8   # the runout (one grain)
    rc.pile_angles(rc.RunOptions(variables=settings, redo=True), 0.068, 0.6, rc.SEEDS[0])   # --redo
    assert ran[-1] == f"mur0.068_mus0.6_seed{rc.SEEDS[0]}_ampl1.0"


def test_save_runs_by_keys_replaces_a_run_of_the_deck_defaults(tmp_path):
    # a run of the defaults has the empty settings label, read back from the CSV as missing:
    # saving it again must replace it, not add a second row
    path = tmp_path / "angles.csv"
    run = {"repose_deg": 25.0, "mu_r": 0.068, "mu_s": 0.6, "seed": 15485863, "settings": ""}
    for angle in (25.0, 26.0):
        rc.save_runs(path, [dict(run, repose_deg=angle)], keys=["mu_r", "mu_s", "seed", "settings"])
    saved = pd.read_csv(path)
    assert len(saved) == 1 and saved["repose_deg"].iloc[0] == 26.0


def test_reference_copies_the_results_not_the_runs(tmp_path, monkeypatch):
    # `reference` is the deliberate step from the git-ignored output folders to the committed
    # reference folders: results files only, the run folders stay behind
    at(monkeypatch, tmp_path)
    out = tmp_path / "calibration/sand_pile/output"
    (out / "mur0.068_mus0.6_seed1").mkdir(parents=True)
    (out / "mur0.068_mus0.6_seed1" / "pile.dump").write_text("dump")
    (out / "angles.csv").write_text("repose_deg\n25.0\n")
    (tmp_path / "calibration/output").mkdir(parents=True)
    rc.write_summary([row("pile", 25.0)], 1)            # output/summary.csv and .md
    copied = rc.update_references()
    assert sorted(p.relative_to(tmp_path).as_posix() for p in copied) == [
        "calibration/reference/summary.csv", "calibration/reference/summary.md",
        "calibration/sand_pile/reference/angles.csv"]
    # the reference's summary.md is made from the merged summary.csv, not copied
    assert "Merged by" in (tmp_path / "calibration/reference/summary.md").read_text()
    assert not (tmp_path / "calibration/sand_pile/reference/mur0.068_mus0.6_seed1").exists()


def test_grid_part_maps_the_piles_and_picks_the_pairs(tmp_path, monkeypatch, capsys):
    # a fake amplified pile, phi = 10 + 100 mu_r + 5 mu_s (seed scatter -1, 0, +1 degrees); with
    # collect_only a pile not done (here: mu_r 0.2 of the third seed) is left out, not run
    at(monkeypatch, tmp_path)
    scatter = dict(zip(rc.SEEDS, [-1.0, 0.0, 1.0]))
    seen = []

    def fake_pile(opts, mu_r, mu_s, seed, variables, record, run):
        seen.append((dict(variables)["ampl"], record, run))
        if seed == rc.SEEDS[2] and mu_r == 0.2:
            return None
        return {"repose_deg": 10.0 + 100.0 * mu_r + 5.0 * mu_s + scatter[seed], "mu_r": mu_r, "mu_s": mu_s,
                "seed": seed, "settings": rc.variables_label(variables), "r99_m": 1.0, "base_half_m": 1.8}

    monkeypatch.setattr(sand_pile_runs, "pile_angles", fake_pile)
    picks = rc.grid(rc.RunOptions(seeds=3), [0.3, 0.6, 0.9], [0.07, 0.1, 0.15, 0.2], collect_only=True)
    assert len(seen) == 36 and set(seen) == {("1.8", "grid.csv", False)}
    out = tmp_path / "calibration/sand_pile/output"
    table = pd.read_csv(out / "grid_map.csv")
    assert len(table) == 12 and list(table[table["mu_r"] == 0.2]["piles"]) == [2, 2, 2]
    # 30 deg at mu_s 0.6: between mu_r 0.15 (28 deg) and 0.2, whose two seeds average 32.5 deg
    assert picks[30.0][:2] == pytest.approx((0.6, 0.15 + 0.05 * 2.0 / 4.5))
    assert len(pd.read_csv(out / "grid.csv")) == 33 and (out / "grid_map.png").exists()
    assert "30 deg: mu_s 0.6, mu_r 0.172 (paper's mu_s)" in capsys.readouterr().out


def test_save_runs_keeps_a_run_listed_twice_once(tmp_path):
    # invert measures both ends of a range that is one value: the same runs come twice
    path = tmp_path / "inverse.csv"
    run = {"sliding_deg": 21.0, "mu_r": 0.15, "mu_sc": 0.4, "seed": 15485863, "settings": "ampl=1.8"}
    rc.save_runs(path, [run, dict(run), dict(run, seed=32452867)], keys=["mu_r", "mu_sc", "seed", "settings"])
    assert len(pd.read_csv(path)) == 2


def test_materials_part_piles_each_named_set(tmp_path, monkeypatch):
    # the sets' mu_s and mu_r come from cases/common/in.materials; a fake pile stands at
    # 10 + 100 mu_r + 5 mu_s degrees, plus 1 degree for the second seed and 2 at real size
    monkeypatch.setattr(calibration_runs, "ROOT", tmp_path)         # outputs in tmp, decks real
    seen, records = [], set()

    def fake_pile(opts, mu_r, mu_s, seed, variables, record):
        seen.append((mu_s, mu_r, dict(variables)["ampl"]))
        records.add(record)
        real = 2.0 if dict(variables)["ampl"] == "1.0" else 0.0
        return {"repose_deg": 10.0 + 100.0 * mu_r + 5.0 * mu_s + sand_pile_runs.SEEDS.index(seed) + real,
                "mu_r": mu_r, "mu_s": mu_s, "seed": seed, "settings": rc.variables_label(variables)}

    monkeypatch.setattr(sand_pile_runs, "pile_angles", fake_pile)
    rows = rc.materials(rc.RunOptions(seeds=2), ["paper30", "paper35"])
    assert set(seen) == {(0.6, 0.068, "1.8"), (0.8, 0.1, "1.8")} and len(seen) == 4
    assert [r["paper"] for r in rows] == [30.0, 35.0] and rows[0]["ours"] == pytest.approx(20.3)
    piles = pd.read_csv(tmp_path / "calibration/sand_pile/output/material_piles.csv")
    assert list(piles["material"]) == ["paper30", "paper30", "paper35", "paper35"]
    rc.materials(rc.RunOptions(seeds=1), ["paper19"], real_size=True)
    assert seen[-1] == (0.233, 0.068, "1.0")
    assert (tmp_path / "calibration/sand_pile/output/material_piles_real.csv").exists()
    # each part looks up piles whose folders have gone in its own runs CSV
    assert records == {"material_piles.csv", "material_piles_real.csv"}
    # the scale effect: paper19 has no amplified piles; paper30, two seeds each way, stands
    # 2 degrees higher at real size, Welch's interval 2 +- t(0.975, 2) sqrt(0.5/2 + 0.5/2)
    rc.materials(rc.RunOptions(seeds=2), ["paper30"], real_size=True)
    effect = pd.read_csv(tmp_path / "calibration/sand_pile/output/scale_effect.csv")
    assert list(effect["material"]) == ["paper30"]
    row = effect.iloc[0]
    assert (row["reference_mean"], row["mean"], row["difference"]) == pytest.approx((20.3, 22.3, 2.0))
    assert row["difference_ci_high"] - 2.0 == pytest.approx(4.302653 * 0.5 ** 0.5, rel=1e-6)
    assert row["verdict"] == "not resolved" and row["runs"] == 2


def reference_and_output(tmp_path, monkeypatch, part):
    """A part's reference and output folders under a repository moved to tmp_path."""
    at(monkeypatch, tmp_path)
    folders = [tmp_path / "calibration" / part / name for name in ("reference", "output")]
    for folder in folders:
        folder.mkdir(parents=True)
    return folders


def test_reference_merges_the_runs_of_other_machines(tmp_path, monkeypatch):
    # a reference runs CSV keeps its rows; the output's new rows join it, an equal row once
    ref, out = reference_and_output(tmp_path, monkeypatch, "column_sliding")
    pd.DataFrame({"mu_sc": [0.488, 0.3], "sliding_deg": [24.0, 15.0]}).to_csv(ref / "inverse.csv", index=False)
    pd.DataFrame({"mu_sc": [0.3, 0.4], "sliding_deg": [15.0, 21.0]}).to_csv(out / "inverse.csv", index=False)
    rc.update_references()
    merged = pd.read_csv(ref / "inverse.csv")
    assert list(merged["mu_sc"]) == [0.488, 0.3, 0.4]


def test_reference_merges_a_run_by_its_names_not_its_floats(tmp_path, monkeypatch):
    # the same pile read back from a CSV differs in its last float digit: still one row; the
    # grid's map is replaced whole
    ref, out = reference_and_output(tmp_path, monkeypatch, "sand_pile")
    pile = {"mu_r": 0.1, "mu_s": 0.6, "seed": 15485863, "settings": "ampl=1.8"}
    pd.DataFrame([dict(pile, H_m=0.4140509999999999)]).to_csv(ref / "grid.csv", index=False)
    pd.DataFrame([dict(pile, H_m=0.414051)]).to_csv(out / "grid.csv", index=False)
    pd.DataFrame({"mu_s": [0.3], "piles": [1]}).to_csv(ref / "grid_map.csv", index=False)
    pd.DataFrame({"mu_s": [0.6], "piles": [2]}).to_csv(out / "grid_map.csv", index=False)
    rc.update_references()
    assert len(pd.read_csv(ref / "grid.csv")) == 1
    assert list(pd.read_csv(ref / "grid_map.csv")["mu_s"]) == [0.6]


def test_a_run_killed_while_it_wrote_its_marker_is_not_done(tmp_path):
    # the marker alone does not make a run done when the run was made here (screen.txt) and did
    # not end well (no run.done): a pile killed in its write_dump is run again, not read half written
    (tmp_path / "pile.dump").write_text("ITEM: TIMESTEP\n")
    assert calibration_runs.is_done(tmp_path, "pile.dump")          # copied results: no screen file
    (tmp_path / "screen.txt").write_text("LIGGGHTS ...\n")
    assert not calibration_runs.is_done(tmp_path, "pile.dump")      # killed
    (tmp_path / "run.done").write_text("12.0 s\n")
    assert calibration_runs.is_done(tmp_path, "pile.dump")
    assert not calibration_runs.is_done(tmp_path, "column.dump")
