#!/usr/bin/env python3
"""P(t), deposition height and net deflection of barrier runs (cases/*/in.barrier), from the
time series each deck writes (output/timeseries.csv, columns documented in
cases/common/in.barrier_outputs).

Time is counted from the first contact of the flow with the net, as the paper does (Section
4.2: "the starting time of impact is set to 0 s"): the first row after the door is removed in
which a grain is within one largest radius of the net plane.

Writes passing_ratio.png (Fig. 8a / 10a / 11 of the paper: P against time since impact, one
curve per run), deposition.png (Fig. 9: deposition height and net deflection against time),
net_loads.png (P and the net's deflection beside its loads: the grains' force on the net and
what the anchors hold, normal to the net, and the largest wire tension; for runs whose time
series has the load columns) and summary.csv (per run: first-contact time, final P, largest
deflection, final deposit height and, with the load columns, the peaks of the load normal to
the net, of the anchors' reaction and of the largest wire tension).
"""
import re
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet import files, run_description
from flexnet.plotting import command_line, guarded, pyplot, save


def read_timeseries(path):
    """The time series of one run as a DataFrame (columns as written by the deck). A resumed
    run appends to its predecessor's file (after a '#' line) from its restart file's time on,
    so rows of the same time are replaced by the later ones."""
    try:
        frame = pd.read_csv(path, comment="#")
    except pd.errors.EmptyDataError:
        raise ValueError(f"{path}: empty file") from None
    frame = frame.drop_duplicates("time_s", keep="last").sort_values("time_s", kind="stable")
    frame = frame.reset_index(drop=True)
    required = ["time_s", "P_percent", "deposit_m", "deflection_m", "near_net", "door_open"]
    missing = set(required) - set(frame.columns)
    if missing:
        raise ValueError(f"{path}: missing columns {sorted(missing)}")
    if frame.empty:
        raise ValueError(f"{path}: no rows")
    bad = [column for column in required if frame[column].isna().any()]
    if bad:
        first = int(frame[frame[bad[0]].isna()].index[0])
        raise ValueError(f"{path}: NaN or an empty field in column {bad[0]} (row {first + 1})")
    return frame


def first_contact_time(frame):
    """Time (s) of the first row after the door opened with a grain at the net; NaN if none."""
    hits = frame[(frame["door_open"] > 0) & (frame["near_net"] > 0)]
    return float(hits["time_s"].iloc[0]) if len(hits) else float("nan")


# the project's criterion of a stable deposit (stabilisation_time)
STABLE_RATE = 0.1                   # percentage points per second
STABLE_WINDOW = 0.5                 # s


def stabilisation_time(frame, rate=STABLE_RATE, window=STABLE_WINDOW):
    """Time (s) from first contact until the deposit is stable: the first time t after which
    P(t' + window) - P(t') < rate * window for every t' >= t with t' + window in the record.
    NaN if no contact, or if P still grows faster than that over the record's last window
    (a net that keeps leaking)."""
    t0 = first_contact_time(frame)
    if np.isnan(t0):
        return float("nan")
    after = frame[frame["time_s"] >= t0]
    t = after["time_s"].to_numpy()
    p = after["P_percent"].to_numpy()
    ahead = np.interp(t + window, t, p)
    valid = t + window <= t[-1] + 1e-12
    growing = (ahead - p >= rate * window) & valid
    if not valid.any() or growing[valid][-1]:
        return float("nan")
    last = np.nonzero(growing)[0]
    index = last[-1] + 1 if len(last) else 0
    return float(t[index] - t0)


def since_contact(frame):
    """The rows from first contact on, with t_impact_s = time since first contact (s)."""
    t0 = first_contact_time(frame)
    if np.isnan(t0):
        raise ValueError("the flow never reached the net")
    out = frame[frame["time_s"] >= t0].copy()
    out["t_impact_s"] = out["time_s"] - t0
    return out


def largest_deflection(frame):
    """The net's largest deflection along the slope (m): the last deflection_peak_m, the
    running maximum fix bond/parallel keeps at every step. A time series without that column
    (written before the decks had it) gives its largest sampled deflection_m, a lower bound
    that misses peaks shorter than the output interval."""
    if "deflection_peak_m" in frame.columns:
        return float(frame["deflection_peak_m"].max())
    return float(frame["deflection_m"].max())


