"""check_vars (src_plugin/doc/check_vars.md): every barrier, calibration and rolling deck
stops with an ERROR naming a misspelt -var and the declared name it most likely meant, with a
non-zero exit and before any step runs; a name every deck declares passes."""
import subprocess

import pytest

from conftest import ROOT, lmp_auto_path

DECKS = ["cases/demo/in.barrier", "cases/full_scale/in.barrier", "cases/parametric/in.1-2",
         "cases/parametric/in.150_rnb", "calibration/sand_pile/in.sand_pile",
         "calibration/column_sliding/in.column_sliding", "cases/rolling/in.rolling",
         "calibration/net/in.tensile", "calibration/net/in.punch"]


def run(deck, tmp_path, *variables):
    cmd = [lmp_auto_path(), "-in", deck, "-log", str(tmp_path / "log.lammps"), "-var", "out", str(tmp_path / "out")]
    for name, value in variables:
        cmd += ["-var", name, value]
    return subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, errors="replace", timeout=300)


@pytest.mark.parametrize("deck", DECKS)
def test_a_misspelt_variable_stops_the_deck(deck, tmp_path):
    proc = run(deck, tmp_path, ("mesh_size", "0.15"))
    output = proc.stdout + proc.stderr
    errors = [line for line in output.splitlines() if line.startswith("ERROR")]
    assert proc.returncode != 0, output[-2000:]
    assert errors and "check_vars: unknown variable 'mesh_size' given with -var" in errors[0], output[-2000:]
    assert "did you mean '" in errors[0]
    assert "Setting up run" not in output and "\nStep" not in output  # no step ran


def test_the_suggestion_is_the_declared_name(tmp_path):
    proc = run("cases/demo/in.barrier", tmp_path, ("mesh_size", "0.15"))
    assert "did you mean 'mesh'?" in proc.stdout + proc.stderr
