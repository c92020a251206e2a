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
  statements.md        the paper's seven statements of Section 5 next to what the runs show,
                       each with the numbers and a verdict (paper_statements)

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
    """One row per finished case of either group with the chart quantities: group, case, phi,
    D_rm (the chosen one), final P, stabilisation time, rigid. A run still going (summary
    column finished false) is left out: its P and stabilisation are not final yet."""
    column = {"grains": "D_rm", "paper": "D_rm_paper"}[d_rm]
    parts = []
    for name, cases in (("1", GROUP1), ("2", GROUP2)):
        rows = _cases(summary, cases)[0].reset_index()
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


# Section 5's statements and the numbers that test them. "Around 5 %" is read as within
# AROUND_5 percentage points of 5 %; "about 4 s" as within ABOUT_4 s of 4 s.
AROUND_5 = 2.0
ABOUT_4 = 1.0


def _cases(summary, cases):
    """The finished runs among these cases, indexed by case, and what keeps the others out
    ("1-2 unfinished", "2-3 not run")."""
    rows = group_rows(summary, cases).set_index("case")
    started = set(rows.index)
    if "finished" in rows:
        rows = rows[rows["finished"].astype(str).str.lower().isin(["true", "1"])]
    return rows, [f"{c} {'unfinished' if c in started else 'not run'}"
                  for c in cases if c not in rows.index]


def _stable(rows, case):
    t = rows.loc[case, "t_stable_s"]
    return "never (leaks to the end)" if np.isnan(t) else f"{t:.2f} s"


def paper_statements(summary):
    """One row per statement of the paper's Section 5: statement, the cases it needs, what the
    runs show (numbers), verdict: 'agrees', 'disagrees' or 'not run' (some case has no
    finished run; "ours" then says which are unfinished and which not run). Only finished runs
    count."""
    def row(text, cases, judge):
        rows, missing = _cases(summary, cases)
        if missing:
            return {"statement": text, "cases": " ".join(cases),
                    "ours": ", ".join(missing), "verdict": "not run"}
        ours, agrees = judge(rows)
        return {"statement": text, "cases": " ".join(cases), "ours": ours,
                "verdict": "agrees" if agrees else "disagrees"}

    def friction(rows):
        by_phi = rows.sort_values("phi_deg")
        p = by_phi["P_final_percent"].to_numpy()
        ours = ", ".join(f"{phi:g} deg: {v:.2f} %" for phi, v in zip(by_phi["phi_deg"], p))
        return ours, bool(np.all(np.diff(p) < 0))

    def within(cases, limit):
        def judge(rows):
            t = rows.loc[cases, "t_stable_s"].to_numpy()
            ours = ", ".join(f"{c}: {_stable(rows, c)}" for c in cases)
            return ours, bool(np.all(t <= limit))  # NaN (never stable) compares False
        return judge

    def around_5(rows):
        p = rows.loc[["1-3", "1-4"], "P_final_percent"].to_numpy()
        return (f"24 deg: {p[0]:.2f} %, 19 deg: {p[1]:.2f} %",
                bool(np.all(np.abs(p - 5.0) <= AROUND_5)))

    def about_4(rows):
        t = rows.loc["2-3", "t_stable_s"]
        return f"2-3: {_stable(rows, '2-3')}", bool(abs(t - 4.0) <= ABOUT_4)

    def leaks(rows):
        return f"150_flexible: stable {_stable(rows, '150_flexible')}", \
            bool(np.isnan(rows.loc["150_flexible", "t_stable_s"]))

    def rnb(rows):
        p_rnb = rows.loc["150_rnb", "P_final_percent"]
        p_small = rows.loc[["1-2", "2-2", "2-3"], "P_final_percent"]
        t = rows.loc["150_rnb", "t_stable_s"]
        ours = (f"RNB P {p_rnb:.2f} % against {p_small.max():.2f} % at most for 75-135 mm; "
                f"stable {_stable(rows, '150_rnb')}")
        return ours, bool(p_rnb > p_small.max() and t <= 3.0)

    return pd.DataFrame([
        row("lower friction gives a higher P", GROUP1, friction),
        row("phi >= 30 deg forms a stable dam within 2 s of first contact", ["1-1", "1-2"],
            within(["1-1", "1-2"], 2.0)),
        row(f"19-24 deg give P around 5 % (within {AROUND_5:g} points)", ["1-3", "1-4"], around_5),
        row("75 and 105 mm clog within 2.5 s of first contact", ["1-2", "2-2"],
            within(["1-2", "2-2"], 2.5)),
        row(f"135 mm needs about 4 s (within {ABOUT_4:g} s)", ["2-3"], about_4),
        row("the 150 mm flexible net never stabilises: it leaks continuously", ["150_flexible"], leaks),
        row("the 150 mm RNB has a higher P than 75-135 mm but is stable within 3 s",
            ["1-2", "2-2", "2-3", "150_rnb"], rnb),
    ])


def statements_markdown(table):
    lines = ["| the paper (Section 5) | cases | our runs | verdict |", "|---|---|---|---|"]
    lines += [f"| {r.statement} | {r.cases} | {r.ours} | {r.verdict} |" for r in table.itertuples()]
    return "\n".join(lines) + "\n"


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
    statements = statements_markdown(paper_statements(summary))
    (args.out_dir / "statements.md").write_text(statements)
    print(statements)
    return 0


if __name__ == "__main__":
    sys.exit(main())
