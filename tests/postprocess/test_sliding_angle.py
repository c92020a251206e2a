"""postprocess/sliding_angle.py on synthetic column sliding records with known answers: a
column that sticks, slips once and stops (stick-slip), then slides continuously from a known
tilt; a record that never slides; and the command line."""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import sliding_angle

ROOT = Path(__file__).resolve().parents[2]

RATE = 1.0   # deg/s


def record(slips, onset_deg, t_end, dt=0.01, accel=0.5):
    """A record tilting at RATE from 0: at rest except for each (t0, duration, v_peak) slip of
    the list (a triangle of velocity) and, from the tilt onset_deg on, uniform acceleration."""
    t = np.arange(0.0, t_end, dt)
    v = np.full_like(t, 1e-5)
    for t0, duration, peak in slips:
        inside = (t >= t0) & (t < t0 + duration)
        v[inside] = peak * (1.0 - np.abs(2.0 * (t[inside] - t0) / duration - 1.0))
    t_on = onset_deg / RATE
    moving = t >= t_on
    v[moving] = np.maximum(v[moving], 0.03 + accel * (t[moving] - t_on))
    slid = np.cumsum(v) * dt
    return pd.DataFrame({"time_s": t, "theta_deg": RATE * t, "v_slide_m_s": v, "slid_m": slid,
                         "ke_J": 0.5 * v ** 2})


def test_continuous_sliding_after_a_stick_slip():
    frame = record([(12.0, 0.6, 0.1)], onset_deg=24.5, t_end=25.3)
    result = sliding_angle.sliding_angle(frame)
    # the record's first row at or past 24.5 deg
    assert result["sliding_deg"] == pytest.approx(24.5, abs=0.011)
    assert result["sliding_time_s"] == pytest.approx(24.5, abs=0.011)
    # the slip at 12 s passes 0.02 m/s a fifth of its duration in
    assert result["first_slip_deg"] == pytest.approx(12.0 + 0.6 * 0.1, abs=0.02)
    assert result["slid_m"] == pytest.approx(frame["slid_m"].iloc[-1])


def test_a_slip_that_stops_is_not_continuous():
    frame = record([(12.0, 0.6, 0.1)], onset_deg=99.0, t_end=20.0)
    result = sliding_angle.sliding_angle(frame)
    assert math.isnan(result["sliding_deg"])
    assert not math.isnan(result["first_slip_deg"])


def test_a_short_final_slip_is_not_continuous():
    # fast at the end of the record but only a few millimetres: the deck ran out of tilt
    frame = record([], onset_deg=24.9, t_end=25.0)
    assert frame["slid_m"].iloc[-1] < sliding_angle.MIN_RUN
    assert math.isnan(sliding_angle.sliding_angle(frame)["sliding_deg"])
    assert sliding_angle.sliding_angle(frame, min_run=0.001)["sliding_deg"] == pytest.approx(24.9, abs=0.011)


def test_threshold_moves_the_onset():
    # below the threshold a slow start does not count: with v_slide 0.1 the onset is where
    # 0.03 + 0.5 (t - t_on) reaches 0.1, 0.14 s (0.14 deg) later
    frame = record([], onset_deg=20.0, t_end=21.0)
    late = sliding_angle.sliding_angle(frame, v_slide=0.1)
    assert late["sliding_deg"] == pytest.approx(20.14, abs=0.011)


def test_command_line(tmp_path):
    path = tmp_path / "sliding.csv"
    record([(10.0, 0.5, 0.08)], onset_deg=22.0, t_end=23.0).to_csv(path, index=False)
    png = tmp_path / "sliding.png"
    proc = subprocess.run([sys.executable, str(ROOT / "postprocess/sliding_angle.py"), str(path),
                           "--plot", str(png)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert "continuous sliding at 22.00 deg" in proc.stdout
    assert png.stat().st_size > 1000
    help_text = subprocess.run([sys.executable, str(ROOT / "postprocess/sliding_angle.py"), "--help"],
                               capture_output=True, text=True).stdout
    assert "continuous sliding" in help_text


def test_not_a_record(tmp_path):
    path = tmp_path / "other.csv"
    pd.DataFrame({"time_s": [0.0], "P_percent": [0.0]}).to_csv(path, index=False)
    with pytest.raises(ValueError, match="not a column sliding record"):
        sliding_angle.read_record(path)
