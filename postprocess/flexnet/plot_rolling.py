#!/usr/bin/env python3
"""Plot the rolling case (cases/rolling/in.rolling): speed of each sphere against time, with the
deceleration of Eq. (3) for a rolling sphere, 5/7 mu_r g, drawn through the measured rolling
phase; prints measured and predicted decelerations."""
import argparse
import sys

import numpy as np
import pandas as pd
from flexnet.plotting import guarded

G = 9.81


def rolling_deceleration(t, v, t_from):
    """Least-squares deceleration (positive, m/s^2) of v(t) for t >= t_from while v > 0."""
    t = np.asarray(t, dtype=float)
    v = np.asarray(v, dtype=float)
    keep = (t >= t_from) & (v > 1e-3 * np.max(v))
    if keep.sum() < 3:
        raise ValueError("fewer than 3 samples in the rolling phase")
    return -np.polyfit(t[keep], v[keep], 1)[0]


def predicted_deceleration(mu_r, g=G):
    """Rolling sphere (I = 2/5 m r^2) under the constant torque mu_r m g r: a = 5/7 mu_r g."""
    return 5.0 / 7.0 * mu_r * g


def summarise(frame, mu_r, t_from):
    rows = []
    for i, mu in enumerate(mu_r, start=1):
        a = rolling_deceleration(frame["t"], frame[f"v{i}"], t_from)
        rows.append({"sphere": i, "mu_r": mu, "measured": a, "eq3": predicted_deceleration(mu)})
    out = pd.DataFrame(rows)
    out["rel_error"] = out["measured"] / out["eq3"] - 1.0
    return out


def plot(frame, summary, t_from, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    for _, row in summary.iterrows():
        i = int(row["sphere"])
        t, v = frame["t"].to_numpy(), frame[f"v{i}"].to_numpy()
        line, = ax.plot(t, v, label=f"$\\mu_r$ = {row['mu_r']:g}")
        k = np.searchsorted(t, t_from)
        model = np.clip(v[k] - row["eq3"] * (t - t[k]), 0.0, None)
        ax.plot(t[k:], model[k:], ":", color="k", lw=1.2)
    ax.set_xlabel("time after launch (s)")
    ax.set_ylabel("sphere speed (m/s)")
    ax.set_title("cdt/own rolling resistance: simulation (solid), $5/7\\,\\mu_r g$ (dotted)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=150)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("csv", help="rolling.csv written by cases/rolling/in.rolling")
    parser.add_argument("--mu-r", type=float, nargs="+", required=True,
                        help="rolling friction coefficient of sphere 1, 2, ... (the deck's mur1..)")
    parser.add_argument("--t-from", type=float, default=0.2,
                        help="start of the fitted rolling phase, s after launch (default 0.2)")
    parser.add_argument("--out", default=None, help="PNG to write (default: no plot)")
    args = parser.parse_args(argv)
    frame = pd.read_csv(args.csv)
    summary = summarise(frame, args.mu_r, args.t_from)
    print(summary.to_string(index=False, float_format=lambda x: f"{x:.5g}"))
    if args.out:
        plot(frame, summary, args.t_from, args.out)
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
