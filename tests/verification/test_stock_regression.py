"""lmp_auto must behave exactly like the stock liggghts program: the packing tutorial of
liggghts-doc (insertion, growing particles, Hertz/history walls), shortened, gives identical
thermo output with both programs, on 1 and on 2 ranks."""
import shutil
import subprocess
from pathlib import Path

import pytest

from conftest import mpirun_prefix, lmp_auto_path

TUTORIALS = Path("/usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public")


def shortened_packing(text):
    """The packing tutorial with 10x fewer growth/relax steps and no VTK dumps."""
    out = []
    for line in text.splitlines():
        if line.startswith("dump"):
            continue
        line = line.replace("growts equal 50000", "growts equal 5000")
        line = line.replace("relaxts equal 20000", "relaxts equal 2000")
        out.append(line)
    return "\n".join(out) + "\n"


def thermo_lines(log_text):
    """Thermo rows only (CPU-time columns and dates are not in this tutorial's thermo)."""
    rows, inside = [], False
    for line in log_text.splitlines():
        words = line.split()
        if words[:1] == ["Step"]:
            inside = True
            rows.append(line)
        elif inside and line.startswith("Loop time"):
            inside = False
        elif inside:
            rows.append(line)
    return rows


def run_program(exe, folder, deck, nprocs):
    cmd = mpirun_prefix(nprocs) + [exe, "-in", deck, "-log", "log.lammps"]
    proc = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, errors="replace", timeout=900)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    return thermo_lines((folder / "log.lammps").read_text(errors="replace"))


@pytest.mark.parametrize("nprocs", [1, 2])
def test_packing_tutorial_identical(tmp_path, nprocs):
    stock = shutil.which("liggghts")
    if not stock:
        pytest.fail("stock liggghts program missing (Debian package liggghts)")
    deck = shortened_packing((TUTORIALS / "packing" / "in.packing").read_text())
    results = []
    for name, exe in (("stock", stock), ("auto", lmp_auto_path())):
        folder = tmp_path / name
        folder.mkdir()
        (folder / "in.packing").write_text(deck)
        (folder / "post").mkdir()
        results.append(run_program(exe, folder, "in.packing", nprocs))
    assert len(results[0]) > 10
    assert results[0] == results[1]
