"""Every keyword of the package's three styles (fix wirenet, fix bond/parallel, rolling_friction
cdt/own) given missing, zero, negative, non-numeric, and a factor of 1000 off (lengths in mm,
moduli in GPa or kPa): each case ends with an ERROR line naming the style and what is wrong and
exit code 1, or, where the input is legal but very likely a mistake, runs with a WARNING that
names it; never with a signal, a hang or in silence. Decks: decks/in.net_gravity (a 0.3 m net
of 10 mm steel particles, 15 mm apart, 75 mm mesh, softened wires E 2e9 Pa, in a 0.7 m box)
and decks/in.incline (one sphere, rolling friction mu_r 0)."""
import re
import subprocess

import pytest

import conftest
from conftest import run_deck


def edit_command(fix_id, change):
    """A deck edit: the words of the command 'fix <fix_id> ...' ('&' continuations joined)
    go through change(words), which edits the list in place; the command becomes one line."""
    def edit(text):
        match = re.search(rf"^fix\s+{re.escape(fix_id)}\s", text, re.M)
        assert match, f"no fix {fix_id} in the deck"
        end = match.start()
        for line in text[match.start():].splitlines(keepends=True):
            end += len(line)
            if not line.rstrip().endswith("&"):
                break
        words = text[match.start():end].replace("&\n", " ").split()
        change(words)
        return text[:match.start()] + " ".join(words) + "\n" + text[end:]
    return edit


def set_keyword(fix_id, keyword, arity, values):
    """In 'fix <fix_id>', keyword's `arity` values become `values` (a list of words; None
    drops the keyword's values but keeps the keyword; a keyword not in the command is
    appended)."""
    def change(words):
        new = [] if values is None else list(values)
        if keyword in words[3:]:
            k = words.index(keyword, 3)
            words[k + 1:k + 1 + arity] = new
        else:
            words += [keyword] + new
    return edit_command(fix_id, change)


def drop_keyword(fix_id, keyword, arity):
    """In 'fix <fix_id>', keyword and its `arity` values are left out."""
    def change(words):
        k = words.index(keyword, 3)
        del words[k:k + 1 + arity]
    return edit_command(fix_id, change)


