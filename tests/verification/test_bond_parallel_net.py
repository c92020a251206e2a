"""fix bond/parallel on a net made by fix wirenet (decks/in.net_gravity): statics, MPI and
restart.

- A net hanging from its top edge comes to rest: the anchored particles then carry the whole
  net's weight (statics, tolerance 1e-5) and nothing moves any more.
- A trampoline (held on all four edges, gravity across its plane) gives the same positions,
  velocities and bond forces on 1, 2, 3, 4 and 8 ranks (8 oversubscribed on a 2-core machine),
  loses no atom and no bond, and breaks the same bonds at the same steps. On 2 ranks the box is split at the net's plane, so every
  sagging atom migrates to the other rank with its bonds; on 3 ranks bonds span subdomains.
  Positions agree to 1e-12 m: only the order of force summation differs between runs.
- Restart: 2000 steps, write_restart, then 2000 more on another number of ranks (the atoms and
  their bonds are redistributed: LIGGGHTS 3.8 has no `balance` command, and this is the way
  its users re-partition a run) continue exactly as the uninterrupted run. With bond damping
  the restarted run's setup sees full-step instead of half-step velocities (as every
  velocity-dependent force in LIGGGHTS does), so that case is compared at 1e-7 relative.
- Displacement peaks (per-atom columns 5-8): the largest displacement reached, kept every step,
  equals the running maximum of the current one printed every step (exactly, on 1 and 2 ranks
  with atoms changing rank); it survives a restart, and a restart file written before the
  peaks were kept (data/restart_before_peaks.net, made by the previous lmp_auto with
  in.net_gravity, 2000 steps, 1 rank) is read with its peaks starting from the displacement
  at the restart."""
from pathlib import Path

import numpy as np
import pytest

from conftest import run_deck

DATA = Path(__file__).resolve().parent / "data"

HANGING = {"nx": 1, "nz": 0, "uy": 0, "uz": 1, "anchor": "top"}
# Bond forces and moments are compared to 1e-5 of their largest value: F_n = k_n A (L - L0) with
# an extension of about 1e-9 m here, so one unit in the last place of a position (3e-17 m) is
# already 3e-8 of it.
FORCE_TOL = 1e-5


def read_atoms(path):
    """atoms.dump (sorted by ID) of the last step: an array of id x y z vx vy vz wx wy wz."""
    lines = path.read_text().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    return np.array([[float(w) for w in line.split()] for line in lines[start:]])


def read_bonds(path):
    """bonds.dump of the last step, rows sorted by the two atom IDs:
    id_lo id_hi length fn |fs| mt |mb|."""
    lines = path.read_text().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ENTRIES")) + 1
    rows = np.array([[float(w) for w in line.split()] for line in lines[start:]])
    return rows[np.lexsort((rows[:, 1], rows[:, 0]))]


def assert_close(actual, expected, atol):
    """|actual - expected| <= atol elementwise (atol broadcast per column)."""
    excess = np.abs(actual - expected) - atol
    worst = np.unravel_index(np.argmax(excess), excess.shape)
    assert excess.max() <= 0, (f"worst at {worst}: {actual[worst]!r} vs {expected[worst]!r}, "
                               f"tolerance {np.broadcast_to(atol, excess.shape)[worst]!r}")


def breaks(output):
    return [line.split(" at (")[0] for line in output.splitlines() if " broke at step " in line]


def test_hanging_net_comes_to_rest_and_carries_its_weight(tmp_path):
    run = run_deck("in.net_gravity", tmp_path, dict(HANGING, gamma=0.3, zeta=0.2, dt=3e-6,
                                                    nsteps=100000, every=10000))
    rows = run.blocks[-1]
    weight = rows[-1]["mass"] * 9.81
    assert rows[-1]["fza"] == pytest.approx(-weight, rel=1e-5)
    assert rows[-1]["KinEng"] < 1e-13          # J; the net's potential energy is ~1e-4 J
    assert rows[-1]["dmax"] == pytest.approx(rows[-2]["dmax"], rel=1e-4)
    assert rows[-1]["intact"] == 158 and rows[-1]["broken"] == 0
    assert "fix bond/parallel: critical time step 5.16638e-06 s (time step 3e-06 s)" in run.output


@pytest.fixture(scope="module")
def trampoline_reference(tmp_path_factory):
    path = tmp_path_factory.mktemp("trampoline_1rank")
    run = run_deck("in.net_gravity", path, {"sigma_c": 2.5e5})
    return run, read_atoms(path / "atoms.dump"), read_bonds(path / "bonds.dump")


@pytest.mark.parametrize("grid", [(1, 1, 2), (3, 1, 1), (2, 1, 2), (4, 1, 2)], ids=["2z", "3x", "4xz", "8xz"])
def test_trampoline_same_on_any_number_of_ranks(tmp_path, grid, trampoline_reference):
    ref_run, ref_atoms, ref_bonds = trampoline_reference
    nprocs = grid[0] * grid[1] * grid[2]
    run = run_deck("in.net_gravity", tmp_path, {"sigma_c": 2.5e5, "px": grid[0], "py": grid[1],
                                                "pz": grid[2]}, nprocs=nprocs)
    atoms, bonds = read_atoms(tmp_path / "atoms.dump"), read_bonds(tmp_path / "bonds.dump")
    last, ref_last = run.blocks[-1][-1], ref_run.blocks[-1][-1]
    assert last["Atoms"] == ref_last["Atoms"] == 151
    assert len(breaks(ref_run.output)) > 0
    assert breaks(run.output) == breaks(ref_run.output)
    assert last["intact"] == ref_last["intact"] == len(bonds) == len(ref_bonds)
    assert last["intact"] + last["broken"] == 158
    np.testing.assert_array_equal(atoms[:, 0], ref_atoms[:, 0])
    assert_close(atoms[:, 1:4], ref_atoms[:, 1:4], 1e-12)
    assert_close(atoms[:, 4:], ref_atoms[:, 4:], 1e-8)
    np.testing.assert_array_equal(bonds[:, :2], ref_bonds[:, :2])
    scale = np.abs(ref_bonds[:, 3:]).max(axis=0)
    assert_close(bonds[:, 3:], ref_bonds[:, 3:], FORCE_TOL * scale)
    # the sag carried the free atoms below the plane z = 0 where the 2-rank grid splits the box
    assert atoms[:, 3].min() < -1e-5


