#!/usr/bin/env python3
"""Force chains and arches behind the net's openings (the paper's Fig. 12) from the contact
dumps a barrier deck writes with -var contacts_every N (output/contacts.<step>.local: both
particles' positions and IDs and the contact force of every particle-particle contact, see
cases/common/in.barrier_outputs).

Per dump it keeps the contacts whose midpoint lies in a band upstream of the net plane
(x_net - band <= x <= x_net + margin, slope coordinates) and splits them, after Radjai et al.
(1998, Phys. Rev. Lett. 80, 61), into a strong network (force above the band's mean) and a
weak one. It then measures arching:
  arch            a connected set of grains joined by strong contacts that presses on the net
                  through strong contacts at two or more net particles at least one clear
                  opening (mesh - wire diameter) apart: the set bridges an opening
  arching share   the part of the strong grain-net contact force carried by arches (0: every
                  grain presses on the net by itself, nothing spans an opening; near 1: the
                  load reaches the net through arches)
  local arch      an arch across one opening: two strong grain-net contacts on the wires
                  around an opening (clear opening <= distance <= the opening's diagonal,
                  sqrt(2) mesh, plus a wire), whose grains are joined by strong contacts
                  among grains in front of that opening only (within half the distance plus
                  half a mesh of the two contacts' midpoint, in the net's plane; one grain
                  pressing on both sides, a plug, counts too). In a filled
                  net the strong network is one cluster that touches the net everywhere, so
                  the arch count above saturates at one; the local arches tell how many
                  openings are bridged. Reported: their number (at most one per half mesh of
                  the net's plane) and the share of the strong grain-net force at their ends
and draws a front view (the net's plane, y across the channel and z up from the bed) of the
band's contacts: line width and colour by force, strong network dark, weak network light,
over the net's particles (net_vtk.<step>.dump of the same step, else net.final.dump) so that
the openings the chains bridge show.

Net particles are told from grains by their atom IDs (a range), read from the run's log
(the "fix wirenet: created ... atom IDs A-B" line) or given with --net-ids.

  flexnet forces cases/parametric/output/2-3/contacts.*.local \
      --x-net 6.5 --mesh 0.135 --log cases/parametric/output/2-3/log.liggghts \
      --out cases/parametric/output/2-3
"""
import re
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet.dumps import read_last
from flexnet.run_description import fill_from_run
from flexnet.plotting import command_line, guarded, pyplot, save
from flexnet import files

COLUMNS = ["x1", "y1", "z1", "x2", "y2", "z2", "id1", "id2", "periodic", "fx", "fy", "fz"]
WIRE_D = 0.010   # m: net particle (wire) diameter of the barrier decks


def read_contacts(path):
    """The contacts of one local dump as a DataFrame (COLUMNS plus f = |force|), with the
    dump's step in frame.attrs["step"]."""
    lines = Path(path).read_text().splitlines()
    try:
        start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ENTRIES"))
    except StopIteration:
        raise ValueError(f"{path}: not a LIGGGHTS local dump (no ITEM: ENTRIES)") from None
    if len(lines[start].split()) - 2 != len(COLUMNS):
        raise ValueError(f"{path}: expected {len(COLUMNS)} columns (pos id force)")
    rows = [line.split() for line in lines[start + 1:] if line.strip()]
    frame = pd.DataFrame(np.array(rows, dtype=float).reshape(-1, len(COLUMNS)), columns=COLUMNS)
    for key in ("id1", "id2"):
        frame[key] = frame[key].astype(np.int64)
    frame["f"] = np.sqrt(frame["fx"] ** 2 + frame["fy"] ** 2 + frame["fz"] ** 2)
    frame.attrs["step"] = int(lines[lines.index("ITEM: TIMESTEP") + 1])
    return frame


def net_ids_from_log(path):
    """(first, last) atom ID of the net's particles, from the fix wirenet line of a log."""
    match = re.search(r"fix wirenet: created .*atom IDs (\d+)-(\d+)", Path(path).read_text())
    if not match:
        raise ValueError(f"{path}: no 'fix wirenet: created ... atom IDs A-B' line")
    return int(match.group(1)), int(match.group(2))


def near_net(contacts, x_net, band, margin=0.05):
    """The contacts whose midpoint lies between x_net - band and x_net + margin."""
    mid = 0.5 * (contacts["x1"] + contacts["x2"])
    return contacts[(mid >= x_net - band) & (mid <= x_net + margin)].copy()


def strong_network(contacts, net_ids):
    """The strong network of one band of contacts (force above the band's mean, Radjai et al.
    1998): the threshold (N), its grain-grain contacts, and its grain-net contacts as (grain ID,
    y and z of the net particle, y and z of the grain, force). net_ids: (first, last) atom ID of
    the net's particles."""
    lo, hi = net_ids
    threshold = float(contacts["f"].mean()) if len(contacts) else 0.0
    strong = contacts[contacts["f"] > threshold]
    net1, net2 = strong["id1"].between(lo, hi), strong["id2"].between(lo, hi)
    ends = []
    for row in strong[net1 ^ net2].itertuples(index=False):
        if lo <= row.id1 <= hi:
            ends.append((row.id2, row.y1, row.z1, row.y2, row.z2, row.f))
        else:
            ends.append((row.id1, row.y2, row.z2, row.y1, row.z1, row.f))
    return threshold, strong[~net1 & ~net2], ends