# (case id, fix ID, keyword, arity, new values or None for "missing", expected outcome,
#  fragments the ERROR or WARNING line must hold)
W, B = "fix wirenet: ", "fix bond/parallel: "
NET_CASES = [
    # fix wirenet (deck: type 1 origin -0.15 -0.15 0 normal 0 0 1 up 0 1 0 width 0.3 height 0.3
    # mesh 0.075 spacing 0.015 diameter 0.01 density 7650 anchor left right bottom top)
    ("type-missing", "net", "type", 1, None, "error", [W, "'type' expects a whole number", "'origin'"]),
    ("type-zero", "net", "type", 1, ["0"], "error", [W, "'type'", "'0'"]),
    ("type-negative", "net", "type", 1, ["-1"], "error", [W, "'type'", "'-1'"]),
    ("type-word", "net", "type", 1, ["one"], "error", [W, "'type'", "'one'"]),
    ("type-fraction", "net", "type", 1, ["1.5"], "error", [W, "'type'", "'1.5'"]),
    ("type-too-large", "net", "type", 1, ["1000"], "error", [W, "'type' must be an existing atom type", "1000"]),
    ("origin-missing", "net", "origin", 3, None, "error", [W, "'origin' expects a number", "'normal'"]),
    ("origin-word", "net", "origin", 3, ["a", "b", "c"], "error", [W, "'origin'", "'a'"]),
    ("origin-in-mm", "net", "origin", 3, ["-150", "-150", "0"], "error", [W, "does not fit in the simulation box"]),
    ("normal-missing", "net", "normal", 3, None, "error", [W, "'normal' expects a number", "'up'"]),
    ("normal-zero", "net", "normal", 3, ["0", "0", "0"], "error", [W, "'normal' must not be the zero vector"]),
    ("normal-word", "net", "normal", 3, ["x", "0", "0"], "error", [W, "'normal'", "'x'"]),
    ("up-missing", "net", "up", 3, None, "error", [W, "'up' expects a number", "'width'"]),
    ("up-zero", "net", "up", 3, ["0", "0", "0"], "error", [W, "'up' must not be the zero vector"]),
    ("up-along-normal", "net", "up", 3, ["0", "0", "2"], "error", [W, "'up' must not be parallel to 'normal'"]),
    ("width-missing", "net", "width", 1, None, "error", [W, "'width' expects a number", "'height'"]),
    ("width-zero", "net", "width", 1, ["0"], "error", [W, "width 0 must be > 0"]),
    ("width-negative", "net", "width", 1, ["-0.3"], "error", [W, "width -0.3 must be > 0"]),
    ("width-word", "net", "width", 1, ["wide"], "error", [W, "'width'", "'wide'"]),
    ("width-in-mm", "net", "width", 1, ["300"], "error", [W, "does not fit in the simulation box"]),
    ("width-in-km", "net", "width", 1, ["0.0003"], "error", [W, "width 0.0003 and height 0.3 m holds 3 particle(s) and no wire segment"]),
    ("height-missing", "net", "height", 1, None, "error", [W, "'height' expects a number", "'mesh'"]),
    ("height-zero", "net", "height", 1, ["0"], "error", [W, "height 0 must be > 0"]),
    ("height-negative", "net", "height", 1, ["-0.3"], "error", [W, "height -0.3 must be > 0"]),
    ("height-word", "net", "height", 1, ["tall"], "error", [W, "'height'", "'tall'"]),
    ("height-in-mm", "net", "height", 1, ["300"], "error", [W, "does not fit in the simulation box"]),
    ("height-in-km", "net", "height", 1, ["0.0003"], "error", [W, "no wire segment"]),
    ("mesh-missing", "net", "mesh", 1, None, "error", [W, "'mesh' expects a number", "'spacing'"]),
    ("mesh-zero", "net", "mesh", 1, ["0"], "error", [W, "mesh size 0 must be > 0"]),
    ("mesh-negative", "net", "mesh", 1, ["-0.075"], "error", [W, "mesh size -0.075 must be > 0"]),
    ("mesh-word", "net", "mesh", 1, ["fine"], "error", [W, "'mesh'", "'fine'"]),
    ("mesh-in-mm", "net", "mesh", 1, ["75"], "error", [W, "mesh size 75 m does not fit", "no opening"]),
    ("mesh-in-km", "net", "mesh", 1, ["7.5e-5"], "error", [W, "mesh size 7.5e-05 is not a multiple"]),
    ("spacing-missing", "net", "spacing", 1, None, "error", [W, "'spacing' expects a number", "'diameter'"]),
    ("spacing-zero", "net", "spacing", 1, ["0"], "error", [W, "spacing 0 must be > 0"]),
    ("spacing-negative", "net", "spacing", 1, ["-0.015"], "error", [W, "spacing -0.015 must be > 0"]),
    ("spacing-word", "net", "spacing", 1, ["close"], "error", [W, "'spacing'", "'close'"]),
    ("spacing-in-mm", "net", "spacing", 1, ["15"], "error", [W, "is not a multiple of the particle spacing 15"]),
    ("spacing-in-km", "net", "spacing", 1, ["1.5e-5"], "error", [W, "spacing 1.5e-05", "lattice points"]),
    ("angle-missing", "net", "angle", 1, None, "error", [W, "missing value for 'angle'"]),
    ("angle-zero", "net", "angle", 1, ["0"], "error", [W, "wire angle 0 must be between 0 and 90"]),
    ("angle-negative", "net", "angle", 1, ["-45"], "error", [W, "wire angle -45"]),
    ("angle-word", "net", "angle", 1, ["steep"], "error", [W, "'angle'", "'steep'"]),
    ("angle-in-mrad", "net", "angle", 1, ["785"], "error", [W, "wire angle 785"]),
    ("diameter-missing", "net", "diameter", 1, None, "error", [W, "'diameter' expects a number", "'density'"]),
    ("diameter-zero", "net", "diameter", 1, ["0"], "error", [W, "'diameter' must be given and > 0"]),
    ("diameter-negative", "net", "diameter", 1, ["-0.01"], "error", [W, "'diameter' must be given and > 0"]),
    ("diameter-word", "net", "diameter", 1, ["thin"], "error", [W, "'diameter'", "'thin'"]),
    ("diameter-in-mm", "net", "diameter", 1, ["10"], "error", [W, "diameter 10 m is not smaller than the mesh"]),
    ("diameter-in-km", "net", "diameter", 1, ["1e-5"], "warning", [W, "grains can slip between"]),
    ("diameter-overlap", "net", "diameter", 1, ["0.02"], "warning", [W, "neighbouring net particles overlap"]),
    ("density-missing", "net", "density", 1, None, "error", [W, "'density' expects a number", "'anchor'"]),
    ("density-zero", "net", "density", 1, ["0"], "error", [W, "'density' must be given and > 0"]),
    ("density-negative", "net", "density", 1, ["-7650"], "error", [W, "'density' must be given and > 0"]),
    ("density-word", "net", "density", 1, ["heavy"], "error", [W, "'density'", "'heavy'"]),
    ("density-in-g-per-cm3", "net", "density", 1, ["7.65"], "warning", [W, "density 7.65 is not a solid's"]),
    ("density-times-1000", "net", "density", 1, ["7.65e6"], "warning", [W, "density 7.65e+06"]),
    ("gap-missing", "net", "gap", 1, None, "error", [W, "missing value for 'gap'"]),
    ("gap-negative", "net", "gap", 1, ["-0.01"], "error", [W, "'gap' must be >= 0"]),
    ("gap-word", "net", "gap", 1, ["small"], "error", [W, "'gap'", "'small'"]),
    ("gap-in-mm", "net", "gap", 1, ["50"], "error", [W, "does not fit in the simulation box"]),
    ("anchor-missing", "net", "anchor", 4, None, "error", [W, "'anchor' expects none, all, or edges"]),
    ("anchor-word", "net", "anchor", 4, ["middle"], "error", [W, "'anchor' expects none, all, or edges"]),
    ("anchor-number", "net", "anchor", 4, ["0"], "error", [W, "'anchor' expects none, all, or edges"]),
    # fix bond/parallel (deck: from net youngs 2e9 shear 0.8e9 damping 0.05 0.05 0.05 strength 0 0
    # dtcheck error idle 0 0, at dt 5e-6 s; critical step of the softened net about 5.2e-6 s)
    ("from-missing", "bonds", "from", 1, None, "error", [B, "missing value for 'from'"]),
    ("from-unknown", "bonds", "from", 1, ["nonet"], "error", [B, "'from nonet' is not a fix wirenet"]),
    ("file-with-from", "bonds", "file", 1, ["no_such.txt"], "error", [B, "give 'from' or 'file', not both"]),
    ("youngs-missing", "bonds", "youngs", 1, None, "error", [B, "'youngs' expects a number", "'shear'"]),
    ("youngs-zero", "bonds", "youngs", 1, ["0"], "error", [B, "'youngs' must be > 0, got 0"]),
    ("youngs-negative", "bonds", "youngs", 1, ["-2e9"], "error", [B, "'youngs' must be > 0, got -2e9"]),
    ("youngs-word", "bonds", "youngs", 1, ["steel"], "error", [B, "'youngs' expects a number", "'steel'"]),
    ("youngs-in-kPa", "bonds", "youngs", 1, ["2e12"], "error", [B, "exceeds the bonds' critical time step"]),
    ("youngs-in-GPa", "bonds", "youngs", 1, ["200"], "warning", [B, "'youngs' 200", "below 1e6 Pa"]),
    ("shear-missing", "bonds", "shear", 1, None, "error", [B, "'shear' expects a number", "'damping'"]),
    ("shear-zero", "bonds", "shear", 1, ["0"], "error", [B, "'shear' must be > 0, got 0"]),
    ("shear-negative", "bonds", "shear", 1, ["-8e8"], "error", [B, "'shear' must be > 0, got -8e8"]),
    ("shear-word", "bonds", "shear", 1, ["G"], "error", [B, "'shear' expects a number", "'G'"]),
    ("shear-in-kPa", "bonds", "shear", 1, ["8e11"], "error", [B, "exceeds the bonds' critical time step"]),
    ("shear-in-GPa", "bonds", "shear", 1, ["80"], "warning", [B, "'shear' 80", "below 1e6 Pa"]),
    ("damping-missing", "bonds", "damping", 3, None, "error", [B, "'damping' expects a number", "'strength'"]),
    ("damping-negative", "bonds", "damping", 3, ["-0.05", "0.05", "0.05"], "error", [B, "'damping' must be >= 0"]),
    ("damping-word", "bonds", "damping", 3, ["some", "0.05", "0.05"], "error", [B, "'damping'", "'some'"]),
    ("damping-in-percent", "bonds", "damping", 3, ["5", "5", "5"], "error", [B, "exceeds the bonds' critical time step"]),
    ("damping-above-one", "bonds", "damping", 3, ["1.5", "0", "0"], "warning", [B, "overdamps"]),
    ("strength-missing", "bonds", "strength", 2, None, "error", [B, "'strength' expects a number", "'dtcheck'"]),
    ("strength-negative", "bonds", "strength", 2, ["-1e8", "0"], "error", [B, "'strength' must be >= 0"]),
    ("strength-word", "bonds", "strength", 2, ["high", "0"], "error", [B, "'strength'", "'high'"]),
    ("radius-missing", "bonds", "radius", 1, None, "error", [B, "missing value for 'radius'"]),
    ("radius-zero", "bonds", "radius", 1, ["0"], "error", [B, "'radius' must be > 0, got 0"]),
    ("radius-negative", "bonds", "radius", 1, ["-1"], "error", [B, "'radius' must be > 0, got -1"]),
    ("radius-word", "bonds", "radius", 1, ["wide"], "error", [B, "'radius'", "'wide'"]),
    ("radius-in-mm", "bonds", "radius", 1, ["1000"], "error", [B, "exceeds the bonds' critical time step"]),
    ("radius-above-one", "bonds", "radius", 1, ["1.2"], "warning", [B, "'radius' 1.2", "wider than the smaller particle"]),
    ("max_bonds-missing", "bonds", "max_bonds", 1, None, "error", [B, "missing value for 'max_bonds'"]),
    ("max_bonds-zero", "bonds", "max_bonds", 1, ["0"], "error", [B, "'max_bonds' expects a whole number >= 1, got '0'"]),
    ("max_bonds-negative", "bonds", "max_bonds", 1, ["-4"], "error", [B, "'max_bonds'", "'-4'"]),
    ("max_bonds-fraction", "bonds", "max_bonds", 1, ["4.5"], "error", [B, "'max_bonds'", "'4.5'"]),
    ("max_bonds-word", "bonds", "max_bonds", 1, ["four"], "error", [B, "'max_bonds'", "'four'"]),
    ("max_bonds-too-few", "bonds", "max_bonds", 1, ["2"], "error", [B, "has more than 2 bonds (raise max_bonds)"]),
    ("max_bonds-huge", "bonds", "max_bonds", 1, ["4e12"], "error", [B, "'max_bonds'", "'4e12'"]),
    ("dtcheck-missing", "bonds", "dtcheck", 1, None, "error", [B, "'dtcheck' expects error or warn, got 'idle'"]),
    ("dtcheck-word", "bonds", "dtcheck", 1, ["0"], "error", [B, "'dtcheck' expects error or warn, got '0'"]),
    ("idle-missing", "bonds", "idle", 2, None, "error", [B, "missing value for 'idle'"]),
    ("idle-negative", "bonds", "idle", 2, ["-1e-3", "0"], "error", [B, "'idle' must be >= 0, got -1e-3"]),
    ("idle-word", "bonds", "idle", 2, ["slow", "0"], "error", [B, "'idle' expects a number", "'slow'"]),
    ("substep-missing", "bonds", "substep", 2, None, "error", [B, "'substep' expects auto or a positive integer, got ''"]),
    ("substep-zero", "bonds", "substep", 2, ["0", "net_free"], "error", [B, "'substep'", "got '0'"]),
    ("substep-negative", "bonds", "substep", 2, ["-3", "net_free"], "error", [B, "'substep'", "got '-3'"]),
    ("substep-fraction", "bonds", "substep", 2, ["2.5", "net_free"], "error", [B, "'substep'", "got '2.5'"]),
    ("substep-huge", "bonds", "substep", 2, ["1000000", "net_free"], "error", [B, "'substep'", "got '1000000'"]),
]


