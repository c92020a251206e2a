"""cases/sensitivity/run_sensitivity.py without simulations: every setting of settings.csv
names a deck and variables that deck has, and changes what its reason says against its
baseline; the resume decisions from the files a run leaves; the variables of a run and of its
continuation; the baselines of the tornado (full_base, else the committed full-scale runs)."""
import pandas as pd
import pytest

from flexnet import run_sensitivity as rsens
from flexnet.decks import ROOT, deck_variables


def test_parse_variables_refuses_a_word_without_a_value():
    assert rsens.parse_variables("a=1 b=x") == [("a", "1"), ("b", "x")]
    assert rsens.parse_variables("") == []
    with pytest.raises(ValueError, match="'mass' is not NAME=VALUE"):
        rsens.parse_variables("mass")


@pytest.mark.parametrize("name", list(rsens.read_settings()))
def test_every_setting_is_its_deck_with_known_variables(name):
    deck, variables, why = rsens.read_settings()[name]
    assert (ROOT / deck).exists() and why
    defaults = deck_variables(ROOT / deck)
    for key, _ in variables:
        assert key in defaults, f"{name}: {deck} has no variable {key}"
    values = deck_variables(ROOT / deck, variables)
    for key, value in variables:
        assert values[key] == value
    # each deck's settings differ from its *_base setting only in what they add to it
    base = rsens.read_settings()[("demo" if "demo" in deck else "full") + "_base"][1]
    assert set(base) <= set(variables)


def test_the_demo_stand_in_keeps_the_full_scale_material_and_output_interval():
    settings = rsens.read_settings()
    full = deck_variables(ROOT / "cases/full_scale/in.barrier")
    for name, (deck, variables, _) in settings.items():
        values = deck_variables(ROOT / deck, variables)
        assert values["material"] == full["material"] == "phi30"
        # 0.01 s between time-series rows at every step size
        assert float(values["dt"]) * float(values["out_every"]) == pytest.approx(0.01)


def test_run_state_and_resume_variables(tmp_path):
    out = tmp_path / "demo_base_seed7"
    assert rsens.run_state(out) == "new"
    out.mkdir()
    (out / "restart.a").write_text("a")
    assert rsens.run_state(out) == "interrupted"
    pairs = rsens.run_variables([("material", "phi30")], 7, "new", out, [("rest_v", "0.02")])
    assert pairs == [("material", "phi30"), ("rest_v", "0.02"), ("seed_grains", "7")]
    inside = ROOT / "cases/sensitivity/output/test_resume_seed7"
    inside.mkdir(parents=True, exist_ok=True)
    try:
        (inside / "restart.b").write_text("b")
        pairs = rsens.run_variables([], 7, "interrupted", inside)
        assert ("resume", "1") in pairs
        assert ("restart_file", "cases/sensitivity/output/test_resume_seed7/restart.b") in pairs
    finally:
        (inside / "restart.b").unlink()
        inside.rmdir()
    (out / "restart.end").write_text("end")
    assert rsens.run_state(out) == "done"


def test_baselines_take_full_base_first_else_the_committed_runs(tmp_path):
    table = pd.DataFrame({"run": ["demo_base_seed2", "demo_base_seed1", "demo_e_grain0.6_seed1"],
                          "P_final_percent": [10.0, 11.0, 8.0]})
    committed = tmp_path / "full.csv"
    pd.DataFrame({"run": ["phi30_seed1000003", "phi30_seed1000033"], "P_final_percent": [2.5, 2.6]}).to_csv(committed)
    joined, names = rsens.baselines(table, committed)
    assert names == ["phi30_seed1000003", "demo_base_seed1"] and len(joined) == 5
    with_full = pd.concat([table, pd.DataFrame({"run": ["full_base_seed9"], "P_final_percent": [2.4]})])
    joined, names = rsens.baselines(with_full, committed)
    assert names == ["full_base_seed9", "demo_base_seed1"] and len(joined) == 4


def test_collect_keeps_the_committed_runs_whose_folders_are_elsewhere(tmp_path):
    # a run here replaces its committed row; committed runs of known settings stay, others not
    committed = tmp_path / "runs.csv"
    pd.DataFrame({"run": ["demo_base_seed1", "demo_base_seed2", "gone_seed1"],
                  "P_final_percent": [10.0, 11.0, 5.0]}).to_csv(committed, index=False)
    here = pd.DataFrame({"run": ["demo_base_seed1", "full_base_seed1"], "P_final_percent": [10.5, 2.5]})
    joined = rsens.with_committed(here, {"demo_base": None, "full_base": None}, committed)
    assert list(joined["run"]) == ["demo_base_seed1", "full_base_seed1", "demo_base_seed2"]
    assert list(joined["P_final_percent"]) == [10.5, 2.5, 11.0]
    assert rsens.with_committed(here, {}, tmp_path / "none.csv") is here
    empty = rsens.with_committed(pd.DataFrame(), {"demo_base": None}, committed)
    assert list(empty["run"]) == ["demo_base_seed1", "demo_base_seed2"]
    with pytest.raises(SystemExit, match="none committed"):
        rsens.collect({"demo_base": None}, tmp_path / "out", committed=tmp_path / "none.csv")
