"""Running lmp_auto: the mpirun prefix, the -var arguments, a deck run into its output folder,
what its LIGGGHTS log says (loop times, an early end at rest), and the bookkeeping of long runs
done in pieces (their restart files, their wall time, progress lines).

The shell scripts take the mpirun prefix from here too:
  python3 -m flexnet.runs mpirun-prefix 2      # prints: mpirun -np 2 [--allow-run-as-root]
"""
import os
import re
import subprocess
import sys
import time
from pathlib import Path

from flexnet import files
from flexnet.decks import ROOT

LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", re.M)
# what cases/common/in.barrier_run prints when a run with -var rest_v ends its flow early: the
# printed line, which starts with it and a number; the log also echoes the deck's if command
# that holds the same words, once per piece of the flow, long before the flow ends
REST_MARK = "flow ended at rest at t = "
REST_LINE = re.compile(r"^" + re.escape(REST_MARK) + r"[0-9]", re.M)
RESTART_FILES = ("restart.end", "restart.a", "restart.b")
WALL_FILE = "wall.csv"  # the runner's record of each call's wall time, per run


def default_exe():
    """The lmp_auto a runner starts unless told (--exe): the one src_plugin/setup.sh put in this
    checkout's environment (.venv/bin/lmp_auto, or $FLEXNET_VENV's), else lmp_auto on PATH."""
    own = Path(os.environ.get("FLEXNET_VENV", ROOT / ".venv")) / "bin" / "lmp_auto"
    return str(own) if own.exists() else "lmp_auto"


def default_np():
    """The MPI ranks per run of every runner unless told (--np): all the cores, for a runner
    that runs one deck at a time (run_sweep shares them among the runs it runs at once)."""
    return os.cpu_count() or 1


def mpirun_prefix(nprocs, oversubscribe=False):
    """The words before lmp_auto for nprocs MPI ranks (none for one); as root Open MPI needs
    --allow-run-as-root, and oversubscribe lets tests run more ranks than cores. Never bound
    to cores: Open MPI binds each job's ranks to the cores from the first one on, so two runs
    started side by side (run_sweep --jobs) would share the first cores and leave the rest idle."""
    if nprocs <= 1:
        return []
    cmd = ["mpirun", "-np", str(nprocs), "--bind-to", "none"]
    if oversubscribe:
        cmd.append("--oversubscribe")
    if os.geteuid() == 0:
        cmd.append("--allow-run-as-root")
    return cmd


def var_args(variables):
    """lmp_auto's -var NAME VALUE arguments for deck variables (a dict or pairs)."""
    items = variables.items() if hasattr(variables, "items") else variables
    return [word for key, value in items for word in ("-var", key, str(value))]


def deck_command(exe, deck, variables=(), nprocs=1):
    """The command line that runs a deck with these variables on nprocs ranks."""
    return mpirun_prefix(nprocs) + [str(exe), "-in", str(deck)] + var_args(variables)


DONE = "run.done"   # written into a run's folder once lmp_auto has ended without an error


def run_deck(exe, deck, out, variables=(), nprocs=1):
    """Runs a deck from the repository root into the folder out (its -var out, relative to the
    root), the screen output in out/screen.txt, and once it has ended well out/run.done (its
    wall time); returns the wall time (s), or raises naming the command and the screen file."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    items = list(variables.items() if hasattr(variables, "items") else variables)
    cmd = deck_command(exe, deck, [("out", os.path.relpath(out, ROOT))] + items, nprocs)
    start = time.time()
    with open(out / "screen.txt", "w") as screen:
        proc = subprocess.run(cmd, cwd=ROOT, stdout=screen, stderr=subprocess.STDOUT)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed; see {out / 'screen.txt'}")
    wall = time.time() - start
    files.write_text(out / DONE, f"{wall:.1f} s\n")
    return wall


def loop_times(log_text):
    """Every run command's (seconds, procs, steps, atoms) of a LIGGGHTS log, in order."""
    return [(float(s), int(p), int(n), int(a)) for s, p, n, a in LOOP.findall(log_text)]


def seed_folder(name, seed):
    """The folder name of one grain seed's run of a case or setting, <name>_seed<seed>; the
    name alone for a run at its deck's own seed (seed None, or NaN in a summary written
    before runs had seeds)."""
    if seed is None or seed != seed:
        return name
    return f"{name}_seed{int(seed)}"


def ended_at_rest(out):
    """True if the run's log says that its flow ended early, the grains at rest (rest_v > 0)."""
    log = Path(out) / "log.liggghts"
    return log.exists() and REST_LINE.search(log.read_text(errors="replace")) is not None


def resume_file(out):
    """The newest restart file of a run (None if it has none)."""
    files = [Path(out) / name for name in RESTART_FILES if (Path(out) / name).exists()]
    return max(files, key=lambda f: f.stat().st_mtime) if files else None