@pytest.mark.parametrize("fix_id, keyword, arity, values, outcome, fragments",
                         [case[1:] for case in NET_CASES], ids=[case[0] for case in NET_CASES])
def test_net_keyword(tmp_path, fix_id, keyword, arity, values, outcome, fragments):
    edits = [set_keyword(fix_id, keyword, arity, values)]
    variables = {"nsteps": 10, "every": 10}
    if keyword == "substep":
        edits.insert(0, substepped)
    check(run_edited(tmp_path, "in.net_gravity", variables, edits), outcome, fragments)


def substepped(text):
    # sub-stepped, the net's free atoms are not integrated by fix nve/sphere too
    return text.replace('"${nsub} == 0"', '"${nsub} == 1"')


def test_substep_auto_needing_too_many(tmp_path):
    # wires 1e6 times too stiff: 'substep auto' would need over a thousand sub-steps
    run = run_edited(tmp_path, "in.net_gravity", {"nsteps": 10, "every": 10, "E": 2e15, "G": 8e14},
                     [substepped, set_keyword("bonds", "substep", 2, ["auto", "net_free"])])
    check(run, "error", [B, "'substep auto' would need", "more than 500"])


def test_many_explicit_substeps_are_allowed(tmp_path):
    # the cap is for 'auto' only: a count the user gives is taken as it is
    run = run_edited(tmp_path, "in.net_gravity", {"nsteps": 2, "every": 1},
                     [substepped, set_keyword("bonds", "substep", 2, ["600", "net_free"])])
    assert run.returncode == 0, run.output[-2000:]
    assert "in 600 sub-steps" in run.output