def arches(contacts, net_ids, mesh, wire_d=WIRE_D):
    """Arching in one band of contacts: {"strong_threshold_N", "n_arches", "arching_share",
    "largest_span_m"} (spans measured in the net's y-z plane) and the arches as lists of grain
    IDs. net_ids: (first, last) atom ID of the net's particles."""
    threshold, grains, ends = strong_network(contacts, net_ids)
    # components of grains joined by strong grain-grain contacts (union-find)
    parent = {}

    def find(a):
        parent.setdefault(a, a)
        while parent[a] != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a

    for a, b in grains[["id1", "id2"]].itertuples(index=False):
        parent[find(a)] = find(b)
    # each strong grain-net contact: the grain's component, the net particle's position
    touching = {}
    for grain, y, z, _, _, f in ends:
        touching.setdefault(find(grain), []).append((y, z, f))
    clear = mesh - wire_d
    found, carried, total, largest = [], 0.0, 0.0, 0.0
    for root, points in touching.items():
        pts = np.array(points)
        force = float(pts[:, 2].sum())
        total += force
        if len(pts) < 2:
            continue
        d = np.hypot(pts[:, None, 0] - pts[None, :, 0], pts[:, None, 1] - pts[None, :, 1])
        span = float(d.max())
        largest = max(largest, span)
        if span >= clear:
            carried += force
            found.append(sorted(g for g in parent if find(g) == root) or [root])
    return ({"strong_threshold_N": threshold, "n_arches": len(found),
             "arching_share": carried / total if total > 0 else float("nan"),
             "largest_span_m": largest}, found)


def local_arches(contacts, net_ids, mesh, wire_d=WIRE_D):
    """Local arches (see the module's help) in one band of contacts: {"n_local_arches",
    "local_arch_share"} and the arches' midpoints and spans, [(y, z, span)] (net plane, m)."""
    _, grains, ends = strong_network(contacts, net_ids)
    neighbours, where = {}, {}
    for row in grains.itertuples(index=False):
        neighbours.setdefault(row.id1, set()).add(row.id2)
        neighbours.setdefault(row.id2, set()).add(row.id1)
        where[row.id1], where[row.id2] = (row.y1, row.z1), (row.y2, row.z2)
    for grain, _, _, gy, gz, _ in ends:
        where.setdefault(grain, (gy, gz))
    clear, diagonal = mesh - wire_d, np.sqrt(2.0) * mesh + wire_d

    def joined(a, b, centre, radius):
        """a and b connected through strong contacts among grains within radius of centre."""
        seen, todo = {a}, [a]
        while todo:
            g = todo.pop()
            if g == b:
                return True
            for n in neighbours.get(g, ()):
                if n not in seen and np.hypot(where[n][0] - centre[0],
                                              where[n][1] - centre[1]) <= radius:
                    seen.add(n)
                    todo.append(n)
        return False

    found, arch_ends = [], set()
    for i in range(len(ends)):
        for j in range(i + 1, len(ends)):
            (ga, ya, za, _, _, _), (gb, yb, zb, _, _, _) = ends[i], ends[j]
            span = float(np.hypot(yb - ya, zb - za))
            if not clear <= span <= diagonal:
                continue
            centre = (0.5 * (ya + yb), 0.5 * (za + zb))
            if ga == gb or joined(ga, gb, centre, 0.5 * span + 0.5 * mesh):
                arch_ends.update((i, j))
                if all(np.hypot(y - centre[0], z - centre[1]) > 0.5 * mesh for y, z, _ in found):
                    found.append((centre[0], centre[1], span))
    total = sum(e[5] for e in ends)
    carried = sum(ends[k][5] for k in arch_ends)
    return ({"n_local_arches": len(found),
             "local_arch_share": carried / total if total > 0 else float("nan")}, found)


def net_at(folder, step):
    """The net's particles (id, y, z, ...) at a step: net_vtk.<step>.dump (written with
    -var vtk_every), else the run's net.final.dump, else None."""
    for path in (Path(folder) / f"net_vtk.{step}.dump", Path(folder) / "net.final.dump"):
        if path.exists():
            return read_last(path)
    return None


