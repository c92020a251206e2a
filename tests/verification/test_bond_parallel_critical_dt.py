"""fix bond/parallel's critical time step (output 6) against the exact one of the net it reports
it for.

A free rhombic net (decks/in.net_gravity with `anchor none`: 151 particles of 10 mm, 158 bonds,
75 mm mesh, E = 2 GPa, G = 0.8 GPa). Its bonds, linearised about the net as made (P&C 2004,
Eqs. 12-13: axial k_n A, shear k_s A at the bond centre with the lever arms L/2, twisting
k_s J, bending k_n I), give the stiffness matrix K of the 6 degrees of freedom per particle;
with the masses m and the moments of inertia 2/5 m r^2, velocity Verlet is stable for
dt < 2 / omega_max, omega_max^2 the largest eigenvalue of M^-1/2 K M^-1/2. The fix finds that
eigenvalue by Lanczos iteration over its own linearisation (src_plugin/lanczos.h).

- Undamped, the fix's step is the exact one (numpy's dense eigenvalues here, independent of
  the fix's code): measured 1.07426e-5 s both, agreement to 1e-6 asked.
- The exact step is the net's real limit, which checks the linearisation against the fix's
  own arithmetic: started from random displacements of up to 0.1 micrometre, the net stays
  bounded at 0.97 dt_exact for 400 steps and blows up within 400 steps at 1.03 dt_exact
  (measured: kinetic energy 0.05 J at step 40, then lost atoms).
- Damped (zeta 0.05, as the barrier decks), the fix reports 2 / omega_max (sqrt(1 + zeta^2) -
  zeta) with zeta = lambda_max(M^-1/2 C M^-1/2) / (2 omega_max) (measured 0.1998, so 8.80855e-6
  s = 0.81996 dt_exact; the largest step at which the amplification matrix of the damped
  linear net has spectral radius 1, found with numpy, is 0.8200 dt_exact). The net set
  vibrating stays bounded at 0.97 times the fix's step and blows up at 1.03 times it.
- With keyword 'inertia 4' (the net integrated by the fix, one sub-step a step), the fix's
  step is the exact one of the net whose moments of inertia are 4 times a sphere's, and its
  own integration is stable at 0.97 times that step and blows up at 1.03 times it: the
  integrator and the critical step use the same inertia. Measured: 1.88313e-5 s against the
  spheres' 1.07426e-5 s, 1.75 times (2.5 times the inertia: 1.67480e-5 s), less than the
  square root of 4 because the fastest mode, the particles' rotation against the bonds'
  shear, gives way to the stretching of the wires."""
import numpy as np

from conftest import run_deck
from test_bond_parallel_net import read_atoms, read_bonds

E, G, RADIUS, DENSITY = 2e9, 0.8e9, 0.005, 7650.0   # the deck's wire and particles
FREE_NET = {"anchor": "none", "zeta": 0, "E": E, "G": G, "dtcheck": "warn"}


def skew(a):
    """The matrix of a x (cross product with a)."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def exact_critical_step(atoms, bonds, young, shear, radius, density, lam=1.0, inertia_scale=1.0):
    """2 / omega_max of the linearised bonded particles: atoms rows id x y z ..., bonds rows
    id_lo id_hi length ...; equal particles, moduli in Pa, radius in m, density in kg/m^3,
    moments of inertia inertia_scale times a solid sphere's."""
    index = {int(row[0]): k for k, row in enumerate(atoms)}
    pos = atoms[:, 1:4]
    n = len(atoms)
    mass = density * 4.0 / 3.0 * np.pi * radius ** 3
    inertia = inertia_scale * 0.4 * mass * radius ** 2
    r_bond = lam * radius
    area, i_bend, j_twist = np.pi * r_bond ** 2, np.pi * r_bond ** 4 / 4, np.pi * r_bond ** 4 / 2
    stiffness = np.zeros((6 * n, 6 * n))
    for row in bonds:
        i, j = index[int(row[0])], index[int(row[1])]
        d = pos[j] - pos[i]
        length = np.linalg.norm(d)
        axis = d / length
        kn, ks = young / length, shear / length   # per unit area (modulus mode: E / L0)
        along = np.outer(axis, axis)
        across = np.eye(3) - along
        # relative displacement of j's bond point to i's: u_j - u_i - (a_j th_j + a_i th_i) x n
        move = np.zeros((3, 12))
        move[:, 0:3], move[:, 6:9] = -np.eye(3), np.eye(3)
        move[:, 3:6] = move[:, 9:12] = 0.5 * length * skew(axis)
        turn = np.zeros((3, 12))   # relative rotation th_j - th_i
        turn[:, 3:6], turn[:, 9:12] = -np.eye(3), np.eye(3)
        k_bond = (move.T @ (kn * area * along + ks * area * across) @ move
                  + turn.T @ (ks * j_twist * along + kn * i_bend * across) @ turn)
        dofs = list(range(6 * i, 6 * i + 6)) + list(range(6 * j, 6 * j + 6))
        stiffness[np.ix_(dofs, dofs)] += k_bond
    scale = np.sqrt(np.tile([1.0 / mass] * 3 + [1.0 / inertia] * 3, n))
    omega2 = np.linalg.eigvalsh(scale[:, None] * stiffness * scale[None, :]).max()
    return 2.0 / np.sqrt(omega2)


