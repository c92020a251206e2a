#!/usr/bin/env python3
"""The final deposition wedges of several barrier runs side by side (Fig. 10b of the paper),
from the deposit_profile.csv and segregation.csv that postprocess/deposit_profile.py wrote for
each run into its own folder.

Per run (wedges.csv, or NAME.csv with --name): the wedge's height at the net (the surface in
the bin next to it), its length (from the net upstream to the first bin where the surface is
lower than --threshold) and the small groups' share of the mass in the lowest height bin of
the segregation and in its upper half (the bins above half the highest; small low and large
high is reverse segregation). wedges.png: the surfaces over each other (left) and the small
groups' share along the height (right).

  flexnet wedge cases/parametric/output/1-{1,2,3,4}_seed1000003 \\
      --labels "35 deg" "30 deg" "24 deg" "19 deg" --out cases/parametric/output
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet.plotting import command_line, guarded, pyplot, save
from flexnet import files


def wedge_length(profile, threshold):
    """Distance (m) from the net upstream to the start of the first bin whose surface is below
    threshold (m); to the end of the profile if the surface stays above it. The bins are
    uniform and the first one starts at the net."""
    ordered = profile.sort_values("distance_to_net_m")
    distance = ordered["distance_to_net_m"].to_numpy()
    half = 0.5 * (distance[1] - distance[0]) if len(distance) > 1 else distance[0]
    low = np.nonzero(ordered["height_m"].to_numpy() < threshold)[0]
    return float(distance[low[0]] - half if len(low) else distance[-1] + half)


def small_share(seg, z_lo, z_hi):
    """The small groups' share (%) of the mass in the height bins with z_lo <= z < z_hi."""
    part = seg[(seg["z_m"] >= z_lo) & (seg["z_m"] < z_hi)]
    return float((part["small_percent"] * part["mass_kg"]).sum() / part["mass_kg"].sum())


def wedge_row(label, profile, seg, threshold):
    nearest = profile.loc[profile["distance_to_net_m"].idxmin()]
    seg = seg.sort_values("z_m")
    top = float(seg["z_m"].iloc[-1])
    return {"run": label, "height_at_net_m": float(nearest["height_m"]),
            "length_m": wedge_length(profile, threshold),
            "small_lowest_bin_percent": float(seg["small_percent"].iloc[0]),
            "small_upper_half_percent": small_share(seg, 0.5 * top, np.inf)}


def read_run(folder):
    folder = Path(folder)
    return (pd.read_csv(folder / "deposit_profile.csv"), pd.read_csv(folder / "segregation.csv"))


def plot(runs, path, title="Final deposition wedges"):
    """runs: list of (label, profile, segregation)."""
    plt = pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4), gridspec_kw={"width_ratios": [2, 1]})
    for label, profile, seg in runs:
        left.plot(profile["distance_to_net_m"], profile["height_m"], label=label)
        right.plot(seg["small_percent"], seg["z_m"], "o-", markersize=3, label=label)
    left.set_xlabel("distance upstream of the net (m)")
    left.set_ylabel("deposit surface normal to the bed (m)")
    left.invert_xaxis()
    left.grid(alpha=0.3)
    left.legend()
    right.set_xlabel("small groups (1, 2): share of the mass (%)")
    right.set_ylabel("height (m)")
    right.grid(alpha=0.3)
    fig.suptitle(title)
    save(fig, path)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("folders", nargs="+", type=Path,
                        help="folders with deposit_profile.csv and segregation.csv")
    parser.add_argument("--labels", nargs="+", help="one label per folder (default: its name)")
    parser.add_argument("--threshold", type=float, default=0.1,
                        help="surface height where the wedge ends (m, default 0.1)")
    parser.add_argument("--name", default="wedges", help="file names: NAME.csv, NAME.png")
    parser.add_argument("--title", default="", help="what the runs are, for the plot's title (default: their folders)")
    parser.add_argument("--out", "--out-dir", dest="out_dir", metavar="FOLDER", type=Path, required=True)
    args = parser.parse_args(argv)
    labels = args.labels or [f.name for f in args.folders]
    if len(labels) != len(args.folders):
        parser.error("give one label per folder")
    runs = [(label,) + read_run(folder) for label, folder in zip(labels, args.folders)]
    table = pd.DataFrame([wedge_row(label, profile, seg, args.threshold)
                          for label, profile, seg in runs])
    args.out_dir.mkdir(parents=True, exist_ok=True)
    files.write_csv(table, args.out_dir / f"{args.name}.csv", index=False)
    plot(runs, args.out_dir / f"{args.name}.png",
         f"Final deposition wedges: {args.title or ', '.join(f.resolve().name for f in args.folders)}")
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
