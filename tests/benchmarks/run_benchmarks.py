#!/usr/bin/env python3
"""Benchmarks of liggghts-flexnet on this machine (not timed tests: they print figures).

Each benchmark runs LIGGGHTS decks from tests/benchmarks/decks/ through lmp_auto and reads
LIGGGHTS's own timer (the "Loop time of T on P procs for N steps" line of the timed run).
Compared runs alternate (a b a b ..., five of each) and a share is the median of the pairwise
ratios, so that it holds when the machine's speed drifts. Results go to
tests/benchmarks/output/ (git-ignored) as a CSV and a Markdown table.

  net      the flexible net's cost (decks/in.net_cost): step time of a 35,700-sphere dense
           flow with and without the paper's full-scale net (3485 particles, 3835 bonds) on 1
           and 2 ranks, and the bonds' cost per bond and step from the net alone at rest,
           bonded and not; once with the softened wire of the old decks in one step, once
           with steel wires sub-stepped (10 sub-steps at dt = 5e-6 s).
  rolling  the package's rolling model (cdt/own, Eq. 3) against stock LIGGGHTS's cdt on the
           same flow and binary: step times, and, when valgrind is installed (Debian package
           valgrind), the instructions executed per step (callgrind), a count that the
           machine's noise does not move.
  contacts the package's contact loop (pair_style gran ... contact_loop flexnet) against LIGGGHTS's
           (contact_loop stock), same binary, a deck switch: LIGGGHTS's "Pair time" of a piece
           of the demo (10,000 steps from t = 0.6 s, its 611 grains settling in the tank, from
           a restart file the benchmark makes first) and, from --restart, of the full-scale
           case (2000 steps), the two loops in turn on 1 rank; the speed-up
           of the pair loop and its cost per contact (the contacts counted at four points of
           the piece by a separate run with the contact output on).
  cases    the barrier decks: the demo run whole on 1 and 2 ranks (wall time, particle-steps
           per second, speed-up), and, from a restart file of the full-scale case in its flow
           (--restart), a piece of its run on 1 and 2 ranks: particle-steps per second, the
           speed-up, the wall time to solution with the default settings (its steps at the
           deck's dt times the measured 2-rank step time), with the previous default dt
           (1e-5 s) and with the paper's (Table 4: dt = 1.71e-7 s, every step a bond step),
           each extrapolated the same way from a piece run at that step. The piece is the
           flow before it reaches the net; the impact and the deposit cost more per step, so
           this extrapolation is a lower bound. With --full-log, the log of a whole run of
           the full-scale deck at its defaults on 2 ranks, its measured loop time is
           reported too, settling and flow apart (the time to solution itself).
  neighbours the neighbour lists' skin and bin size (cases/common/in.barrier_case: skin,
           bin_factor): 1000 steps of the full-scale case from --restart on 1 rank with each
           setting in turn: loop, pair-loop and neighbour-list time per step (LIGGGHTS's
           timers), builds, neighbour pairs, and the loop time over the default setting's.
"""
import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from flexnet import paper
from flexnet.decks import deck_variables
from flexnet.runs import loop_times, mpirun_prefix, var_args

HERE = Path(__file__).resolve().parent
DECKS = HERE / "decks"


def run_pairs(exe, deck, a, b, nprocs, repeat):
    """Runs the variable sets a and b in turn, a b a b ..., `repeat` times each; returns the
    median seconds per step of each and the median of the pairwise ratios b/a, which holds
    when the machine's speed drifts."""
    ta, tb, ratios, atoms = [], [], [], {}
    for _ in range(repeat):
        for variables, times, key in ((a, ta, "a"), (b, tb, "b")):
            with tempfile.TemporaryDirectory() as work:
                seconds, steps, atoms[key] = run_once(exe, deck, variables, nprocs, work)
            times.append(seconds / steps)
        ratios.append(tb[-1] / ta[-1])
    return median(ta), median(tb), median(ratios), atoms


def median(values):
    ordered = sorted(values)
    mid = len(ordered) // 2
    return ordered[mid] if len(ordered) % 2 else 0.5 * (ordered[mid - 1] + ordered[mid])


