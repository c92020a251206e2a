"""Rolling model cdt/own, the rolling torque of Eq. (3) of the paper.

1. A sphere rolling on a horizontal plane decelerates at 5/7 mu_r g once friction has turned
   its initial sliding into rolling (I = 2/5 m r^2, torque mu_r m g r opposing the spin); on a
   plane tilted by theta > atan(mu_r) it accelerates at 5/7 g (sin(theta) - mu_r cos(theta)).
   Tolerance 0.5 % (lever arm r - delta/2). Run on 1 and 2 ranks, the sphere crossing the
   subdomain boundary on 2.
2. Below tan(theta) = mu_r a sphere at rest stays at rest. The stop limit leaves a creep of
   at most 2.5 g sin(theta) dt (documented in the doc page); once the tangential spring has
   loaded we require the speed below twice that, and the distance covered below 1e-4 of what a
   sphere without rolling resistance rolls.
3. Two spheres (r = 0.01 and 0.02 m) pressed together with overlap delta and spinning about the
   same axis: each decelerates at mu_r F_n (r_i - delta/2) / I_i with the Hertz force
   F_n = 4/3 E* sqrt(R* delta) delta, and stops for good; stock cdt (relative angular velocity)
   leaves both spins untouched. Tolerance 0.2 %."""
import math

import pytest

from conftest import run_deck
from test_contact_friction import slope

G, R, MUR, DT = 9.81, 0.01, 0.1, 1e-6


@pytest.mark.parametrize("nprocs", [1, 2])
def test_deceleration_on_plane(tmp_path, nprocs):
    run = run_deck("in.incline", tmp_path, {"theta": 0, "v0": 1.0, "mur": MUR, "x0": -0.05,
                                            "ranks_x": nprocs}, nprocs=nprocs)
    rows = run.blocks[-1]
    a = slope(rows, "vx", 0.12)
    a_theory = -5.0 / 7.0 * MUR * G
    print(f"{nprocs} rank(s): a {a:.6f} m/s^2 (theory {a_theory:.6f}); x from "
          f"{rows[0]['x']:.3f} to {rows[-1]['x']:.3f} m")
    assert rows[0]["x"] < 0.0 < rows[-1]["x"]
    assert a == pytest.approx(a_theory, rel=5e-3)


def test_rolls_down_steeper_incline(tmp_path):
    theta = 10.0
    rows = run_deck("in.incline", tmp_path, {"theta": theta, "mur": MUR}).blocks[-1]
    a = slope(rows, "vx", 0.1)
    c, s = math.cos(math.radians(theta)), math.sin(math.radians(theta))
    a_theory = 5.0 / 7.0 * G * (s - MUR * c)
    print(f"theta={theta}: a {a:.6f} (theory {a_theory:.6f})")
    assert a == pytest.approx(a_theory, rel=5e-3)


def test_rest_stays_at_rest(tmp_path):
    theta = 4.0
    rows = run_deck("in.incline", tmp_path, {"theta": theta, "mur": MUR}).blocks[-1]
    s = math.sin(math.radians(theta))
    creep_bound = 2.5 * G * s * DT
    duration = rows[-1]["t"] - rows[0]["t"]
    free_roll = 0.5 * 5.0 / 7.0 * G * s * duration**2
    moved = abs(rows[-1]["x"] - rows[0]["x"])
    # after the tangential spring has loaded (first 0.05 s of the tilt)
    vmax = max(abs(row["vx"]) for row in rows if row["t"] - rows[0]["t"] > 0.05)
    print(f"theta={theta}: max speed {vmax:.3e} m/s (bound {creep_bound:.3e}), moved {moved:.3e} m "
          f"(free rolling {free_roll:.3e} m)")
    assert vmax < 2.0 * creep_bound
    assert moved < 1e-4 * free_roll


E, NU, RHO, R1, R2, DELTA, W0 = 1e8, 0.25, 2500.0, 0.01, 0.02, 1e-4, 10.0


def write_spin_pair(path):
    x2 = R1 + R2 - DELTA
    path.write_text(
        "LIGGGHTS data file: two spheres pressed together, spinning about y\n\n"
        "2 atoms\n1 atom types\n\n"
        "-0.05 0.08 xlo xhi\n-0.05 0.05 ylo yhi\n-0.05 0.05 zlo zhi\n\n"
        "Atoms\n\n"
        f"1 1 {2 * R1} {RHO} 0.0 0.0 0.0\n2 1 {2 * R2} {RHO} {x2} 0.0 0.0\n\n"
        "Velocities\n\n"
        f"1 0 0 0 0 {W0} 0\n2 0 0 0 0 {W0} 0\n")


def spin_decelerations():
    e_star = 1.0 / (2.0 * (1.0 - NU**2) / E)
    r_star = R1 * R2 / (R1 + R2)
    fn = 4.0 / 3.0 * e_star * math.sqrt(r_star * DELTA) * DELTA
    out = []
    for r in (R1, R2):
        inertia = 0.4 * RHO * 4.0 / 3.0 * math.pi * r**3 * r**2
        out.append(MUR * fn * (r - DELTA / 2) / inertia)
    return out


def test_spinning_pair_each_feels_own_torque(tmp_path):
    write_spin_pair(tmp_path / "data.spin_pair")
    rows = run_deck("in.spin_pair", tmp_path, {"every": 50, "nsteps": 20000}).blocks[-1]
    theory = spin_decelerations()
    spinning = [row for row in rows if row["w1"] > 0.05 * W0]
    rate1 = -slope(spinning, "w1", 0.0)
    rate2 = -slope([row for row in rows if row["w2"] > 0.05 * W0], "w2", 0.0)
    print(f"domega/dt: sphere 1 {rate1:.2f} (Eq. 3: {theory[0]:.2f}), "
          f"sphere 2 {rate2:.3f} (Eq. 3: {theory[1]:.3f}) rad/s^2")
    assert rate1 == pytest.approx(theory[0], rel=2e-3)
    assert rate2 == pytest.approx(theory[1], rel=2e-3)
    for key, rate in (("w1", theory[0]), ("w2", theory[1])):
        stopped = [row[key] for row in rows if row["t"] > 1.2 * W0 / rate]
        assert stopped and max(abs(w) for w in stopped) < 1e-12


def test_stock_cdt_gives_no_torque_to_corotating_pair(tmp_path):
    write_spin_pair(tmp_path / "data.spin_pair")
    rows = run_deck("in.spin_pair", tmp_path, {"roll": "cdt", "nsteps": 2000}).blocks[-1]
    assert rows[-1]["w1"] == pytest.approx(W0, rel=1e-12)
    assert rows[-1]["w2"] == pytest.approx(W0, rel=1e-12)
