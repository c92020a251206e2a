"""The sand-pile deck (calibration/sand_pile/in.sand_pile), shortened (a 0.5 m tube of the
amplified grains, lifted at 0.5 m/s, on a 1.2 m base: about 40 grains), runs from the
repository root, stops lifting once the tube has cleared the grains (before its edge passes
the filled column's top), keeps its grains (at most one may bounce out of the box, which the
deck allows), ends at rest or at t_max, and postprocess/repose_angle.py measures the pile it
leaves (its silhouette and phi3's height and base radius). With the base of fixed spheres
(base_spheres 1) the grains on it stay above it: none sinks into the layer or pushes it away;
with base_own 1 the base takes the grains' own friction. The angles themselves are compared
with Table 1 in calibration/reference/summary.md, not here: this is the pipeline's test."""
import os
import subprocess
from pathlib import Path

import pytest

from flexnet import repose_angle
from flexnet.dumps import read_last

ROOT = Path(__file__).resolve().parents[2]


BASE_D = 0.02043   # the deck's default base sphere diameter (m)
BASE_W = 1.2       # and the width of their layer here (m; the deck's default is 1.6)


@pytest.mark.parametrize("base_spheres, base_own", [(0, 0), (1, 0), (1, 1)],
                         ids=["plane", "spheres", "spheres-own-friction"])
def test_short_sand_pile(tmp_path, base_spheres, base_own):
    exe = os.environ.get("LMP_AUTO", "lmp_auto")
    out = tmp_path / "pile"
    cmd = [exe, "-in", "calibration/sand_pile/in.sand_pile", "-var", "out", str(out),
           "-var", "tube_l", "0.5", "-var", "t_fill", "0.3", "-var", "lift_v", "0.5",
           "-var", "t_max", "2.0", "-var", "thermo_every", "50000", "-var", "ampl", "1.8",
           "-var", "base_w", str(BASE_W),
           "-var", "base_spheres", str(base_spheres), "-var", "base_own", str(base_own)]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, errors="replace",
                          timeout=900)
    assert proc.returncode == 0, proc.stdout[-3000:]
    # the rough base's friction (1.0, 0.5), or with base_own the grains' own (mu_s 0.6, mu_r
    # 0.068 by default)
    base = "friction 0.6, rolling friction 0.068" if base_own else "friction 1.0, rolling friction 0.5"
    assert f"base of the sand pile: {base}" in proc.stdout
    filled = [line for line in proc.stdout.splitlines() if line.startswith("sand pile:")][0]
    inserted = int(filled.split()[2])
    # the lift stops once the tube's edge clears the grains, before it passes the filled top
    top = float(filled.split()[-2])
    cleared = [line for line in proc.stdout.splitlines() if "the tube cleared the grains" in line]
    assert len(cleared) == 1
    t_clear = float(cleared[0].split("t = ")[1].split()[0])
    assert 0.3 + (top - 0.02) / 0.5 > t_clear >= 0.3 + 0.02 / 0.5
    atoms = read_last(out / "pile.dump")
    assert inserted > 20 and len(atoms) >= inserted - 1
    if base_spheres:
        # a grain resting in the pocket of four touching base spheres (diameter D) has its
        # centre at D/2 + sqrt((r + D/2)^2 - D^2/2) >= D (r >= D/2, the smallest grains)
        on_layer = atoms[(atoms["x"].abs() < 0.5 * BASE_W - BASE_D)
                         & (atoms["y"].abs() < 0.5 * BASE_W - BASE_D)]
        # on the grains' own friction they spread further, many of them off the layer
        assert len(on_layer) > (10 if base_own else 20)
        assert on_layer["z"].min() > 0.99 * BASE_D
        atoms = repose_angle.above_base(atoms, BASE_D)
    # a pile of some 40 grains is two grains high: too low for the shoulder fit, enough for
    # the silhouette and phi3 = atan(H / B)
    centres, heights = repose_angle.silhouette(atoms, "x", 0.05)
    radius = repose_angle.base_radius(atoms)[0]
    height = (atoms["z"] + atoms["radius"]).max()
    assert len(centres) >= 3 and heights.max() == pytest.approx(height)
    assert 0.05 < radius < 1.5 and 0.0 < height < 0.5
