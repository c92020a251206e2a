#!/usr/bin/env python3
"""The numbers and plots of the wire mesh's tensile and punch tests (calibration/net/in.tensile,
in.punch): for each run folder given, its curve's peak force, the stroke at the peak, the free
stroke and the stiffness (definitions in postprocess/flexnet/net_tests.py), as one table
(net_tests.csv) and one plot per test of force against stroke, the nets side by side.

A run folder is named <test>[_across]_<net> (what calibration/net/README's commands write);
the tensile strip's width, for the peak per metre, is --width (m, the deck's default 0.3).

  flexnet net-tests calibration/net/output/* --out calibration/net/output
"""
import sys
from pathlib import Path

from flexnet import files, net_tests
from flexnet.plotting import command_line, guarded, pyplot, save

NETS = ("bars", "thin_welded", "wire_mesh")


def split_name(name):
    """(test, net) of a run folder's name: tensile_wire_mesh -> (tensile, wire_mesh),
    tensile_across_bars -> (tensile_across, bars); ValueError for any other name."""
    for net in NETS:
        if name.endswith("_" + net):
            test = name[: -len(net) - 1]
            if test in ("tensile", "tensile_across", "punch"):
                return test, net
    raise ValueError(f"{name}: not a net test folder (<tensile|tensile_across|punch>_<net>)")


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("runs", nargs="+", type=Path, help="run folders, each with its tensile.csv or punch.csv")
    parser.add_argument("--out", type=Path, required=True, help="folder for net_tests.csv and the plots")
    parser.add_argument("--width", type=float, default=0.3, help="the tensile strip's width (m)")
    args = parser.parse_args(argv)
    rows, curves = [], {}
    for run in sorted(args.runs):
        try:
            test, net = split_name(run.name)
            frame = net_tests.read_curve(run / ("punch.csv" if test == "punch" else "tensile.csv"))
        except (ValueError, FileNotFoundError) as error:
            print(f"net_tests: {error}", file=sys.stderr)
            return 1
        rows.append(net_tests.test_row(frame, net, test, None if test == "punch" else args.width))
        curves.setdefault(test, []).append((net, frame, rows[-1]))
    import pandas as pd
    args.out.mkdir(parents=True, exist_ok=True)
    table = pd.DataFrame(rows)
    tmp = args.out / "net_tests.csv.tmp"
    files.write_csv(table, tmp, index=False, float_format="%.6g")
    tmp.replace(args.out / "net_tests.csv")
    plt = pyplot()
    titles = {"tensile": "Tensile test of a 0.3 m mesh strip (wires at 45 deg)",
              "tensile_across": "Tensile test across the rhombi",
              "punch": "Punch test: 0.3 m plate into a 1 m panel held at its edges"}
    for test, items in curves.items():
        fig, (ax, axlog) = plt.subplots(1, 2, figsize=(10, 4))
        for net, frame, row in items:
            for axis in (ax, axlog):
                line, = axis.plot(frame["stroke_m"] * 1e3, frame["force_N"] / 1e3, label=net)
                axis.plot(row["stroke_at_peak_m"] * 1e3, row["peak_N"] / 1e3, "o", color=line.get_color())
        ax.set_xlabel("stroke (mm)")
        ax.set_ylabel("force (kN)")
        axlog.set_xlabel("stroke (mm)")
        axlog.set_ylabel("force (kN), log scale")
        axlog.set_yscale("log")
        axlog.set_ylim(bottom=1e-3)
        ax.legend(title="net (dot: peak)", loc="upper left")
        fig.suptitle(titles[test] + ", calibration/net")
        save(fig, args.out / f"{test}.png")
    print(table.to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
