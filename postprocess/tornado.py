#!/usr/bin/env python3
"""What moves P: a tornado chart of the change in the final passing ratio when one guessed
input of the barrier case changes alone, with its 95 % interval over the grain seeds, against
the gap between the paper's P and ours.

Reads the rows per run that postprocess/run_statistics.py writes (--runs-csv; several files
are joined). Runs with the same settings (every setting_* column: the run description's
fields but the seed) are one setting; the baseline is the setting of the run named by
--baseline. Each other setting must differ from it in the inputs changed on purpose: the
chart's bar for it is labelled by those fields ("mu_sc 0.4 -> 0.3") and is

  delta = mean P of the setting - mean P of the baseline   (percentage points)

with Welch's 95 % interval (flexnet.stats.welch_difference; a setting or baseline of one run
has no interval). Bars are sorted by |delta|, the largest on top. The gap is the baseline's
mean P minus the paper's (--paper, default 1.7 %); a setting "moves P by more than the gap"
when its whole interval lies beyond the gap's size (verdict "more than the gap"), "less than
the gap" when it lies wholly within +-gap, and "not resolved" otherwise.

  /usr/bin/python3 postprocess/tornado.py runs.csv --baseline phi30_seed1000003 \\
      --csv tornado.csv --out tornado.png
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet import stats
from plotting import command_line, pyplot, save

PAPER_P = 1.7   # %: the paper's full-scale final P (Section 4)


def setting_key(row, columns):
    return tuple("" if pd.isna(row[c]) else str(row[c]) for c in columns)


def changed_fields(setting, baseline, columns):
    """The fields (without the setting_ prefix) in which a setting differs from the baseline,
    as "name old -> new"."""
    return ", ".join(f"{c[len('setting_'):]} {b or '-'} -> {s or '-'}"
                     for c, s, b in zip(columns, setting, baseline) if s != b)


def classify(low, high, gap):
    """Does a change of P with interval [low, high] move P by more than |gap|?"""
    if np.isnan(low):
        return "not resolved"
    size = abs(gap)
    if low > size or high < -size:
        return "more than the gap"
    if -size <= low and high <= size:
        return "less than the gap"
    return "not resolved"


def tornado_table(runs, baseline_run, paper_p=PAPER_P):
    """One row per setting other than the baseline's: change (the fields changed), runs,
    baseline_runs, delta, ci_low, ci_high (percentage points), gap, verdict; sorted by |delta|,
    the largest first."""
    columns = sorted(c for c in runs.columns if c.startswith("setting_"))
    keys = runs.apply(lambda r: setting_key(r, columns), axis=1)
    names = runs["run"].astype(str)
    if baseline_run not in set(names):
        raise ValueError(f"no run named {baseline_run!r} among the runs")
    base_key = keys[names == baseline_run].iloc[0]
    base = runs.loc[keys == base_key, "P_final_percent"].to_numpy(dtype=float)
    gap = float(base.mean() - paper_p)
    rows = []
    for key in dict.fromkeys(keys):
        if key == base_key:
            continue
        p = runs.loc[keys == key, "P_final_percent"].to_numpy(dtype=float)
        delta, low, high = float(p.mean() - base.mean()), float("nan"), float("nan")
        if len(p) > 1 and len(base) > 1:
            delta, _, _, low, high = stats.welch_difference(base.mean(), base.std(ddof=1), len(base),
                                                            p.mean(), p.std(ddof=1), len(p))
        rows.append({"change": changed_fields(key, base_key, columns), "runs": len(p), "baseline_runs": len(base),
                     "delta": delta, "ci_low": low, "ci_high": high, "gap": gap,
                     "verdict": classify(low, high, gap)})
    table = pd.DataFrame(rows, columns=["change", "runs", "baseline_runs", "delta", "ci_low", "ci_high", "gap",
                                        "verdict"])
    return table.reindex(table["delta"].abs().sort_values(ascending=False).index).reset_index(drop=True)


def plot_tornado(table, path):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 0.5 * len(table) + 1.5))
    y = np.arange(len(table))[::-1]
    ax.barh(y, table["delta"], color="0.6")
    err = np.nan_to_num(np.vstack([table["delta"] - table["ci_low"], table["ci_high"] - table["delta"]]))
    ax.errorbar(table["delta"], y, xerr=err, fmt="none", color="k", capsize=3)
    if len(table):
        gap = abs(float(table["gap"].iloc[0]))
        ax.axvspan(-gap, gap, color="tab:blue", alpha=0.12, label=f"+- the gap to the paper ({gap:.2f} points)")
        ax.legend(loc="lower right", fontsize=8)
    ax.axvline(0.0, color="k", linewidth=0.8)
    ax.set_yticks(y)
    ax.set_yticklabels(table["change"], fontsize=8)
    ax.set_xlabel("change of the final passing ratio P (percentage points, 95 % interval)")
    ax.grid(axis="x", alpha=0.3)
    save(fig, path)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("runs", nargs="+", type=Path, help="run_statistics.py --runs-csv files")
    parser.add_argument("--baseline", required=True, help="the name (run column) of a run of the baseline setting")
    parser.add_argument("--paper", type=float, default=PAPER_P, help="the paper's P (%%, default 1.7)")
    parser.add_argument("--csv", type=Path, help="write the table here")
    parser.add_argument("--out", type=Path, help="write the chart here (PNG)")
    args = parser.parse_args(argv)
    runs = pd.concat([pd.read_csv(p) for p in args.runs], ignore_index=True)
    table = tornado_table(runs, args.baseline, args.paper)
    if args.csv:
        table.to_csv(args.csv, index=False)
    if args.out:
        plot_tornado(table, args.out)
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
