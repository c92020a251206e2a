#!/usr/bin/env python3
"""A side view of a barrier run from a grains dump (grains.final.dump, or one snapshot of
grains.*.dump): the channel seen from the side with the true vertical up, so the 35 degree bed
runs down to the right as in the experiment; the grains as circles of their own radius,
coloured by size group (types 1-4, legend), the bed, the tank's back wall, the catch wall and
the net (its basal gap and height) drawn, the time since the run's start stamped and a scale
bar. The geometry comes from the run's run.json (next to the dump; --run to give it).

With --deposit the view is framed on the deposit behind the net (the paper's Fig. 10b): from
the net up the slope as far as the deposit reaches, up to 1.5 times the net's top.

Example (from the repository root, after bash cases/demo/run.sh):
  flexnet side cases/demo/output/grains.final.dump \\
      --out cases/demo/output/side_view.png
"""
import math
import sys
from pathlib import Path

import numpy as np

from flexnet.barrier_plots import first_contact_time, read_timeseries
from flexnet.dumps import last_snapshot
from flexnet.plotting import command_line, guarded, pyplot, save
from flexnet.run_description import load, run_file

GROUP_COLOURS = {1: "#1f77b4", 2: "#2ca02c", 3: "#ff7f0e", 4: "#d62728"}
NET_TYPE = 5


def to_view(x, z, slope_deg):
    """Slope coordinates (x down the slope, z normal to the bed) to the side view's (horizontal,
    vertical), the vertical pointing up against gravity."""
    a = math.radians(slope_deg)
    return x * math.cos(a) + z * math.sin(a), -x * math.sin(a) + z * math.cos(a)


def channel_lines(run):
    """The channel's outline in slope coordinates: {name: (xs, zs)} for the bed, the tank's
    back wall, the catch wall and the net (from its basal gap to its top)."""
    wall_h = run["net_h_m"] + run["gap_m"] + 0.3
    net_top = run["gap_m"] + run["net_h_m"]
    return {
        "bed": ([0.0, run["x_catch_m"]], [0.0, 0.0]),
        "back wall": ([0.0, 0.0], [0.0, wall_h]),
        "catch wall": ([run["x_catch_m"]] * 2, [0.0, wall_h]),
        "net": ([run["x_net_m"]] * 2, [run["gap_m"], net_top]),
    }


def deposit_frame(atoms, run, margin=0.08):
    """View limits (x0, x1, y0, y1) around the deposit behind the net: the grains resting within
    1.5 net tops of the bed, from 8 net tops upstream of the net to 0.2 m past it, and the net."""
    grains = atoms[atoms["type"] < NET_TYPE]
    top = run["gap_m"] + run["net_h_m"]
    lying = grains[(grains["z"] < 1.5 * top) & (grains["x"] < run["x_net_m"] + 0.2)
                   & (grains["x"] > run["x_net_m"] - 8.0 * top)]
    xs = np.concatenate([lying["x"].to_numpy(), [run["x_net_m"]] * 2, [run["x_net_m"] - top]])
    zs = np.concatenate([lying["z"].to_numpy(), [0.0, top], [0.0]])
    r = np.concatenate([lying["radius"].to_numpy(), [0.0] * 3])
    hx, hz = to_view(xs, zs, run["slope_deg"])
    return (hx - r).min() - margin, (hx + r).max() + margin, (hz - r).min() - margin, (hz + r).max() + margin


