#!/usr/bin/env python3
"""Runs the calibration suite (or a part of it), skipping runs that are already done, and
writes calibration/summary.md and calibration/summary.csv: each calibrated quantity, the
paper's value, ours, the spread over seeds, and the decks and seeds that gave it.

Parts:
  sand_pile   the conical sand-pile test (Section 3.1) for the four (mu_r, mu_s) pairs of
              Table 1, each with several seeds; measured with postprocess/repose_angle.py.

Run from the repository root:
  /usr/bin/python3 calibration/run_calibration.py sand_pile --seeds 2 --np 2
  /usr/bin/python3 calibration/run_calibration.py sand_pile --var ampl 1.0 --var lift_v 0.05
Each run goes to calibration/<part>/output/<case>_seed<seed>[_<var><value>...]/; a run whose
result file exists is not run again unless --redo is given. --var settings (deck variables)
apply to every run and are named in the summary.
"""
import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "postprocess"))
import repose_angle  # noqa: E402
from grading import read_dump  # noqa: E402

# Table 1 of the paper: (mu_r, mu_s) and the angle of repose the paper's piles gave
TABLE1 = [(0.068, 0.233, 19.0), (0.068, 0.364, 24.0), (0.068, 0.6, 30.0), (0.1, 0.8, 35.0)]
# silhouette bins of the side view (m): below the smallest real-size grain (37 mm)
SILHOUETTE_BIN = 0.03
# insertion seeds (primes > 10000), one per repetition
SEEDS = [15485863, 32452867, 49979693, 67867979, 86028157]


def mpirun(nprocs):
    if nprocs <= 1:
        return []
    cmd = ["mpirun", "-np", str(nprocs)]
    if os.geteuid() == 0:
        cmd.append("--allow-run-as-root")
    return cmd


def run_deck(exe, deck, out, variables, nprocs):
    """Runs a deck from the repository root into `out`; returns the wall time (s)."""
    out.mkdir(parents=True, exist_ok=True)
    cmd = mpirun(nprocs) + [exe, "-in", deck, "-var", "out", str(out.relative_to(ROOT))]
    for key, value in variables.items():
        cmd += ["-var", key, str(value)]
    start = time.time()
    with open(out / "screen.txt", "w") as screen:
        proc = subprocess.run(cmd, cwd=ROOT, stdout=screen, stderr=subprocess.STDOUT)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed; see {out / 'screen.txt'}")
    return time.time() - start


def sand_pile(exe, seeds, nprocs, redo, settings):
    """Rows of the sand-pile part: one per Table 1 pair, with mean and spread over seeds."""
    deck = "calibration/sand_pile/in.sand_pile"
    tag = "".join(f"_{key}{value}" for key, value in settings)
    label = " ".join(f"{key}={value}" for key, value in settings)
    rows, runs = [], []
    for mu_r, mu_s, paper in TABLE1:
        angles = []
        for seed in SEEDS[:seeds]:
            out = ROOT / "calibration/sand_pile/output" / f"mur{mu_r}_mus{mu_s}_seed{seed}{tag}"
            dump = out / "pile.dump"
            if redo or not dump.exists():
                print(f"sand pile: mu_r {mu_r}, mu_s {mu_s}, seed {seed} ...", flush=True)
                variables = dict(settings)
                variables.update({"mu_r": mu_r, "mu_s": mu_s, "seed": seed})
                wall = run_deck(exe, deck, out, variables, nprocs)
                print(f"  done in {wall:.0f} s", flush=True)
            else:
                print(f"sand pile: mu_r {mu_r}, mu_s {mu_s}, seed {seed}: done before", flush=True)
            result = repose_angle.repose_angles(read_dump(dump), bin_width=SILHOUETTE_BIN)
            result.update({"mu_r": mu_r, "mu_s": mu_s, "seed": seed, "settings": label})
            runs.append(result)
            angles.append(result["repose_deg"])
        series = pd.Series(angles)
        rows.append({"quantity": f"angle of repose, mu_r {mu_r}, mu_s {mu_s} (deg)",
                     "paper": paper, "ours": series.mean(),
                     "spread": series.std() if len(series) > 1 else float("nan"),
                     "runs": len(series), "deck": f"{deck} {label}".strip(),
                     "seeds": " ".join(str(s) for s in SEEDS[:seeds])})
    angles = ROOT / "calibration/sand_pile/angles.csv"
    previous = pd.read_csv(angles) if angles.exists() else pd.DataFrame()
    if not previous.empty and "settings" in previous:
        previous = previous[previous["settings"].fillna("") != label]
    pd.concat([previous, pd.DataFrame(runs)], ignore_index=True).to_csv(angles, index=False)
    return rows


def write_summary(rows, nprocs):
    """Writes summary.csv and summary.md: these rows, plus earlier rows of other decks or
    settings (a row is identified by its quantity and deck)."""
    table = pd.DataFrame(rows)
    path = ROOT / "calibration/summary.csv"
    if path.exists():
        earlier = pd.read_csv(path)
        keys = set(zip(table["quantity"], table["deck"]))
        keep = [(q, d) not in keys for q, d in zip(earlier["quantity"], earlier["deck"])]
        table = pd.concat([earlier[keep], table], ignore_index=True)
    table.to_csv(path, index=False)
    lines = ["# Calibration summary", "",
             f"Written by `calibration/run_calibration.py` on {time.strftime('%Y-%m-%d')}, "
             f"{nprocs} MPI rank(s) per run. Spread: sample standard deviation over the seeds.",
             "", "| quantity | paper | ours | spread | runs | deck | seeds |",
             "|---|---|---|---|---|---|---|"]
    for _, r in table.iterrows():
        lines.append(f"| {r['quantity']} | {r['paper']:g} | {r['ours']:.1f} | {r['spread']:.1f} "
                     f"| {r['runs']} | `{r['deck']}` | {r['seeds']} |")
    (ROOT / "calibration/summary.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("parts", nargs="*", default=["sand_pile"], choices=["sand_pile"],
                        help="which parts to run (default: all there are)")
    parser.add_argument("--seeds", type=int, default=3, help="repetitions per case (1-5)")
    parser.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    parser.add_argument("--redo", action="store_true", help="run again what is done")
    parser.add_argument("--exe", default="lmp_auto", help="the lmp_auto to use")
    parser.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                        help="a deck variable for every run (repeatable)")
    args = parser.parse_args(argv)
    if not 1 <= args.seeds <= len(SEEDS):
        parser.error(f"--seeds must be between 1 and {len(SEEDS)}")
    rows = []
    if "sand_pile" in args.parts:
        rows += sand_pile(args.exe, args.seeds, args.np, args.redo, args.var)
    write_summary(rows, args.np)
    return 0


if __name__ == "__main__":
    sys.exit(main())
