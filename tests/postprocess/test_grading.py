"""postprocess/grading.py on synthetic spheres: the design mixture of
cases/common/in.barrier_grading (mass fractions 10/20/30/40 % in the four sieve fractions)
gives Table 3's D10, D30, D60, D90 exactly and D50 = 32.53 mm; amplification is undone."""
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import dumps
from flexnet import grading, run_description

ROOT = Path(__file__).resolve().parents[2]

DIAMETERS = np.array([0.02043, 0.02476, 0.03116, 0.03975])   # before amplification (m)
FRACTIONS = np.array([0.1, 0.2, 0.3, 0.4])
RHO = 2650.0


def mixture(total_mass, ampl):
    d = ampl * DIAMETERS
    m = RHO * np.pi / 6.0 * d**3
    counts = np.round(total_mass * FRACTIONS / m).astype(int)
    return np.repeat(d, counts)


@pytest.mark.parametrize("ampl", [1.0, 1.8])
def test_design_mixture_reproduces_table3(ampl):
    result = grading.grading(mixture(6025.0, ampl), RHO, ampl)
    assert result["D10"] == pytest.approx(22.0, abs=0.05)
    assert result["D30"] == pytest.approx(28.0, abs=0.05)
    assert result["D50"] == pytest.approx(28.0 + 6.8 * 20.0 / 30.0, abs=0.05)
    assert result["D60"] == pytest.approx(34.8, abs=0.05)
    assert result["D90"] == pytest.approx(43.0, abs=0.05)
    assert result["Cu"] == pytest.approx(1.58, abs=0.01)
    assert result["Cc"] == pytest.approx(1.02, abs=0.01)
    assert result["mass_kg"] == pytest.approx(6025.0, rel=0.01)


def test_sphere_outside_the_fractions_is_an_error():
    with pytest.raises(ValueError):
        grading.grading(np.array([0.1]), RHO, 1.0)


def test_reads_a_dump(tmp_path):
    path = tmp_path / "grains.dump"
    path.write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n"
                    "0 1\n0 1\n0 1\nITEM: ATOMS id type radius mass x y z\n"
                    "1 1 0.01 1 0 0 0\n2 4 0.02 1 0 0 0\n")
    atoms = dumps.read_last(path)
    assert list(atoms["radius"]) == [0.01, 0.02]


def test_the_command_takes_the_amplification_from_run_json(tmp_path):
    # grains of 20-40 mm: sieve fractions only at amplification 1 (at the decks' 1.8 they would
    # fall below the smallest fraction), so the run.json beside the dump must be read
    d = np.array([0.0200, 0.0250, 0.0300, 0.0400])
    lines = [f"{k + 1} 1 {r / 2:.6f} 1 0 0 0" for k, r in enumerate(d)]
    (tmp_path / "grains.initial.dump").write_text(
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n4\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n"
        "ITEM: ATOMS id type radius mass x y z\n" + "\n".join(lines) + "\n")
    (tmp_path / "run.json").write_text(json.dumps({"format": run_description.FORMAT, "ampl": 1.0,
                                                   "rho_grain_kg_per_m3": 2650}))
    assert grading.main([str(tmp_path / "grains.initial.dump"), "--csv", str(tmp_path / "g.csv")]) == 0
    table = pd.read_csv(tmp_path / "g.csv").set_index("quantity")
    assert table.loc["D90 (mm)", "simulated size"] == pytest.approx(table.loc["D90 (mm)", "generated"])
