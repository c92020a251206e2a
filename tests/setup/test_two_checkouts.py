"""Two checkouts on one machine stay apart (issue 42): two copies of this working tree are set up
one after the other (src_plugin/setup.sh, packages not installed, linking the lmp_auto the
suite built instead of building again), and the second's set-up changes nothing of the first.
Each one's environment imports its own package; each one's flexnet command and its old script
name, run with the system's Python from anywhere, run a tiny sweep of its own decks (the second
copy's deck prints a line of its own at its end) into its own output folder; and neither set-up wrote a
.pth file into the user's or the system's site-packages."""
import os
import shutil
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
EXE = os.environ.get("LMP_AUTO") or shutil.which("lmp_auto")
# test_kill_and_resume.py's tiny sweep, one case, 0.2 s of flow
TINY = [("width", "0.3"), ("net_h", "0.3"), ("mass", "8"), ("x_net", "2.2"), ("t_settle", "0.1"),
        ("t_flow", "0.2"), ("snap_every", "0"), ("rest_v", "0")]
MARK = "this deck is the second checkout's"


def copy_working_tree(target):
    """The files git tracks or would (not those it ignores), as they are in the working tree."""
    names = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=ROOT, capture_output=True, check=True).stdout
    for name in filter(None, names.decode().split("\0")):
        source = ROOT / name
        if source.is_file():
            (target / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(source, target / name)


def set_up(checkout, home):
    env = dict(os.environ, FLEXNET_NO_APT="1", FLEXNET_LMP_AUTO=EXE, PYTHONUSERBASE=str(home))
    for name in ("FLEXNET_VENV", "FLEXNET_PREFIX", "FLEXNET_BUILD_DIR"):
        env.pop(name, None)
    proc = subprocess.run(["bash", str(checkout / "src_plugin" / "setup.sh")], capture_output=True, text=True,
                          env=env, timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout == f"{checkout}/.venv/bin/python\n", proc.stdout
    return proc.stdout.strip()


def sweep(command, summary, cwd):
    args = [*command, "1-3", "--np", "1", "--seeds", "1000003", "--every", "1", "--summary", str(summary)]
    for key, value in TINY:
        args += ["--var", key, value]
    proc = subprocess.run(args, capture_output=True, text=True, timeout=600, cwd=cwd,
                          env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"})
    assert proc.returncode == 0, proc.stderr[-2000:]


def test_two_checkouts_each_run_their_own_package_and_decks(tmp_path):
    home = tmp_path / "userbase"
    first, second = tmp_path / "first", tmp_path / "second"
    for checkout in (first, second):
        copy_working_tree(checkout)
    deck = second / "cases" / "parametric" / "in.1-3"
    deck.write_text(deck.read_text() + f'print "{MARK}"\n')   # after the run, in its log
    pythons = [set_up(first, home), set_up(second, home)]
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    for checkout, python in zip((first, second), pythons):
        root = subprocess.run([python, "-c", "import flexnet.decks; print(flexnet.decks.ROOT)"], capture_output=True,
                              text=True, cwd=elsewhere)
        assert root.stdout.strip() == str(checkout), root.stderr
        # the environment holds the package and nothing else of postprocess/
        plain = subprocess.run([python, "-c", "import barrier_plots"], capture_output=True, text=True, cwd=elsewhere)
        assert plain.returncode != 0
    # each checkout's flexnet command, then its old script name with the system's Python
    for checkout in (first, second):
        sweep([str(checkout / ".venv" / "bin" / "flexnet"), "sweep"], elsewhere / f"{checkout.name}_a.csv", elsewhere)
        sweep(["/usr/bin/python3", str(checkout / "cases" / "parametric" / "run_sweep.py")],
              elsewhere / f"{checkout.name}_b.csv", elsewhere)
    for checkout in (first, second):
        log = (checkout / "cases" / "parametric" / "output" / "1-3_seed1000003" / "log.liggghts").read_text()
        assert (MARK in log) == (checkout == second)
    assert not list(home.rglob("*.pth"))
    system_site = subprocess.run(["/usr/bin/python3", "-c", "import site; print(site.getsitepackages()[0])"],
                                 capture_output=True, text=True).stdout.strip()
    assert not (Path(system_site) / "liggghts_flexnet.pth").exists()