def run_lmp(exe, args, variables, nprocs, cwd, log):
    """Runs lmp_auto with args and -var settings in cwd; returns the loop times read from the
    log file [(seconds, procs, steps, atoms), ...] and the wall time (s)."""
    runs, wall, _ = run_lmp_log(exe, args, variables, nprocs, cwd, log)
    return runs, wall


def run_lmp_log(exe, args, variables, nprocs, cwd, log):
    """run_lmp, and the log's text."""
    cmd = mpirun_prefix(nprocs) + [exe] + list(args) + var_args(variables)
    start = time.monotonic()
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, errors="replace")
    wall = time.monotonic() - start
    log = Path(log)
    text = log.read_text(errors="replace") if log.exists() else ""
    runs = loop_times(text)
    if proc.returncode != 0 or not runs:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")
    return runs, wall, text


def run_once(exe, deck, variables, nprocs, workdir):
    """Runs a benchmark deck once; returns the last run's (seconds, steps, atoms)."""
    runs, _ = run_lmp(exe, ["-in", str(DECKS / deck), "-log", "log.lammps"], variables, nprocs,
                      workdir, Path(workdir) / "log.lammps")
    seconds, _, steps, atoms = runs[-1]
    return seconds, steps, atoms


NET_VARIANTS = {
    # label: deck variables of the net, sub-steps per step
    "softened wire, one step": ({"Ewire": 2e9, "Gwire": 0.8e9, "nsub": 0}, 1),
    # a fixed count, so that the figures compare with the calls before the fix's exact critical
    # step (at dt 5e-6 s auto now gives 8)
    "steel wire, 10 sub-steps": ({"Ewire": 200e9, "Gwire": 80e9, "nsub": 10}, 10),
}


def net_cost_figures(pairs, nbonds, label="", nsub=1):
    """Derived figures of the 'net' benchmark. pairs[("flow", nprocs)] = (flow s/step,
    flow + net s/step, median ratio); pairs[("net", 1)] = (unbonded net s/step, bonded net
    s/step, median ratio); nsub bond evaluations per step."""
    rows = []
    tag = f" ({label})" if label else ""
    for (case, nprocs), (t_a, t_b, ratio) in sorted(pairs.items()):
        if case == "flow":
            rows += [{"figure": f"flow step time, {nprocs} rank(s)", "value": t_a * 1e3, "unit": "ms"},
                     {"figure": f"flow + net step time{tag}, {nprocs} rank(s)", "value": t_b * 1e3,
                      "unit": "ms"},
                     {"figure": f"net's share of the flow's step{tag}, {nprocs} rank(s)",
                      "value": 100.0 * (ratio - 1.0), "unit": "%"}]
        elif case == "net":
            per_step = (t_b - t_a) / nbonds
            rows.append({"figure": f"bond cost per bond and step{tag}, {nprocs} rank(s)",
                         "value": per_step * 1e9, "unit": "ns"})
            if nsub > 1:
                rows.append({"figure": f"bond cost per bond and sub-step{tag}, {nprocs} rank(s)",
                             "value": per_step / nsub * 1e9, "unit": "ns"})
    return rows


def bench_net(exe, quick, repeat=5):
    flow_steps, net_steps = (100, 1000) if quick else (300, 5000)
    repeat = 1 if quick else repeat
    rows = []
    for label, (net_vars, nsub) in NET_VARIANTS.items():
        pairs = {}
        for nprocs in (1, 2):
            t_a, t_b, ratio, atoms = run_pairs(exe, "in.net_cost", {"net": 0, "nsteps": flow_steps},
                                               dict(net_vars, net=1, nsteps=flow_steps), nprocs, repeat)
            pairs[("flow", nprocs)] = (t_a, t_b, ratio)
            print(f"  {label}: flow {atoms['a']} atoms / with net {atoms['b']} atoms, {nprocs} "
                  f"rank(s): {t_a * 1e3:.4f} / {t_b * 1e3:.4f} ms/step, ratio {ratio:.4f}", flush=True)
        # the net alone at rest (no gravity), unbonded and bonded: the difference is the bonds' cost
        t_a, t_b, ratio, atoms = run_pairs(
            exe, "in.net_cost", dict(net_vars, flow=0, g=0, bonds=0, nsteps=net_steps),
            dict(net_vars, flow=0, g=0, bonds=1, nsteps=net_steps), 1, repeat)
        pairs[("net", 1)] = (t_a, t_b, ratio)
        print(f"  {label}: net {atoms['a']} atoms, unbonded / bonded, 1 rank: {t_a * 1e6:.2f} / "
              f"{t_b * 1e6:.2f} us/step", flush=True)
        rows += net_cost_figures(pairs, nbonds=3835, label=label, nsub=nsub)
    return rows


