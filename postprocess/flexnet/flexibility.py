#!/usr/bin/env python3
"""What flexibility does (issue 41): runs of one case with different nets (the named nets of
cases/common/in.nets, and the rigid netting barrier) over the same grain seeds, compared net by
net against the first group given, seed by seed.

Per run (postprocess/run_statistics.py's numbers, and from the time series the net's loads;
finished: at the end of the flow or at rest):
P_final_percent (and by route where the run has crossings), t_stable_s (NaN: never stable),
deflection_max_m, the largest deflection in the first second after contact and the final one, deposit_final_m, and the peaks of the load of the
grains normal to the net, of the anchors' reaction and of the largest wire tension. Per group
and quantity, the mean and its 95 % interval; per group against the first, the paired
difference over the seeds both have and the unpaired (Welch) one, the ratio of their interval
widths and a verdict (higher, lower, not resolved) from the narrower of the two intervals
(basis: paired or unpaired; flexnet.pairing).

Writes runs.csv, groups.csv, comparisons.csv and flexibility.png (P and the time to a stable
deposit against the peak deflection, a point per group with its intervals, the rigid net at
zero deflection) into --out.

  flexnet flexibility --title "150 mm, 30 deg" \\
      --group bars cases/parametric/reference/150_flexible_seed* \\
      --group wire_mesh other/cases/parametric/output/150_flexible_seed* \\
      --group RNB cases/parametric/reference/150_rnb_seed* --out flexibility_150
"""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet import barrier_plots, files, pairing, run_description, run_statistics, runs as flexnet_runs, stats
from flexnet.plotting import command_line, guarded, pyplot, save

QUANTITIES = ("P_final_percent", "P_under_percent", "P_through_percent", "P_over_percent", "t_stable_s",
              "deflection_max_m", "deflection_1s_m", "deflection_final_m", "deposit_final_m", "load_x_peak_N",
              "R_x_peak_N", "T_max_peak_N")


def run_numbers(folder):
    """One run's row: run_statistics' numbers and the net's loads (NaN without their columns)."""
    row = run_statistics.run_row(folder)
    frame = barrier_plots.read_timeseries(Path(folder) / "timeseries.csv")
    summary = barrier_plots.summary_row(Path(folder).name, frame)
    row["deflection_final_m"] = float(frame["deflection_m"].iloc[-1])
    # the largest deflection within the first second after contact (Fig. 9a's first second)
    t0 = barrier_plots.first_contact_time(frame)
    first = frame[(frame["time_s"] >= t0) & (frame["time_s"] <= t0 + 1.0)]
    column = "deflection_peak_m" if "deflection_peak_m" in frame else "deflection_m"
    row["deflection_1s_m"] = float(first[column].max()) if len(first) else math.nan
    # at the end of the flow, or ended early at rest (the deck's printed line, or for a folder of
    # committed results without its log the grains' rms speed in the last row below rest_v): a
    # run still going is left out of the statements (paper_vs_ours) but kept here
    description = run_description.load(folder)
    last = frame.iloc[-1]
    rest_v = float(description.get("rest_v_m_per_s", 0.0))
    v_rms = math.sqrt(2.0 * float(last["ke_J"]) / float(last["passed_kg"] + last["retained_kg"]))
    row["finished"] = bool(flexnet_runs.ended_at_rest(folder) or last["time_s"] >= description.get("t_end_s", math.inf) - 1e-6
                           or (rest_v > 0 and v_rms < rest_v))
    for key in ("load_x_peak_N", "R_x_peak_N", "T_max_peak_N"):
        row[key] = summary[key]
    return row


def group_table(runs):
    """Per group and quantity: runs, mean and 95 % interval, and for t_stable_s how many runs
    never stabilised (runs: a table of run_numbers rows with a 'group' column)."""
    rows = []
    for group, part in runs.groupby("group", sort=False):
        for quantity in QUANTITIES:
            if quantity not in part:
                continue
            values = part[quantity].to_numpy(dtype=float)
            kept = values[~np.isnan(values)]
            mean, low, high = stats.mean_interval(kept)
            rows.append({"group": group, "quantity": quantity, "runs": len(kept), "mean": mean,
                         "ci_low": low, "ci_high": high,
                         "never_stable": int(np.isnan(values).sum()) if quantity == "t_stable_s" else 0})
    return pd.DataFrame(rows)