# the net's load columns (cases/common/in.barrier_outputs), in time series written since they were
LOAD_COLUMNS = ("load_x_N", "R_x_N", "T_max_N")


def has_loads(frame):
    return all(column in frame.columns for column in LOAD_COLUMNS)


def summary_row(label, frame):
    """First-contact time, final P, largest net deflection and final deposit height; with the
    load columns, the peaks of load_x_N, R_x_N and T_max_N (NaN without them)."""
    t0 = first_contact_time(frame)
    last = frame.iloc[-1]
    loads = has_loads(frame)
    return {"run": label, "t_contact_s": t0,
            "t_end_after_contact_s": float(last["time_s"] - t0) if not np.isnan(t0) else np.nan,
            "P_final_percent": float(last["P_percent"]),
            "deflection_max_m": largest_deflection(frame),
            "deposit_final_m": float(last["deposit_m"]),
            "load_x_peak_N": float(frame["load_x_N"].max()) if loads else np.nan,
            "R_x_peak_N": float(frame["R_x_N"].max()) if loads else np.nan,
            "T_max_peak_N": float(frame["T_max_N"].max()) if loads else np.nan}


def plot_passing_ratio(runs, path, marks=(), title=""):
    """runs: list of (label, frame since contact), runs of one label (seeds of one setting) in
    one colour with one legend entry; marks: (label, P in %) drawn as lines; title: which runs."""
    plt = pyplot()
    # more than three settings: the legend goes beside the axes, where it hides no curve
    beside = len({label for label, _ in runs}) > 3
    fig, ax = plt.subplots(figsize=(9, 4) if beside else (6, 4))
    colours = {}
    for label, frame in runs:
        first = label not in colours
        colour = colours.setdefault(label, f"C{len(colours)}")
        ax.plot(frame["t_impact_s"], frame["P_percent"], color=colour, label=label if first else None)
    for label, value in marks:
        ax.axhline(value, color="k", linestyle="--", linewidth=1)
        ax.annotate(label, (0.0, value), textcoords="offset points", xytext=(4, 4), fontsize=8)
    ax.set_xlabel("time since first contact (s)")
    ax.set_ylabel("particle passing ratio P (%)")
    ax.set_title(f"Particle passing ratio: {title}" if title else "Particle passing ratio")
    ax.grid(alpha=0.3)
    if beside:
        ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small")
    else:
        ax.legend(loc="lower right")   # P rises from the left: the lower right is free
    save(fig, path)


def deposit_ceiling(runs, net_heights):
    """The top of the deposition axis (m): 1.25 times the tallest net where the runs say how tall
    (net_heights, m, NaN where unknown), else 1.25 times the highest 95th percentile of the
    runs' deposits. Above it are only grains thrown up off the deposit for a sample or two."""
    known = [h for h in net_heights if np.isfinite(h)]
    if known:
        return 1.25 * max(known)
    return 1.25 * max(float(np.nanpercentile(frame["deposit_m"], 95)) for _, frame in runs)


def plot_deposition(runs, path, net_heights=(), title=""):
    """Deposition height at the net and the net's deflection against time since contact (Fig.
    9), the deposition axis cut at deposit_ceiling and the samples above it said in a note."""
    plt = pyplot()
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    ceiling = deposit_ceiling(runs, list(net_heights) or [np.nan])
    above = [float(frame["deposit_m"].max()) for _, frame in runs if (frame["deposit_m"] > ceiling).any()]
    for label, frame in runs:
        top.plot(frame["t_impact_s"], frame["deposit_m"], label=label)
        line, = bottom.plot(frame["t_impact_s"], 1e3 * frame["deflection_m"], label=label)
        if "deflection_peak_m" in frame.columns:
            # the every-step peak: impacts between two samples show only here
            bottom.plot(frame["t_impact_s"], 1e3 * frame["deflection_peak_m"], ls="--",
                        color=line.get_color(), lw=0.8)
    top.set_ylim(0.0, ceiling)
    if above:
        top.set_title(f"axis cut at {ceiling:.2f} m; above it, up to {max(above):.1f} m: grains in flight over "
                      f"the net, which the deposit measure counts", fontsize=7)
    top.set_ylabel("deposition height at the net (m)")
    bottom.set_ylabel("net deflection along the slope (mm)\n(dashed: largest so far)")
    bottom.set_xlabel("time since first contact (s)")
    for ax in (top, bottom):
        ax.grid(alpha=0.3)
    top.legend(loc="lower right")
    fig.suptitle(f"Deposition and deflection: {title}" if title else "Deposition and deflection")
    save(fig, path)


