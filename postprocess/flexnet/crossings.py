#!/usr/bin/env python3
"""Where the passing grains passed the net: under it (the basal gap), through its openings or
over its top edge.

A barrier deck run with -var crossings_every N (cases/common/in.barrier_outputs) writes
crossings.dump: every N steps the grains within 3 cm of the plane x = x_pass where the passing
ratio P counts them (the net plane plus pass_margin, past the net's deflection). For each grain
the first step at which its centre is past x_pass is its crossing; its height z (normal to the
bed) and its position y across the channel are interpolated to x_pass between that snapshot and
the grain's one before. A crossing with z below the net's bottom edge went through the basal
gap, above its top edge over the top, else through the net. Grains move at most a few
millimetres between snapshots 1 ms apart, so the interpolation is good to that.

Writes a CSV of the crossings (id, step, time_s, y, z, radius, mass_kg, route), prints the
mass by route as a share of the grains' total mass (the routes' P contributions), writes P(t)
split by route (--by-time) and plots the crossing points over the net's outline, front view.

The geometry, the grains' density and total mass and the time step come from the run's
run.json (next to the dump); an option given on the command line overrides it.

Example (from the repository root, after a full-scale run with -var crossings_every 200):
  flexnet crossings cases/full_scale/output/crossings.dump \\
      --csv crossings.csv --plot crossings.png
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet.dumps import read_frames
from flexnet.plotting import command_line, guarded, pyplot, save
from flexnet.run_description import fill_from_run, run_file
from flexnet import files

ROUTES = ("under", "through", "over")


def first_crossings(frames, x_pass):
    """One row per grain whose centre got past x_pass: the step of its first snapshot there and
    its y and z interpolated to x = x_pass from its snapshot before (taken as they are when the
    grain has no earlier snapshot upstream of x_pass)."""
    frames = frames.sort_values(["id", "step"], kind="mergesort")
    past = frames["x"] >= x_pass
    previous = frames.groupby("id").shift(1)
    first = past & ~(past.groupby(frames["id"]).cumsum() > 1)
    rows = frames[first].copy()
    before = previous[first]
    usable = before["x"].notna() & (before["x"] < x_pass)
    weight = ((x_pass - before["x"]) / (rows["x"] - before["x"])).where(usable, 1.0)
    for axis in ("y", "z"):
        rows[axis] = (before[axis] + weight * (rows[axis] - before[axis])).where(usable, rows[axis])
    return rows.drop(columns=["x"]).reset_index(drop=True)


def classify(crossings, net_bottom, net_top):
    """The route of each crossing, by the height of the grain's centre at x_pass."""
    route = np.where(crossings["z"] < net_bottom, "under",
                     np.where(crossings["z"] > net_top, "over", "through"))
    return crossings.assign(route=route)


def with_mass(crossings, density):
    """The crossings with each grain's mass (kg), a sphere of its radius and the density."""
    return crossings.assign(mass_kg=density * 4.0 / 3.0 * np.pi * crossings["radius"] ** 3)


def routed_crossings(path, x_pass, net_bottom, net_top, density):
    """The first crossings of a crossings dump, each with its route and the grain's mass."""
    crossings = classify(first_crossings(read_frames(path), x_pass), net_bottom, net_top)
    return with_mass(crossings, density)


def route_shares(crossings, total_kg):
    """Mass (kg) and share of the total grain mass (%) of each route, and their sum."""
    mass = crossings["mass_kg"]
    by_route = mass.groupby(crossings["route"]).sum().reindex(ROUTES, fill_value=0.0)
    table = pd.DataFrame({"route": list(ROUTES) + ["all"],
                          "mass_kg": list(by_route) + [by_route.sum()],
                          "count": [int((crossings["route"] == r).sum()) for r in ROUTES]
                          + [len(crossings)]})
    table["percent_of_total"] = 100.0 * table["mass_kg"] / total_kg
    return table


def route_percentages(path, x_pass, net_bottom, net_top, density, total_kg):
    """P split by route from a crossings dump: {"P_under_percent": ..., "P_through_percent": ...,
    "P_over_percent": ...}, each in % of the total grain mass."""
    shares = route_shares(routed_crossings(path, x_pass, net_bottom, net_top, density), total_kg).set_index("route")
    return {f"P_{route}_percent": float(shares.loc[route, "percent_of_total"]) for route in ROUTES}