CALLGRIND_TOTAL = re.compile(r"^totals:\s+(\d+)", re.M)


def callgrind_total(text):
    """The instructions executed (the 'totals:' line of a callgrind output file)."""
    match = CALLGRIND_TOTAL.search(text)
    if not match:
        raise ValueError("no 'totals:' line in the callgrind output")
    return int(match.group(1))


def instructions_per_step(short, long, steps_short, steps_long):
    """Instructions per step from two runs of one deck that differ only in their step count,
    so that start-up, set-up and the warm-up cancel."""
    return (long - short) / (steps_long - steps_short)


def count_instructions(exe, deck, variables):
    """Instructions executed by one lmp_auto run under callgrind."""
    with tempfile.TemporaryDirectory() as work:
        out = Path(work) / "callgrind.out"
        cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", exe, "-in",
               str(DECKS / deck), "-log", "none", "-screen", "none"] + var_args(variables)
        proc = subprocess.run(cmd, cwd=work, capture_output=True, text=True, errors="replace")
        if proc.returncode != 0 or not out.exists():
            raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stderr[-2000:]}")
        return callgrind_total(out.read_text(errors="replace"))


def rolling_instructions(exe, quick):
    """Instructions per step of the flow with stock cdt and with cdt/own."""
    lengths = (10, 30) if quick else (50, 150)
    per_step = {}
    for model in ("cdt", "cdt/own"):
        counts = [count_instructions(exe, "in.net_cost", {"net": 0, "rolling": model, "warmup": 20,
                                                          "nsteps": n}) for n in lengths]
        per_step[model] = instructions_per_step(counts[0], counts[1], *lengths)
    print(f"  instructions per step: cdt {per_step['cdt']:.4g}, cdt/own {per_step['cdt/own']:.4g}",
          flush=True)
    return [{"figure": "instructions per step, stock cdt, 1 rank(s)", "value": per_step["cdt"], "unit": "1"},
            {"figure": "instructions per step, cdt/own (Eq. 3), 1 rank(s)", "value": per_step["cdt/own"],
             "unit": "1"},
            {"figure": "cdt/own more instructions per step than cdt by",
             "value": 100.0 * (per_step["cdt/own"] / per_step["cdt"] - 1.0), "unit": "%"}]


def bench_rolling(exe, quick, repeat=5):
    steps = 100 if quick else 300
    repeat = 1 if quick else repeat
    t_a, t_b, ratio, atoms = run_pairs(exe, "in.net_cost", {"net": 0, "rolling": "cdt", "nsteps": steps},
                                       {"net": 0, "rolling": "cdt/own", "nsteps": steps}, 1, repeat)
    print(f"  flow {atoms['a']} atoms, 1 rank: cdt {t_a * 1e3:.4f} / cdt/own {t_b * 1e3:.4f} ms/step, "
          f"ratio {ratio:.4f}", flush=True)
    rows = [{"figure": "flow step time, stock cdt, 1 rank(s)", "value": t_a * 1e3, "unit": "ms"},
            {"figure": "flow step time, cdt/own (Eq. 3), 1 rank(s)", "value": t_b * 1e3, "unit": "ms"},
            {"figure": "cdt/own slower than cdt by", "value": 100.0 * (ratio - 1.0), "unit": "%"}]
    if shutil.which("valgrind"):
        rows += rolling_instructions(exe, quick)
    else:
        print("  instructions per step: skipped (valgrind not installed: apt-get install valgrind)",
              flush=True)
    return rows


ROOT = HERE.parents[1]
PAPER_DT = paper.TABLE4["dt_s"]
PREVIOUS_DT = 1e-5              # the barrier decks' step until 2026-12-18 (5e-6 s until 2026-12-13)


def particle_steps(runs):
    """Particle-steps per second over the runs [(seconds, procs, steps, atoms), ...]."""
    return sum(steps * atoms for _, _, steps, atoms in runs) / sum(t for t, _, _, _ in runs)


