"""The column sliding deck (calibration/column_sliding/in.column_sliding), shortened (a 0.5 s
fill, the plate tilted at 4 deg/s, stopped after 0.1 m of sliding), runs from the repository
root, keeps its grains, tilts as asked, and postprocess/sliding_angle.py finds continuous
sliding at a tilt in a sensible band: above 15 deg (the column stands on a nearly level plate)
and at most 6 deg above atan(mu_sc) = 26.0 deg, the angle at which a rigid block with the
paper's mu_sc = 0.488 slides (a column can start earlier, its base grains rolling, and the
4 deg/s tilt overshoots by the time the column takes to reach 0.02 m/s). The paper's 21 deg
is compared in calibration/reference/summary.md, not here."""
import math
import os
import subprocess
from pathlib import Path

import numpy as np

from flexnet import sliding_angle
from flexnet.dumps import read_last

ROOT = Path(__file__).resolve().parents[2]

RATE = 4.0


def test_short_column_sliding(tmp_path):
    exe = os.environ.get("LMP_AUTO", "lmp_auto")
    out = tmp_path / "column"
    cmd = [exe, "-in", "calibration/column_sliding/in.column_sliding", "-var", "out", str(out),
           "-var", "tilt_rate", str(RATE), "-var", "t_fill", "0.5", "-var", "slide_stop", "0.1"]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, errors="replace",
                          timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:]
    filled = [line for line in proc.stdout.splitlines() if line.startswith("column sliding:")][0]
    inserted = int(filled.split()[2])
    assert inserted > 50
    assert len(read_last(out / "column.dump")) == inserted
    record = sliding_angle.read_record(out / "sliding.csv")
    # the tilt grows at the rate asked (the deck's own clock)
    ramp = record[record["theta_deg"] < 35.0]
    slope = np.polyfit(ramp["time_s"], ramp["theta_deg"], 1)[0]
    assert abs(slope - RATE) < 1e-6
    result = sliding_angle.sliding_angle(record)
    assert not math.isnan(result["sliding_deg"]), result
    assert 15.0 < result["sliding_deg"] < math.degrees(math.atan(0.488)) + 6.0, result
    assert result["slid_m"] >= 0.1
