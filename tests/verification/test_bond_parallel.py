"""fix bond/parallel on a straight chain of bonded particles (decks/in.bond_chain) against
closed-form answers. The bond is Potyondy & Cundall's (2004) parallel bond with
k_n = E/L0, k_s = G/L0, radius R = lambda r (A = pi R^2, I = pi R^4/4, J = pi R^4/2).

- axial: a tip force F on a chain of n-1 bonds stretches it by F (n-1) L0/(E A) (a bar);
- cantilever: a transverse tip force F bends it; the discrete chain's exact static answer is
  F/(E I) sum_m d_m^2 L0 + (n-1) F L0/(G A), d_m the distance from bond m's centre to the tip,
  which is Timoshenko's F L^3/(3 E I) + F L/(G A) less F L L0^2/(12 E I) (0.06 % here);
- twisting: the tip spinning at w about the axis of a single bond builds M_t = G J w t / L0;
- breakage: a bond pulled at speed v breaks on the first step at which E v t / L0 reaches
  the tensile strength, and is logged with its step and atom IDs.
The static cases settle under viscous and bond damping, neither of which changes the static
answer."""
import math

import pytest

from conftest import CHAIN_L0 as L0, CHAIN_R as R, run_deck, write_chain

E, G = 2e9, 0.8e9
AREA, INERTIA, POLAR = math.pi * R**2, math.pi * R**4 / 4, math.pi * R**4 / 2


def chain_vars(n, **extra):
    values = {"E": E, "G": G, "tip": n, "free": f"2:{n}"}
    values.update(extra)
    return values


@pytest.mark.parametrize("nprocs", [1, 2])
def test_axial_tip_force_stretches_like_a_bar(tmp_path, nprocs):
    n, force = 21, 1.0
    write_chain(tmp_path, n)
    run = run_deck("in.bond_chain", tmp_path, chain_vars(n, fx=force, gamma=3.0, dt=5e-6,
                                                         nsteps=40000, every=10000, px=nprocs),
                   nprocs=nprocs)
    last = run.blocks[-1][-1]
    expected = force * (n - 1) * L0 / (E * AREA)
    assert last["tipx"] - (n - 1) * L0 == pytest.approx(expected, rel=1e-4)
    assert last["fnmax"] == pytest.approx(force, rel=1e-4)   # max tension = the load
    assert last["fx1"] == pytest.approx(force, rel=1e-4)   # the root holds the load
    assert last["intact"] == n - 1 and last["broken"] == 0


@pytest.mark.parametrize("nprocs", [1, 2])
def test_cantilever_tip_deflection_against_beam_theory(tmp_path, nprocs):
    n, force = 21, 1e-3
    write_chain(tmp_path, n)
    run = run_deck("in.bond_chain", tmp_path, chain_vars(n, fz=force, gamma=0.3, zeta=0.2, dt=5e-6,
                                                         nsteps=60000, every=10000, px=nprocs),
                   nprocs=nprocs)
    last = run.blocks[-1][-1]
    length = (n - 1) * L0
    discrete = (force / (E * INERTIA) * sum(((n - 1 - m) - 0.5) ** 2 * L0**3 for m in range(n - 1))
                + (n - 1) * force * L0 / (G * AREA))
    timoshenko = force * length**3 / (3 * E * INERTIA) + force * length / (G * AREA)
    assert last["tipz"] == pytest.approx(discrete, rel=1e-4)
    assert last["tipz"] == pytest.approx(timoshenko, rel=2e-3)
    # the root carries the shear force and the moment F L (about -y for a load along +z)
    assert last["fz1"] == pytest.approx(force, rel=1e-3)
    assert last["tqy1"] == pytest.approx(-force * length, rel=1e-3)


def test_twisting_moment_grows_as_g_j_theta_over_l(tmp_path):
    spin, dt, nsteps = 2.0, 1e-6, 1000
    write_chain(tmp_path, 2, tip_spin=spin)
    run = run_deck("in.bond_chain", tmp_path, chain_vars(2, free=0, dt=dt, nsteps=nsteps, every=500))
    last = run.blocks[-1][-1]
    moment = G / L0 * POLAR * spin * nsteps * dt  # Eq. 13 of P&C 2004, integrated
    assert last["tqx1"] == pytest.approx(moment, rel=1e-9)
    assert last["taumax"] == pytest.approx(moment * R / POLAR, rel=1e-9)  # Eq. 15, tau_max


def test_bond_breaks_exactly_at_its_tensile_strength(tmp_path):
    speed, dt, sigma_c = 0.01, 1e-6, 2.0001e6  # crossed between steps 1500 and 1501
    write_chain(tmp_path, 2)
    run = run_deck("in.bond_chain", tmp_path, chain_vars(2, free=0, vx=speed, dt=dt, nsteps=2000,
                                                         every=1, sigma_c=sigma_c))
    # sigma = E (v t) / L0 reaches sigma_c at t = sigma_c L0 / (E v)
    first = math.ceil(sigma_c * L0 / (E * speed) / dt - 1e-9)
    rows = {int(r["Step"]): r for r in run.blocks[-1]}
    assert rows[first - 1]["intact"] == 1 and rows[first - 1]["sigmax"] < sigma_c
    assert rows[first]["intact"] == 0 and rows[first]["broken"] == 1 and rows[first]["fx1"] == 0
    assert f"bond 1-2 broke at step {first} " in run.output
    assert rows[2000]["broken"] == 1 and rows[2000]["fx1"] == 0
