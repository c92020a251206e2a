"""calibration/run_calibration.py's summary: rows of a new run replace the rows of the same
quantity and deck (settings included) and keep the others, and the Markdown table lists them
all (no simulation is run here)."""
import sys
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "calibration"))
import run_calibration as rc  # noqa: E402


def row(deck, ours):
    return {"quantity": "angle of repose, mu_r 0.068, mu_s 0.6 (deg)", "paper": 30.0,
            "ours": ours, "spread": 1.0, "runs": 2, "deck": deck, "seeds": "1 2"}


def test_summary_merges_by_quantity_and_deck(tmp_path, monkeypatch):
    monkeypatch.setattr(rc, "ROOT", tmp_path)
    (tmp_path / "calibration").mkdir()
    rc.write_summary([row("pile", 13.0), row("pile ampl=1.0", 29.0)], 1)
    rc.write_summary([row("pile ampl=1.0", 27.5)], 1)
    table = pd.read_csv(tmp_path / "calibration" / "summary.csv")
    assert sorted(zip(table["deck"], table["ours"])) == [("pile", 13.0), ("pile ampl=1.0", 27.5)]
    text = (tmp_path / "calibration" / "summary.md").read_text()
    assert "| 27.5 |" in text and "| 13.0 |" in text and "29.0" not in text