@pytest.mark.parametrize("zeta, rtol", [(0.0, 1e-12), (0.05, 1e-7)])
def test_restart_on_other_ranks_continues_the_run(tmp_path, zeta, rtol):
    whole, first, second = (tmp_path / name for name in ("whole", "first", "second"))
    for path in (whole, first, second):
        path.mkdir()
    whole_run = run_deck("in.net_gravity", whole, {"zeta": zeta, "nsteps": 4000})
    run_deck("in.net_gravity", first, {"zeta": zeta, "nsteps": 2000, "restart": 1, "pz": 2},
             nprocs=2)
    (second / "restart.net").write_bytes((first / "restart.net").read_bytes())
    run = run_deck("in.net_gravity_restart", second, {"zeta": zeta, "nsteps": 2000, "px": 3},
                   nprocs=3)
    assert "158 bonds restored from the restart file" in run.output
    peak_whole = max(row["dpeak"] for row in whole_run.blocks[-1])
    assert run.blocks[-1][-1]["dpeak"] == pytest.approx(peak_whole, rel=1e-9)
    a, b = read_atoms(whole / "atoms.dump"), read_atoms(second / "atoms.dump")
    np.testing.assert_array_equal(a[:, 0], b[:, 0])
    sag = np.abs(a[:, 3]).max()
    assert_close(b[:, 1:4], a[:, 1:4], rtol * sag + 1e-15)
    bw, bs = read_bonds(whole / "bonds.dump"), read_bonds(second / "bonds.dump")
    np.testing.assert_array_equal(bw[:, :2], bs[:, :2])
    scale = np.abs(bw[:, 3:]).max(axis=0)
    assert_close(bs[:, 3:], bw[:, 3:], FORCE_TOL * scale)


def test_restart_written_during_a_run_continues_it(tmp_path):
    """A restart file written by `restart N` in the middle of a run holds the bonds' current
    states: between two neighbor-list builds they live in the fix's batch, not in the per-atom
    arrays the file is written from (the run rebuilds its lists twice in 4000 steps, neither
    time at step 2000). The run continued from the file at step 2000 ends where the
    uninterrupted one does (undamped, so to round-off)."""
    whole, first, second = (tmp_path / name for name in ("whole", "first", "second"))
    for path in (whole, first, second):
        path.mkdir()
    run_deck("in.net_gravity", whole, {"zeta": 0.0, "nsteps": 4000})
    run_deck("in.net_gravity", first, {"zeta": 0.0, "nsteps": 4000, "restart_every": 2000})
    (second / "restart.net").write_bytes((first / "restart.2000.net").read_bytes())
    run_deck("in.net_gravity_restart", second, {"zeta": 0.0, "nsteps": 2000})
    a, b = read_atoms(whole / "atoms.dump"), read_atoms(second / "atoms.dump")
    np.testing.assert_array_equal(a[:, 0], b[:, 0])
    sag = np.abs(a[:, 3]).max()
    assert_close(b[:, 1:4], a[:, 1:4], 1e-12 * sag + 1e-15)
    bw, bs = read_bonds(whole / "bonds.dump"), read_bonds(second / "bonds.dump")
    np.testing.assert_array_equal(bw[:, :2], bs[:, :2])
    scale = np.abs(bw[:, 3:]).max(axis=0)
    assert_close(bs[:, 3:], bw[:, 3:], FORCE_TOL * scale)


@pytest.mark.parametrize("nprocs", [1, 2])
def test_displacement_peak_is_the_running_maximum(tmp_path, nprocs):
    # undamped trampoline: the net overshoots its sag and swings back, so the peak and the
    # current displacement part; on 2 ranks the box is split at the net's plane
    run = run_deck("in.net_gravity", tmp_path, {"zeta": 0.0, "nsteps": 2000, "every": 1,
                                                "pz": nprocs}, nprocs=nprocs)
    rows = run.blocks[-1][1:]   # from the first step: setup prints no displacement yet
    running = np.maximum.accumulate([row["dmax"] for row in rows])
    np.testing.assert_array_equal([row["dpeak"] for row in rows], running)
    assert running[-1] > 1.5 * rows[-1]["dmax"] > 0


def test_restart_file_without_peaks_is_read(tmp_path):
    (tmp_path / "restart.net").write_bytes((DATA / "restart_before_peaks.net").read_bytes())
    run = run_deck("in.net_gravity_restart", tmp_path, {"nsteps": 10, "every": 1})
    assert "158 bonds restored from the restart file" in run.output
    rows = run.blocks[-1]
    # the displacement printed by the run that wrote the file, at its step 2000 (m)
    written = 1.69798472937148e-05
    assert rows[1]["dpeak"] == pytest.approx(written, rel=1e-3)
    assert all(row["dpeak"] >= row["dmax"] for row in rows[1:])