def comparisons(runs):
    """Every group after the first against the first, per quantity (flexnet.pairing.compare)."""
    groups = list(dict.fromkeys(runs["group"]))
    reference = runs[runs["group"] == groups[0]]
    rows = []
    for group in groups[1:]:
        other = runs[runs["group"] == group]
        for quantity in QUANTITIES:
            if quantity not in runs:
                continue
            a = dict(zip(reference["seed_grains"], reference[quantity]))
            b = dict(zip(other["seed_grains"], other[quantity]))
            rows.append(dict({"group": group, "against": groups[0], "quantity": quantity}, **pairing.compare(a, b)))
    return pd.DataFrame(rows)


def plot(table, title, path):
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    cell = table.set_index(["group", "quantity"])
    for k, group in enumerate(dict.fromkeys(table["group"])):
        x = cell.loc[(group, "deflection_max_m")]
        for ax, quantity in zip(axes, ("P_final_percent", "t_stable_s")):
            if (group, quantity) not in cell.index:
                continue
            y = cell.loc[(group, quantity)]
            xm = 0.0 if math.isnan(x["mean"]) else 1e3 * x["mean"]
            xerr = [[1e3 * (x["mean"] - x["ci_low"])], [1e3 * (x["ci_high"] - x["mean"])]] \
                if not math.isnan(x["ci_low"]) else None
            yerr = [[y["mean"] - y["ci_low"]], [y["ci_high"] - y["mean"]]] if not math.isnan(y["ci_low"]) else None
            label = f"{group} ({int(y['runs'])} runs"
            if quantity == "t_stable_s" and y["never_stable"]:
                label += f", {int(y['never_stable'])} never stable"
            ax.errorbar([xm], [y["mean"]], xerr=xerr, yerr=yerr, fmt="s" if xm == 0.0 else "o", color=f"C{k}",
                        capsize=3, label=label + ")")
    axes[0].set_ylabel("final passing ratio P (%)")
    axes[1].set_ylabel("time from first contact to a stable deposit (s)")
    for ax in axes:
        ax.set_xlabel("peak net deflection (mm); rigid net at 0")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    fig.suptitle(f"What flexibility does: {title} (means, 95 % intervals)")
    save(fig, path)


def write_csv(frame, path):
    tmp = path.with_name(path.name + ".tmp")
    files.write_csv(frame, tmp, index=False, float_format="%.6g")
    tmp.replace(path)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("--group", nargs="+", action="append", required=True, metavar=("LABEL", "RUN"),
                        help="a group's label and its run folders (repeatable; the first is the reference)")
    parser.add_argument("--title", default="", help="what the runs are, for the plot's title")
    parser.add_argument("--out", type=Path, required=True, help="folder for the tables and the plot")
    args = parser.parse_args(argv)
    rows = []
    for label, *folders in args.group:
        if not folders:
            parser.error(f"group {label} has no run folders")
        for folder in folders:
            try:
                rows.append(dict(run_numbers(folder), group=label))
            except (ValueError, FileNotFoundError, KeyError) as error:
                print(f"flexibility: {folder}: {error}", file=sys.stderr)
                return 1
    runs = pd.DataFrame(rows)
    table = group_table(runs)
    args.out.mkdir(parents=True, exist_ok=True)
    keep = ["group", "run", "seed_grains"] + [q for q in QUANTITIES if q in runs] + ["t_end_s", "finished"]
    write_csv(runs[keep], args.out / "runs.csv")
    write_csv(table, args.out / "groups.csv")
    if runs["group"].nunique() > 1:
        write_csv(comparisons(runs), args.out / "comparisons.csv")
    plot(table, args.title, args.out / "flexibility.png")
    print(table.to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