def test_bond_file_alone_missing(tmp_path):
    run = run_edited(tmp_path, "in.net_gravity", {"nsteps": 10, "every": 10},
                     [drop_keyword("bonds", "from", 1), set_keyword("bonds", "file", 1, ["no_such.txt"])])
    check(run, "error", [B, "cannot open bond file no_such.txt"])


def test_bond_file_empty(tmp_path):
    (tmp_path / "empty.txt").write_text("# no pairs\n")
    run = run_edited(tmp_path, "in.net_gravity", {"nsteps": 10, "every": 10},
                     [drop_keyword("bonds", "from", 1), set_keyword("bonds", "file", 1, ["empty.txt"])])
    check(run, "error", [B, "bond file empty.txt holds no atom pairs"])


def test_bond_file_bad_line(tmp_path):
    (tmp_path / "pairs.txt").write_text("1 2\nx 3\n")
    run = run_edited(tmp_path, "in.net_gravity", {"nsteps": 10, "every": 10},
                     [drop_keyword("bonds", "from", 1), set_keyword("bonds", "file", 1, ["pairs.txt"])])
    check(run, "error", [B, "bond file pairs.txt must hold two atom IDs per line"])


ROLL = "rolling_friction cdt/own: "


@pytest.mark.parametrize("variables, outcome, fragments", [
    ({"roll": "cdt/own stopLimit"}, "error", ["stopLimit"]),
    ({"roll": "cdt/own stopLimit 0"}, "error", ["'stopLimit'", "'0'"]),
    ({"roll": "cdt/own stopLimit yes"}, "error", ["'stopLimit'", "'yes'"]),
    ({"mur": -0.068}, "error", [ROLL, "coefficientRollingFriction -0.068", "must be >= 0"]),
    ({"mur": "high"}, "error", ["Expected floating point parameter"]),
    ({"mur": 68}, "warning", [ROLL, "coefficientRollingFriction 68", "above 1"]),
], ids=["stopLimit-missing", "stopLimit-number", "stopLimit-word", "mu_r-negative", "mu_r-word",
        "mu_r-times-1000"])