def run_case(exe, deck, variables, nprocs):
    """Runs a barrier deck from the repository root into a temporary output folder; returns
    its loop times [(seconds, procs, steps, atoms), ...] and its wall time (s)."""
    with tempfile.TemporaryDirectory() as out:
        return run_lmp(exe, ["-in", deck, "-var", "out", out], variables, nprocs, ROOT,
                       Path(out, "log.liggghts"))


def case_figures(name, per_rank):
    """per_rank[nprocs] = (loop times, wall s): particle-steps per second and speed-up."""
    rows = []
    for nprocs, (runs, wall) in sorted(per_rank.items()):
        rows.append({"figure": f"{name}: particle-steps per second, {nprocs} rank(s)",
                     "value": particle_steps(runs), "unit": "1/s"})
    if 1 in per_rank and 2 in per_rank:
        rows.append({"figure": f"{name}: speed-up on 2 ranks", "value":
                     particle_steps(per_rank[2][0]) / particle_steps(per_rank[1][0]), "unit": "x"})
    return rows


def time_to_solution(seconds_per_step, dt, total_time):
    """Wall time (h) of a run of total_time (s) at step dt and the measured cost per step."""
    return math.ceil(total_time / dt) * seconds_per_step / 3600.0


def whole_run_figures(log_text, settle_steps, total_steps):
    """The measured time to solution from the log of a whole full-scale run: its loop times
    summed (h), and the settling's and the flow's apart, the runs split at settle_steps.
    Raises ValueError unless the log's runs add up to total_steps on 2 ranks."""
    runs = loop_times(log_text)
    steps = sum(r[2] for r in runs)
    if not runs or steps != total_steps or any(r[1] != 2 for r in runs):
        raise ValueError(f"not a whole 2-rank run of {total_steps} steps: runs {runs}")
    settle, done = 0.0, 0
    for seconds, _, n, _ in runs:
        if done < settle_steps:
            settle += seconds
        done += n
    total = sum(r[0] for r in runs)
    label = "full scale, whole run at the defaults (log given), 2 ranks"
    return [{"figure": f"{label}: wall time to solution (loop time)", "value": total / 3600.0, "unit": "h"},
            {"figure": f"{label}: settling in the tank", "value": settle / 60.0, "unit": "min"},
            {"figure": f"{label}: flow after the door", "value": (total - settle) / 60.0, "unit": "min"}]


def bench_cases(exe, quick, restart=None, full_log=None):
    rows = []
    demo = {} if quick else {n: run_case(exe, "cases/demo/in.barrier", {"snap_every": 0}, n) for n in (1, 2)}
    for nprocs, (runs, wall) in sorted(demo.items()):
        rows.append({"figure": f"demo: wall time, {nprocs} rank(s)", "value": wall / 60.0, "unit": "min"})
        print(f"  demo, {nprocs} rank(s): {wall:.1f} s", flush=True)
    rows += case_figures("demo", demo)
    if restart is None:
        print("  full scale: skipped (give --restart with a restart file of its flow)", flush=True)
        return rows
    steps = 200 if quick else 2000
    resumed = {"resume": 1, "restart_file": str(Path(restart).resolve()), "run_steps": steps,
               "out_every": 10 * steps, "thermo_every": 10 * steps, "snap_every": 0,
               "restart_every": 100 * steps}
    full = {n: run_case(exe, "cases/full_scale/in.barrier", resumed, n) for n in (1, 2)}
    rows += case_figures("full scale (from the restart file)", full)
    per_step = {n: runs[-1][0] / runs[-1][2] for n, (runs, _) in full.items()}
    for nprocs, value in sorted(per_step.items()):
        print(f"  full scale, {nprocs} rank(s): {value * 1e3:.3f} ms/step", flush=True)
    # the deck's defaults: its step, settling and flow (s)
    deck = deck_variables(ROOT / "cases/full_scale/in.barrier")
    dt, settle, flow = (float(deck[key]) for key in ("dt", "t_settle", "t_flow"))
    total_time = settle + flow
    rows.append({"figure": f"full scale: wall time to solution, defaults (dt {dt:g} s), 2 ranks, "
                           "extrapolated from the piece (a lower bound)",
                 "value": time_to_solution(per_step[2], dt, total_time), "unit": "h"})
    if dt != PREVIOUS_DT:
        # t_settle 0: at another step the restart file's step count would fall inside the
        # settling and the deck would close the door again on the flowing grains
        before = run_case(exe, "cases/full_scale/in.barrier",
                          dict(resumed, dt=PREVIOUS_DT, t_settle=0), 2)[0]
        rows.append({"figure": f"full scale: wall time to solution, the previous default dt "
                               f"{PREVIOUS_DT:g} s, 2 ranks",
                     "value": time_to_solution(before[-1][0] / before[-1][2], PREVIOUS_DT,
                                               total_time), "unit": "h"})
    # the same state at the paper's step, the door long gone as above
    paper = run_case(exe, "cases/full_scale/in.barrier",
                     dict(resumed, dt=PAPER_DT, n_sub=1, t_settle=0), 2)[0]
    paper_step = paper[-1][0] / paper[-1][2]
    rows.append({"figure": "full scale: wall time to solution, the paper's dt 1.71e-7 s in one step, 2 ranks",
                 "value": time_to_solution(paper_step, PAPER_DT, total_time), "unit": "h"})
    if full_log is not None:
        # the deck's step counts (in.barrier_run: n_settle, n_end)
        settle_steps = math.ceil(settle / dt)
        rows += whole_run_figures(Path(full_log).read_text(errors="replace"), settle_steps,
                                  settle_steps + math.ceil(flow / dt))
    return rows