def draw(ax, atoms, run, title, limits=None):
    """Grains, channel and legend on ax; returns the view's limits (x0, x1, y0, y1), framed on
    the grains and the net unless limits are given."""
    from matplotlib.collections import EllipseCollection
    slope = run["slope_deg"]
    grains = atoms[atoms["type"] < NET_TYPE]
    hx, hz = to_view(grains["x"].to_numpy(), grains["z"].to_numpy(), slope)
    d = 2.0 * grains["radius"].to_numpy()
    colours = [GROUP_COLOURS.get(int(t), "grey") for t in grains["type"]]
    ax.add_collection(EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=np.column_stack([hx, hz]),
                                        transOffset=ax.transData, facecolors=colours,
                                        edgecolors="black", linewidths=0.2))
    for name, (xs, zs) in channel_lines(run).items():
        vx, vz = to_view(np.array(xs), np.array(zs), slope)
        style = dict(color="black", lw=3.0 if name == "net" else 1.5)
        if name == "net":
            style.update(color="#444444", solid_capstyle="butt")
        ax.plot(vx, vz, **style, label="net" if name == "net" else None)
    for group, colour in GROUP_COLOURS.items():
        size = run["grain_diameters_m"][group - 1] * 1000.0
        ax.scatter([], [], color=colour, edgecolor="black", s=40, label=f"group {group}: {size:.1f} mm")
    ax.set_aspect("equal")
    ax.legend(loc="upper right", fontsize=8, framealpha=0.9)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("horizontal (m)")
    ax.set_ylabel("vertical (m)")
    limits = limits or frame(hx, hz, d, run)
    ax.set_xlim(limits[0], limits[1])
    ax.set_ylim(limits[2], limits[3])
    width = limits[1] - limits[0]
    scale = 10 ** math.floor(math.log10(width / 4.0))
    x0, y0 = limits[0] + 0.04 * width, limits[2] + 0.05 * (limits[3] - limits[2])
    ax.plot([x0, x0 + scale], [y0, y0], color="black", lw=3)
    ax.text(x0 + 0.5 * scale, y0, f"{scale:g} m\n", ha="center", va="bottom", fontsize=8)
    return limits


def frame(hx, hz, d, run, margin=0.25):
    """View limits (x0, x1, y0, y1) around the grains and the net, margin metres wide."""
    nx, nz = to_view(np.array([run["x_net_m"]] * 2),
                     np.array([0.0, run["gap_m"] + run["net_h_m"]]), run["slope_deg"])
    xs = np.concatenate([hx - d, hx + d, nx])
    zs = np.concatenate([hz - d, hz + d, nz])
    return xs.min() - margin, xs.max() + margin, zs.min() - margin, zs.max() + margin


def first_contact(timeseries):
    """The time (s) of first contact with the net from a run's timeseries.csv, as
    barrier_plots.py defines it, or None (no file, or the flow never reached the net)."""
    if not Path(timeseries).exists():
        return None
    t = first_contact_time(read_timeseries(timeseries))
    return None if math.isnan(t) else t


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("dump", type=Path,
                        help="the run's output folder (its grains.final.dump) or a grains dump (its last snapshot is drawn)")
    parser.add_argument("--run", type=Path, help="the run's run.json or folder (default: the dump's folder)")
    parser.add_argument("--time", type=float, help="simulated time of the snapshot (s; default from the dump's step)")
    parser.add_argument("--deposit", action="store_true", help="frame the view on the deposit behind the net")
    parser.add_argument("--out", type=Path, required=True, help="the PNG to write")
    args = parser.parse_args(argv)
    args.dump = run_file(args.dump, "grains.final.dump")
    run = load(args.run or args.dump)
    step, atoms = last_snapshot(args.dump)
    t = args.time if args.time is not None else step * run["dt_s"]
    contact = first_contact(args.dump.parent / "timeseries.csv")
    since = "" if contact is None else f" ({t - contact:.2f} s after first contact)"
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(10, 5))
    what = "the deposit behind the net" if args.deposit else f"{len(atoms[atoms['type'] < NET_TYPE])} grains"
    x0, x1, y0, y1 = draw(ax, atoms, run, f"{Path(run['input']).parent.name}: t = {t:.2f} s{since}, {what}",
                          deposit_frame(atoms, run) if args.deposit else None)
    fig.set_size_inches(10, min(10, max(3.5, 10 * (y1 - y0) / (x1 - x0) + 0.8)))
    save(fig, args.out)
    print(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
