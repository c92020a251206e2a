"""postprocess/flexnet, the package the drivers share: the mpirun prefix and -var arguments,
LIGGGHTS's loop timer read from a log, a deck's variables as LIGGGHTS sets them, Student's t
intervals against textbook values and a sample worked by hand, the paper's tables against the
case decks that reproduce them; that every script is a thin wrapper of a command of its own
checkout's package, and the flexnet command."""
import math
import os
import re
import subprocess
import sys

import pytest

from flexnet import paper, runs, stats
from flexnet.decks import ROOT, deck_variables

LOG = """Setting up run ...
Loop time of 0.25 on 1 procs for 200 steps with 35700 atoms, finish time Sun Dec 13 2026
Pair  time (%) = 0.1 (40)
Loop time of 1.5e+00 on 2 procs for 500 steps with 39185 atoms, finish time Sun Dec 13 2026
"""


def test_loop_times_reads_every_run():
    assert runs.loop_times(LOG) == [(0.25, 1, 200, 35700), (1.5, 2, 500, 39185)]
    assert runs.loop_times("no timer here\n") == []


def test_mpirun_prefix_and_var_arguments():
    assert runs.mpirun_prefix(1) == []
    two = runs.mpirun_prefix(2, oversubscribe=True)
    assert two[:6] == ["mpirun", "-np", "2", "--bind-to", "none", "--oversubscribe"]
    assert ("--allow-run-as-root" in two) == (os.geteuid() == 0)
    assert runs.var_args({"mu_s": 0.6, "out": "a b"}) == ["-var", "mu_s", "0.6", "-var", "out", "a b"]
    assert runs.deck_command("lmp_auto", "in.x", [("seed", 7)]) == ["lmp_auto", "-in", "in.x", "-var", "seed", "7"]


def test_deck_variables_take_the_command_line_first(tmp_path):
    (tmp_path / "in.inner").write_text("variable a index 9\nvariable c index 3   # a comment\n")
    (tmp_path / "in.outer").write_text(f"variable a index 1\ninclude {tmp_path}/in.inner\nvariable b index 2\n")
    values = deck_variables(tmp_path / "in.outer", [("b", "5")])
    assert (values["a"], values["b"], values["c"]) == ("1", "5", "3")


def test_t_quantiles_are_the_textbook_values():
    # two-sided 95 %: 12.706 (1 dof), 2.776 (4), 2.262 (9), 1.960 (infinite)
    for dof, t in ((1, 12.706), (4, 2.776), (9, 2.262), (math.inf, 1.960)):
        assert stats.t_quantile(dof) == pytest.approx(t, abs=5e-4)
    with pytest.raises(ValueError):
        stats.t_quantile(0)


def test_mean_interval_by_hand():
    # 1, 2, 3: mean 2, s = 1, half-width t(2) / sqrt(3) = 4.303 / 1.732 = 2.484
    mean, low, high = stats.mean_interval([1.0, 2.0, 3.0])
    assert mean == 2.0 and high - mean == pytest.approx(4.3027 / math.sqrt(3.0), rel=1e-4)
    assert mean - low == pytest.approx(high - mean)
    assert math.isnan(stats.mean_interval([5.0])[1])


@pytest.mark.parametrize("case", paper.TABLE5, ids=lambda c: c.case)
def test_table5_is_what_the_case_decks_run(case):
    values = deck_variables(ROOT / "cases/parametric" / f"in.{case.case}")
    assert float(values["phi_deg"]) == case.phi_deg
    assert float(values["mesh"]) == pytest.approx(case.mesh_mm / 1e3)
    assert int(values["rigid"]) == case.rigid
    # the set calibrated to the case's angle where there is one (phi30), else Table 1's pair
    if values["material"].startswith("phi"):
        assert float(values["phi_deg"]) == float(values["material"][3:])
    else:
        pair = {p.phi_deg: p for p in paper.TABLE1}[case.phi_deg]
        assert (float(values["mu_s"]), float(values["mu_r"])) == (pair.mu_s, pair.mu_r)


# scripts that are not wrappers: a ParaView script (pvbatch's own Python) and the decks' helper
# that LIGGGHTS runs with the first python3 on PATH (no package of ours, no guard)
NOT_WRAPPERS = {"postprocess/paraview_scene.py", "calibration/make_tube.py"}


def scripts():
    """Every Python file outside the package and the tests, by its path from the root."""
    found = [p for folder in ("postprocess", "cases", "calibration", "src_plugin") for p in (ROOT / folder).rglob("*.py")]
    return {str(p.relative_to(ROOT)): p for p in found if "flexnet" not in p.relative_to(ROOT).parts}