def plot_front_view(contacts, threshold, path, title="", marks=(), net=None, fmax=None):
    """Contacts of the band seen along the slope (y across, z up): width and colour by force,
    on one scale from 0 to fmax (N; default this dump's largest force) so that the pictures of
    one run compare; with net (its particles' y, z), the net drawn under them, so that the
    openings the chains bridge show (the front view of postprocess/front_view.py, the paper's
    Fig. 12); without, the picture says that it has no net."""
    from matplotlib.collections import LineCollection
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    if net is not None and len(net):
        ax.scatter(net["y"], net["z"], s=4, color="#9a9a9a", zorder=0, label="net particles")
    if fmax is None:
        fmax = float(contacts["f"].max()) if len(contacts) else 1.0
    if net is None or not len(net):
        ax.annotate("net not drawn: no net dump (net_vtk.<step>.dump or net.final.dump) beside the contacts",
                    (0.01, 0.01), xycoords="axes fraction", fontsize=7, color="0.4")
    for subset, alpha in ((contacts[contacts["f"] <= threshold], 0.35),
                          (contacts[contacts["f"] > threshold], 1.0)):
        segments = np.stack([subset[["y1", "z1"]].to_numpy(), subset[["y2", "z2"]].to_numpy()], axis=1)
        lines = LineCollection(segments, linewidths=0.3 + 3.0 * subset["f"].to_numpy() / fmax,
                               cmap="inferno_r", alpha=alpha)
        lines.set_array(subset["f"].to_numpy())
        lines.set_clim(0.0, fmax)
        ax.add_collection(lines)
    if len(contacts):
        ax.set_xlim(min(contacts["y1"].min(), contacts["y2"].min()) - 0.02,
                    max(contacts["y1"].max(), contacts["y2"].max()) + 0.02)
        ax.set_ylim(0.0, max(contacts["z1"].max(), contacts["z2"].max()) + 0.02)
    if len(marks):
        marks = np.array(marks)
        ax.plot(marks[:, 0], marks[:, 1], "o", markersize=7, markerfacecolor="none",
                markeredgecolor="tab:blue", label="local arch (opening bridged)")
    if len(marks) or (net is not None and len(net)):
        # below the picture, off the contacts and the net
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize=8, frameon=False)
    ax.set_aspect("equal")
    ax.set_xlabel("across the channel y (m)")
    ax.set_ylabel("above the bed z (m)")
    ax.set_title(title, fontsize=9)
    mappable = plt.cm.ScalarMappable(cmap="inferno_r", norm=plt.Normalize(0.0, fmax))
    fig.colorbar(mappable, ax=ax, label="contact force (N)")
    save(fig, path)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("dumps", nargs="+", type=Path, help="contacts.<step>.local files")
    parser.add_argument("--run", type=Path,
                        help="the run's run.json or output folder (default: the first dump's folder)")
    parser.add_argument("--x-net", type=float, help="net plane position x (m; default: the run's)")
    parser.add_argument("--mesh", type=float, help="mesh size d_m (m; default: the run's)")
    parser.add_argument("--band", type=float, default=0.15,
                        help="depth of the band upstream of the net (m, default 0.15)")
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--log", type=Path,
                       help="the run's log.liggghts (for the net's IDs; default: the one next to the dumps)")
    group.add_argument("--net-ids", nargs=2, type=int, metavar=("FIRST", "LAST"))
    parser.add_argument("--out", "--out-dir", dest="out_dir", metavar="FOLDER", type=Path, required=True,
                        help="where force_chains.csv and the front views go")
    parser.add_argument("--dt", type=float, help="time step (s), for the time column (default: the run's)")
    parser.add_argument("--force-max", type=float,
                        help="top of the colour scale (N; default the largest force of the dumps given): the "
                             "same value for the calls of several runs puts their pictures on one scale")
    args = parser.parse_args(argv)
    fill_from_run(args, parser, [("x_net", "x_net_m"), ("mesh", "mesh_m"), ("dt", "dt_s")],
                  args.run or args.dumps[0])
    if not args.net_ids and args.log is None:
        args.log = args.dumps[0].parent / "log.liggghts"
        if not args.log.exists():
            parser.error(f"--log or --net-ids is needed: no {args.log}")
    net_ids = tuple(args.net_ids) if args.net_ids else net_ids_from_log(args.log)
    args.out_dir.mkdir(parents=True, exist_ok=True)
    rows = []
    bands = []
    for path in args.dumps:
        contacts = read_contacts(path)
        bands.append((path, contacts.attrs["step"], near_net(contacts, args.x_net, args.band)))
    # one colour scale for every picture of the call: the largest force of all the bands
    fmax = args.force_max or max([float(band["f"].max()) for _, _, band in bands if len(band)] or [1.0])
    source = Path(args.run or args.dumps[0].parent).resolve()   # the run, named in every title
    run_name = source.parent.name if source.suffix == ".json" else source.name
    for path, step, band in bands:
        measures, _ = arches(band, net_ids, args.mesh)
        local, marks = local_arches(band, net_ids, args.mesh)
        rows.append({"step": step, "time_s": step * args.dt, "contacts": len(band), **measures,
                     **local})
        plot_front_view(band, measures["strong_threshold_N"],
                        args.out_dir / f"force_chains.{step}.png",
                        f"{run_name}, t = {step * args.dt:.2f} s: {measures['n_arches']} arches, arching share "
                        f"{measures['arching_share']:.2f}; {local['n_local_arches']} openings "
                        f"bridged, share {local['local_arch_share']:.2f}", marks, net_at(path.parent, step), fmax)
    table = pd.DataFrame(rows).sort_values("step")
    files.write_csv(table, args.out_dir / "force_chains.csv", index=False)
    print(table.to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
