"""fix bond/parallel's sub-stepped integration of the net (keyword substep): the net's atoms and
bonds advance in n velocity Verlet sub-steps of h = dt/n per time step, every other force known
at the step's ends and held over the sub-steps at its value at the step's start (coupling
held, the default) or extrapolated over them from the last two steps (coupling linear), or the
grains' contacts re-evaluated at every sub-step from their state at the step's start (coupling
contact).

- n = 1 is fix nve/sphere bit for bit (a ball bouncing on a net, or one falling away under it,
  which puts the net's atoms after it in LIGGGHTS's arrays; on 2 ranks to round-off).
- An axial wave in a steel chain (root held, 20 free particles, started in its first mode) has
  the period of the discrete chain integrated by velocity Verlet at the sub-step h:
  omega = 2 sqrt(k/m) sin(pi / (2 (2N + 1))) (fixed-free chain of N masses, k = E A / L0) and
  cos(omega_h h) = 1 - (omega h)^2 / 2; tolerance 1e-4, at a time step 7.7 times the bonds'
  critical one (1 and 2 ranks: bonds across ranks need their ghosts in every sub-step).
- A net hanging from its top edge, sub-stepped at 5.8 times the critical step with gravity and
  viscous damping over the sub-steps, comes to rest carrying its weight (1e-5).
- A 1.4 kg ball dropped at 2 m/s onto a steel-wire net (critical step 8.8e-7 s): sub-stepped
  at dt = 5e-6 s (8 sub-steps) against the single-step run at dt = 5e-7 s, on 1 and 2 ranks.
  The net's deepest point, the ball's lowest point and its rebound speed agree within 0.5 %.
  The same with the barrier decks' contact moduli (net 2 GPa, grains 0.7 GPa), a 4 m/s impact
  and their steps, 2e-5 s in 29 sub-steps (full scale, parametric) and 1e-5 s in 15 (demo), and
  for the decks' shortest grain-net impact, their smallest grain (36.8 mm) at 5 m/s at 2e-5 s,
  with coupling linear and contact: the deepest point, the grain's lowest point, its rebound
  speed and the largest bond tension within 0.5 % (the small grain's deepest point with contact
  within 1 %), the deepest point along the way within 1 % of its largest excursion (measured on
  this machine, 1 rank: rebound +0.003 and +0.013 % at 1e-5 and 2e-5 s with linear, -0.009 and
  -0.015 % with contact; the small grain -0.079 % and +0.033 %, its largest tension +0.006 %
  and -0.317 %, its deepest point +0.214 % and +0.775 %). With coupling held (the decks'):
  the deepest and lowest points within 0.5 %, the small grain's rebound within 3 % and its
  largest bond tension within 4 % (measured -2.1 % and +3.0 %).
- With coupling held the contact forces reach the net half a step late, an error of first
  order in the step: the rebound falls short by 0.50 % at 1e-5 s and 1.04 % at 2e-5 s, twice
  as much at twice the step (the test: a ratio of 1.7 to 2.4).
- A sub-stepped run restarted on another number of ranks continues the uninterrupted one (to
  1e-8 of the net's sag: round-off); restarted in the middle of an impact, it continues within
  2e-7 m (measured 5.9e-8 m with linear, 1.04e-7 m with contact; 1.0e-6 m when the restart file
  did not keep linear's held forces, whose change the first step after the restart needs)."""
import math

import numpy as np
import pytest

from conftest import CHAIN_L0, CHAIN_R, CHAIN_RHO, run_deck, write_chain
from test_bond_parallel_net import HANGING, assert_close, read_atoms

STEEL = {"E": 200e9, "G": 80e9}


def ball_run(path, nprocs=1, grid=(1, 1, 1), **variables):
    values = dict(STEEL, ball=1, px=grid[0], py=grid[1], pz=grid[2])
    values.update(variables)
    return run_deck("in.net_gravity", path, values, nprocs=nprocs)


@pytest.mark.parametrize("below", [0, 1])
def test_one_substep_is_fix_nve_sphere_bit_for_bit(tmp_path, below):
    # below 1: the ball starts under the net and falls away from it; LIGGGHTS's spatial sort
    # puts it before the net's atoms in the per-atom arrays, and the fix's group is the net
    # only, so the net's atoms are not the first of the arrays (as in a barrier deck, where
    # grains and net interleave)
    plain, sub = tmp_path / "nve", tmp_path / "substep1"
    plain.mkdir()
    sub.mkdir()
    where = {"ball_z": -0.1, "net_only": 1} if below else {}
    # the default (softer) wire, so that dt = 5e-6 s is a single stable step
    for path, nsub in ((plain, 0), (sub, 1)):
        ball_run(path, E=2e9, G=0.8e9, nsub=nsub, nsteps=12000, every=1000, **where)
    assert (sub / "atoms.dump").read_bytes() == (plain / "atoms.dump").read_bytes()
    assert (sub / "bonds.dump").read_bytes() == (plain / "bonds.dump").read_bytes()


