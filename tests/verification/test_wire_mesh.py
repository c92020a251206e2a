"""fix bond/parallel as a wire mesh rather than a frame of bars (decks/in.wire_frame): a bond
with the radius of a thin wire ('wire'), tension only ('slack yes') and hinged at the knots or
everywhere ('hinges'), against closed-form answers.

- Catenary: a tension-only chain hinged at every bond, hanging under gravity between two held
  particles, takes the catenary: the pins at the bond centres are the links' ends, so between
  the first and last pin (N - 1 links of length s) the chain's sag is a (cosh(S/2a) - 1) with
  2 a sinh(S/2a) = (N - 1) s. Within 1 % (measured: 0.05 %). A welded chain of the same wire
  keeps the memory of its V-shaped start through its bending stiffness and misses it by 9 %.
- A rhombic cell (a square of side m standing on a corner, 5 bonds a side) pulled along its
  vertical diagonal by a force P at the top knot, the bottom knot held:
  * welded knots: a frame; by symmetry each side is a beam guided at both ends, so the diagonal
    opens by P (C_b + C_s + C_a) / 2, with the discrete chain's bending compliance
    C_b = sum_k (x_k - m/2)^2 L0 / (E I) over its bond centres x_k, shear C_s = n L0 / (G A) and
    axial C_a = m / (E A): within 1 %;
  * pinned (every bond hinged, a cable mesh): a mechanism. A load that opens the welded cell by
    0.2 mm opens it until its wires line up, at least 95 % of the ideal pin-jointed stroke
    (2 - sqrt 2) m (the hinges sit half a spacing from the knots), and from there it stiffens
    as its wires in series and parallel, E A / m, within 5 %;
  * pinned at the knots only (the wires between knots welded): the same mechanism (at least
    90 % of the ideal stroke; the wires bend where they leave a knot), then stiffening towards
    E A / m as those bends straighten: monotonically, and within 10 % of it at 400-800 N.
- The clamped net under a uniform pressure (decks/in.net_pressure: a 0.6 m square panel of the
  wire mesh, held on its edges, 5 kPa) against the finer mesh of the same model: the paper's
  amplified 75 mm mesh with the rule's 2.45 mm wire (calibration/README.md, "The net") against
  the real 50 mm mesh with its 2 mm wire sags by the same amount (13.30 and 13.22 mm measured,
  within 2 %) with the same stress in its wires (183 and 184 MPa, within 2 %): the
  amplification keeps the membrane."""
import math

import pytest

from conftest import run_deck

RHO, D_PARTICLE = 7850.0, 0.005
E, G = 2e9, 0.8e9   # soft steel-like wire, so the critical step stays near 1e-5 s


def write_frame(path, atoms, bonds, box):
    """frame.data (atoms: type, diameter, density, x, y, z) and frame.bonds (1-based ID pairs)."""
    (xl, xh), (yl, yh), (zl, zh) = box
    lines = ["LIGGGHTS data file: a frame of bonded wire particles", "", f"{len(atoms)} atoms",
             "4 atom types", "", f"{xl} {xh} xlo xhi", f"{yl} {yh} ylo yhi", f"{zl} {zh} zlo zhi",
             "", "Atoms", ""]
    lines += [f"{i + 1} {t} {d!r} {rho!r} {x!r} {y!r} {z!r}"
              for i, (t, d, rho, x, y, z) in enumerate(atoms)]
    (path / "frame.data").write_text("\n".join(lines) + "\n")
    (path / "frame.bonds").write_text("".join(f"{a} {b}\n" for a, b in bonds))


def write_v_chain(path, links, s, span):
    """A chain of links + 1 particles s apart in a V between two held ends span apart at z = 0;
    returns the cosine and sine of the V's arms to the horizontal."""
    c = span / (links * s)
    sn = math.sqrt(1.0 - c * c)
    atoms = []
    for k in range(links + 1):
        x = k * s * c if k <= links // 2 else span - (links - k) * s * c
        z = -min(k, links - k) * s * sn
        atoms.append((2 if k in (0, links) else 1, D_PARTICLE, RHO, x, 0.0, z))
    write_frame(path, atoms, [(k + 1, k + 2) for k in range(links)],
                ((-0.05, span + 0.05), (-0.05, 0.05), (-0.7, 0.1)))
    return c, sn


def catenary_parameter(span, length):
    """a of the catenary of this length between two points at one height, span apart."""
    lo, hi = 1e-3 * span, 1e3 * span
    for _ in range(200):  # 2 a sinh(S / 2a) falls as a grows
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if 2 * mid * math.sinh(span / (2 * mid)) > length else (lo, mid)
    return 0.5 * (lo + hi)


def test_tension_only_hinged_chain_takes_the_catenary(tmp_path):
    links, s, span, wire = 40, 0.02, 0.6, 0.002
    c, sn = write_v_chain(tmp_path, links, s, span)
    common = {"E": 2e8, "G": 0.8e8, "wire": wire, "gamma": 5e-3, "gz": 9.81, "probe": links // 2 + 1,
              "dt": 1e-5, "nsteps": 240000, "every": 40000}
    run = run_deck("in.wire_frame", tmp_path, dict(common, slack="yes", hinged=1, kept=0))
    last = run.blocks[-1][-1]
    assert last["ke"] < 1e-9  # at rest
    # the first and last pins (centres of the end bonds) stay where they were made
    pin_span, pin_z = span - s * c, -0.5 * s * sn
    a = catenary_parameter(pin_span, (links - 1) * s)
    sag = a * (math.cosh(pin_span / (2 * a)) - 1)
    # the middle particle is the midpoint of the horizontal bottom link, whose ends are on the curve
    expected = pin_z - sag + a * (math.cosh(s / (2 * a)) - 1)
    assert last["z1"] == pytest.approx(expected, rel=0.01)
    assert last["x1"] == pytest.approx(span / 2, abs=1e-9)
    weight = (links - 1) * RHO * math.pi / 6 * D_PARTICLE**3 * 9.81
    assert -last["hz"] == pytest.approx(weight, rel=1e-4)  # the ends carry the chain
    welded = run_deck("in.wire_frame", tmp_path, dict(common, slack="no", hinged=0))
    assert abs(welded.blocks[-1][-1]["z1"] / expected - 1) > 0.05  # a bar is no cable


