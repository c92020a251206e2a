"""The default demo deck (cases/rolling/in.rolling), shortened to 0.6 s, run from the repository root
as the README does, into an output folder two levels below any that exists (the deck makes its
parents); its three spheres decelerate at 5/7 mu_r g within 0.5 %."""
import os
import subprocess
from pathlib import Path

import pandas as pd

from flexnet import plot_rolling as demo

ROOT = Path(__file__).resolve().parents[2]


def test_demo_deck(tmp_path):
    exe = os.environ.get("LMP_AUTO", "lmp_auto")
    out = tmp_path / "new" / "nested"
    proc = subprocess.run([exe, "-in", "cases/rolling/in.rolling", "-var", "out", str(out),
                           "-var", "tend", "0.6", "-log", str(tmp_path / "log.lammps")],
                          cwd=ROOT, capture_output=True, text=True, errors="replace", timeout=600)
    assert proc.returncode == 0, proc.stdout[-2000:]
    summary = demo.summarise(pd.read_csv(out / "rolling.csv"), [0.02, 0.05, 0.1], 0.2)
    print(summary)
    assert summary["rel_error"].abs().max() < 5e-3
