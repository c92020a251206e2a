#!/usr/bin/env python3
"""A progress line for a barrier run in progress: the simulated time of the whole case (settling
and flow), P so far and the wall time left for the whole case, estimated from the rate of
the last minute (the cost of a step changes as the deposit grows). LIGGGHTS's own cpuremain
counts only the current run command; this reads the run's files instead, so the full screen
output can go to a file meanwhile.

Reads <out>/run.json (t_end_s) and the last row of <out>/timeseries.csv (time_s, P_percent),
every --every seconds, until the process --pid ends. On a terminal the line is rewritten in
place; otherwise (a log, CI) a line is printed every --log-every seconds. With -var rest_v the
run may end before t_end, so the time left is an upper bound then.

Example (cases/demo/run.sh does this):
  lmp_auto -in cases/demo/in.barrier > cases/demo/output/screen.txt &
  flexnet progress cases/demo/output --pid $!
"""
import os
import sys
import time
from pathlib import Path

from flexnet.plotting import command_line, guarded
from flexnet.run_description import load

WINDOW_S = 60.0


def last_row(timeseries):
    """(time_s, P_percent) of the last whole row of a timeseries.csv (a row being written is
    not whole yet), or None when there is none."""
    try:
        with open(timeseries, "rb") as handle:
            handle.seek(0, os.SEEK_END)
            handle.seek(max(0, handle.tell() - 4096))
            text = handle.read().decode(errors="replace")
    except OSError:
        return None
    lines = text.split("\n")[:-1]  # what follows the last newline is not a whole row
    for row in reversed(lines):
        words = row.split(",")
        try:
            return float(words[0]), float(words[1])
        except (ValueError, IndexError):
            continue
    return None


def time_left(samples, t_end):
    """Wall seconds left to simulated time t_end from samples [(wall_s, sim_s), ...] (oldest
    first): the rate over the last WINDOW_S wall seconds (or all samples if fewer); None
    until the simulated time has moved."""
    if len(samples) < 2:
        return None
    wall_now, sim_now = samples[-1]
    start = next((s for s in samples if wall_now - s[0] <= WINDOW_S), samples[0])
    if start is samples[-1]:
        start = samples[-2]
    d_wall, d_sim = wall_now - start[0], sim_now - start[1]
    if d_sim <= 0.0 or d_wall <= 0.0:
        return None
    return max(0.0, t_end - sim_now) * d_wall / d_sim


def clock(seconds):
    """h:mm:ss or m:ss."""
    seconds = int(round(seconds))
    h, rest = divmod(seconds, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m}:{s:02d}"


def line(sim_s, t_end, p_percent, left_s, t_settle=None):
    """The progress line: simulated time of the whole case, its share, P, time left."""
    phase = ""
    if t_settle is not None:
        phase = " settling" if sim_s < t_settle else " flow"
    left = "estimating" if left_s is None else f"about {clock(left_s)} left"
    return (f"t = {sim_s:6.3f} of {t_end:g} s ({100.0 * sim_s / t_end:5.1f} %{phase}), "
            f"P = {p_percent:5.2f} %, {left}")


def alive(pid):
    """Whether process pid still runs (an ended child that is not yet reaped does not)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return True
    return state != "Z"


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("out", type=Path, help="the run's output folder")
    parser.add_argument("--pid", type=int, required=True, help="the run's process (lmp_auto or mpirun)")
    parser.add_argument("--every", type=float, default=2.0, help="seconds between looks (default 2)")
    parser.add_argument("--log-every", type=float, default=30.0,
                        help="seconds between lines when not on a terminal (default 30)")
    args = parser.parse_args(argv)
    tty = sys.stderr.isatty()
    samples, last_print, shown = [], 0.0, ""
    description = None
    while alive(args.pid):
        time.sleep(args.every)
        if description is None:
            try:
                description = load(args.out / "run.json")
            except (FileNotFoundError, ValueError):
                continue
        row = last_row(args.out / "timeseries.csv")
        if row is None:
            continue
        now = time.monotonic()
        if not samples or row[0] != samples[-1][1]:
            samples.append((now, row[0]))
        text = line(row[0], description["t_end_s"], row[1],
                    time_left(samples, description["t_end_s"]), description.get("t_settle_s"))
        if tty:
            sys.stderr.write("\r" + text.ljust(len(shown)))
            sys.stderr.flush()
            shown = text
        elif now - last_print >= args.log_every:
            print(text, file=sys.stderr, flush=True)
            last_print = now
    if tty and shown:
        sys.stderr.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
