"""src_plugin/setup.sh keeps its contract (written at its top) on a machine that lacks the
packages: scripts capture its standard output as the Python to use (cases/demo/run.sh,
cases/rolling/run.sh, cases/demo/stiffness_study.sh), so it must be exactly one line, the path
of a Python that imports pandas and matplotlib, while progress goes to standard error and the
commands' own output to the log. Stand-ins for dpkg-query (every package missing) and apt-get
(records its arguments, installs nothing) come first on PATH, so this runs the fresh-machine
path on a machine that has everything. The build is a full one in a folder of its own, with
-Werror for this package's sources (FLEXNET_WERROR): our code builds without a warning."""
import os
import shutil
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SETUP = ROOT / "src_plugin" / "setup.sh"


def stand_ins(folder):
    """dpkg-query says no package is installed; apt-get and sudo record their arguments."""
    folder.mkdir(parents=True)
    calls = folder / "calls.txt"
    scripts = {
        "dpkg-query": "#!/bin/sh\necho \"dpkg-query: no packages found matching $*\" >&2\nexit 1\n",
        "apt-get": f"#!/bin/sh\necho \"apt-get $*\" >> {calls}\necho 'Reading package lists...'\n",
        "sudo": f"#!/bin/sh\necho \"sudo $*\" >> {calls}\nexec \"$@\"\n",
    }
    for name, text in scripts.items():
        path = folder / name
        path.write_text(text)
        path.chmod(0o755)
    return calls


def run_setup(tmp_path, extra_env, args=()):
    bin_dir = tmp_path / "stand_ins"
    calls = stand_ins(bin_dir)
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ['PATH']}",
               FLEXNET_BUILD_DIR=str(tmp_path / "build"), FLEXNET_VENV=str(tmp_path / "venv"),
               PYTHONUSERBASE=str(tmp_path / "userbase"))
    env.update(extra_env)
    proc = subprocess.run(["bash", str(SETUP), *args], capture_output=True, text=True, env=env, timeout=1500)
    return proc, calls


def test_fresh_machine_prints_only_the_python(tmp_path):
    proc, calls = run_setup(tmp_path, {"FLEXNET_CMAKE_ARGS": "-DFLEXNET_WERROR=ON"})
    assert proc.returncode == 0, proc.stderr[-3000:]
    lines = proc.stdout.splitlines()
    assert len(lines) == 1 and proc.stdout.endswith("\n"), repr(proc.stdout)
    python = lines[0]
    check = subprocess.run([python, "-c", "import pandas, matplotlib"], capture_output=True, text=True)
    assert check.returncode == 0, f"{python}: {check.stderr}"
    # the packages were asked for, and everything on standard error is the set-up's own words
    asked = calls.read_text()
    for package in ("liggghts", "libliggghts-dev", "python3-pandas", "python3-matplotlib", "python3-scipy",
                    "openmpi-bin"):
        assert package in asked, asked
    err = proc.stderr.splitlines()
    assert err and all(line.startswith("setup: ") for line in err), proc.stderr
    for step in ("setup: installing", "setup: configuring", "setup: building", "setup: installed"):
        assert any(line.startswith(step) for line in err), proc.stderr
    assert len(err) <= 8, proc.stderr
    # the compiler's output is in the log, and with -Werror it holds no warning
    log = (tmp_path / "build" / "setup.log").read_text()
    assert "-Werror" in (tmp_path / "build" / "CMakeFiles").joinpath(
        "lmp_auto.dir", "flags.make").read_text()
    assert "warning:" not in log, [line for line in log.splitlines() if "warning:" in line][:5]
    # lmp_auto, the flexnet command and the Python are the checkout's own environment's: the
    # Python imports this checkout's package from anywhere, and nothing outside changed (no
    # .pth in the user's or the system's site-packages)
    venv = tmp_path / "venv"
    assert python == str(venv / "bin" / "python")
    assert (venv / "bin" / "lmp_auto").exists()
    check = subprocess.run([python, "-c", "import flexnet.decks, flexnet.paper; print(flexnet.decks.ROOT, len(flexnet.paper.TABLE5))"],
                           capture_output=True, text=True, cwd="/")
    assert check.stdout.split() == [str(ROOT), "8"], check.stderr
    listing = subprocess.run([str(venv / "bin" / "flexnet"), "--help"], capture_output=True, text=True, cwd="/")
    assert listing.returncode == 0 and "sweep" in listing.stdout, listing.stderr
    assert not list((tmp_path / "userbase").rglob("*.pth"))
    system_site = subprocess.run(["/usr/bin/python3", "-c", "import site; print(site.getsitepackages()[0])"],
                                 capture_output=True, text=True).stdout.strip()
    assert not (Path(system_site) / "liggghts_flexnet.pth").exists()


def test_failure_says_where_the_log_is(tmp_path):
    proc, _ = run_setup(tmp_path, {"FLEXNET_CMAKE_ARGS": f"-DLIGGGHTS_INCLUDE_DIR={tmp_path}/nowhere"})
    assert proc.returncode != 0
    assert proc.stdout == "", repr(proc.stdout)
    log = tmp_path / "build" / "setup.log"
    assert f"setup: the whole log: {log}" in proc.stderr, proc.stderr
    assert "LIGGGHTS headers not found" in proc.stderr, proc.stderr   # the log's tail is shown
    assert "setup: configuring failed" in proc.stderr, proc.stderr


def test_extras_only_with_the_commands_that_need_them(tmp_path):
    # the first command installs what the build and the postprocessing need; ParaView, ffmpeg,
    # Slurm and the layout checkers come with --with (an lmp_auto built already: no build)
    exe = os.environ.get("LMP_AUTO") or shutil.which("lmp_auto")
    extras = {"paraview", "xvfb", "ffmpeg", "slurm-wlm", "munge", "clang-format", "python3-pyflakes"}
    proc, calls = run_setup(tmp_path / "plain", {"FLEXNET_LMP_AUTO": exe})
    assert proc.returncode == 0, proc.stderr
    asked = set(calls.read_text().split())
    assert "python3-pandas" in asked and not asked & extras, asked & extras
    proc, calls = run_setup(tmp_path / "film", {"FLEXNET_LMP_AUTO": exe}, ["--with", "film,cluster"])
    assert proc.returncode == 0, proc.stderr
    asked = set(calls.read_text().split())
    assert asked & extras == {"ffmpeg", "slurm-wlm", "munge"}, asked & extras
    assert "setup: installing ffmpeg (--with film: films;" in proc.stderr, proc.stderr
    proc, _ = run_setup(tmp_path / "bad", {"FLEXNET_LMP_AUTO": exe}, ["--with", "movies"])
    assert proc.returncode == 2 and "--with movies: no such group" in proc.stderr, proc.stderr
