"""Hertz normal impact (sphere on a plane wall, and two identical spheres) against Hertz theory.

Theory (Johnson 1985, ch. 11): with E* = 1 / ((1-nu1^2)/E1 + (1-nu2^2)/E2), R* and m* the
reduced radius and mass and v the approach speed,
    delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5),   t_c = 2.9432 delta_max / v.
Run with e = 0.9999 so that damping does not shift t_c; the restitution test uses the paper's
e = 0.8 and compares the rebound speed ratio with the input. Tolerances: 0.5 % for t_c and
delta_max (one time step is 0.1 % of t_c), 1 % for e (LIGGGHTS's Hertz damping reproduces the
input e only approximately). Not compared: the force history itself.

The last test asks whether the barrier decks' time step resolves their shortest contact: the
smallest grain (the first size group, amplified) striking a free net particle (10 mm, 7650
kg/m^3, Table 4) at 5 m/s with the decks' moduli and e_net, in steps of the deck's dt. Where
the contact starts within a step changes the rebound of so short a contact (11-12 steps at
2e-5 s), so the impact is run at PHASES starting points spread evenly over one step. The
contact must last at least 10 steps, the restitution averaged over the phases (what a flow of
many impacts sees) must stay within 3 % of the input and each phase's within 6 % (the paper
gives e = 0.4 to one digit, +-0.05). Measured (1 rank): at 2e-5 s 11-12 steps, mean 0.3902,
0.3779 to 0.4100; at 1e-5 s 24 steps, 0.3949, 0.3922 to 0.4066; at 5e-6 s 48-49 steps,
0.3969, 0.3941 to 0.3992 (LIGGGHTS's Hertz damping gives about 0.398 in the limit). With
real-size grains (the full scale at ampl 1, 20.43 mm) at 2e-5 s: 10-12 steps, mean 0.3892,
0.3791 to 0.4210: the net particle, not the grain, sets the shortest contact."""
import math
from pathlib import Path

import pytest

from conftest import run_deck

from flexnet.decks import deck_variables

ROOT = Path(__file__).resolve().parents[2]

E, NU, R, RHO, V0, DT = 1e8, 0.25, 0.01, 2500.0, 1.0, 1e-6


def hertz_prediction(pair):
    e_star = 1.0 / (2.0 * (1.0 - NU**2) / E)
    mass = RHO * 4.0 / 3.0 * math.pi * R**3
    r_star, m_star, v = (R / 2, mass / 2, 2 * V0) if pair else (R, mass, V0)
    delta = (15.0 * m_star * v**2 / (16.0 * e_star * math.sqrt(r_star))) ** 0.4
    return 2.9432 * delta / v, delta


def contact_measures(run, dt=DT):
    """Contact duration, largest overlap, and the upper and lower spheres' final velocities."""
    rows = run.blocks[-1]
    duration = sum(1 for row in rows if row["gap"] < 0.0) * dt
    overlap = -min(row["gap"] for row in rows)
    return duration, overlap, rows[-1]["vz"], rows[-1]["vz2"]


@pytest.mark.parametrize("pair", [0, 1], ids=["sphere-wall", "sphere-sphere"])
def test_hertz_duration_and_overlap(tmp_path, pair):
    run = run_deck("in.hertz_impact", tmp_path, {"pair": pair, "e": 0.9999})
    duration, overlap, _, _ = contact_measures(run)
    t_theory, delta_theory = hertz_prediction(pair)
    print(f"pair={pair}: t_c {duration:.6e} s (Hertz {t_theory:.6e}), "
          f"delta_max {overlap:.6e} m (Hertz {delta_theory:.6e})")
    assert duration == pytest.approx(t_theory, rel=5e-3)
    assert overlap == pytest.approx(delta_theory, rel=5e-3)


@pytest.mark.parametrize("pair", [0, 1], ids=["sphere-wall", "sphere-sphere"])
def test_restitution_matches_input(tmp_path, pair):
    run = run_deck("in.hertz_impact", tmp_path, {"pair": pair, "e": 0.8})
    _, _, v_after, _ = contact_measures(run)
    print(f"pair={pair}: rebound ratio {v_after / V0:.5f} (input 0.8)")
    assert v_after / V0 == pytest.approx(0.8, rel=1e-2)


NET_PARTICLE_R, NET_PARTICLE_RHO, IMPACT_SPEED, PHASES = 0.005, 7650.0, 5.0, 12


# the full scale also with real-size grains (-var ampl 1): the net particle, not the grain,
# sets the shortest contact, so the 2e-5 s step still resolves it
@pytest.mark.parametrize("deck, override", [("cases/demo/in.barrier", {}), ("cases/full_scale/in.barrier", {}),
                                            ("cases/full_scale/in.barrier", {"ampl": "1.0"}),
                                            ("cases/parametric/in.1-2", {})])
def test_barrier_step_resolves_grain_net_impact(tmp_path, deck, override):
    values = dict(deck_variables(ROOT / deck), **override)
    dt = float(values["dt"])
    e_scale = float(values["E_scale"])
    e_net = float(values["e_net"])
    r_grain = float(values["ampl"]) * float(values["g1"]) / 2.0
    half = IMPACT_SPEED / 2.0   # the two spheres approach each other at +-half
    steps = int(round(2e-3 / dt))
    durations, restitutions = [], []
    for k in range(PHASES):
        path = tmp_path / f"phase{k}"
        path.mkdir()
        # each sphere starts k / PHASES of one step's travel further from the mid-plane
        run = run_deck("in.hertz_impact", path, {
            "pair": 1, "E": 70e9 * e_scale, "E2": 200e9 * e_scale, "r": r_grain,
            "rho": values["rho_grain"], "r2": NET_PARTICLE_R, "rho2": NET_PARTICLE_RHO,
            "v0": half, "e": e_net, "dt": dt, "nsteps": steps,
            "gap0": 1e-4 + k / PHASES * half * dt})
        duration, _, v_grain, v_net = contact_measures(run, dt)
        durations.append(duration / dt)
        restitutions.append((v_grain - v_net) / IMPACT_SPEED)
    mean = sum(restitutions) / PHASES
    print(f"{deck} {override}: dt {dt:g} s, contact {min(durations):.0f}-{max(durations):.0f} steps, "
          f"restitution {mean:.4f} on average, {min(restitutions):.4f} to "
          f"{max(restitutions):.4f} (input {e_net})")
    assert min(durations) >= 10
    assert mean == pytest.approx(e_net, rel=3e-2)
    for restitution in restitutions:
        assert restitution == pytest.approx(e_net, rel=6e-2)
