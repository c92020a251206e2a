#!/usr/bin/env python3
"""Plots of the parametric study (cases/parametric, Table 5) from the summary that
cases/parametric/run_sweep.py writes and each case's time series:

  passing_group1.png   P against time since first contact for the friction group 1-1 ... 1-4
                       (the paper's Fig. 10a)
  passing_group2.png   the same for the mesh-size group: 75 (1-2 = 2-1), 105, 135, 150 mm
                       flexible and the 150 mm RNB (Fig. 11)
  design_charts.png    final P against the angle of repose (group 1), final P against the
                       relative mesh size D_rm and stabilisation time against D_rm (group 2),
                       flexible nets as a line, the RNB as a separate marker
  design_table.csv     the rows the charts are drawn from

  /usr/bin/python3 postprocess/parametric_plots.py cases/parametric/output/summary.csv \
      --out-dir cases/parametric/output [--d-rm paper]

--d-rm chooses the D_rm on the charts' axis: `grains` (default: d_m over the d90 of the grains
the runs generated) or `paper` (d_m over the paper's d90 of 43 mm, the values it quotes).
A case without a run is left out; a stabilisation time that never came (a net still leaking
at the end of its run) is drawn at the top of its axis with an upward arrow.
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from barrier_plots import first_contact_time, plot_passing_ratio, read_timeseries, since_contact
from plotting import command_line, pyplot, save

GROUP1 = ["1-1", "1-2", "1-3", "1-4"]
GROUP2 = ["1-2", "2-2", "2-3", "150_flexible", "150_rnb"]


def group_rows(summary, cases):
    """The summary's rows of these cases, in this order (cases without a row are left out)."""
    rows = summary.set_index("case")
    return rows.loc[[c for c in cases if c in rows.index]].reset_index()


def curve_label(row):
    net = "RNB" if int(row["rigid"]) else "flexible"
    return f"{row['case']}: phi {row['phi_deg']:g} deg, {row['mesh_mm']:g} mm {net}"


def design_table(summary, d_rm="grains"):
    """One row per case of either group with the chart quantities: group, case, phi, D_rm (the
    chosen one), final P, stabilisation time, rigid."""
    column = {"grains": "D_rm", "paper": "D_rm_paper"}[d_rm]
    parts = []
    for name, cases in (("1", GROUP1), ("2", GROUP2)):
        rows = group_rows(summary, cases)
        parts.append(pd.DataFrame({"group": name, "case": rows["case"], "phi_deg": rows["phi_deg"],
                                   "D_rm": rows[column], "P_final_percent": rows["P_final_percent"],
                                   "t_stable_s": rows["t_stable_s"], "rigid": rows["rigid"]}))
    return pd.concat(parts, ignore_index=True)


def plot_design_charts(table, path, d_rm_label):
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    g1 = table[table["group"] == "1"].sort_values("phi_deg")
    g2 = table[table["group"] == "2"].sort_values("D_rm")
    flexible, rigid = g2[g2["rigid"] == 0], g2[g2["rigid"] == 1]
    axes[0].plot(g1["phi_deg"], g1["P_final_percent"], "o-", color="k")
    axes[0].set_xlabel("angle of repose phi (deg)")
    axes[0].set_ylabel("final passing ratio P (%)")
    axes[1].plot(flexible["D_rm"], flexible["P_final_percent"], "o-", color="k", label="flexible net")
    axes[1].plot(rigid["D_rm"], rigid["P_final_percent"], "s", color="tab:red", label="RNB")
    axes[1].set_ylabel("final passing ratio P (%)")
    stable = g2["t_stable_s"]
    top = 1.15 * np.nanmax(stable) if stable.notna().any() else 1.0
    for frame, style, colour in ((flexible, "o-", "k"), (rigid, "s", "tab:red")):
        axes[2].plot(frame["D_rm"], frame["t_stable_s"], style, color=colour)
        leaking = frame[frame["t_stable_s"].isna()]
        axes[2].plot(leaking["D_rm"], np.full(len(leaking), top), "^", color=colour,
                     markerfacecolor="none", label="never stable (leaks)" if len(leaking) else None)
    axes[2].set_ylim(0.0, 1.1 * top)
    axes[2].set_ylabel("stabilisation time after contact (s)")
    for ax in axes[1:]:
        ax.set_xlabel(f"relative mesh size D_rm ({d_rm_label})")
    axes[1].legend()
    if table["t_stable_s"].isna().any():
        axes[2].legend()
    for ax in axes:
        ax.grid(alpha=0.3)
    save(fig, path)


def case_series(summary_path, case):
    """The time series of one case, next to the summary (output/<case>/timeseries.csv)."""
    return read_timeseries(Path(summary_path).parent / case / "timeseries.csv")


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("summary", type=Path, help="summary.csv of cases/parametric/run_sweep.py")
    parser.add_argument("--out-dir", type=Path, required=True, help="where the plots go")
    parser.add_argument("--d-rm", choices=["grains", "paper"], default="grains",
                        help="which D_rm the charts use (default: grains)")
    args = parser.parse_args(argv)
    summary = pd.read_csv(args.summary)
    args.out_dir.mkdir(parents=True, exist_ok=True)
    for name, cases in (("passing_group1.png", GROUP1), ("passing_group2.png", GROUP2)):
        runs = []
        for _, row in group_rows(summary, cases).iterrows():
            frame = case_series(args.summary, row["case"])
            if not np.isnan(first_contact_time(frame)):
                runs.append((curve_label(row), since_contact(frame)))
        if runs:
            plot_passing_ratio(runs, args.out_dir / name)
    table = design_table(summary, args.d_rm)
    table.to_csv(args.out_dir / "design_table.csv", index=False)
    label = "d90 of the grains" if args.d_rm == "grains" else "paper's d90 = 43 mm"
    plot_design_charts(table, args.out_dir / "design_charts.png", label)
    print(table.to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