M, S = 0.075, 0.015   # the cell's side (mesh size) and particle spacing
WIRE = 0.00245        # the calibrated mesh's wire (calibration/README.md)
AREA, INERTIA = math.pi * WIRE**2 / 4, math.pi * WIRE**4 / 64


def write_cell(path):
    """A square cell of side M standing on a corner: knots bottom (held, type 2), right (free
    knot, 4), top (loaded, 3), left (4); the wire particles between them type 1."""
    n, h = round(M / S), M / math.sqrt(2)
    corners = [(0.0, 0.0), (h, h), (0.0, 2 * h), (-h, h)]
    atoms = [(t, D_PARTICLE, RHO, x, 0.0, z) for t, (x, z) in zip((2, 4, 3, 4), corners)]
    bonds = []
    for side in range(4):
        (ax, az), (bx, bz) = corners[side], corners[(side + 1) % 4]
        previous = side + 1
        for k in range(1, n):
            atoms.append((1, D_PARTICLE, RHO, ax + k / n * (bx - ax), 0.0, az + k / n * (bz - az)))
            bonds.append((previous, len(atoms)))
            previous = len(atoms)
        bonds.append((previous, (side + 1) % 4 + 1))
    write_frame(path, atoms, bonds, ((-0.1, 0.1), (-0.05, 0.05), (-0.05, 0.25)))
    return 2 * h


def opening(tmp_path, force, **options):
    """The cell's diagonal opening (m) at rest under the force P on its top knot."""
    diagonal = write_cell(tmp_path)
    variables = {"E": E, "G": G, "wire": WIRE, "slack": "yes", "gamma": 2e-2, "fz": force,
                 "dt": 3e-6, "nsteps": 300000, "every": 50000}
    variables.update(options)
    last = run_deck("in.wire_frame", tmp_path, variables).blocks[-1][-1]
    assert last["ke"] < 1e-10 and last["hz"] == pytest.approx(force, rel=1e-3)  # at rest, P held
    return last["pz"] - diagonal


def test_welded_cell_opens_as_its_frame(tmp_path):
    force, n = 0.05, round(M / S)
    bending = sum(((k + 0.5) * S - M / 2) ** 2 for k in range(n)) * S / (E * INERTIA)
    shear, axial = n * S / (G * AREA), M / (E * AREA)
    assert opening(tmp_path, force, hinged=0) == pytest.approx(force * (bending + shear + axial) / 2, rel=0.01)


def test_pinned_cell_is_a_mechanism_then_its_wires_stretch(tmp_path):
    ideal = (2 - math.sqrt(2)) * M
    welded = opening(tmp_path, 0.05, hinged=0)
    cable = opening(tmp_path, 0.05, hinged=1, kept=0)
    assert cable > 100 * welded and 0.95 * ideal < cable < ideal
    k_axial = E * AREA / M
    stiffness = 5.0 / (opening(tmp_path, 10.0, hinged=1, kept=0) - opening(tmp_path, 5.0, hinged=1, kept=0))
    assert stiffness == pytest.approx(k_axial, rel=0.05)


def test_cell_pinned_at_its_knots_stiffens_towards_its_wires(tmp_path):
    ideal, k_axial = (2 - math.sqrt(2)) * M, E * AREA / M
    forces = [0.05, 5.0, 10.0, 400.0, 800.0]
    strokes = [opening(tmp_path, f, hinged=2, kept=0) for f in forces]
    assert 0.90 * ideal < strokes[0] < ideal
    tangent = [(f1 - f0) / (s1 - s0) for f0, f1, s0, s1 in zip(forces[1:], forces[2:], strokes[1:], strokes[2:])]
    assert tangent[0] < tangent[-1] < k_axial
    assert tangent[-1] == pytest.approx(k_axial, rel=0.10)


def test_amplified_mesh_keeps_the_membrane_of_the_real_one(tmp_path):
    results = {}
    for mesh, spacing, diameter, wire in ((0.075, 0.015, 0.01, 0.00245), (0.05, 0.01, 0.0067, 0.002)):
        folder = tmp_path / f"mesh{mesh}"
        folder.mkdir()
        last = run_deck("in.net_pressure", folder, {"mesh": mesh, "spacing": spacing, "diameter": diameter,
                                                   "wire": wire, "gamma": 0.5, "t_run": 0.3}).blocks[-1][-1]
        assert last["ke"] < 1e-4  # at rest
        results[mesh] = (last["w0"], last["fnmax"] / (math.pi * wire**2 / 4))
    (w_amplified, stress_amplified), (w_real, stress_real) = results[0.075], results[0.05]
    assert w_real > 0.01  # a membrane's sag, not a plate's
    assert w_amplified == pytest.approx(w_real, rel=0.02)
    assert stress_amplified == pytest.approx(stress_real, rel=0.02)

