"""Bad input for fix bond/parallel and fix wirenet (on decks/in.net_gravity) stops with a
LIGGGHTS ERROR line naming the style and the bad argument, exit code 1, never a crash."""
import pytest

import conftest
from conftest import run_deck


def expect_error(tmp_path, variables, fragments, edit=None):
    conftest.expect_error("in.net_gravity", tmp_path, dict(variables, nsteps=10, every=10),
                          fragments, edit)


def replace(old, new):
    def edit(text):
        assert old in text
        return text.replace(old, new)
    return edit


@pytest.mark.parametrize("old, new, fragments", [
    ("youngs ${E} shear", "shear", ["fix bond/parallel: 'youngs' (Pa) is required with 'shear'"]),
    ("youngs ${E} shear ${G}", "kn 1e11", ["fix bond/parallel: shear stiffness 'ks' (Pa/m)"]),
    ("youngs ${E}", "youngs ${E} kn 1e11", ["fix bond/parallel: give either 'kn' and 'ks' or"]),
    ("damping ${zeta}", "stiffness 3 damping ${zeta}", ["fix bond/parallel: unknown keyword 'stiffness'"]),
    ("from net", "from m1", ["fix bond/parallel: 'from m1' is not a fix wirenet"]),
    ("from net", "file nothere.txt", ["fix bond/parallel: cannot open bond file nothere.txt"]),
    ("from net", "", ["fix bond/parallel: no bonds"]),
    ("dtcheck ${dtcheck}", "dtcheck maybe", ["fix bond/parallel: 'dtcheck' expects error or warn, got 'maybe'"]),
    ("${sub_key} ${sub_n} ${sub_group}", "substep often net_free",
     ["fix bond/parallel: 'substep' expects auto or a positive integer, got 'often'"]),
    ("${sub_key} ${sub_n} ${sub_group}", "substep 0 net_free",
     ["fix bond/parallel: 'substep' expects auto or a positive integer, got '0'"]),
    ("${sub_key} ${sub_n} ${sub_group}", "substep 4",
     ["fix bond/parallel: 'substep' needs the group of atoms to integrate after its count"]),
    ("${sub_key} ${sub_n} ${sub_group}", "substep 4 nosuchgroup",
     ["fix bond/parallel: substep group 'nosuchgroup' does not exist"]),
    ("${sub_key} ${sub_n} ${sub_group}", "substep auto net_free",
     ["fix bond/parallel: 135 bonded atoms are also integrated by fix integr (nve/sphere); with "
      "'substep' this fix integrates group net_free itself"]),
], ids=["missing-youngs", "missing-ks", "both-kinds", "unknown-keyword", "from-not-wirenet",
        "missing-file", "no-source", "bad-dtcheck", "substep-word", "substep-zero",
        "substep-no-group", "substep-bad-group", "substep-twice-integrated"])
def test_bad_bond_arguments(tmp_path, old, new, fragments):
    expect_error(tmp_path, {}, fragments, edit=replace(old, new))


@pytest.mark.parametrize("variables, fragments", [
    ({"E": "-2e9"}, ["fix bond/parallel: 'youngs' must be > 0, got -2e9"]),
    ({"G": 0}, ["fix bond/parallel: 'shear' must be > 0, got 0"]),
    ({"zeta": -0.1}, ["fix bond/parallel: 'damping' must be >= 0, got -0.1"]),
    ({"dt": 2e-5}, ["fix bond/parallel: time step 2e-05 s exceeds the bonds' critical time step"]),
    ({"dt": 2e-5, "nsub": 2},
     ["fix bond/parallel: sub-step 1e-05 s (2e-05 s / 2) exceeds the bonds' critical time step"]),
    ({"mesh": 0.08}, ["fix wirenet: mesh size 0.08 is not a multiple of the particle spacing 0.015"]),
    ({"size": 0.8}, ["fix wirenet: the net does not fit in the simulation box"]),
    ({"anchor": "left middle"}, ["fix wirenet: unknown keyword 'middle'"]),
], ids=["negative-youngs", "zero-shear", "negative-damping", "time-step", "sub-step", "mesh",
        "too-big", "bad-edge"])
def test_bad_values(tmp_path, variables, fragments):
    expect_error(tmp_path, variables, fragments)


def test_ghost_velocities_required(tmp_path):
    # without a granular pair style (which asks for them too) the fix's own check speaks
    def edit(text):
        for line in ("communicate     single vel yes", "pair_style      gran model hertz tangential history",
                     "pair_coeff      * *"):
            assert line in text
            text = text.replace(line, "")
        return text
    expect_error(tmp_path, {}, ["fix bond/parallel: needs ghost velocities"], edit=edit)


def test_time_step_check_can_warn(tmp_path):
    run = run_deck("in.net_gravity", tmp_path, {"dt": 1e-5, "dtcheck": "warn", "nsteps": 10,
                                                "every": 10})
    assert "WARNING: fix bond/parallel: time step 1e-05 s exceeds" in run.output


def test_bonded_atom_outside_the_group(tmp_path):
    # bonds read back from a restart file by a fix whose group holds only some of their atoms:
    # the fix reaches the group's atoms only, so this is an error, not a silent half bond
    first = tmp_path / "first"
    first.mkdir()
    run_deck("in.net_gravity", first, {"nsteps": 10, "every": 10, "restart": 1})
    (tmp_path / "restart.net").write_bytes((first / "restart.net").read_bytes())
    conftest.expect_error("in.net_gravity_restart", tmp_path, {"nsteps": 10, "every": 10},
                          ["fix bond/parallel: bond ", "is not in group one"],
                          replace("fix             bonds all bond/parallel",
                                  "group           one id 1\nfix             bonds one bond/parallel"))


def test_contact_coupling_needs_the_packages_contact_loop(tmp_path):
    # LIGGGHTS's loop (the deck's default pair style) does not linearise the net's contacts
    expect_error(tmp_path, {"nsub": -1, "coupling": "contact"},
                 ["fix bond/parallel: 'coupling contact' needs pair_style gran model hertz tangential "
                  "history rolling_friction cdt/own with contact_loop flexnet"])
