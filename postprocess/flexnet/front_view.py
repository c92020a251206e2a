#!/usr/bin/env python3
"""A front view of a barrier run: looking down the slope at the net (along the bed, from
upstream), the grains in front of the net and in its openings as circles of their own radius
coloured by size group (types 1-4, legend), drawn translucent so that the net's wires, drawn
over them from its particles, stay visible; the bed, the side walls and the net's frame (its
basal gap and height) drawn, the time since first contact stamped and a scale bar. The grains
shown are those within --depth metres upstream of the net's plane, nearest last.
The geometry comes from the run's run.json; the net from net.final.dump (written at the end of
every barrier run) or --net.

  flexnet front cases/demo/output/grains.final.dump \\
      --out cases/demo/output/front_view.png
"""
import math
import sys
from pathlib import Path

import numpy as np

from flexnet.dumps import last_snapshot, read_last
from flexnet.run_description import load, run_file
from flexnet.plotting import command_line, guarded, pyplot, save
from flexnet.side_view import GROUP_COLOURS, NET_TYPE, first_contact

NET_COLOUR = "#222222"


def front_grains(atoms, run, depth):
    """The grains within depth (m) upstream of the net's plane and in it (up to one grain's
    radius past it), farthest first so that the nearest are drawn on top."""
    grains = atoms[atoms["type"] < NET_TYPE]
    x_net = run["x_net_m"]
    near = grains[(grains["x"] > x_net - depth) & (grains["x"] < x_net + grains["radius"])]
    return near.sort_values("x", ascending=False)


def draw(ax, grains, net, run, title):
    """Grains, net and channel on ax, seen from upstream: y to the right, z (normal to the bed) up."""
    from matplotlib.collections import EllipseCollection
    hw, gap, top = 0.5 * run["width_m"], run["gap_m"], run["gap_m"] + run["net_h_m"]
    d = 2.0 * grains["radius"].to_numpy()
    ax.add_collection(EllipseCollection(d, d, np.zeros_like(d), units="xy",
                                        offsets=np.column_stack([grains["y"], grains["z"]]), transOffset=ax.transData,
                                        facecolors=[GROUP_COLOURS.get(int(t), "grey") for t in grains["type"]],
                                        edgecolors="black", linewidths=0.2, alpha=0.55))
    if net is not None and len(net):
        dn = 2.0 * net["radius"].to_numpy() if "radius" in net else np.full(len(net), 0.01)
        ax.add_collection(EllipseCollection(dn, dn, np.zeros_like(dn), units="xy",
                                            offsets=np.column_stack([net["y"], net["z"]]), transOffset=ax.transData,
                                            facecolors=NET_COLOUR, edgecolors="none", zorder=3))
    ax.plot([-hw - 0.05, hw + 0.05], [0.0, 0.0], color="black", lw=2.0)                  # bed
    for y in (-hw, hw):
        ax.plot([y, y], [0.0, top + 0.15], color="black", lw=1.5)                         # side walls
    ax.plot([-hw, hw, hw, -hw, -hw], [gap, gap, top, top, gap], color=NET_COLOUR, lw=0.8, ls="--",
            label="net frame")
    ax.scatter([], [], color=NET_COLOUR, s=10, label="net particles")
    for group, colour in GROUP_COLOURS.items():
        size = run["grain_diameters_m"][group - 1] * 1000.0
        ax.scatter([], [], color=colour, edgecolor="black", s=40, label=f"group {group}: {size:.1f} mm")
    ax.set_aspect("equal")
    ax.set_xlim(-hw - 0.08, hw + 0.08)
    ax.set_ylim(-0.05, top + 0.2)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8, framealpha=0.9)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("across the channel (m)")
    ax.set_ylabel("normal to the bed (m)")
    width = 2 * hw + 0.16
    scale = 10 ** math.floor(math.log10(width / 4.0))
    x0, y0 = -hw + 0.02, top + 0.1
    ax.plot([x0, x0 + scale], [y0, y0], color="black", lw=3)
    ax.text(x0 + 0.5 * scale, y0, f"{scale:g} m\n", ha="center", va="bottom", fontsize=8)


def render(dump, out, net_dump=None, depth=None, run_path=None):
    """Writes the front view of a dump's last snapshot to out (PNG); returns out."""
    run = load(run_path or dump)
    step, atoms = last_snapshot(dump)
    net_dump = Path(net_dump) if net_dump else Path(dump).parent / "net.final.dump"
    net = read_last(net_dump) if net_dump.exists() else None
    depth = depth if depth is not None else 0.5 * run["net_h_m"]
    grains = front_grains(atoms, run, depth)
    t = step * run["dt_s"]
    contact = first_contact(Path(dump).parent / "timeseries.csv")
    since = "" if contact is None else f" ({t - contact:.2f} s after first contact)"
    plt = pyplot()
    hw, top = 0.5 * run["width_m"], run["gap_m"] + run["net_h_m"]
    fig, ax = plt.subplots(figsize=(8.5, max(3.5, 6.5 * (top + 0.25) / (2 * hw + 0.16))))
    draw(ax, grains, net, run, f"{Path(run['input']).parent.name}, looking down the slope: t = {t:.2f} s{since}; "
                               f"{len(grains)} grains within {depth:.2f} m of the net")
    save(fig, out)
    return out


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("dump", type=Path,
                        help="the run's output folder (its grains.final.dump) or a grains dump (its last snapshot is drawn)")
    parser.add_argument("--net", type=Path, help="the net's dump (default net.final.dump next to the grains')")
    parser.add_argument("--depth", type=float, help="grains this far upstream of the net are shown (m; default half its height)")
    parser.add_argument("--run", type=Path, help="the run's run.json or folder (default: the dump's folder)")
    parser.add_argument("--out", type=Path, required=True, help="the PNG to write")
    args = parser.parse_args(argv)
    args.dump = run_file(args.dump, "grains.final.dump")
    print(render(args.dump, args.out, args.net, args.depth, args.run))
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