TIMER = re.compile(r"^(Pair|Neigh|Comm|Outpt|Other)\s+time \(%\) = ([0-9.eE+-]+)", re.M)
BUILDS = re.compile(r"^Neighbor list builds = (\d+)", re.M)
NEIGHBOURS = re.compile(r"^Total # of neighbors = (\d+)", re.M)


def pair_seconds(log_text):
    """LIGGGHTS's "Pair time" of the log's last run (s)."""
    found = [value for name, value in TIMER.findall(log_text) if name == "Pair"]
    if not found:
        raise ValueError("no Pair time in the log")
    return float(found[-1])


def last_run_breakdown(log_text):
    """LIGGGHTS's timer breakdown of the log's last run: {Pair, Neigh, Comm, Outpt, Other: s},
    with its neighbour-list builds and the neighbour pairs at its end."""
    runs = loop_times(log_text)
    if not runs:
        raise ValueError("no run in the log")
    tail = log_text[log_text.rindex("Loop time of"):]
    parts = dict((name, float(value)) for name, value in TIMER.findall(tail))
    builds, pairs = BUILDS.findall(tail), NEIGHBOURS.findall(tail)
    if len(parts) != 5 or not builds or not pairs:
        raise ValueError("the log's last run has no timer breakdown or neighbour statistics")
    return dict(parts, loop=runs[-1][0], steps=runs[-1][2], builds=int(builds[-1]), pairs=int(pairs[-1]))


# skin (m) and bin_factor (bins over the lists' reach: 0 LIGGGHTS's default, half its cutoff)
# of cases/common/in.barrier_case; the first is the decks' default, the others compare with it
NEIGHBOUR_VARIANTS = ((0.01, 0), (0.01, 1), (0.015, 1), (0.02, 1))


def full_scale_piece(restart, steps):
    """Deck variables of a piece of the full-scale case from a restart file of its flow:
    `steps` steps in one run command (rest_v 0: the flow in pieces that end at rest prints no
    timer breakdown), outputs and restart files too rare to cost anything."""
    return {"resume": 1, "restart_file": str(Path(restart).resolve()), "rest_v": 0, "run_steps": steps,
            "out_every": 10 * steps, "thermo_every": 10 * steps, "snap_every": 0, "restart_every": 100 * steps}


