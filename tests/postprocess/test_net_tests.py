"""postprocess/net_tests.py and flexnet.net_tests on synthetic force-stroke curves with known
answers: a mesh that moves freely for a known stroke, then stiffens linearly to a peak and
breaks; a curve with nothing but noise; bad files; and the command line on two runs."""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import net_test_plots as command
from flexnet import net_tests

ROOT = Path(__file__).resolve().parents[2]


def mesh_curve(free=0.1, stiffness=2e5, peak=5e3, step=1e-4, noise=0.0, seed=7):
    """Zero force up to the free stroke, then stiffness * (stroke - free) up to the peak, then a
    drop to a tenth of it (wires broken)."""
    stroke = np.arange(0.0, free + 1.5 * peak / stiffness, step)
    force = np.clip(stiffness * (stroke - free), 0.0, None)
    broken = force > peak
    force[broken] = 0.1 * peak
    force += noise * np.random.default_rng(seed).standard_normal(stroke.size)
    return pd.DataFrame({"stroke_m": stroke, "force_N": force, "broken_bonds": broken.astype(int) * 4})


def test_numbers_of_a_mesh_curve():
    frame = mesh_curve()
    numbers = net_tests.curve_numbers(frame.stroke_m, frame.force_N)
    assert numbers["peak_N"] == pytest.approx(5e3, rel=1e-3)
    assert numbers["stroke_at_peak_m"] == pytest.approx(0.1 + 5e3 / 2e5, abs=1e-4)
    # the force first reaches 5 % of the peak 0.05 * 5e3 / 2e5 past the free stroke
    assert numbers["free_stroke_m"] == pytest.approx(0.1 + 0.05 * 5e3 / 2e5, abs=1.5e-4)
    assert numbers["stiffness_N_per_m"] == pytest.approx(2e5, rel=1e-6)
    row = net_tests.test_row(frame, "wire_mesh", "tensile", width_m=0.3)
    assert row["peak_per_m_N_per_m"] == pytest.approx(5e3 / 0.3, rel=1e-3)
    assert row["broken_bonds_end"] == 4
    noisy = mesh_curve(noise=5.0)
    assert net_tests.curve_numbers(noisy.stroke_m, noisy.force_N)["stiffness_N_per_m"] == pytest.approx(2e5, rel=0.01)


def test_a_flat_curve_has_no_stiffness():
    stroke = np.linspace(0, 0.1, 11)
    numbers = net_tests.curve_numbers(stroke, np.zeros(11))
    assert numbers["peak_N"] == 0.0 and math.isnan(numbers["stiffness_N_per_m"])
    assert math.isnan(numbers["free_stroke_m"])
    with pytest.raises(ValueError):
        net_tests.curve_numbers([], [])


def test_bad_files_name_the_file(tmp_path):
    (tmp_path / "empty.csv").write_text("stroke_m,force_N,broken_bonds\n")
    (tmp_path / "other.csv").write_text("time_s,P_percent\n0,1\n")
    for name, words in (("empty.csv", "no rows"), ("other.csv", "not a net test curve")):
        with pytest.raises(ValueError, match=words):
            net_tests.read_curve(tmp_path / name)
    with pytest.raises(ValueError, match="not a net test folder"):
        command.split_name("punch_cables")
    assert command.split_name("tensile_across_bars") == ("tensile_across", "bars")


def test_command_line_writes_the_table_and_plots(tmp_path):
    for name, curve in (("tensile_wire_mesh", mesh_curve()), ("tensile_bars", mesh_curve(free=0.0, stiffness=2e7))):
        (tmp_path / name).mkdir()
        curve.to_csv(tmp_path / name / "tensile.csv", index=False)
    out = tmp_path / "out"
    proc = subprocess.run([sys.executable, str(ROOT / "postprocess" / "net_tests.py"),
                           str(tmp_path / "tensile_wire_mesh"), str(tmp_path / "tensile_bars"), "--out", str(out)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    table = pd.read_csv(out / "net_tests.csv")
    assert list(table.net) == ["bars", "wire_mesh"]
    assert table.set_index("net").loc["bars", "free_stroke_m"] < 0.01
    assert (out / "tensile.png").stat().st_size > 10000
    bad = subprocess.run([sys.executable, str(ROOT / "postprocess" / "net_tests.py"), str(tmp_path), "--out", str(out)],
                         capture_output=True, text=True)
    assert bad.returncode == 1 and "not a net test folder" in bad.stderr and "Traceback" not in bad.stderr
