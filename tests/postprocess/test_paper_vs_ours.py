"""postprocess/paper_vs_ours.py: the verdict rule on intervals of known position, a row's mean
and interval worked by hand, and cases/paper_vs_ours.csv being exactly what the committed data
give (regenerated here: a change to a reference result must come with the table's update)."""
import math

import pandas as pd
import pytest

from flexnet import paper_vs_ours as pvo


@pytest.mark.parametrize("low, high, runs, expected", [
    (29.2, 30.5, 3, "agrees"),           # inside 30 +- 1
    (25.0, 28.5, 3, "disagrees"),        # wholly below 29
    (28.5, 30.5, 3, "not resolved"),     # straddles 29
    (31.5, 33.0, 3, "disagrees"),        # wholly above 31
    (float("nan"), float("nan"), 1, "not resolved"),
    (float("nan"), float("nan"), 0, "not measured")])
def test_verdict(low, high, runs, expected):
    assert pvo.verdict(30.0, low, high, 1.0, runs) == expected


@pytest.mark.parametrize("low, high, expected", [(1.2, 1.6, "agrees"), (2.1, 2.4, "agrees"),
                                                 (2.3, 2.7, "not resolved"), (2.6, 3.0, "disagrees")])
def test_verdict_against_a_bound(low, high, expected):
    # "within 2 s", tolerance 0.5: below 2.5 s agrees, however much faster
    assert pvo.verdict(2.0, low, high, 0.5, 3, upper_bound=True) == expected


def test_no_number_in_the_paper():
    assert pvo.verdict(float("nan"), 0.1, 0.2, float("nan"), 3) == "no number in the paper"


def test_row_by_hand():
    # 20, 21, 22: mean 21, s = 1, half-width t(2) / sqrt(3) = 2.484: [18.52, 23.48] straddles 19
    r = pvo.row("x", 19.0, [20.0, 21.0, 22.0, float("nan")], 1.0, "somewhere.csv")
    assert r["ours"] == 21.0 and r["runs"] == 3
    assert r["ci_high"] - 21.0 == pytest.approx(4.3027 / math.sqrt(3.0), rel=1e-4)
    assert r["verdict"] == "not resolved"


def test_committed_table_is_current():
    assert pvo.main(["--check"]) == 0, "cases/paper_vs_ours.csv is stale: run flexnet table"


def test_full_scale_rows_of_a_set_not_run_yet():
    # a material whose runs file does not exist yet has its rows, each "not measured"
    rows = pvo.calibrated_full_scale_rows(pvo.ROOT / "cases/full_scale/reference/none/runs.csv", "paper35")
    assert len(rows) == 6 and all(r["verdict"] == "not measured" and r["runs"] == 0 for r in rows)
    assert all("with paper35" in r["quantity"] for r in rows)


def test_readme_counts_are_the_tables():
    # the README's summary of the verdicts is the committed table's, never typed apart from it
    counts = pd.read_csv(pvo.TABLE)["verdict"].value_counts()
    text = " ".join((pvo.ROOT / "README.md").read_text().split())
    assert f"Its verdicts today: {pvo.verdict_counts(counts)}." in text