def test_rolling_keyword(tmp_path, variables, outcome, fragments):
    run = run_deck("in.incline", tmp_path, dict(variables, settle=10, nsteps=10), expect_ok=False)
    check(run, outcome, fragments)


def run_edited(tmp_path, deck, variables, edits):
    def edit(text):
        for e in edits:
            text = e(text)
        return text
    return run_deck(deck, tmp_path, variables, expect_ok=False, edit=edit)


def check(run, outcome, fragments):
    """outcome 'error': exit 1 with an ERROR line holding every fragment; 'warning': a WARNING
    line holding them, and then either a clean end or a named ERROR of its consequence (a net
    of tiny or light particles fails the bonds' time step check). A signal (a negative or
    above-128 exit) fails either way."""
    assert 0 <= run.returncode < 128, f"ended by a signal ({run.returncode}):\n{run.output[-2000:]}"
    tag = "ERROR" if outcome == "error" else "WARNING"
    lines = " ".join(line for line in run.output.splitlines() if line.startswith(tag))
    if outcome == "error":
        assert run.returncode == 1, run.output[-2000:]
    else:
        assert run.returncode == 0 or (run.returncode == 1 and "\nERROR" in run.output), run.output[-2000:]
    for fragment in fragments:
        assert fragment in lines, f"{fragment!r} not in {tag} lines: {lines or run.output[-2000:]}"


