#!/usr/bin/env python3
"""The final deposition wedge behind the net and where the small and the large grains sit in
it (Fig. 10b of the paper), from the final grains dump of a barrier run
(output/grains.final.dump: id type radius mass x y z ...; slope coordinates, x down the slope,
z normal to the bed, the net at x = x_net).

- profile: the wedge's surface, the highest grain top (z + radius) in bins of x upstream of the
  net, for grains at rest (speed below --v-rest);
- segregation: in the wedge's part next to the net (the --seg-length upstream of it, by
  default the --length), the share of the grains' mass in each height bin that belongs to the
  small groups (types 1, 2) and to the large ones (types 3, 4); reverse segregation shows as
  small grains low and large grains high.
Writes deposit_profile.csv, segregation.csv and deposit_profile.png.
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet.dumps import read_last
from flexnet.run_description import fill_from_run, run_file
from flexnet.plotting import command_line, guarded, pyplot, save
from flexnet import files

SMALL_TYPES = (1, 2)
LARGE_TYPES = (3, 4)


def at_rest(atoms, v_rest):
    """The grains slower than v_rest (m/s); all of them if the dump has no velocities."""
    if not {"vx", "vy", "vz"} <= set(atoms.columns):
        return atoms
    speed = np.sqrt(atoms["vx"] ** 2 + atoms["vy"] ** 2 + atoms["vz"] ** 2)
    return atoms[speed < v_rest]


def wedge_profile(atoms, x_net, length, bin_width):
    """Surface height (m) of the deposit in bins of x over [x_net - length, x_net]."""
    edges = np.arange(x_net - length, x_net + 1e-12, bin_width)
    zone = atoms[(atoms["x"] >= edges[0]) & (atoms["x"] < x_net)]
    top = zone["z"] + zone["radius"]
    which = np.digitize(zone["x"], edges) - 1
    heights = [float(top[which == k].max()) if (which == k).any() else 0.0
               for k in range(len(edges) - 1)]
    return pd.DataFrame({"x_m": 0.5 * (edges[:-1] + edges[1:]),
                         "distance_to_net_m": x_net - 0.5 * (edges[:-1] + edges[1:]),
                         "height_m": heights})


def segregation(atoms, x_net, length, bin_height):
    """Mass share (%) of small and large grains per height bin of the wedge."""
    zone = atoms[(atoms["x"] >= x_net - length) & (atoms["x"] < x_net)]
    if zone.empty:
        return pd.DataFrame(columns=["z_m", "mass_kg", "small_percent", "large_percent"])
    edges = np.arange(0.0, zone["z"].max() + bin_height, bin_height)
    which = np.digitize(zone["z"], edges) - 1
    rows = []
    for k in range(len(edges) - 1):
        part = zone[which == k]
        total = part["mass"].sum()
        if total <= 0.0:
            continue
        small = part[part["type"].isin(SMALL_TYPES)]["mass"].sum()
        large = part[part["type"].isin(LARGE_TYPES)]["mass"].sum()
        rows.append({"z_m": 0.5 * (edges[k] + edges[k + 1]), "mass_kg": total,
                     "small_percent": 100.0 * small / total,
                     "large_percent": 100.0 * large / total})
    return pd.DataFrame(rows)


def plot(profile, seg, path, title=""):
    """The wedge's surface upstream of the net and the small and large groups' shares by height;
    title: which run."""
    plt = pyplot()
    fig, (left, right) = plt.subplots(1, 2, figsize=(9, 4), gridspec_kw={"width_ratios": [2, 1]})
    left.fill_between(profile["distance_to_net_m"], profile["height_m"], color="tan")
    left.set_xlabel("distance upstream of the net (m)")
    left.set_ylabel("deposit height normal to the bed (m)")
    left.invert_xaxis()
    left.grid(alpha=0.3)
    right.plot(seg["small_percent"], seg["z_m"], "o-", label="small (groups 1, 2)")
    right.plot(seg["large_percent"], seg["z_m"], "s-", label="large (groups 3, 4)")
    right.set_xlabel("share of the mass (%)")
    right.set_ylabel("height (m)")
    right.legend(loc="best")
    right.grid(alpha=0.3)
    fig.suptitle(f"Final deposit and its segregation: {title}" if title else "Final deposit and its segregation")
    save(fig, path)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("dump", help="the run's output folder, or a grains dump (default grains.final.dump)")
    parser.add_argument("--x-net", type=float, help="net position (m; default: the run's, from run.json next to the dump)")
    parser.add_argument("--length", type=float, default=1.0,
                        help="wedge length upstream of the net (m, default 1)")
    parser.add_argument("--seg-length", type=float, default=None,
                        help="length upstream of the net the segregation counts (m, default: --length)")
    parser.add_argument("--bin", type=float, default=0.05, help="bin size (m, default 0.05)")
    parser.add_argument("--v-rest", type=float, default=0.05,
                        help="speed below which a grain is at rest (m/s, default 0.05)")
    parser.add_argument("--out", "--out-dir", dest="out_dir", metavar="FOLDER", type=Path, required=True)
    args = parser.parse_args(argv)
    args.dump = run_file(args.dump, "grains.final.dump")
    fill_from_run(args, parser, [("x_net", "x_net_m")], args.dump)
    atoms = at_rest(read_last(args.dump), args.v_rest)
    profile = wedge_profile(atoms, args.x_net, args.length, args.bin)
    seg_length = args.length if args.seg_length is None else args.seg_length
    seg = segregation(atoms, args.x_net, seg_length, args.bin)
    args.out_dir.mkdir(parents=True, exist_ok=True)
    files.write_csv(profile, args.out_dir / "deposit_profile.csv", index=False)
    files.write_csv(seg, args.out_dir / "segregation.csv", index=False)
    plot(profile, seg, args.out_dir / "deposit_profile.png", Path(args.dump).resolve().parent.name)
    print(seg.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