def test_one_substep_is_fix_nve_sphere_on_two_ranks(tmp_path):
    # Atoms migrate between the sub-steps (before re-neighboring) and post_force (after), so a
    # step's bonds are summed in another order than fix nve/sphere's run sums them: round-off.
    plain, sub = tmp_path / "nve", tmp_path / "substep1"
    plain.mkdir()
    sub.mkdir()
    for path, nsub in ((plain, 0), (sub, 1)):
        ball_run(path, 2, (1, 1, 2), E=2e9, G=0.8e9, nsub=nsub, nsteps=12000, every=1000)
    a, b = read_atoms(plain / "atoms.dump"), read_atoms(sub / "atoms.dump")
    np.testing.assert_array_equal(a[:, 0], b[:, 0])
    assert_close(b[:, 1:4], a[:, 1:4], 1e-12)
    assert_close(b[:, 4:], a[:, 4:], 1e-8)


def axial_mode_velocities(n, amplitude):
    """Velocities of the first mode of a fixed-free chain of n - 1 free masses: u_i ~
    sin(i pi / (2N + 1)), i = 1..N from the root (atom 1, held)."""
    big_n = n - 1
    return [0.0] + [amplitude * math.sin(i * math.pi / (2 * big_n + 1)) for i in range(1, n)]


def zero_crossings(t, u):
    """Times where u changes sign, linearly interpolated."""
    k = np.nonzero(np.sign(u[:-1]) * np.sign(u[1:]) < 0)[0]
    return t[k] - u[k] * (t[k + 1] - t[k]) / (u[k + 1] - u[k])


@pytest.mark.parametrize("nprocs", [1, 2])
def test_axial_chain_vibrates_at_the_discrete_period(tmp_path, nprocs):
    n, dt, nsteps = 21, 1e-5, 400
    write_chain(tmp_path, n, vx=axial_mode_velocities(n, 0.04))
    run = run_deck("in.bond_chain", tmp_path, dict(STEEL, tip=n, free=f"2:{n}", dt=dt, nsteps=nsteps,
                                                   every=1, nsub=-1, px=nprocs), nprocs=nprocs)
    line = next(l for l in run.output.splitlines() if "fix bond/parallel: critical time step" in l)
    dt_critical = float(line.split("critical time step ")[1].split()[0])
    nsub = int(line.split(" in ")[1].split()[0])
    assert dt > 7 * dt_critical and dt / nsub <= 0.8 * dt_critical
    rows = run.blocks[-1]
    t = np.array([r["Step"] for r in rows]) * dt
    u = np.array([r["tipx"] for r in rows]) - (n - 1) * CHAIN_L0
    crossings = zero_crossings(t, u)
    assert len(crossings) >= 40
    period = 2 * (crossings[-1] - crossings[0]) / (len(crossings) - 1)

    mass = CHAIN_RHO * 4 / 3 * math.pi * CHAIN_R**3
    k = STEEL["E"] * math.pi * CHAIN_R**2 / CHAIN_L0
    omega = 2 * math.sqrt(k / mass) * math.sin(math.pi / (2 * (2 * (n - 1) + 1)))
    h = dt / nsub
    omega_h = math.acos(1 - (omega * h) ** 2 / 2) / h    # velocity Verlet's frequency
    assert period == pytest.approx(2 * math.pi / omega_h, rel=1e-4)


def test_hanging_net_substepped_comes_to_rest_and_carries_its_weight(tmp_path):
    run = run_deck("in.net_gravity", tmp_path, dict(HANGING, gamma=0.3, zeta=0.2, dt=3e-5, nsub=-1,
                                                    nsteps=10000, every=1000))
    assert "(time step 3e-05 s in 8 sub-steps of 3.75e-06 s)" in run.output
    rows = run.blocks[-1]
    weight = rows[-1]["mass"] * 9.81
    assert rows[-1]["fza"] == pytest.approx(-weight, rel=1e-5)
    assert rows[-1]["KinEng"] < 1e-13          # J; the net's potential energy is ~1e-4 J


# 60 ms: the ball falls onto the net, deflects it, rebounds and flies free; sampled every
# 0.1 ms, a whole number of every step compared
BALL_TIME, SAMPLE = 0.06, 1e-4