def cumulative_by_time(crossings, total_kg, interval):
    """The mass that has crossed by each route up to each multiple of `interval` (s), as a
    share of the total grain mass (%): P(t) split by route."""
    ends = np.arange(np.floor(crossings["time_s"].min() / interval),
                     np.ceil(crossings["time_s"].max() / interval) + 1) * interval
    table = pd.DataFrame({"time_s": np.round(ends, 9)})
    for route in ROUTES:
        part = crossings[crossings["route"] == route]
        table[f"P_{route}_percent"] = [100.0 * part["mass_kg"][part["time_s"] <= t + 1e-12].sum()
                                       / total_kg for t in ends]
    return table


def plot_crossings(crossings, width, net_bottom, net_top, path, title=""):
    """Front view (looking down the slope) of the crossing points over the net's outline; the
    channel's centre line is y = 0; title: which run."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.add_patch(plt.Rectangle((-0.5 * width, net_bottom), width, net_top - net_bottom, fill=False,
                               color="black", lw=1.5, label="net"))
    colours = {"under": "tab:blue", "through": "tab:green", "over": "tab:red"}
    for route in ROUTES:
        part = crossings[crossings["route"] == route]
        ax.scatter(part["y"], part["z"], s=4, color=colours[route], alpha=0.6,
                   label=f"{route} ({len(part)} grains)")
    ax.set_xlabel("across the channel y (m)")
    ax.set_ylabel("height above the bed z (m)")
    ax.set_aspect("equal")
    ax.legend(loc="best", fontsize=8)
    ax.set_title(f"Where the passing grains passed the net: {title}" if title else
                 "Where the passing grains passed the net", fontsize=10)
    save(fig, path)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("dump", help="the run's output folder, or its crossings.dump (a run with -var crossings_every N)")
    parser.add_argument("--run", help="the run's run.json or output folder (default: the dump's folder)")
    parser.add_argument("--x-pass", type=float,
                        help="x where P counts a grain, x_net + pass_margin (m; default: the run's)")
    parser.add_argument("--net-bottom", type=float,
                        help="net's bottom edge above the bed, the basal gap (m; default: the run's)")
    parser.add_argument("--net-top", type=float,
                        help="net's top edge above the bed, gap + net_h (m; default: the run's)")
    parser.add_argument("--width", type=float, help="channel width (m; default: the run's)")
    parser.add_argument("--density", type=float, help="grain density (kg/m^3; default: the run's)")
    parser.add_argument("--total-kg", type=float, help="the grains' total mass (kg; default: the run's)")
    parser.add_argument("--dt", type=float, help="time step (s), for time_s (default: the run's)")
    parser.add_argument("--csv", help="write the crossings here")
    parser.add_argument("--plot", help="write the front-view PNG here")
    parser.add_argument("--by-time", metavar="CSV",
                        help="write P(t) split by route (every --interval seconds) here")
    parser.add_argument("--interval", type=float, default=0.1,
                        help="time interval of --by-time (s; default 0.1)")
    args = parser.parse_args(argv)
    args.dump = run_file(args.dump, "crossings.dump")
    fill_from_run(args, parser, [("x_pass", "x_pass_m"), ("net_bottom", "net_bottom_m"),
                                 ("net_top", "net_top_m"), ("width", "width_m"),
                                 ("density", "rho_grain_kg_per_m3"), ("total_kg", "mass_kg"),
                                 ("dt", "dt_s")], args.run or args.dump)
    crossings = routed_crossings(args.dump, args.x_pass, args.net_bottom, args.net_top,
                                 args.density)
    crossings = crossings.assign(time_s=crossings["step"] * args.dt)
    shares = route_shares(crossings, args.total_kg)
    print(shares.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    if args.csv:
        files.write_csv(crossings, args.csv, index=False)
    if args.by_time:
        files.write_csv(cumulative_by_time(crossings, args.total_kg, args.interval), args.by_time)
    if args.plot:
        source = Path(args.run or args.dump).resolve()   # the run, named in the title
        plot_crossings(crossings, args.width, args.net_bottom, args.net_top, args.plot,
                       source.name if source.is_dir() else source.parent.name)
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