def net_and_its_critical_steps(tmp_path, net=FREE_NET, inertia_scale=1.0):
    run = run_deck("in.net_gravity", tmp_path, dict(net, nsteps=1, every=1))
    atoms, bonds = read_atoms(tmp_path / "atoms.dump"), read_bonds(tmp_path / "bonds.dump")
    assert len(atoms) == 151 and len(bonds) == 158
    return run.blocks[-1][-1]["dtc"], exact_critical_step(atoms, bonds, E, G, RADIUS, DENSITY,
                                                          inertia_scale=inertia_scale)


def test_reported_critical_step_is_the_exact_one(tmp_path):
    dt_c, dt_exact = net_and_its_critical_steps(tmp_path)
    assert abs(dt_c / dt_exact - 1.0) <= 1e-6, (dt_c, dt_exact)


def test_exact_critical_step_is_where_the_net_becomes_unstable(tmp_path):
    for part in ("setup", "below", "above"):
        (tmp_path / part).mkdir()
    _, dt_exact = net_and_its_critical_steps(tmp_path / "setup")
    jiggled = dict(FREE_NET, jiggle=1e-7, nsteps=400, every=20)
    below = run_deck("in.net_gravity", tmp_path / "below", dict(jiggled, dt=0.97 * dt_exact))
    # free fall under gravity for 400 steps gives 5e-4 J; the jiggle's vibration adds less
    assert max(row["KinEng"] for row in below.blocks[-1]) < 2e-3
    above = run_deck("in.net_gravity", tmp_path / "above", dict(jiggled, dt=1.03 * dt_exact),
                     expect_ok=False)
    assert blows_up(above), above.blocks[-1][-3:] if above.blocks else above.output[-2000:]


def blows_up(run):
    rows = run.blocks[-1] if run.blocks else []
    return run.returncode != 0 or not np.isfinite(rows[-1]["KinEng"]) or rows[-1]["KinEng"] > 1.0


def test_damped_net_becomes_unstable_at_the_reported_step(tmp_path):
    for part in ("setup", "below", "above"):
        (tmp_path / part).mkdir()
    damped = dict(FREE_NET, zeta=0.05)
    dt_c = run_deck("in.net_gravity", tmp_path / "setup", dict(damped, nsteps=1, every=1)).blocks[-1][-1]["dtc"]
    jiggled = dict(damped, jiggle=1e-7, nsteps=400, every=20)
    below = run_deck("in.net_gravity", tmp_path / "below", dict(jiggled, dt=0.97 * dt_c))
    # free fall under gravity for 400 steps gives 3e-4 J; the jiggle's vibration adds less
    assert max(row["KinEng"] for row in below.blocks[-1]) < 2e-3
    above = run_deck("in.net_gravity", tmp_path / "above", dict(jiggled, dt=1.03 * dt_c), expect_ok=False)
    assert blows_up(above), above.blocks[-1][-3:] if above.blocks else above.output[-2000:]


def test_inertia_scales_the_critical_step_and_the_integration_alike(tmp_path):
    for part in ("setup", "sphere", "below", "above"):
        (tmp_path / part).mkdir()
    heavy = dict(FREE_NET, nsub=1, inertia=4)
    dt_c, dt_exact = net_and_its_critical_steps(tmp_path / "setup", heavy, inertia_scale=4.0)
    assert abs(dt_c / dt_exact - 1.0) <= 1e-6, (dt_c, dt_exact)
    _, dt_sphere = net_and_its_critical_steps(tmp_path / "sphere")
    assert 1.3 < dt_exact / dt_sphere < 2.0
    jiggled = dict(heavy, jiggle=1e-7, nsteps=400, every=20)
    below = run_deck("in.net_gravity", tmp_path / "below", dict(jiggled, dt=0.97 * dt_exact))
    assert max(row["KinEng"] for row in below.blocks[-1]) < 2e-3
    above = run_deck("in.net_gravity", tmp_path / "above", dict(jiggled, dt=1.03 * dt_exact), expect_ok=False)
    assert blows_up(above), above.blocks[-1][-3:] if above.blocks else above.output[-2000:]
