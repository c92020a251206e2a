"""fix bond/parallel's idle net (keyword idle V A, with substep): while every sub-stepped
particle of the net is slower than V and its total force accelerates it less than A, and no
other particle is within reach, the net's sub-steps are skipped.

- A ball dropped onto the net (decks/in.net_gravity, the trampoline, 8 sub-steps): the ball is
  within reach from the start, so the net never idles and the run is the one without the
  keyword bit for bit.
- A trampoline sagging under its weight with damping (viscous 0.5 kg/s, bond damping 0.3)
  comes to rest and idles for most of its 60,000 steps; its particles then stand within 1e-6 m
  (2 % of the 53 um sag; measured 8.7e-8 m) of where the run without idling leaves them, on 1
  and 2 ranks (the decision is global: both idle in the same steps).
- 'idle' without 'substep' is an error naming the keyword."""
import re

import numpy as np
import pytest

from conftest import expect_error, run_deck
from test_bond_parallel_net import read_atoms

REST = {"nsub": -1, "nsteps": 60000, "every": 10000, "gamma": 0.5, "zeta": 0.3}
IDLE = {"idle_v": 1e-3, "idle_a": 1e-2}
IDLED = re.compile(r"the net idled in (\d+) of this run's (\d+) steps")


def idled(output):
    found = IDLED.findall(output)
    return tuple(int(n) for n in found[-1]) if found else (0, 0)


def test_net_touched_from_the_start_never_idles(tmp_path):
    ball = {"ball": 1, "nsub": -1, "nsteps": 4000}
    for name in ("off", "on"):
        (tmp_path / name).mkdir()
    run_deck("in.net_gravity", tmp_path / "off", ball)
    on = run_deck("in.net_gravity", tmp_path / "on", dict(ball, **IDLE))
    assert idled(on.output) == (0, 4000)
    for name in ("atoms.dump", "bonds.dump"):
        assert (tmp_path / "on" / name).read_bytes() == (tmp_path / "off" / name).read_bytes(), name


@pytest.fixture(scope="module")
def resting_net(tmp_path_factory):
    path = tmp_path_factory.mktemp("rest_no_idle")
    run_deck("in.net_gravity", path, REST)
    return read_atoms(path / "atoms.dump")


@pytest.mark.parametrize("nprocs, grid", [(1, (1, 1, 1)), (2, (1, 1, 2))], ids=["1rank", "2ranks"])
def test_resting_net_idles_where_it_stands(tmp_path, resting_net, nprocs, grid):
    run = run_deck("in.net_gravity", tmp_path, dict(REST, px=grid[0], py=grid[1], pz=grid[2], **IDLE),
                   nprocs=nprocs)
    skipped, steps = idled(run.output)
    assert steps == 60000 and skipped > 30000  # measured: 44,358 on 1 rank
    atoms = read_atoms(tmp_path / "atoms.dump")
    np.testing.assert_array_equal(atoms[:, 0], resting_net[:, 0])
    sag = -resting_net[:, 3].min()
    assert 4e-5 < sag < 7e-5
    assert np.abs(atoms[:, 1:4] - resting_net[:, 1:4]).max() < 1e-6


def test_idle_needs_substep(tmp_path):
    expect_error("in.net_gravity", tmp_path, dict(IDLE, nsub=0),
                 ["bond/parallel", "'idle' needs 'substep'"])
