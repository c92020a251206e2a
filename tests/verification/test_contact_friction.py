"""Coulomb friction: a sphere released on an inclined plane (no rolling resistance).

Theory: with tan(theta) < 7/2 mu_s the contact sticks and the sphere rolls without slip,
a = 5/7 g sin(theta), and the contact-point velocity v - omega r stays ~0; above the threshold
it slides, a = g (sin(theta) - mu_s cos(theta)), and the spin grows at 5 mu_s g cos(theta)/(2 r).
mu_s = 0.1 puts the threshold at 19.29 deg; 15 deg sticks, 25 deg slides. Tolerance: 0.5 % on
accelerations (the overlap shortens the lever arm by ~3e-4 relative). The settling transient
(first 0.1 s) is not compared."""
import math

import pytest

from conftest import run_deck

G, R, MU = 9.81, 0.01, 0.1


def slope(rows, key, t_from):
    """Least-squares slope of rows[key] against time for t >= t_from."""
    pts = [(row["t"], row[key]) for row in rows if row["t"] >= t_from]
    n = len(pts)
    mt = sum(p[0] for p in pts) / n
    my = sum(p[1] for p in pts) / n
    return sum((t - mt) * (y - my) for t, y in pts) / sum((t - mt) ** 2 for t, _ in pts)


def incline(tmp_path, theta):
    run = run_deck("in.incline", tmp_path, {"theta": theta, "mus": MU, "mur": 0.0})
    return run.blocks[-1]


def test_below_threshold_sticks_and_rolls(tmp_path):
    theta = 15.0
    rows = incline(tmp_path, theta)
    a = slope(rows, "vx", 0.1)
    a_theory = 5.0 / 7.0 * G * math.sin(math.radians(theta))
    slip = max(abs(row["vx"] - row["wy"] * R) for row in rows if row["t"] >= 0.1)
    print(f"theta={theta}: a {a:.5f} m/s^2 (rolling theory {a_theory:.5f}), max slip {slip:.2e} m/s")
    assert a == pytest.approx(a_theory, rel=5e-3)
    assert slip < 1e-3 * rows[-1]["vx"]


def test_above_threshold_slides(tmp_path):
    theta = 25.0
    rows = incline(tmp_path, theta)
    a = slope(rows, "vx", 0.1)
    spin = slope(rows, "wy", 0.1)
    c, s = math.cos(math.radians(theta)), math.sin(math.radians(theta))
    a_theory = G * (s - MU * c)
    spin_theory = 5.0 * MU * G * c / (2.0 * R)
    print(f"theta={theta}: a {a:.5f} (theory {a_theory:.5f}), "
          f"domega/dt {spin:.3f} (theory {spin_theory:.3f})")
    assert a == pytest.approx(a_theory, rel=5e-3)
    assert spin == pytest.approx(spin_theory, rel=5e-3)