def plot_net_loads(runs, path, title=""):
    """P, deflection, the net's load and its anchors' reaction normal to it, and the largest
    wire tension against time since contact, one colour per run (runs: (label, frame since
    contact), each with the load columns)."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    (p_ax, d_ax), (f_ax, t_ax) = axes
    for k, (label, frame) in enumerate(runs):
        colour = f"C{k % 10}"
        t = frame["t_impact_s"]
        p_ax.plot(t, frame["P_percent"], color=colour, label=label)
        d_ax.plot(t, 1e3 * frame["deflection_m"], color=colour)
        f_ax.plot(t, 1e-3 * frame["load_x_N"], color=colour)
        f_ax.plot(t, 1e-3 * frame["R_x_N"], color=colour, ls="--", lw=0.8)
        t_ax.plot(t, 1e-3 * frame["T_max_N"], color=colour)
    p_ax.set_ylabel("passing ratio P (%)")
    d_ax.set_ylabel("net deflection along the slope (mm)")
    f_ax.set_ylabel("normal to the net (kN)\nsolid: grains on the net, dashed: anchors")
    t_ax.set_ylabel("largest wire tension (kN)")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("time since first contact (s)")
    p_ax.legend(fontsize="small")
    fig.suptitle(f"The net's loads beside P and its deflection: {title}" if title
                 else "The net's loads beside P and its deflection")
    save(fig, path)


def default_title(paths):
    """Which runs: their folders' names without the seed, each with its count of seeds."""
    names = [re.sub(r"_seed\d+$", "", Path(p).resolve().parent.name) for p in paths]
    counts = dict.fromkeys(names, 0)
    for name in names:
        counts[name] += 1
    return ", ".join(f"{name} ({n} runs)" if n > 1 else name for name, n in counts.items())


def net_height(folder):
    """The net's height (m) from the run.json beside a time series; NaN without one."""
    try:
        return float(run_description.load(folder)["net_h_m"])
    except (OSError, ValueError, KeyError):
        return float("nan")


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("timeseries", nargs="+", type=Path,
                        help="each run: its output folder or its timeseries.csv")
    parser.add_argument("--labels", nargs="+",
                        help="a label per run (default: folder names); runs of one label share a colour")
    parser.add_argument("--out", "--out-dir", dest="out_dir", metavar="FOLDER", type=Path, required=True, help="where the plots go")
    parser.add_argument("--title", default="",
                        help="which runs these are, for the plots' titles (default: the run folders' names)")
    parser.add_argument("--mark", nargs=2, action="append", metavar=("LABEL", "P"), default=[],
                        help="a reference passing ratio (%%) to draw, e.g. --mark 'paper' 1.7")
    args = parser.parse_args(argv)
    args.timeseries = [run_description.run_file(p, "timeseries.csv") for p in args.timeseries]
    labels = args.labels or [p.parent.name for p in args.timeseries]
    if len(labels) != len(args.timeseries):
        parser.error("give one label per time series")
    frames = [(label, read_timeseries(path)) for label, path in zip(labels, args.timeseries)]
    summary = pd.DataFrame([summary_row(label, frame) for label, frame in frames])
    # the runs whose flow reached the net, with the net's height from their run.json
    contacted = [(label, frame, path) for (label, frame), path in zip(frames, args.timeseries)
                 if not np.isnan(first_contact_time(frame))]
    reached = [(label, since_contact(frame)) for label, frame, _ in contacted]
    heights = [net_height(path.parent) for _, _, path in contacted]
    args.out_dir.mkdir(parents=True, exist_ok=True)
    files.write_csv(summary, args.out_dir / "summary.csv", index=False)
    title = args.title or default_title(args.timeseries)
    if reached:
        marks = [(label, float(value)) for label, value in args.mark]
        plot_passing_ratio(reached, args.out_dir / "passing_ratio.png", marks, title)
        plot_deposition(reached, args.out_dir / "deposition.png", heights, title)
        loaded = [(label, frame) for label, frame in reached if has_loads(frame)]
        if loaded:
            plot_net_loads(loaded, args.out_dir / "net_loads.png", title)
    print(summary.to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