def ball_history(run, dt):
    rows = run.blocks[-1]
    t = np.array([r["Step"] for r in rows]) * dt
    return t, {key: np.array([r[key] for r in rows]) for key in ("nzmin", "bz", "bvz", "fnmax")}


def single_step_ball_history(path, time=BALL_TIME, sample=SAMPLE, **variables):
    """The ball's history in one step of 5e-7 s (the steel bonds' stable step)."""
    dt = 5e-7
    run = ball_run(path, nsub=0, dt=dt, nsteps=round(time / dt), every=round(sample / dt),
                   **variables)
    return ball_history(run, dt)


@pytest.fixture(scope="module")
def single_step_ball(tmp_path_factory):
    return single_step_ball_history(tmp_path_factory.mktemp("ball_single_step"))


def substepped_ball(path, grid, dt, steps_line, time=BALL_TIME, sample=SAMPLE, **variables):
    """The ball's history sub-stepped at dt (auto sub-steps), checking the count it reports."""
    run = ball_run(path, grid[0] * grid[1] * grid[2], grid, nsub=-1, dt=dt,
                   nsteps=round(time / dt), every=round(sample / dt), **variables)
    assert steps_line in run.output
    return ball_history(run, dt)


def assert_ball_matches(sub_run, ref_run, depth, rebound, rebound_rel, tension_rel=1e-2,
                        path_rel=2e-2, depth_rel=5e-3):
    """The sub-stepped ball (sub_run) against the single step (ref_run): the net's deepest
    point within depth_rel, the ball's lowest point within 0.5 %, its rebound speed within rebound_rel, the
    largest bond tension within tension_rel, and the deepest point along the way within
    path_rel of its largest excursion; the reference bulged below depth (m) and threw the ball
    back faster than rebound (m/s)."""
    (t, sub), (t_ref, ref) = sub_run, ref_run
    np.testing.assert_allclose(t, t_ref, rtol=1e-12)
    assert ref["nzmin"].min() < depth
    assert ref["bvz"][-1] > rebound
    assert sub["nzmin"].min() == pytest.approx(ref["nzmin"].min(), rel=depth_rel)
    assert sub["bz"].min() == pytest.approx(ref["bz"].min(), rel=5e-3)
    assert sub["bvz"][-1] == pytest.approx(ref["bvz"][-1], rel=rebound_rel)
    assert sub["fnmax"].max() == pytest.approx(ref["fnmax"].max(), rel=tension_rel)
    assert_close(sub["nzmin"], ref["nzmin"], path_rel * abs(ref["nzmin"].min()))


@pytest.mark.parametrize("grid", [(1, 1, 1), (1, 1, 2)], ids=["1rank", "2z"])
def test_substepped_steel_net_matches_the_single_step_run(tmp_path, grid, single_step_ball):
    sub = substepped_ball(tmp_path, grid, 5e-6, "(time step 5e-06 s in 8 sub-steps of 6.25e-07 s)")
    assert_ball_matches(sub, single_step_ball, -5e-4, 1.0, 5e-3)


# The barrier decks' contacts (Table 4's moduli times their E_scale of 0.01: net 2 GPa, grains
# 0.7 GPa) and their steps, 2e-5 s (29 sub-steps; full scale, parametric) and 1e-5 s (15; demo),
# for a grain of 1.4 kg at 4 m/s: a stiffer and faster impact, resolved by the grains' step only.
BARRIER = {"Ecnet": 2e9, "Ecball": 7e8, "ball_v": 4}
BARRIER_STEPS = {1e-5: "(time step 1e-05 s in 15 sub-steps of 6.66667e-07 s)",
                 2e-5: "(time step 2e-05 s in 29 sub-steps of 6.89655e-07 s)"}
# the second-order couplings; contact needs the package's contact loop (with no rolling
# friction the same contact law as the reference's LIGGGHTS loop)
SECOND_ORDER = {"linear": {"coupling": "linear"}, "contact": {"coupling": "contact", "own_loop": 1}}


@pytest.fixture(scope="module")
def single_step_barrier_ball(tmp_path_factory):
    return single_step_ball_history(tmp_path_factory.mktemp("ball_single_step_barrier"), **BARRIER)