def bench_neighbours(exe, quick, repeat=5, restart=None):
    """The full-scale deck from a restart file of its flow, 1 rank, with each neighbour-list
    setting of NEIGHBOUR_VARIANTS in turn (a b c d a b c d ...): per step the loop's, the
    pair loop's and the neighbour lists' time (medians), the builds, the neighbour pairs, and
    the loop time over the default's (median of the per-round ratios)."""
    if restart is None:
        raise ValueError("neighbours: give --restart with a restart file of the full-scale flow")
    steps = 200 if quick else 1000
    repeat = 1 if quick else repeat
    variables = full_scale_piece(restart, steps)
    found = {variant: [] for variant in NEIGHBOUR_VARIANTS}
    for _ in range(repeat):
        for skin, factor in NEIGHBOUR_VARIANTS:
            with tempfile.TemporaryDirectory() as out:
                _, _, text = run_lmp_log(exe, ["-in", "cases/full_scale/in.barrier", "-var", "out", out],
                                         dict(variables, skin=skin, bin_factor=factor), 1, ROOT,
                                         Path(out, "log.liggghts"))
            found[(skin, factor)].append(last_run_breakdown(text))
    return neighbour_figures(found)


def neighbour_figures(found):
    """Rows of bench_neighbours from {(skin, bin_factor): [last_run_breakdown, ...]}, the first
    setting the reference of the ratios (its runs and the others' paired by round)."""
    variants = list(found)
    reference = found[variants[0]]
    rows = []
    for skin, factor in variants:
        runs = found[(skin, factor)]
        name = f"skin {skin:g} m, bins {'LIGGGHTS default' if factor == 0 else f'{factor:g} x reach'}"
        per_step = {part: median([r[part] / r["steps"] for r in runs]) for part in ("loop", "Pair", "Neigh")}
        ratio = median([r["loop"] / r["steps"] / (q["loop"] / q["steps"]) for r, q in zip(runs, reference)])
        rows += [{"figure": f"{name}: loop time per step, 1 rank", "value": per_step["loop"] * 1e3, "unit": "ms"},
                 {"figure": f"{name}: pair loop (Pair) per step", "value": per_step["Pair"] * 1e3, "unit": "ms"},
                 {"figure": f"{name}: neighbour lists (Neigh) per step", "value": per_step["Neigh"] * 1e3, "unit": "ms"},
                 {"figure": f"{name}: neighbour-list builds per 1000 steps",
                  "value": 1000 * median([r["builds"] / r["steps"] for r in runs]), "unit": "-"},
                 {"figure": f"{name}: neighbour pairs at the end", "value": median([r["pairs"] for r in runs]),
                  "unit": "-"},
                 {"figure": f"{name}: loop time over the default's (median of {len(runs)} rounds)",
                  "value": ratio, "unit": "x"}]
    return rows


