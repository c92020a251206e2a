#!/usr/bin/env python3
"""Runs the calibration suite (or a part of it), skipping runs that are already done, and
writes calibration/summary.md and calibration/summary.csv: each calibrated quantity, the
paper's value, ours, the spread over seeds, and the decks and seeds that gave it.

Parts:
  sand_pile   the conical sand-pile test (Section 3.1) for the four (mu_r, mu_s) pairs of
              Table 1, each with several seeds; measured with postprocess/repose_angle.py.

Run from the repository root:
  /usr/bin/python3 calibration/run_calibration.py sand_pile --seeds 2 --np 2
Each run goes to calibration/<part>/output/<case>_seed<seed>/; a run whose result file exists
is not run again unless --redo is given.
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


def sand_pile(exe, seeds, nprocs, redo):
    """Rows of the sand-pile part: one per Table 1 pair, with mean and spread over seeds."""
    deck = "calibration/sand_pile/in.sand_pile"
    rows, runs = [], []
    for mu_r, mu_s, paper in TABLE1:
        angles = []
        for seed in SEEDS[:seeds]:
            out = ROOT / "calibration/sand_pile/output" / f"mur{mu_r}_mus{mu_s}_seed{seed}"
            dump = out / "pile.dump"
            if redo or not dump.exists():
                print(f"sand pile: mu_r {mu_r}, mu_s {mu_s}, seed {seed} ...", flush=True)
                wall = run_deck(exe, deck, out, {"mu_r": mu_r, "mu_s": mu_s, "seed": seed},
                                nprocs)
                print(f"  done in {wall:.0f} s", flush=True)
            else:
                print(f"sand pile: mu_r {mu_r}, mu_s {mu_s}, seed {seed}: done before", flush=True)
            result = repose_angle.repose_angles(read_dump(dump))
            result.update({"mu_r": mu_r, "mu_s": mu_s, "seed": seed})
            runs.append(result)
            angles.append(result["repose_deg"])
        series = pd.Series(angles)
        rows.append({"quantity": f"angle of repose, mu_r {mu_r}, mu_s {mu_s} (deg)",
                     "paper": paper, "ours": series.mean(),
                     "spread": series.std() if len(series) > 1 else float("nan"),
                     "runs": len(series), "deck": deck,
                     "seeds": " ".join(str(s) for s in SEEDS[:seeds])})
    pd.DataFrame(runs).to_csv(ROOT / "calibration/sand_pile/angles.csv", index=False)
    return rows


def write_summary(rows, nprocs):
    table = pd.DataFrame(rows)
    table.to_csv(ROOT / "calibration/summary.csv", index=False)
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
    args = parser.parse_args(argv)
    if not 1 <= args.seeds <= len(SEEDS):
        parser.error(f"--seeds must be between 1 and {len(SEEDS)}")
    rows = []
    if "sand_pile" in args.parts:
        rows += sand_pile(args.exe, args.seeds, args.np, args.redo)
    write_summary(rows, args.np)
    return 0


if __name__ == "__main__":
    sys.exit(main())
