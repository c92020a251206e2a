"""Hertz normal impact (sphere on a plane wall, and two identical spheres) against Hertz theory.

Theory (Johnson 1985, ch. 11): with E* = 1 / ((1-nu1^2)/E1 + (1-nu2^2)/E2), R* and m* the
reduced radius and mass and v the approach speed,
    delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5),   t_c = 2.9432 delta_max / v.
Run with e = 0.9999 so that damping does not shift t_c; the restitution test uses the paper's
e = 0.8 and compares the rebound speed ratio with the input. Tolerances: 0.5 % for t_c and
delta_max (one time step is 0.1 % of t_c), 1 % for e (LIGGGHTS's Hertz damping reproduces the
input e only approximately). Not compared: the force history itself."""
import math

import pytest

from conftest import run_deck

E, NU, R, RHO, V0, DT = 1e8, 0.25, 0.01, 2500.0, 1.0, 1e-6


def hertz_prediction(pair):
    e_star = 1.0 / (2.0 * (1.0 - NU**2) / E)
    mass = RHO * 4.0 / 3.0 * math.pi * R**3
    r_star, m_star, v = (R / 2, mass / 2, 2 * V0) if pair else (R, mass, V0)
    delta = (15.0 * m_star * v**2 / (16.0 * e_star * math.sqrt(r_star))) ** 0.4
    return 2.9432 * delta / v, delta


def contact_measures(run):
    rows = run.blocks[-1]
    duration = sum(1 for row in rows if row["gap"] < 0.0) * DT
    overlap = -min(row["gap"] for row in rows)
    return duration, overlap, rows[-1]["vz"]


@pytest.mark.parametrize("pair", [0, 1], ids=["sphere-wall", "sphere-sphere"])
def test_hertz_duration_and_overlap(tmp_path, pair):
    run = run_deck("in.hertz_impact", tmp_path, {"pair": pair, "e": 0.9999})
    duration, overlap, _ = contact_measures(run)
    t_theory, delta_theory = hertz_prediction(pair)
    print(f"pair={pair}: t_c {duration:.6e} s (Hertz {t_theory:.6e}), "
          f"delta_max {overlap:.6e} m (Hertz {delta_theory:.6e})")
    assert duration == pytest.approx(t_theory, rel=5e-3)
    assert overlap == pytest.approx(delta_theory, rel=5e-3)


@pytest.mark.parametrize("pair", [0, 1], ids=["sphere-wall", "sphere-sphere"])
def test_restitution_matches_input(tmp_path, pair):
    run = run_deck("in.hertz_impact", tmp_path, {"pair": pair, "e": 0.8})
    _, _, v_after = contact_measures(run)
    print(f"pair={pair}: rebound ratio {v_after / V0:.5f} (input 0.8)")
    assert v_after / V0 == pytest.approx(0.8, rel=1e-2)
