"""src_plugin/setup.sh keeps its contract (written at its top) on a machine that lacks the
packages: scripts capture its standard output as the Python to use (cases/demo/run.sh,
cases/rolling/run.sh, cases/demo/stiffness_study.sh), so it must be exactly one line, the path
of a Python that imports pandas and matplotlib, while progress goes to standard error and the
commands' own output to the log. Stand-ins for dpkg-query (every package missing) and apt-get
(records its arguments, installs nothing) come first on PATH, so this runs the fresh-machine
path on a machine that has everything. The build is a full one in a folder of its own, with
-Werror for this package's sources (FLEXNET_WERROR): our code builds without a warning."""
import os
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SETUP = ROOT / "src_plugin" / "setup.sh"


def stand_ins(folder):
    """dpkg-query says no package is installed; apt-get and sudo record their arguments."""
    folder.mkdir()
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


def run_setup(tmp_path, extra_env):
    bin_dir = tmp_path / "stand_ins"
    calls = stand_ins(bin_dir)
    env = dict(os.environ, PATH=f"{bin_dir}:{os.environ['PATH']}",
               FLEXNET_BUILD_DIR=str(tmp_path / "build"), FLEXNET_PREFIX=str(tmp_path / "prefix"),
               PYTHONUSERBASE=str(tmp_path / "userbase"))
    env.update(extra_env)
    proc = subprocess.run(["bash", str(SETUP)], capture_output=True, text=True, env=env, timeout=1500)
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
    exe = tmp_path / "prefix" / "bin" / "lmp_auto"
    assert exe.exists()
    # with a prefix of its own the Python modules go to the user's site-packages: a driver
    # run from anywhere imports the package, and nothing else on the machine changed
    pth = list((tmp_path / "userbase").glob("lib/python3*/site-packages/liggghts_flexnet.pth"))
    assert len(pth) == 1 and pth[0].read_text().strip() == str(SETUP.parents[1] / "postprocess")
    env = dict(os.environ, PYTHONUSERBASE=str(tmp_path / "userbase"))
    check = subprocess.run([python, "-c", "import flexnet.paper; print(len(flexnet.paper.TABLE5))"],
                           capture_output=True, text=True, cwd="/", env=env)
    assert check.stdout.strip() == "8", check.stderr


def test_failure_says_where_the_log_is(tmp_path):
    proc, _ = run_setup(tmp_path, {"FLEXNET_CMAKE_ARGS": f"-DLIGGGHTS_INCLUDE_DIR={tmp_path}/nowhere"})
    assert proc.returncode != 0
    assert proc.stdout == "", repr(proc.stdout)
    log = tmp_path / "build" / "setup.log"
    assert f"setup: the whole log: {log}" in proc.stderr, proc.stderr
    assert "LIGGGHTS headers not found" in proc.stderr, proc.stderr   # the log's tail is shown
    assert "setup: configuring failed" in proc.stderr, proc.stderr