def count_contacts(exe, deck, variables, steps):
    """Mean number of contacts between particles at four points of the piece: the rows of the
    contact output (compute pair/gran/local) written every steps/4 steps."""
    with tempfile.TemporaryDirectory() as out:
        run_lmp(exe, ["-in", deck, "-var", "out", out], dict(variables, contacts_every=steps // 4), 1, ROOT,
                Path(out, "log.liggghts"))
        counts = []
        for path in sorted(Path(out).glob("contacts.*.local")):
            lines = path.read_text().splitlines()
            at = lines.index(next(line for line in lines if line.startswith("ITEM: NUMBER OF ENTRIES")))
            counts.append(int(lines[at + 1]))
    return sum(counts[-4:]) / len(counts[-4:])


def bench_contacts(exe, quick, repeat=5, restart=None):
    steps = 400 if quick else 2000
    repeat = 1 if quick else repeat
    with tempfile.TemporaryDirectory() as work:
        # the demo's grains settling in the tank at t = 0.6 s (0.3 s with --quick), at 1e-5 s with
        # the net's forces held (as both loops can run it)
        settled = Path(work, "settled")
        demo = {"dt": 1e-5, "net_coupling": "held"}
        run_lmp(exe, ["-in", "cases/demo/in.barrier", "-var", "out", str(settled)],
                dict(demo, run_steps=30000 if quick else 60000, snap_every=0, thermo_every=60000), 1, ROOT,
                settled / "log.liggghts")
        pieces = {"demo, grains settling in the tank": (
            "cases/demo/in.barrier", {**demo, "resume": 1, "restart_file": str(settled / "restart.end"),
                                      "run_steps": 5 * steps, "out_every": 1000, "thermo_every": 5 * steps,
                                      "snap_every": 0, "restart_every": 100 * steps})}
        if restart is not None:
            pieces["full scale, from the restart file"] = ("cases/full_scale/in.barrier",
                                                           full_scale_piece(restart, steps))
        else:
            print("  full scale: skipped (give --restart with a restart file of its flow)", flush=True)
        return contact_loop_figures(exe, pieces, repeat)


def contact_loop_figures(exe, pieces, repeat):
    rows = []
    for name, (deck, variables) in pieces.items():
        times = {"stock": [], "flexnet": []}
        ratios = []
        for _ in range(repeat):
            for loop in ("stock", "flexnet"):
                with tempfile.TemporaryDirectory() as out:
                    runs, _, text = run_lmp_log(exe, ["-in", deck, "-var", "out", out],
                                                dict(variables, contact_loop=loop), 1, ROOT, Path(out, "log.liggghts"))
                times[loop].append(pair_seconds(text) / runs[-1][2])
            ratios.append(times["stock"][-1] / times["flexnet"][-1])
        contacts = count_contacts(exe, deck, dict(variables, contact_loop="stock"), variables["run_steps"])
        stock, own = median(times["stock"]), median(times["flexnet"])
        print(f"  {name}: {contacts:.0f} contacts, pair loop stock {stock * 1e3:.4f} / own {own * 1e3:.4f} ms/step, "
              f"speed-up {median(ratios):.3f}", flush=True)
        rows += [{"figure": f"{name}: contacts between particles (mean of 4 counts)", "value": contacts, "unit": "-"},
                 {"figure": f"{name}: LIGGGHTS's pair loop, per contact, 1 rank", "value": stock / contacts * 1e9,
                  "unit": "ns"},
                 {"figure": f"{name}: own pair loop, per contact, 1 rank", "value": own / contacts * 1e9, "unit": "ns"},
                 {"figure": f"{name}: own loop's speed-up (median of {repeat} pairs)", "value": median(ratios),
                  "unit": "x"}]
    return rows


def write_outputs(name, rows, outdir):
    outdir.mkdir(parents=True, exist_ok=True)
    with open(outdir / f"{name}.csv", "w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=["figure", "value", "unit"])
        writer.writeheader()
        writer.writerows(rows)
    lines = ["| figure | value | unit |", "|---|---:|---|"]
    lines += [f"| {r['figure']} | {r['value']:.4g} | {r['unit']} |" for r in rows]
    (outdir / f"{name}.md").write_text("\n".join(lines) + "\n")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("benchmarks", nargs="*", default=["net", "rolling", "contacts", "cases"],
                        choices=["net", "rolling", "contacts", "cases", "neighbours"],
                        help="which benchmarks to run (default: net, rolling, contacts, cases)")
    parser.add_argument("--restart", type=Path,
                        help="cases, contacts, neighbours: a restart file of cases/full_scale/in.barrier in its flow")
    parser.add_argument("--full-log", type=Path,
                        help="cases: log.liggghts of a whole run of cases/full_scale/in.barrier at its "
                             "defaults on 2 ranks (its loop time is the measured time to solution)")
    parser.add_argument("--exe", default=os.environ.get("LMP_AUTO") or shutil.which("lmp_auto"),
                        help="the lmp_auto to time (default: $LMP_AUTO, else lmp_auto on PATH)")
    parser.add_argument("--quick", action="store_true", help="fewer steps (a smoke run)")
    parser.add_argument("--repeat", type=int, default=5, help="net, rolling, contacts, neighbours: rounds of runs (default 5)")
    parser.add_argument("--outdir", type=Path, default=HERE / "output",
                        help="where the CSV and Markdown tables go")
    args = parser.parse_args(argv)
    if not args.exe:
        parser.error("lmp_auto not found: build it (bash tests/run.sh) or pass --exe")
    args.exe = str(Path(args.exe).resolve())
    for name in args.benchmarks:
        print(f"benchmark {name}:", flush=True)
        if name == "cases":
            rows = bench_cases(args.exe, args.quick, args.restart, args.full_log)
        elif name == "contacts":
            rows = bench_contacts(args.exe, args.quick, args.repeat, args.restart)
        elif name == "neighbours":
            rows = bench_neighbours(args.exe, args.quick, args.repeat, args.restart)
        else:
            rows = {"net": bench_net, "rolling": bench_rolling}[name](args.exe, args.quick, args.repeat)
        print(write_outputs(name, rows, args.outdir))
    return 0


if __name__ == "__main__":
    sys.exit(main())
