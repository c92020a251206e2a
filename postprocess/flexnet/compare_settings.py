#!/usr/bin/env python3
"""Two settings of a barrier case side by side, by their seeds: for each quantity of
postprocess/run_statistics.py's rows per run (--runs-csv), the mean and 95 % interval of each
setting, and the difference of the means (compared minus reference) with Welch's 95 %
interval (flexnet.stats.welch_difference).

  verdict "higher" / "lower"   the difference's interval excludes zero
          "not resolved"       it includes zero (or a setting has fewer than two runs)
  mean_within_reference_interval   the compared setting's mean lies inside the reference's
                                   interval (the test of "the same physics" for a cheaper
                                   setting, tests/benchmarks/results.md)

Several references (repeat --reference, each with a --label) are each compared with the one
compared setting; the rows of all go into one CSV. --select PATTERN (repeatable) keeps only
the runs whose name (the run column) matches one of the patterns (fnmatch), in every file:
the way to take one setting out of a file that holds several.

  flexnet settings paper30/runs.csv \\
      --reference phi30/runs.csv --label phi30 --csv paper30/compare_phi30.csv
  flexnet settings paper30/runs.csv \\
      --reference cases/sensitivity/reference/runs.csv --label phi30 \\
      --select 'full_base_*' --select 'paper30_*'
"""
import fnmatch
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet import files, stats
from flexnet.plotting import command_line, guarded
from flexnet.run_statistics import QUANTITIES

COLUMNS = ["reference", "quantity", "reference_runs", "reference_mean", "reference_ci_low", "reference_ci_high",
           "runs", "mean", "ci_low", "ci_high", "difference", "difference_ci_low", "difference_ci_high", "verdict",
           "mean_within_reference_interval"]


def _sample(table, quantity):
    return table[quantity].dropna().to_numpy(dtype=float) if quantity in table else np.array([])


def selected(table, patterns):
    """The rows of a runs table whose run matches one of the fnmatch patterns (all without)."""
    if not patterns:
        return table
    return table[[any(fnmatch.fnmatchcase(str(run), p) for p in patterns) for run in table["run"]]]


def compare(reference, runs, label, quantities=QUANTITIES):
    """Rows (COLUMNS) comparing the runs of one setting with a reference setting's, both as
    run_statistics rows per run; a quantity missing from either has no row."""
    rows = []
    for quantity in quantities:
        a, b = _sample(reference, quantity), _sample(runs, quantity)
        if not len(a) or not len(b):
            continue
        mean_a, low_a, high_a = stats.mean_interval(a)
        mean_b, low_b, high_b = stats.mean_interval(b)
        if len(a) > 1 and len(b) > 1:
            diff, _, _, low, high = stats.welch_difference(mean_a, a.std(ddof=1), len(a), mean_b, b.std(ddof=1),
                                                           len(b))
        else:
            diff, low, high = mean_b - mean_a, float("nan"), float("nan")
        if np.isnan(low) or low <= 0.0 <= high:
            verdict = "not resolved"
        else:
            verdict = "higher" if low > 0.0 else "lower"
        rows.append({"reference": label, "quantity": quantity, "reference_runs": len(a), "reference_mean": mean_a,
                     "reference_ci_low": low_a, "reference_ci_high": high_a, "runs": len(b), "mean": mean_b,
                     "ci_low": low_b, "ci_high": high_b, "difference": diff, "difference_ci_low": low,
                     "difference_ci_high": high, "verdict": verdict,
                     "mean_within_reference_interval": bool(low_a <= mean_b <= high_a)})
    return pd.DataFrame(rows, columns=COLUMNS)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("runs", type=Path, help="rows per run of the compared setting (run_statistics --runs-csv)")
    parser.add_argument("--reference", type=Path, action="append", required=True,
                        help="rows per run of a reference setting (repeatable)")
    parser.add_argument("--label", action="append", help="a name for each --reference (default its file's stem)")
    parser.add_argument("--select", action="append", default=[], metavar="PATTERN",
                        help="only the runs whose name matches (fnmatch; repeatable: any of them)")
    parser.add_argument("--csv", type=Path, help="write the comparison here")
    args = parser.parse_args(argv)
    labels = args.label or [path.stem for path in args.reference]
    if len(labels) != len(args.reference):
        parser.error(f"{len(args.reference)} --reference but {len(labels)} --label")
    for path in [args.runs] + args.reference:
        if not path.exists():
            parser.error(f"no such file: {path}")
    runs = selected(pd.read_csv(args.runs), args.select)
    table = pd.concat([compare(selected(pd.read_csv(path), args.select), runs, label)
                       for path, label in zip(args.reference, labels)], ignore_index=True)
    if args.csv:
        files.write_csv(table, args.csv, index=False)
    print(table.drop(columns=["reference_ci_low", "reference_ci_high", "ci_low", "ci_high"])
          .to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
