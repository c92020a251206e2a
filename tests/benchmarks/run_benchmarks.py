#!/usr/bin/env python3
"""Benchmarks of liggghts-flexnet on this machine (not timed tests: they print figures).

Each benchmark runs LIGGGHTS decks from tests/benchmarks/decks/ through lmp_auto and reads
LIGGGHTS's own timer (the "Loop time of T on P procs for N steps" line of the timed run).
Compared runs alternate (a b a b ..., five of each) and a share is the median of the pairwise
ratios, so that it holds when the machine's speed drifts. Results go to
tests/benchmarks/output/ (git-ignored) as a CSV and a Markdown table.

  net   the flexible net's cost (decks/in.net_cost): step time of a 35,700-sphere dense flow
        with and without the paper's full-scale net (3485 particles, 3835 bonds) on 1 and 2
        ranks, and the bonds' cost per bond and step from the net alone at rest, bonded and
        not.
"""
import argparse
import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
DECKS = HERE / "decks"
LOOP = re.compile(r"^Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def parse_loop_times(log_text):
    """Every run's (seconds, procs, steps, atoms) from a LIGGGHTS log, in order."""
    runs = []
    for line in log_text.splitlines():
        match = LOOP.match(line)
        if match:
            runs.append((float(match.group(1)), int(match.group(2)), int(match.group(3)),
                         int(match.group(4))))
    return runs


def mpirun_prefix(nprocs):
    if nprocs == 1:
        return []
    cmd = ["mpirun", "-np", str(nprocs)]
    if os.geteuid() == 0:
        cmd.append("--allow-run-as-root")
    return cmd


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


def run_once(exe, deck, variables, nprocs, workdir):
    """Runs a deck once; returns the last run's (seconds, steps, atoms)."""
    cmd = mpirun_prefix(nprocs) + [exe, "-in", str(DECKS / deck), "-log", "log.lammps"]
    for key, value in variables.items():
        cmd += ["-var", key, str(value)]
    proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, errors="replace")
    log = (Path(workdir) / "log.lammps").read_text(errors="replace")
    runs = parse_loop_times(log)
    if proc.returncode != 0 or not runs:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{proc.stdout[-2000:]}{proc.stderr[-2000:]}")
    seconds, _, steps, atoms = runs[-1]
    return seconds, steps, atoms


def net_cost_figures(pairs, nbonds):
    """Derived figures of the 'net' benchmark. pairs[("flow", nprocs)] = (flow s/step,
    flow + net s/step, median ratio); pairs[("net", 1)] = (unbonded net s/step, bonded net
    s/step, median ratio)."""
    rows = []
    for (case, nprocs), (t_a, t_b, ratio) in sorted(pairs.items()):
        if case == "flow":
            rows += [{"figure": f"flow step time, {nprocs} rank(s)", "value": t_a * 1e3, "unit": "ms"},
                     {"figure": f"flow + net step time, {nprocs} rank(s)", "value": t_b * 1e3,
                      "unit": "ms"},
                     {"figure": f"net's share of the flow's step, {nprocs} rank(s)",
                      "value": 100.0 * (ratio - 1.0), "unit": "%"}]
        elif case == "net":
            rows.append({"figure": f"bond cost per bond and step, {nprocs} rank(s)",
                         "value": (t_b - t_a) / nbonds * 1e9, "unit": "ns"})
    return rows


def bench_net(exe, quick):
    flow_steps, net_steps, repeat = (100, 1000, 1) if quick else (300, 5000, 5)
    pairs = {}
    for nprocs in (1, 2):
        t_a, t_b, ratio, atoms = run_pairs(exe, "in.net_cost", {"net": 0, "nsteps": flow_steps},
                                           {"net": 1, "nsteps": flow_steps}, nprocs, repeat)
        pairs[("flow", nprocs)] = (t_a, t_b, ratio)
        print(f"  flow {atoms['a']} atoms / with net {atoms['b']} atoms, {nprocs} rank(s): "
              f"{t_a * 1e3:.4f} / {t_b * 1e3:.4f} ms/step, ratio {ratio:.4f}", flush=True)
    # the net alone at rest (no gravity), unbonded and bonded: the difference is the bonds' cost
    t_a, t_b, ratio, atoms = run_pairs(
        exe, "in.net_cost", {"flow": 0, "g": 0, "bonds": 0, "nsteps": net_steps},
        {"flow": 0, "g": 0, "bonds": 1, "nsteps": net_steps}, 1, repeat)
    pairs[("net", 1)] = (t_a, t_b, ratio)
    print(f"  net {atoms['a']} atoms, unbonded / bonded, 1 rank: {t_a * 1e6:.2f} / "
          f"{t_b * 1e6:.2f} us/step", flush=True)
    return net_cost_figures(pairs, nbonds=3835)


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
    parser.add_argument("benchmarks", nargs="*", default=["net"], choices=["net"],
                        help="which benchmarks to run (default: all)")
    parser.add_argument("--exe", default=os.environ.get("LMP_AUTO") or shutil.which("lmp_auto"),
                        help="the lmp_auto to time (default: $LMP_AUTO, else lmp_auto on PATH)")
    parser.add_argument("--quick", action="store_true", help="fewer steps (a smoke run)")
    parser.add_argument("--outdir", type=Path, default=HERE / "output",
                        help="where the CSV and Markdown tables go")
    args = parser.parse_args(argv)
    if not args.exe:
        parser.error("lmp_auto not found: build it (bash tests/run.sh) or pass --exe")
    args.exe = str(Path(args.exe).resolve())
    for name in args.benchmarks:
        print(f"benchmark {name}:", flush=True)
        rows = {"net": bench_net}[name](args.exe, args.quick)
        print(write_outputs(name, rows, args.outdir))
    return 0


if __name__ == "__main__":
    sys.exit(main())