def test_every_script_is_a_thin_wrapper_of_its_checkouts_package():
    # issue 42: the code is postprocess/flexnet, and an old script name only runs one of its
    # commands, from the checkout the script is in (its own postprocess/ first on sys.path),
    # so that no script imports another and no checkout runs another checkout's code
    for name, path in scripts().items():
        if name in NOT_WRAPPERS:
            continue
        text = path.read_text()
        assert len(text.splitlines()) <= 12, name
        assert "from flexnet.launch import run" in text and "sys.exit(run(" in text, name
        depth = len(path.relative_to(ROOT).parts) - 1
        own = ("Path(__file__).resolve().parent)" if depth == 1 and path.parent.name == "postprocess" else
               f'Path(__file__).resolve().parents[{depth}] / "postprocess")')
        assert f"sys.path.insert(0, str({own})" in text, name


def test_no_module_of_the_package_edits_sys_path():
    edit = re.compile(r"sys\.path\.(insert|append)\(")
    offenders = [p.name for p in (ROOT / "postprocess" / "flexnet").glob("*.py") if edit.search(p.read_text())]
    assert offenders == []


def test_every_command_is_a_module_of_the_package_with_a_main():
    from flexnet import cli
    for name, (module, what) in cli.COMMANDS.items():
        text = (ROOT / "postprocess" / "flexnet" / f"{module}.py").read_text()
        assert "\ndef main(argv=None):" in text and what, name
    wrapped = {re.search(r'sys\.exit\(run\("(\w+)"\)\)', p.read_text()).group(1)
               for name, p in scripts().items() if name not in NOT_WRAPPERS}
    assert wrapped <= {module for module, _ in cli.COMMANDS.values()}


def test_flexnet_command_lists_and_runs_its_sub_commands(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "postprocess"))
    listing = subprocess.run([sys.executable, "-m", "flexnet", "--help"], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert listing.returncode == 0
    from flexnet import cli
    for name in cli.COMMANDS:
        assert f"\n  {name} " in listing.stdout, name
    sweep = subprocess.run([sys.executable, "-m", "flexnet", "sweep", "--help"], capture_output=True, text=True, env=env,
                           cwd=tmp_path)
    assert sweep.returncode == 0 and sweep.stdout.startswith("usage: flexnet sweep"), sweep.stdout[:200]
    wrong = subprocess.run([sys.executable, "-m", "flexnet", "sweeep"], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert wrong.returncode == 2 and wrong.stderr.count("\n") == 1 and "sweeep" in wrong.stderr


def test_a_python_without_pandas_gets_one_line(tmp_path):
    # a stand-in pandas that cannot be imported, first on the path: the command names what is
    # missing and the Debian package, in one line, and no traceback
    (tmp_path / "pandas").mkdir()
    (tmp_path / "pandas" / "__init__.py").write_text("raise ModuleNotFoundError('no pandas here', name='pandas')\n")
    env = dict(os.environ, PYTHONPATH=f"{tmp_path}:{ROOT / 'postprocess'}")
    proc = subprocess.run([sys.executable, str(ROOT / "postprocess" / "barrier_plots.py"), "x.csv", "--out-dir", "y"],
                          capture_output=True, text=True, env=env, cwd=tmp_path)
    assert proc.returncode == 1 and proc.stderr.count("\n") == 1, proc.stderr
    assert "cannot import pandas" in proc.stderr and "python3-pandas" in proc.stderr
    assert not (tmp_path / "y").exists()


@pytest.mark.parametrize("variables, expected", [((), ("phi30", "0.6", "0.125", "30", "0.4")),
                                                 ((("material", "paper19"),),
                                                  ("paper19", "0.233", "0.068", "19", "0.488")),
                                                 ((("material", "paper35"), ("mu_s", "0.5")),
                                                  ("paper35", "0.5", "0.1", "35", "0.488"))])
def test_deck_variables_read_the_material_set(variables, expected):
    # cases/common/in.materials picks its set by a jump to the set's label; a -var wins over it
    values = deck_variables(ROOT / "cases/full_scale/in.barrier", variables)
    assert (values["material"], values["mu_s"], values["mu_r"], values["phi_deg"], values["mu_sc"]) == expected


def test_deck_variables_stop_at_an_unknown_set():
    # LIGGGHTS stops at a jump to a label the file lacks; reading on would give the first set's
    # values under the unknown name (this once gave a pile "phi35" the friction of paper19)
    with pytest.raises(ValueError, match="no label phi99"):
        deck_variables(ROOT / "cases/full_scale/in.barrier", [("material", "phi99")])


def test_welch_difference_by_hand():
    # means 2 and 5, sd 1 and sqrt(2), 3 and 2 values: se sqrt(1/3 + 1), dof 1.6842
    diff, se, dof, low, high = stats.welch_difference(2.0, 1.0, 3, 5.0, math.sqrt(2.0), 2)
    assert diff == 3.0 and se == pytest.approx(math.sqrt(4.0 / 3.0))
    assert dof == pytest.approx((4.0 / 3.0) ** 2 / ((1.0 / 3.0) ** 2 / 2 + 1.0))
    assert high - diff == pytest.approx(stats.t_quantile(dof) * se) and diff - low == pytest.approx(high - diff)
