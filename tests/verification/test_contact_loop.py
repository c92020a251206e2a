"""The package's contact loop (pair_style gran ... contact_loop flexnet, src_plugin/doc/
pair_gran_contact_loop.md) against LIGGGHTS's (contact_loop stock): the same run of the demo
deck, shortened so that 30 kg of grains pour, settle, flow, strike the net, deflect it and pass
(50,000 steps), gives the same time series, the same final grains and the same restart file
(positions, velocities, spins, every contact's tangential spring) byte for byte, on 1 and on 2
ranks, and with the contact-force output on (whose steps the stock loop computes). Bit for bit
after 50,000 steps of a chaotic flow means every force and torque of every step was the stock
loop's to the last bit; the closed forms are checked by tests/unit/
test_pair_gran_contact_loop_kernel.cpp."""
import os
import subprocess
from pathlib import Path

import pytest

from flexnet import runs

ROOT = Path(__file__).resolve().parents[2]
DECK = "cases/demo/in.barrier"
# at 1e-5 s, with the net's forces held over its sub-steps (coupling contact needs the own loop)
FLOW = {"mass": 30, "x_tank": 0.3, "x_net": 0.7, "x_catch": 1.5, "t_settle": 0.15, "t_flow": 0.35,
        "mesh": 0.105, "snap_every": 0, "thermo_every": 50000, "out_every": 1000, "dt": 1e-5,
        "net_coupling": "held"}
COMPARED = ("timeseries.csv", "grains.final.dump", "restart.end")


def run_demo(out, variables, nprocs=1):
    exe = os.environ.get("LMP_AUTO", "lmp_auto")
    cmd = runs.mpirun_prefix(nprocs, oversubscribe=True) + [exe, "-in", DECK, "-var", "out", str(out)]
    proc = subprocess.run(cmd + runs.var_args(variables), cwd=ROOT, capture_output=True, text=True,
                          errors="replace", timeout=900)
    return proc


# "own" is the old name of "flexnet" (an alias): run once, on 1 rank, it gives the same bits too
@pytest.mark.parametrize("nprocs, extra, name", [(1, {}, "flexnet"), (2, {}, "flexnet"),
                                                 (1, {"contacts_every": 5000}, "flexnet"), (1, {}, "own")])
def test_packages_loop_gives_the_stock_loops_bits(tmp_path, nprocs, extra, name):
    for loop in ("stock", name):
        proc = run_demo(tmp_path / loop, dict(FLOW, contact_loop=loop, **extra), nprocs)
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    series = (tmp_path / name / "timeseries.csv").read_text().splitlines()
    last = dict(zip(series[0].split(","), map(float, series[-1].split(","))))
    assert last["P_percent"] > 0.5 and last["deflection_peak_m"] > 1e-4  # grains struck the net and passed
    for file in COMPARED:
        assert (tmp_path / name / file).read_bytes() == (tmp_path / "stock" / file).read_bytes(), file


def test_unknown_loop_is_an_error_naming_the_keyword(tmp_path):
    proc = run_demo(tmp_path, dict(FLOW, contact_loop="fast", t_flow=2e-5, t_settle=2e-5))
    errors = " ".join(line for line in (proc.stdout + proc.stderr).splitlines() if line.startswith("ERROR"))
    assert proc.returncode == 1
    assert "pair_style gran: contact_loop must be flexnet or stock, got 'fast'" in errors


def test_contact_distance_factor_gives_the_stock_loops_bits(tmp_path):
    """With neigh_modify contact_distance_factor 1.2, near pairs that do not touch have their
    tangential springs reset (surfacesClose): 360 grains of two sizes poured from a jittered
    lattice whose neighbours all start within the factor (tests/verification/decks/
    in.pour_close, 0.5 s) end in the same restart file on both loops, byte for byte. The resets
    matter: at a factor of 1 the same pour ends elsewhere (kinetic energy 4.9e-3 against
    1.1e-3 J, 2026-12-25), so a loop that skipped them would fail here."""
    exe = os.environ.get("LMP_AUTO", "lmp_auto")
    deck = ROOT / "tests" / "verification" / "decks" / "in.pour_close"
    for loop in ("stock", "flexnet"):
        out = tmp_path / loop
        out.mkdir()
        proc = subprocess.run([exe, "-in", str(deck), "-var", "loop", loop, "-var", "out", str(out),
                               "-log", str(out / "log.liggghts")],
                              cwd=tmp_path, capture_output=True, text=True, errors="replace", timeout=600)
        assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    log = (tmp_path / "flexnet" / "log.liggghts").read_text().splitlines()
    last = log[[k for k, line in enumerate(log) if line.startswith("Loop time")][-1] - 1].split()
    assert int(float(last[2])) > 500  # the grains lie on each other: many contacts at the end
    assert (tmp_path / "flexnet" / "restart.end").read_bytes() == (tmp_path / "stock" / "restart.end").read_bytes()
