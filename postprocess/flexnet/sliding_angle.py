#!/usr/bin/env python3
"""Measures the column sliding test (Section 3.2 of the paper) from the record that
calibration/column_sliding/in.column_sliding writes (sliding.csv: time_s, theta_deg,
v_slide_m_s, slid_m, ke_J).

Definitions (the paper: "the final tilting angle for continuous sliding of the column"):
  continuous sliding  the column's centre-of-mass velocity down the plate stays at or above
                      v_slide from some moment to the end of the record (the deck stops once
                      the column slid slide_stop) and carries it at least min_run along the
                      plate; the sliding angle is the tilt at the start of that stretch.
  first slip          the first tilt at which the velocity reached v_slide at all (a slip that
                      may stop again: stick-slip before continuous sliding).
v_slide must be above the velocity kick of one push (a_push * push_len of the deck, 0.01 m/s by
default), so that a push alone never counts; the default 0.02 m/s is twice that.

  flexnet sliding calibration/column_sliding/output/sliding.csv \
      --plot sliding.png
"""
import argparse
import math
import sys

import pandas as pd
from flexnet.plotting import guarded

V_SLIDE = 0.02      # m/s, twice the deck's default push kick
MIN_RUN = 0.05      # m, half the tube's radius: more than any stick-slip event seen


def read_record(path):
    """The sliding record as a DataFrame, sorted by time."""
    frame = pd.read_csv(path, comment="#")
    missing = {"time_s", "theta_deg", "v_slide_m_s", "slid_m"} - set(frame.columns)
    if missing:
        raise ValueError(f"{path}: not a column sliding record (missing {sorted(missing)})")
    return frame.sort_values("time_s").reset_index(drop=True)


def sliding_angle(frame, v_slide=V_SLIDE, min_run=MIN_RUN):
    """{"sliding_deg", "sliding_time_s", "first_slip_deg", "slid_m"} of one record: the tilt at
    the start of continuous sliding (NaN if the record does not end in a stretch at v_slide or
    faster that carried the column min_run), the tilt of the first slip (NaN if none) and how
    far the column slid in all."""
    v = frame["v_slide_m_s"].to_numpy()
    theta = frame["theta_deg"].to_numpy()
    slid = frame["slid_m"].to_numpy()
    fast = v >= v_slide
    result = {"sliding_deg": math.nan, "sliding_time_s": math.nan,
              "first_slip_deg": float(theta[fast.argmax()]) if fast.any() else math.nan,
              "slid_m": float(slid[-1]) if len(slid) else math.nan}
    if not len(v) or not fast[-1]:
        return result
    start = len(v) - 1
    while start > 0 and fast[start - 1]:
        start -= 1
    if slid[-1] - slid[start] < min_run:
        return result
    result["sliding_deg"] = float(theta[start])
    result["sliding_time_s"] = float(frame["time_s"].iloc[start])
    return result


def plot_record(frame, result, path):
    """Velocity down the plate against the tilt, the continuous-sliding angle marked."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 3.6))
    ax.plot(frame["theta_deg"], frame["v_slide_m_s"], lw=1.0, color="k")
    if not math.isnan(result["sliding_deg"]):
        ax.axvline(result["sliding_deg"], color="tab:red", ls="--",
                   label=f"continuous sliding at {result['sliding_deg']:.1f} deg")
        ax.legend(frameon=False)
    ax.set_xlabel("tilt of the plate (deg)")
    ax.set_ylabel("column velocity down the plate (m/s)")
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("record", help="sliding.csv of a column sliding run")
    parser.add_argument("--v-slide", type=float, default=V_SLIDE,
                        help=f"velocity of sliding (m/s, default {V_SLIDE})")
    parser.add_argument("--min-run", type=float, default=MIN_RUN,
                        help=f"continuous sliding carries the column this far (m, default {MIN_RUN})")
    parser.add_argument("--plot", help="PNG of velocity against tilt")
    args = parser.parse_args(argv)
    frame = read_record(args.record)
    result = sliding_angle(frame, args.v_slide, args.min_run)
    print(f"first slip at {result['first_slip_deg']:.2f} deg; continuous sliding at "
          f"{result['sliding_deg']:.2f} deg (t = {result['sliding_time_s']:.2f} s); "
          f"slid {result['slid_m']:.3f} m")
    if args.plot:
        plot_record(frame, result, args.plot)
    return 0 if not math.isnan(result["sliding_deg"]) else 1


if __name__ == "__main__":
    sys.exit(guarded(main))