def test_one_particle_net(tmp_path):
    run = run_edited(tmp_path, "in.net_gravity", {"nsteps": 10, "every": 10},
                     [set_keyword("net", "width", 1, ["0.001"]), set_keyword("net", "height", 1, ["0.001"])])
    check(run, "error", [W, "width 0.001 and height 0.001 m holds 1 particle(s) and no wire segment"])


def test_wirenet_after_read_restart(tmp_path):
    # as stock create_atoms: a named error, not the segmentation fault it once was
    run_deck("in.net_gravity", tmp_path, {"nsteps": 10, "every": 10, "restart": 1})
    deck = (conftest.DECKS / "in.net_gravity_restart").read_text()
    again = ("fix net all wirenet type 1 origin -0.15 -0.15 0 normal 0 0 1 up 0 1 0 width 0.3 "
             "height 0.3 mesh 0.075 spacing 0.015 diameter 0.01 density 7650 anchor all\n")
    assert "read_restart    restart.net\n" in deck
    (tmp_path / "in.again").write_text(deck.replace("read_restart    restart.net\n",
                                                    "read_restart    restart.net\n" + again))
    proc = subprocess.run([conftest.lmp_auto_path(), "-in", "in.again", "-var", "nsteps", "10",
                                    "-var", "every", "10", "-log", "none"], cwd=tmp_path,
                                   capture_output=True, text=True, errors="replace", timeout=300)
    check(conftest.Run(proc, ""), "error", [W, "cannot create the net after read_restart"])
