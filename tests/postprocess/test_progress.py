"""postprocess/progress.py: the last whole row of a time series being written, the time left
from the rate of the last minute, the line's text, and the command line following a process
to its end (a run that writes its rows while the line is shown)."""
import json
import subprocess
import sys
from pathlib import Path

import pytest

from flexnet import progress

ROOT = Path(__file__).resolve().parents[2]


def test_last_whole_row(tmp_path):
    series = tmp_path / "timeseries.csv"
    assert progress.last_row(series) is None
    series.write_text("time_s,P_percent,passed_kg\n")
    assert progress.last_row(series) is None
    series.write_text("time_s,P_percent,passed_kg\n0.01,0,0\n0.02,1.5,3\n0.03,2.")
    assert progress.last_row(series) == (0.02, 1.5)


def test_time_left_from_the_last_minute():
    # 0.1 s of simulated time per 10 wall seconds for the first 100 s, then ten times slower
    samples = [(10.0 * k, 0.1 * k) for k in range(11)]
    assert progress.time_left(samples, 2.0) == pytest.approx(100.0)
    samples += [(100.0 + 10.0 * k, 1.0 + 0.01 * k) for k in range(1, 13)]
    # the last 60 s: 0.06 s simulated, so 0.88 s left take 880 s
    assert progress.time_left(samples, 2.0) == pytest.approx(880.0)
    assert progress.time_left(samples[:1], 2.0) is None
    assert progress.time_left([(0.0, 0.5), (5.0, 0.5)], 2.0) is None


def test_line():
    text = progress.line(1.25, 4.7, 3.456, 125.0, t_settle=1.2)
    assert text == "t =  1.250 of 4.7 s ( 26.6 % flow), P =  3.46 %, about 2:05 left"
    assert "settling" in progress.line(0.5, 4.7, 0.0, None, t_settle=1.2)
    assert "estimating" in progress.line(0.5, 4.7, 0.0, None)
    assert progress.clock(3725) == "1:02:05"


def test_follows_a_run_to_its_end(tmp_path):
    (tmp_path / "run.json").write_text(json.dumps({"format": "liggghts-flexnet run description 1", "t_end_s": 0.5, "t_settle_s": 0.1}))
    writer = subprocess.Popen([sys.executable, "-c", (
        "import time\n"
        "f = open('timeseries.csv', 'w'); f.write('time_s,P_percent\\n'); f.flush()\n"
        "for k in range(1, 6):\n"
        "    time.sleep(0.3); f.write(f'{0.1 * k},{k}\\n'); f.flush()\n")], cwd=tmp_path)
    proc = subprocess.run([sys.executable, str(ROOT / "postprocess/progress.py"), str(tmp_path),
                           "--pid", str(writer.pid), "--every", "0.1", "--log-every", "0"],
                          capture_output=True, text=True, timeout=60)
    writer.wait()
    assert proc.returncode == 0, proc.stderr
    lines = proc.stderr.splitlines()
    assert lines and lines[0].startswith("t =")
    assert "P =  4.00 %" in lines[-1] or "P =  5.00 %" in lines[-1], lines
