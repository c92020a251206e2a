"""Helpers shared by the verification tests: run a deck through lmp_auto (or stock liggghts)
and parse its thermo output. The decks live in decks/; every run gets its own folder."""
import os
import shutil
import subprocess
from pathlib import Path

import pytest

from flexnet import runs

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]  # the repository
DECKS = HERE / "decks"


def lmp_auto_path():
    """The lmp_auto under test: $LMP_AUTO (set by ctest), else the one on PATH."""
    exe = os.environ.get("LMP_AUTO") or shutil.which("lmp_auto")
    if not exe:
        pytest.fail("lmp_auto not found: build it (bash tests/run.sh) or set LMP_AUTO")
    return exe


def mpirun_prefix(nprocs):
    return runs.mpirun_prefix(nprocs, oversubscribe=True)


class Run:
    """Result of one LIGGGHTS run: return code, screen text and thermo blocks."""

    def __init__(self, proc, log_text):
        self.returncode = proc.returncode
        self.output = proc.stdout + proc.stderr
        self.log = log_text
        self.blocks = parse_thermo(log_text)


def parse_thermo(text):
    """Thermo blocks of a LIGGGHTS log: a list (one per run) of lists of {column: float}."""
    blocks, header = [], None
    for line in text.splitlines():
        words = line.split()
        if words[:1] == ["Step"]:
            header, rows = words, []
            blocks.append(rows)
            continue
        if header is None:
            continue
        if line.startswith("Loop time"):
            header = None
            continue
        # messages printed during the run (a bond breaking, a warning) interrupt no block
        if len(words) != len(header):
            continue
        try:
            rows.append(dict(zip(header, (float(w) for w in words))))
        except ValueError:
            continue
    return blocks


def run_deck(deck, tmp_path, variables=None, nprocs=1, exe=None, expect_ok=True, edit=None):
    """Run decks/<deck> in tmp_path with -var settings; returns a Run.
    edit: optional function applied to the deck's text before the run."""
    src = DECKS / deck
    text = src.read_text()
    (tmp_path / src.name).write_text(edit(text) if edit else text)
    cmd = mpirun_prefix(nprocs) + [exe or lmp_auto_path(), "-in", src.name, "-log", "log.lammps"]
    for key, value in (variables or {}).items():
        cmd += ["-var", key, str(value)]
    # LIGGGHTS can print stray non-UTF-8 bytes after an error message
    proc = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, errors="replace",
                          timeout=900)
    log = tmp_path / "log.lammps"
    run = Run(proc, log.read_text(errors="replace") if log.exists() else "")
    if expect_ok and run.returncode != 0:
        pytest.fail(f"{' '.join(cmd)} failed ({run.returncode}):\n{run.output[-3000:]}")
    return run


def expect_error(deck, tmp_path, variables, fragments, edit=None):
    """Run a deck that must stop with a LIGGGHTS ERROR (exit code 1, no crash) whose ERROR
    lines contain every fragment."""
    run = run_deck(deck, tmp_path, variables, expect_ok=False, edit=edit)
    errors = " ".join(line for line in run.output.splitlines() if line.startswith("ERROR"))
    assert run.returncode == 1, run.output[-2000:]
    for fragment in fragments:
        assert fragment in errors, errors or run.output[-2000:]
    return run


# the straight chains of decks/in.bond_chain: particles of a 10 mm steel wire, 15 mm apart
CHAIN_L0, CHAIN_R, CHAIN_RHO = 0.015, 0.005, 7650.0


def write_chain(path, n, tip_spin=None, vx=None):
    """chain.data (n atoms along x from the origin, CHAIN_L0 apart) and chain.bonds (i, i+1)
    for decks/in.bond_chain; optionally the tip spinning about x at tip_spin (rad/s), or the
    atoms moving along x at the velocities vx (m/s, one per atom)."""
    lines = ["LIGGGHTS data file: a straight chain of bonded particles along x", "",
             f"{n} atoms", "1 atom types", "",
             f"-0.05 {n * CHAIN_L0 + 0.05} xlo xhi", "-0.1 0.1 ylo yhi", "-0.1 0.1 zlo zhi", "",
             "Atoms", ""]
    lines += [f"{i + 1} 1 {2 * CHAIN_R} {CHAIN_RHO} {i * CHAIN_L0} 0 0" for i in range(n)]
    if tip_spin is not None or vx is not None:
        spins = [tip_spin if (tip_spin is not None and i == n - 1) else 0 for i in range(n)]
        speeds = vx if vx is not None else [0] * n
        lines += ["", "Velocities", ""]
        lines += [f"{i + 1} {speeds[i]!r} 0 0 {spins[i]} 0 0" for i in range(n)]
    (path / "chain.data").write_text("\n".join(lines) + "\n")
    (path / "chain.bonds").write_text("".join(f"{i} {i + 1}\n" for i in range(1, n)))