@pytest.mark.parametrize("coupling", sorted(SECOND_ORDER))
@pytest.mark.parametrize("dt", sorted(BARRIER_STEPS))
@pytest.mark.parametrize("grid", [(1, 1, 1), (1, 1, 2)], ids=["1rank", "2z"])
def test_substepped_at_the_barrier_decks_step_matches_the_single_step(tmp_path, grid, dt, coupling,
                                                                      single_step_barrier_ball):
    # measured on this machine (1 rank; each figure the sub-stepped over the single step's, less
    # 1: + is deeper, faster, larger), at 1e-5 and 2e-5 s, linear: deepest point -0.011 and
    # -0.026 %, ball's lowest point +0.001 and +0.001 %, rebound speed +0.003 and +0.013 %,
    # largest bond tension +0.066 and +0.004 %, the deepest point along the way within 0.06 and
    # 0.20 % of its largest excursion; contact: deepest +0.033 and +0.092 %, lowest +0.001 and
    # +0.000 %, rebound -0.009 and -0.015 %, tension +0.121 and +0.122 %
    sub = substepped_ball(tmp_path, grid, dt, BARRIER_STEPS[dt], **SECOND_ORDER[coupling], **BARRIER)
    assert_ball_matches(sub, single_step_barrier_ball, -2e-3, 3.0, 5e-3, 5e-3, 1e-2)


def test_held_coupling_is_first_order_in_the_step(tmp_path, single_step_barrier_ball):
    # measured: rebound -0.502 % at 1e-5 s and -1.039 % at 2e-5 s (ratio 2.07); the linear
    # coupling's +0.003 and +0.013 % above
    ref = single_step_barrier_ball[1]["bvz"][-1]
    short = {}
    for dt in sorted(BARRIER_STEPS):
        path = tmp_path / f"dt{dt}"
        path.mkdir()
        sub = substepped_ball(path, (1, 1, 1), dt, BARRIER_STEPS[dt], coupling="held", **BARRIER)
        short[dt] = 1.0 - sub[1]["bvz"][-1] / ref
    assert 2e-3 < short[1e-5] < 1e-2
    assert 1.7 < short[2e-5] / short[1e-5] < 2.4


# The barrier decks' shortest grain-net impact: their smallest grain (the first size group
# amplified, 36.8 mm, 69 g) at 5 m/s, 20 ms sampled every 20 us (the contact lasts about a
# millisecond), at the full-scale and parametric decks' step.
SMALL_GRAIN = dict(BARRIER, ball_d=0.0368, ball_v=5, ball_z=0.05)
SMALL_TIME, SMALL_SAMPLE = 0.02, 2e-5


@pytest.fixture(scope="module")
def single_step_small_grain(tmp_path_factory):
    return single_step_ball_history(tmp_path_factory.mktemp("small_grain_single_step"),
                                    SMALL_TIME, SMALL_SAMPLE, **SMALL_GRAIN)


@pytest.mark.parametrize("coupling", sorted(SECOND_ORDER))
@pytest.mark.parametrize("grid", [(1, 1, 1), (1, 1, 2)], ids=["1rank", "2z"])
def test_smallest_grain_at_the_barrier_decks_step_matches_the_single_step(tmp_path, grid, coupling,
                                                                          single_step_small_grain):
    # measured on this machine (1 rank), linear: deepest point +0.214 %, grain's lowest point
    # +0.017 %, rebound speed -0.079 %, largest bond tension +0.006 %, the deepest point along
    # the way within 0.47 % of its largest excursion; contact: +0.775 %, +0.019 %, +0.033 %,
    # -0.317 % (the net a little deeper: the grain is taken to move on at its velocity at the
    # step's start while the net slows it; with coupling held: -0.016 %, +0.071 %, -2.1 %,
    # +3.0 %, 1.59 %)
    sub = substepped_ball(tmp_path, grid, 2e-5, BARRIER_STEPS[2e-5], SMALL_TIME, SMALL_SAMPLE,
                          **SECOND_ORDER[coupling], **SMALL_GRAIN)
    assert_ball_matches(sub, single_step_small_grain, -5e-4, 3.0, 5e-3, 5e-3, 1e-2,
                        depth_rel=1e-2 if coupling == "contact" else 5e-3)


def test_smallest_grain_with_the_held_coupling(tmp_path, single_step_small_grain):
    # the decks' coupling: measured deepest point +0.016 %, lowest +0.071 %, rebound -2.1 %,
    # largest bond tension +3.0 %, the path within 1.59 %
    sub = substepped_ball(tmp_path, (1, 1, 1), 2e-5, BARRIER_STEPS[2e-5], SMALL_TIME, SMALL_SAMPLE,
                          coupling="held", **SMALL_GRAIN)
    assert_ball_matches(sub, single_step_small_grain, -5e-4, 3.0, 3e-2, 4e-2)