def resume_variables(out, root=ROOT):
    """The deck variables that continue a run from its newest restart file (its path relative
    to root, the repository's, where the runners start lmp_auto)."""
    return [("resume", "1"), ("restart_file", os.path.relpath(resume_file(out), root))]


RESUME_FILE = "resumes.csv"


def restart_step(path):
    """The step a LIGGGHTS 3.8 restart file was written at, read from its header: flagged
    records, VERSION (a string), SMALLINT, TAGINT, BIGINT (ints), UNITS (a string), then
    NTIMESTEP (a 64-bit int; LAMMPS's write_restart.cpp, flags 0 to 5); None if the file cannot
    tell (another layout, or not a restart file)."""
    import struct
    try:
        data = Path(path).read_bytes()[:4096]
        offset = 0
        while offset + 8 <= len(data):
            flag, = struct.unpack_from("<i", data, offset)
            offset += 4
            if flag in (VERSION_FLAG, UNITS_FLAG):
                length, = struct.unpack_from("<i", data, offset)
                offset += 4 + length
            elif flag in (1, 2, 3):
                offset += 4
            elif flag == NTIMESTEP_FLAG:
                step, = struct.unpack_from("<q", data, offset)
                return step if step >= 0 else None
            else:
                return None
    except (OSError, struct.error):
        return None
    return None


# LAMMPS's restart-file flags (write_restart.cpp): VERSION 0, SMALLINT 1, TAGINT 2, BIGINT 3,
# UNITS 4, NTIMESTEP 5
VERSION_FLAG, UNITS_FLAG, NTIMESTEP_FLAG = 0, 4, 5


def record_resume(out, restart_file):
    """Appends to the run's resumes.csv that a call continues it from restart_file, and the step
    that file holds (empty when it cannot be read)."""
    step = restart_step(restart_file)
    path = Path(out) / RESUME_FILE
    new = not path.exists()
    with open(path, "a") as f:
        if new:
            f.write("restart_file,step\n")
        f.write(f"{Path(restart_file).name},{'' if step is None else step}\n")


def resumes(out):
    """(how many times the run was continued from a restart file, the steps it continued
    from, as text 'step step ...')."""
    path = Path(out) / RESUME_FILE
    if not path.exists():
        return 0, ""
    rows = [line.split(",") for line in path.read_text().splitlines()[1:] if line.strip()]
    return len(rows), " ".join(row[1] if len(row) > 1 and row[1] else "?" for row in rows)


def record_wall(out, call, elapsed):
    """Appends this call's wall time so far to the run's wall.csv (one row per record, which
    run_sweep makes every WALL_EVERY s and at the call's end; a call is named by its start
    time), so that a piece killed mid-run still counts."""
    with open(Path(out) / WALL_FILE, "a") as f:
        f.write(f"{call:.0f},{elapsed:.1f}\n")


def wall_seconds(out):
    """Wall time (s) of a run: the sum over the runner's calls of each one's last wall.csv
    entry; for a run without wall.csv (run by hand or by Slurm) the sum of the loop times of
    its (possibly appended) LIGGGHTS log, which leaves out setup and any piece killed before
    its end (LIGGGHTS writes the line when a run command ends)."""
    wall, log = Path(out) / WALL_FILE, Path(out) / "log.liggghts"
    if wall.exists():
        calls = {}
        for line in wall.read_text().split():
            call, elapsed = line.split(",")
            calls[call] = max(calls.get(call, 0.0), float(elapsed))
        return sum(calls.values())
    if not log.exists():
        return 0.0
    return sum(seconds for seconds, _, _, _ in loop_times(log.read_text(errors="replace")))


# the estimate of the time left uses the simulated time per wall second of this last stretch of
# wall time: a case slows down once the flow loads the net and the deposit grows
RATE_WINDOW = 900.0


def recent_rate(samples, window=RATE_WINDOW):
    """Simulated seconds per wall second over the last `window` wall seconds of samples, a
    list of (wall s, simulated s) in time order (NaN while there are fewer than two)."""
    if len(samples) < 2:
        return float("nan")
    wall_now, t_now = samples[-1]
    wall_then, t_then = next((w, t) for w, t in samples if w >= wall_now - window)
    if wall_then == wall_now:
        wall_then, t_then = samples[-2]
    return (t_now - t_then) / (wall_now - wall_then)


def progress_line(name, t_now, t_stop, p_now, elapsed, rate):
    """'name: t = .. of .. s, P = .. %, .. min so far, about .. min left' (the estimate from
    the rate, simulated seconds per wall second; none without a positive rate)."""
    text = f"{name}: t = {t_now:.2f} of {t_stop:.2f} s, P = {p_now:.2f} %, {elapsed / 60:.1f} min so far"
    if rate > 0:
        text += f", about {(t_stop - t_now) / rate / 60:.0f} min left"
    return text


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) == 2 and argv[0] == "mpirun-prefix" and argv[1].isdigit():
        print(" ".join(mpirun_prefix(int(argv[1]))))
        return 0
    print("usage: python3 -m flexnet.runs mpirun-prefix NPROCS", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