def test_substepped_restart_on_other_ranks_continues_the_run(tmp_path):
    whole, first, second = (tmp_path / name for name in ("whole", "first", "second"))
    for path in (whole, first, second):
        path.mkdir()
    common = {"zeta": 0.0, "dt": 2e-5, "nsub": -1}
    run_deck("in.net_gravity", whole, dict(common, nsteps=4000))
    run_deck("in.net_gravity", first, dict(common, nsteps=2000, restart=1, pz=2), nprocs=2)
    (second / "restart.net").write_bytes((first / "restart.net").read_bytes())
    run = run_deck("in.net_gravity_restart", second, dict(common, nsteps=2000, px=3), nprocs=3)
    assert "in 3 sub-steps of 6.66667e-06 s" in run.output
    a, b = read_atoms(whole / "atoms.dump"), read_atoms(second / "atoms.dump")
    np.testing.assert_array_equal(a[:, 0], b[:, 0])
    sag = np.abs(a[:, 3]).max()
    assert sag > 1e-6
    # round-off only: the held forces are totals less the bonds' share, re-evaluated at setup
    assert_close(b[:, 1:4], a[:, 1:4], 1e-8 * sag)


@pytest.mark.parametrize("coupling", sorted(SECOND_ORDER))
def test_restart_in_an_impact_continues_the_run(tmp_path, coupling):
    # With coupling linear or contact, the barrier decks' 1.4 kg grain at 4 m/s, 2e-5 s in 29
    # sub-steps: it strikes the net from step 550 to 780; the run restarted at step 650 ends
    # (step 1300) with every atom within 2e-7 m of the uninterrupted run (measured 5.9e-8 m with
    # linear, the same with coupling held: the restarted setup's contact damping sees full-step
    # velocities; 1.04e-7 m with contact, whose records of the setup's contacts see them too); a
    # restart file without linear's held forces left 1.0e-6 m.
    whole, first, second = (tmp_path / name for name in ("whole", "first", "second"))
    for path in (whole, first, second):
        path.mkdir()
    common = dict(STEEL, ball=1, nsub=-1, dt=2e-5, every=650, **SECOND_ORDER[coupling], **BARRIER)
    run_deck("in.net_gravity", whole, dict(common, nsteps=1300))
    run = run_deck("in.net_gravity", first, dict(common, nsteps=650, restart=1))
    assert run.blocks[-1][-1]["fnmax"] > 100.0      # N: the grain is on the net at the restart
    (second / "restart.net").write_bytes((first / "restart.net").read_bytes())
    run_deck("in.net_gravity_restart", second, dict(common, nsteps=650))
    a, b = read_atoms(whole / "atoms.dump"), read_atoms(second / "atoms.dump")
    np.testing.assert_array_equal(a[:, 0], b[:, 0])
    assert_close(b[:, 1:4], a[:, 1:4], 2e-7)


# 'inertia 2.5' (the wire segment's moment of inertia across it, src_plugin/doc/fix_bond_parallel.md)
# at the barrier decks' 2e-5 s with coupling contact: 18 sub-steps instead of 29, against the
# spheres' single step
INERTIA_STEPS = "(time step 2e-05 s in 18 sub-steps of 1.11111e-06 s)"


def test_wire_inertia_at_the_barrier_decks_step_matches_the_spheres_single_step(tmp_path, single_step_barrier_ball,
                                                                                 single_step_small_grain):
    # measured on this machine (1 rank), 1.4 kg grain: deepest point +0.155 %, lowest +0.001 %,
    # rebound -0.037 %, tension +0.139 %; 36.8 mm grain: +0.634, +0.021, -0.278, -0.953 %. The
    # net's deepest point along the way follows the spheres' within 0.16 % of its excursion
    # while the 1.4 kg grain presses on it (14 ms), but the net's ringing after the impact has
    # another phase (the physics, not the step: the same in single steps of 5e-7 s): up to
    # 5.0 % (1.4 kg, at 59 ms) and 8.5 % (36.8 mm, at 20 ms) of the excursion
    for name, reference, ball, time, sample, tension in (
            ("heavy", single_step_barrier_ball, BARRIER, BALL_TIME, SAMPLE, 5e-3),
            ("small", single_step_small_grain, SMALL_GRAIN, SMALL_TIME, SMALL_SAMPLE, 1.5e-2)):
        (tmp_path / name).mkdir()
        sub = substepped_ball(tmp_path / name, (1, 1, 1), 2e-5, INERTIA_STEPS, time, sample, inertia=2.5,
                              **SECOND_ORDER["contact"], **ball)
        if name == "heavy":
            assert_ball_matches(sub, reference, -2e-3, 3.0, 5e-3, tension, 0.1)
        else:
            assert_ball_matches(sub, reference, -5e-4, 3.0, 5e-3, tension, 0.15, depth_rel=1e-2)
