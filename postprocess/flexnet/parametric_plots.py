#!/usr/bin/env python3
"""Plots of the parametric study (cases/parametric, Table 5) from the summary that
cases/parametric/run_sweep.py writes and each case's time series:

  passing_group1.png   P against time since first contact for the friction group 1-1 ... 1-4
                       (the paper's Fig. 10a)
  passing_group2.png   the same for the mesh-size group: 75 (1-2 = 2-1), 105, 135, 150 mm
                       flexible and the 150 mm RNB (Fig. 11)
  design_charts.png    final P against the angle of repose (group 1), final P against the
                       relative mesh size D_rm and stabilisation time against D_rm (group 2),
                       flexible nets as a line, the RNB as a separate marker; each point the
                       mean over the case's runs (seeds) with its 95 % interval
  drm_chart.png        final P, stabilisation time and the deposit at the net against D_rm
                       for Group 2 (the paper's meshes) and the D_rm family (the paper's D_rm
                       for our grains), and P against the mesh: does clogging follow D_rm or
                       the mesh alone? (drawn once a D_rm family case has a finished run)
  design_table.csv     the rows the charts are drawn from (group 1, 2 or drm)
  case_statistics.csv  per case and quantity of the summary (P and P by route, the times to a
                       stable deposit and to 95 / 99 % of P, peak deflection, deposit height,
                       the wedge, segregation): its finished runs' mean, standard deviation
                       and 95 % interval (postprocess/run_statistics.py's statistics)
  cases.md             case_statistics.csv as one Markdown row per case (mean [95 % interval])
  statements.md        the paper's seven statements of Section 5, and its conclusions' design rule
                       in D_rm (on the D_rm family), next to what the runs show,
                       each with the numbers, a verdict judged by 95 % intervals over the
                       seeds (agrees, disagrees, not resolved) and, where not resolved, the
                       seeds per case that the measured spread says would resolve it
  statements.csv       every comparison behind them, one row each (paper_statements_parts)

  flexnet parametric cases/parametric/output/summary.csv \
      --out cases/parametric/output [--d-rm paper]

--d-rm chooses the D_rm on the charts' axis: `grains` (default: d_m over the d90 of the grains
the runs generated) or `paper` (d_m over the paper's d90 of 43 mm, the values it quotes).
A case without a run is left out; a case with runs whose stabilisation never came (a net
still leaking at the end of the run) has an open triangle at the top of its axis, labelled
with how many of its runs. The P(t) plots read each run's time series from its folder beside
the summary (<case>_seed<seed>/timeseries.csv); a run without one is left out of them, with a
message, and everything else is written from the summary alone.
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet import run_statistics
from flexnet.barrier_plots import first_contact_time, plot_passing_ratio, read_timeseries, since_contact
from flexnet import files, paper, stats
from flexnet.decks import ROOT, deck_variables
from flexnet.runs import seed_folder
from flexnet.plotting import command_line, guarded, pyplot, save

GROUP1 = ["1-1", "1-2", "1-3", "1-4"]
GROUP2 = ["1-2", "2-2", "2-3", "150_flexible", "150_rnb"]
DRM = list(paper.DRM_FAMILY)


def group_rows(summary, cases):
    """The summary's rows of these cases, in this order (cases without a row are left out)."""
    rows = summary.set_index("case")
    return rows.loc[[c for c in cases if c in rows.index]].reset_index()


def curve_label(row):
    net = "RNB" if int(row["rigid"]) else "flexible"
    return f"{row['case']}: phi {row['phi_deg']:g} deg, {row['mesh_mm']:g} mm {net}"


def _mean_interval(values):
    """(mean, low, high) of the values; NaN when any is NaN (a run that never stabilised) or
    the interval where there is one value."""
    values = np.asarray(values, dtype=float)
    if np.isnan(values).any():
        return np.nan, np.nan, np.nan
    if len(values) < 2:
        return float(values[0]), np.nan, np.nan
    return stats.mean_interval(values)


def design_table(summary, d_rm="grains"):
    """One row per finished case of either group with the chart quantities over its runs
    (seeds): group, case, phi, D_rm (the chosen one), runs, the final P's, the stabilisation
    time's (NaN where a run never stabilised) and the final deposit height's at the net mean
    and 95 % interval, rigid. A run
    still going (summary column finished false) is left out: its P and stabilisation are not
    final yet."""
    column = {"grains": "D_rm", "paper": "D_rm_paper"}[d_rm]
    rows = []
    for name, cases in (("1", GROUP1), ("2", GROUP2), ("drm", DRM)):
        finished = _cases(summary, cases)[0]
        for case in dict.fromkeys(finished.index):
            runs = finished.loc[[case]]
            p, p_low, p_high = _mean_interval(runs["P_final_percent"])
            t, t_low, t_high = _mean_interval(runs["t_stable_s"])
            h, h_low, h_high = _mean_interval(runs["deposit_final_m"])
            rows.append({"group": name, "case": case, "phi_deg": runs["phi_deg"].iloc[0],
                         "D_rm": runs[column].mean(), "mesh_mm": runs["mesh_mm"].iloc[0], "runs": len(runs), "P_final_percent": p,
                         "P_ci_low": p_low, "P_ci_high": p_high, "t_stable_s": t, "t_ci_low": t_low,
                         "t_ci_high": t_high, "deposit_m": h, "deposit_ci_low": h_low, "deposit_ci_high": h_high,
                         "never_stable": int(runs["t_stable_s"].isna().sum()),
                         "rigid": int(runs["rigid"].iloc[0])})
    return pd.DataFrame(rows)


def case_statistics(summary):
    """Per case (Table 5's order, then the D_rm family) and quantity of run_statistics
    .QUANTITIES that the summary has: its finished runs' count, mean, sd and 95 % interval
    (a stabilisation that never came is left out of the mean: never_stable counts it; a case
    that never stabilised has a t_stable_s row of 0 runs)."""
    finished, _ = _cases(summary, list(dict.fromkeys(GROUP1 + GROUP2 + DRM)))
    if finished.empty:
        return pd.DataFrame(columns=["case", "quantity", "runs", "mean", "sd", "ci_low", "ci_high", "seeds",
                                     "never_stable"])
    table = finished.reset_index()
    table = table.assign(setting_material=table.get("material", ""),
                         seed_grains=table.get("seed_grains", ""))   # summaries before seeds have none
    result = pd.concat([run_statistics.statistics(runs).assign(case=case)
                        for case, runs in table.groupby("case", sort=False)], ignore_index=True)
    result.insert(0, "case", result.pop("case"))
    never = table.groupby("case", sort=False)["t_stable_s"].apply(lambda t: int(t.isna().sum()))
    result["never_stable"] = [never[c] if q == "t_stable_s" else 0 for c, q in zip(result["case"], result["quantity"])]
    stable = set(result[result["quantity"] == "t_stable_s"]["case"])
    unstable = [{"case": c, "quantity": "t_stable_s", "runs": 0, "never_stable": n,
                 "seeds": " ".join(str(s) for s in table[table["case"] == c]["seed_grains"])}
                for c, n in never.items() if c not in stable]
    return pd.concat([result.drop(columns=["setting"]), pd.DataFrame(unstable)], ignore_index=True)


# the per-case table's columns: (quantity, heading, scale to the heading's unit, decimals)
CASE_TABLE = (("P_final_percent", "final P (%)", 1.0, 2), ("P_through_percent", "through (points)", 1.0, 2),
              ("P_over_percent", "over the top (points)", 1.0, 2), ("P_under_percent", "under (points)", 1.0, 2),
              ("t_stable_s", "stable after contact (s)", 1.0, 2), ("t_P95_s", "95 % of P (s)", 1.0, 2),
              ("t_P99_s", "99 % of P (s)", 1.0, 2), ("deflection_max_m", "peak deflection (mm)", 1e3, 1),
              ("deposit_final_m", "deposit at the net (m)", 1.0, 3), ("wedge_angle_deg", "wedge slope (deg)", 1.0, 1),
              ("small_low_minus_high_points", "small grains low minus high (points)", 1.0, 1))


def case_table_markdown(statistics, summary):
    """case_statistics as one Markdown row per case: its mesh, net and phi, the runs, and per
    CASE_TABLE quantity "mean [95 % interval]" (the mean alone with one run; "never (n)" for a
    stabilisation that never came in n runs)."""
    runs = summary.drop_duplicates("case").set_index("case")
    cells = statistics.set_index(["case", "quantity"])
    lines = ["| case | phi (deg) | mesh (mm) | net | runs | " + " | ".join(h for _, h, _, _ in CASE_TABLE) + " |",
             "|---" * (5 + len(CASE_TABLE)) + "|"]
    for case in dict.fromkeys(statistics["case"]):
        row = runs.loc[case]
        counts = [cells.loc[(case, q), "runs"] for q, _, _, _ in CASE_TABLE if (case, q) in cells.index]
        text = []
        for quantity, _, scale, digits in CASE_TABLE:
            if (case, quantity) not in cells.index:
                text.append("-")
                continue
            c = cells.loc[(case, quantity)]
            value = "" if c["runs"] == 0 else f"{scale * c['mean']:.{digits}f}"
            if c["runs"] > 1:
                value += f" [{scale * c['ci_low']:.{digits}f}, {scale * c['ci_high']:.{digits}f}]"
            if quantity == "t_stable_s" and c["never_stable"] > 0:
                value = (value + "; " if value else "") + f"never ({c['never_stable']:.0f})"
            text.append(value)
        net = "RNB" if int(row["rigid"]) else "flexible"
        lines.append(f"| {case} | {row['phi_deg']:g} | {row['mesh_mm']:g} | {net} | {max(counts):.0f} | "
                     + " | ".join(text) + " |")
    return "\n".join(lines) + "\n"


def _errors(frame, column, low, high):
    """matplotlib's yerr (distances below and above) of intervals, 0 where there is none."""
    return np.nan_to_num(np.vstack([frame[column] - frame[low], frame[high] - frame[column]]))


def _count_never(ax, leaking, x, top, colour, done=None):
    """Beside each case's never-stable triangle, how many of its runs never stabilised: one of
    three is a case whose net sometimes clogs, not one that always leaks. done: the cases
    annotated already (2-3 is in two families), which are skipped and added to."""
    done = set() if done is None else done
    for _, row in leaking.iterrows():
        if row["case"] in done:
            continue
        done.add(row["case"])
        ax.annotate(f"{row['never_stable']:.0f} of {row['runs']:.0f}", (row[x], top),
                    textcoords="offset points", xytext=(5, -3), fontsize=7, color=colour)


def plot_design_charts(table, path, d_rm_label):
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    g1 = table[table["group"] == "1"].sort_values("phi_deg")
    g2 = table[table["group"] == "2"].sort_values("D_rm")
    flexible, rigid = g2[g2["rigid"] == 0], g2[g2["rigid"] == 1]
    axes[0].errorbar(g1["phi_deg"], g1["P_final_percent"], _errors(g1, "P_final_percent", "P_ci_low", "P_ci_high"),
                     fmt="o-", color="k", capsize=3)
    axes[0].set_xlabel("angle of repose phi (deg)")
    axes[0].set_ylabel("final passing ratio P (%)")
    for frame, style, colour, label in ((flexible, "o-", "k", "flexible net"), (rigid, "s", "tab:red", "RNB")):
        axes[1].errorbar(frame["D_rm"], frame["P_final_percent"],
                         _errors(frame, "P_final_percent", "P_ci_low", "P_ci_high"), fmt=style, color=colour,
                         capsize=3, label=label)
    axes[1].set_ylabel("final passing ratio P (%)")
    stable = g2["t_stable_s"]
    top = 1.15 * np.nanmax(stable) if stable.notna().any() else 1.0
    for frame, style, colour in ((flexible, "o-", "k"), (rigid, "s", "tab:red")):
        axes[2].errorbar(frame["D_rm"], frame["t_stable_s"], _errors(frame, "t_stable_s", "t_ci_low", "t_ci_high"),
                         fmt=style, color=colour, capsize=3)
        leaking = frame[frame["t_stable_s"].isna()]
        axes[2].plot(leaking["D_rm"], np.full(len(leaking), top), "^", color=colour,
                     markerfacecolor="none", label="runs never stable (k of n)" if len(leaking) else None)
        _count_never(axes[2], leaking, "D_rm", top, colour)
    axes[2].set_ylim(0.0, 1.1 * top)
    axes[2].set_ylabel("stabilisation time after contact (s)")
    for ax in axes[1:]:
        ax.set_xlabel(f"relative mesh size D_rm ({d_rm_label})")
    axes[1].legend()
    if g2["t_stable_s"].isna().any():
        axes[2].legend()
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle("Parametric study (Table 5): final P and time to a stable deposit, means with 95 % intervals over the seeds")
    save(fig, path)


def net_top_m(deck=ROOT / "cases/parametric/in.barrier"):
    """The height of the parametric net's top above the bed (m): its basal gap plus its height."""
    values = deck_variables(deck, [])
    return float(values["gap"]) + float(values["net_h"])


def plot_drm_chart(table, path, d_rm_label, net_top=None):
    """Does clogging follow the relative mesh size or the mesh alone? Final P and the
    stabilisation time of Group 2 (the paper's meshes) and of the D_rm family (the paper's
    D_rm for our grains) against D_rm, and P against the mesh, flexible nets as lines, the RNBs
    as markers, each point a case's mean with its 95 % interval (a case with a run that never
    stabilised is an open triangle at the top of its panel, labelled k of n runs); dotted,
    where the paper's flexible net leaked continuously. A third panel has the final deposit at the net against D_rm, the
    net's top (net_top, m; default the parametric deck's) dashed: a net that clogs fills to
    its top, while P also stops growing once the flow is over, clogged or not."""
    net_top = net_top_m() if net_top is None else net_top
    plt = pyplot()
    fig, grid = plt.subplots(2, 2, figsize=(10, 7.6))
    axes = [grid[0, 0], grid[0, 1], grid[1, 1], grid[1, 0]]   # P, stabilisation, P by mesh, deposit
    families = (("2", "Group 2: the paper's meshes", "k", "o"), ("drm", "the paper's D_rm for our grains", "tab:blue", "D"))
    # a case with a run that never stabilised: an open triangle at the top of the stabilisation panel
    stable = table[table["group"].isin(["2", "drm"])]["t_stable_s"]
    top = 1.15 * np.nanmax(stable) if stable.notna().any() else 1.0
    counted = set()
    for group, label, colour, marker in families:
        rows = table[table["group"] == group].sort_values("mesh_mm")
        for rigid, style, suffix in ((0, "-", ""), (1, "none", " (RNB)")):
            part = rows[rows["rigid"] == rigid]
            if part.empty:
                continue
            common = dict(color=colour, marker="s" if rigid else marker, linestyle=style, capsize=3)
            p_err = _errors(part, "P_final_percent", "P_ci_low", "P_ci_high")
            axes[0].errorbar(part["D_rm"], part["P_final_percent"], p_err, label=label + suffix, **common)
            axes[1].errorbar(part["D_rm"], part["t_stable_s"], _errors(part, "t_stable_s", "t_ci_low", "t_ci_high"),
                             **common)
            leaking = part[part["t_stable_s"].isna()]
            axes[1].plot(leaking["D_rm"], np.full(len(leaking), top), "^", color=colour, markerfacecolor="none")
            _count_never(axes[1], leaking, "D_rm", top, colour, counted)
            axes[2].errorbar(part["mesh_mm"], part["P_final_percent"], p_err, **common)
            axes[3].errorbar(part["D_rm"], part["deposit_m"], _errors(part, "deposit_m", "deposit_ci_low",
                                                                     "deposit_ci_high"), **common)
    # where the paper's flexible net leaked continuously (Section 5.2: 150 mm, D_rm 3.49 by its
    # d90): if clogging follows D_rm ours leaks there on the D_rm panels, if it follows the mesh
    # alone at 150 mm on the mesh panel
    leak_mesh = max(paper.D_RM_OF_MESH)
    for ax, x in ((axes[0], paper.D_RM_OF_MESH[leak_mesh]), (axes[1], paper.D_RM_OF_MESH[leak_mesh]),
                  (axes[2], leak_mesh), (axes[3], paper.D_RM_OF_MESH[leak_mesh])):
        ax.axvline(x, color="tab:red", linestyle=":", linewidth=1.2,
                   label="the paper's net that leaks" if ax is axes[0] else None)
    axes[1].set_ylim(0.0, 1.1 * top)
    axes[0].set_ylabel("final passing ratio P (%)")
    axes[1].set_ylabel("stabilisation time after contact (s)\n(triangle: k of n runs never stable)")
    axes[2].set_ylabel("final passing ratio P (%)")
    axes[3].axhline(net_top, color="0.4", linestyle="--", linewidth=1.0, label="the net's top")
    axes[3].set_ylim(0.0, 1.15 * net_top)
    axes[3].set_ylabel("final deposit height at the net (m)")
    axes[3].legend(fontsize=8)
    for ax in (axes[0], axes[1], axes[3]):
        ax.set_xlabel(f"relative mesh size D_rm ({d_rm_label})")
    axes[2].set_xlabel("mesh size (mm)")
    axes[0].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle("P, stabilisation and deposit against the relative mesh size, both mesh families")
    save(fig, path)


# Section 5's statements, the numbers they name and how their words are read are
# flexnet.paper's (STATEMENTS, AROUND_POINTS, ABOUT_SECONDS); a comparison is resolved when its 95 % interval lies on one side of the statement's bound;
# the seeds per case that would resolve one follow from its measured spread (searched up to
# MAX_SEEDS)
MAX_SEEDS = 1000


def _seeds_needed(spread2, distance):
    """The fewest seeds per case n (at least 3) whose 95 % interval, of half-width
    t(n - 1) sqrt(spread2 / n) at the measured spread, is narrower than distance; inf beyond
    MAX_SEEDS."""
    for n in range(3, MAX_SEEDS + 1):
        if stats.t_quantile(n - 1) * np.sqrt(spread2 / n) < distance:
            return float(n)
    return float("inf")


def finished_mask(summary):
    """True for the summary's runs that reached their end (run_sweep.py's finished column, as
    booleans or, read back from a CSV, as text)."""
    return summary["finished"].astype(str).str.lower().isin(["true", "1"])


def _cases(summary, cases):
    """The finished runs among these cases, indexed by case (one row per run), and what keeps
    the others out ("1-2 unfinished", "2-3 not run")."""
    rows = group_rows(summary, cases).set_index("case")
    started = set(rows.index)
    if "finished" in rows:
        rows = rows[finished_mask(rows)]
    return rows, [f"{c} {'unfinished' if c in started else 'not run'}"
                  for c in cases if c not in rows.index]


def case_values(runs, case, column):
    """A case's finished runs' values of one column (NaN kept: a stabilisation that never came)."""
    rows, _ = _cases(runs, [case])
    if case not in rows.index:
        return np.array([])
    return np.atleast_1d(rows.loc[[case], column].to_numpy(dtype=float))


def _judged(low, high, lo, hi):
    """The verdict of an interval [low, high] for a statement that the quantity lies in [lo, hi]
    (either end may be infinite)."""
    if lo <= low and high <= hi:
        return "agrees"
    if high < lo or low > hi:
        return "disagrees"
    return "not resolved"


def _part(statement, comparison, cases, values, mean, low, high, verdict, seeds, bound=(np.nan, np.nan)):
    """A comparison's row; bound (the paper's value, tolerance) says what the statement asks of
    the mean: within value +- tolerance, at most value (tolerance 0, a bound from above), or
    above value (a difference, 0 and 0)."""
    return {"statement": statement, "comparison": comparison, "cases": " ".join(cases), "ours": values,
            "mean": mean, "ci_low": low, "ci_high": high,
            "runs": min(len(v) for v in seeds[0]) if seeds[0] else 0, "verdict": verdict,
            "seeds_to_resolve": seeds[1], "paper": bound[0], "tolerance": bound[1]}


def _missing(runs, cases, column="P_final_percent"):
    return [f"{c} {'unfinished' if c in set(runs['case']) else 'not run'}" for c in cases
            if len(case_values(runs, c, column)) == 0]


def _fmt(values, unit):
    return ", ".join("never" if np.isnan(v) else f"{v:.2f}" for v in values) + f" {unit}"


def band_part(runs, statement, case, column, lo, hi, unit, label):
    """The statement that a case's mean of column lies in [lo, hi], judged by its interval; a
    stabilisation time that never came counts as beyond any bound."""
    bound = (hi, 0.0) if np.isinf(lo) else (0.5 * (lo + hi), 0.5 * (hi - lo))
    missing = _missing(runs, [case])
    if missing:
        return _part(statement, label, [case], ", ".join(missing), np.nan, np.nan, np.nan, "not run", ([], np.nan),
                     bound)
    v = case_values(runs, case, column)
    text = f"{case}: {_fmt(v, unit)}"
    never = np.isnan(v)
    if never.all():
        verdict = "disagrees" if np.isfinite(hi) and len(v) >= 2 else "not resolved"
        return _part(statement, label, [case], text, np.inf, np.inf, np.inf, verdict, ([v], np.nan), bound)
    if never.any() or len(v) < 2:
        # a run that never stabilised lies beyond every bound: with every run outside [lo, hi]
        # (two or more) the statement disagrees whatever the mean of the others
        outside = never | (v < lo) | (v > hi)
        verdict = "disagrees" if len(v) >= 2 and outside.all() and np.isfinite(hi) else "not resolved"
        return _part(statement, label, [case], text, np.nanmean(v), np.nan, np.nan, verdict, ([v], np.nan),
                     bound)
    mean, low, high = stats.mean_interval(v)
    verdict = _judged(low, high, lo, hi)
    seeds = np.nan
    if verdict == "not resolved":
        seeds = _seeds_needed(np.var(v, ddof=1), min(abs(mean - lo), abs(mean - hi)))
    return _part(statement, label, [case], text, mean, low, high, verdict, ([v], seeds), bound)


def difference_part(runs, statement, case_a, case_b, label, cases=None, column="P_final_percent", unit="%"):
    """The statement that case_b's mean exceeds case_a's, judged by the Welch interval of the
    difference b - a (cases: those the comparison stands for, if more than the two)."""
    cases = cases or [case_a, case_b]
    missing = _missing(runs, cases, column)
    if missing:
        return _part(statement, label, cases, ", ".join(missing), np.nan, np.nan, np.nan, "not run", ([], np.nan),
                     (0.0, 0.0))
    a, b = case_values(runs, case_a, column), case_values(runs, case_b, column)
    text = f"{case_a}: {_fmt(a, unit)}; {case_b}: {_fmt(b, unit)}"
    if min(len(a), len(b)) < 2:
        return _part(statement, label, cases, text, b.mean() - a.mean(), np.nan, np.nan, "not resolved",
                     ([a, b], np.nan), (0.0, 0.0))
    diff, _, _, low, high = stats.welch_difference(a.mean(), a.std(ddof=1), len(a), b.mean(), b.std(ddof=1), len(b))
    verdict = _judged(low, high, 0.0, np.inf)
    seeds = np.nan
    if verdict == "not resolved":
        seeds = _seeds_needed(np.var(a, ddof=1) + np.var(b, ddof=1), abs(diff))
    return _part(statement, label, cases, text, diff, low, high, verdict, ([a, b], seeds), (0.0, 0.0))


def never_part(runs, statement, case):
    """The statement that a case never stabilises: agrees when none of its runs (two or more)
    stabilised, disagrees when all did."""
    label = f"{case}: runs that never stabilise"
    missing = _missing(runs, [case])
    if missing:
        return _part(statement, label, [case], ", ".join(missing), np.nan, np.nan, np.nan, "not run", ([], np.nan))
    v = case_values(runs, case, "t_stable_s")
    never = int(np.isnan(v).sum())
    verdict = "not resolved"
    if len(v) >= 2 and never == len(v):
        verdict = "agrees"
    elif len(v) >= 2 and never == 0:
        verdict = "disagrees"
    return _part(statement, label, [case], f"{case}: stable after {_fmt(v, 's')}; {never} of {len(v)} never",
                 float(never), np.nan, np.nan, verdict, ([v], np.nan))


def paper_statements_parts(runs):
    """Every comparison that Section 5's seven statements and the conclusions' design rule (in
    D_rm, judged on the D_rm family) need, one row each, judged by 95 %
    intervals over the seeds of each case (finished runs only): statement, comparison, cases,
    ours (the runs' values), mean (of the quantity or of the difference), ci_low, ci_high, runs
    (seeds of the case with fewest), verdict (agrees, disagrees, not resolved, not run),
    seeds_to_resolve (per case, from the measured spread, where not resolved), and what the
    statement asks (paper, tolerance: _part)."""
    s = paper.STATEMENTS
    around, about = paper.AROUND_POINTS, paper.ABOUT_SECONDS
    p5, t135 = paper.LOW_FRICTION_P_PERCENT, paper.MESH_135_ABOUT_S
    s1, s2, s4, s6, s7, s8, s9 = (s[k] for k in ("friction", "dam", "clog", "flexible_150", "rnb_150", "majority",
                                                  "arches"))
    s3 = f"{s['low_friction_p']} (within {around:g} points)"
    s5 = f"{s['mesh_135']} (within {about:g} s)"
    parts = []
    for high, low in zip(GROUP1, GROUP1[1:]):   # 35 > 30 > 24 > 19 deg
        parts.append(difference_part(runs, s1, high, low, f"P({low}) - P({high}) > 0"))
    for case in ("1-1", "1-2"):
        parts.append(band_part(runs, s2, case, "t_stable_s", -np.inf, paper.DAM_WITHIN_S, "s",
                               f"t_stable({case}) <= {paper.DAM_WITHIN_S:g} s"))
    for case in ("1-3", "1-4"):
        parts.append(band_part(runs, s3, case, "P_final_percent", p5 - around, p5 + around, "%",
                               f"P({case}) in {p5:g} +- {around:g} %"))
    for case in ("1-2", "2-2"):
        parts.append(band_part(runs, s4, case, "t_stable_s", -np.inf, paper.CLOG_WITHIN_S, "s",
                               f"t_stable({case}) <= {paper.CLOG_WITHIN_S:g} s"))
    parts.append(band_part(runs, s5, "2-3", "t_stable_s", t135 - about, t135 + about, "s",
                           f"t_stable(2-3) in {t135:g} +- {about:g} s"))
    parts.append(never_part(runs, s6, "150_flexible"))
    smaller = ["1-2", "2-2", "2-3"]
    means = {c: np.nanmean(case_values(runs, c, "P_final_percent")) for c in smaller
             if len(case_values(runs, c, "P_final_percent"))}
    largest = max(means, key=means.get) if len(means) == len(smaller) else "2-3"
    parts.append(difference_part(runs, s7, largest, "150_rnb", f"P(150_rnb) - P({largest}, the largest of 75-135 mm) > 0",
                                 smaller + ["150_rnb"]))
    parts.append(band_part(runs, s7, "150_rnb", "t_stable_s", -np.inf, paper.RNB_150_WITHIN_S, "s",
                           f"t_stable(150_rnb) <= {paper.RNB_150_WITHIN_S:g} s"))
    # the conclusions' design rule, stated in D_rm, tested on the D_rm family (the paper's D_rm
    # for our grains): drm_240 stands at D_rm 3.10, drm_270 at 3.49
    parts.append(band_part(runs, s8, "drm_240", "P_final_percent", -np.inf, paper.MAJORITY_P_PERCENT, "%",
                           f"P(drm_240) < {paper.MAJORITY_P_PERCENT:g} %"))
    parts.append(never_part(runs, s9, "drm_270"))
    return pd.DataFrame(parts)


def combined_verdict(verdicts):
    """A statement's verdict from its comparisons': disagrees if any does, agrees if all do,
    not run if any has no run, else not resolved."""
    verdicts = list(verdicts)
    if "disagrees" in verdicts:
        return "disagrees"
    if all(v == "agrees" for v in verdicts):
        return "agrees"
    return "not run" if "not run" in verdicts else "not resolved"


def paper_statements(runs):
    """One row per statement of Section 5: statement, cases, ours (its comparisons with their
    intervals), verdict (combined_verdict) and the seeds per case that would resolve it."""
    parts = paper_statements_parts(runs)
    rows = []
    for statement, group in parts.groupby("statement", sort=False):
        ours = "; ".join(_part_text(r) for r in group.itertuples())
        cases = " ".join(dict.fromkeys(" ".join(group["cases"]).split()))
        seeds = group["seeds_to_resolve"].max()
        rows.append({"statement": statement, "cases": cases, "ours": ours,
                     "verdict": combined_verdict(group["verdict"]), "seeds_to_resolve": seeds})
    return pd.DataFrame(rows)


def _part_text(r):
    if r.verdict == "not run":
        return f"{r.comparison}: {r.ours}"
    interval = "" if np.isnan(r.ci_low) else f" [{r.ci_low:.2f}, {r.ci_high:.2f}]"
    mean = "" if np.isnan(r.mean) or r.comparison.endswith("never stabilise") else f", mean {r.mean:.2f}{interval}"
    return f"{r.comparison}: {r.verdict} ({r.ours}{mean})"


def statements_markdown(table):
    lines = ["| the paper (Section 5) | cases | our runs (mean [95 % interval]) | verdict | seeds per case to resolve |",
             "|---|---|---|---|---|"]
    for r in table.itertuples():
        seeds = "" if np.isnan(r.seeds_to_resolve) else (
            "more than 100" if np.isinf(r.seeds_to_resolve) or r.seeds_to_resolve > 100 else f"{r.seeds_to_resolve:.0f}")
        lines.append(f"| {r.statement} | {r.cases} | {r.ours} | {r.verdict} | {seeds} |")
    return "\n".join(lines) + "\n"


def run_series(summary_path, row):
    """The time series of one run (a summary row), next to the summary: output/<case>_seed<seed>/
    timeseries.csv, or output/<case>/ for a run at the deck's own seed."""
    return read_timeseries(Path(summary_path).parent / seed_folder(row["case"], row.get("seed_grains"))
                           / "timeseries.csv")


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("summary", type=Path, help="summary.csv of cases/parametric/run_sweep.py")
    parser.add_argument("--out", "--out-dir", dest="out_dir", metavar="FOLDER", type=Path, required=True, help="where the plots go")
    parser.add_argument("--d-rm", choices=["grains", "paper"], default="grains",
                        help="which D_rm the charts use (default: grains)")
    args = parser.parse_args(argv)
    summary = pd.read_csv(args.summary)
    args.out_dir.mkdir(parents=True, exist_ok=True)
    missing = {}   # time series not found (1-2 is in both groups: once)
    for name, cases in (("passing_group1.png", GROUP1), ("passing_group2.png", GROUP2)):
        curves = {}
        for _, row in group_rows(summary, cases).iterrows():
            try:
                frame = run_series(args.summary, row)
            except FileNotFoundError as error:
                missing.setdefault(error.filename)
                continue
            if not np.isnan(first_contact_time(frame)):
                curves.setdefault(curve_label(row), []).append(since_contact(frame))
        if curves:
            # each case's seeds under one label, so in one colour (plot_passing_ratio)
            group = "Group 1, the friction angle" if cases is GROUP1 else "Group 2, the mesh size"
            plot_passing_ratio([(f"{label} ({len(frames)} run{'s' if len(frames) > 1 else ''})", frame)
                                for label, frames in curves.items() for frame in frames], args.out_dir / name,
                               title=f"Table 5's {group}")
    if missing:
        # the tables and statements need the summary only; the curves need each run's folder
        print(f"parametric_plots: {len(missing)} runs of the summary have no time series next to it "
              f"(first: {next(iter(missing))}), so their P(t) curves are left out; each run's folder "
              "<case>_seed<seed> belongs beside the summary", file=sys.stderr)
    table = design_table(summary, args.d_rm)
    files.write_csv(table, args.out_dir / "design_table.csv", index=False)
    statistics = case_statistics(summary)
    files.write_csv(statistics, args.out_dir / "case_statistics.csv", index=False)
    if not statistics.empty:
        files.write_text(args.out_dir / "cases.md", case_table_markdown(statistics, summary))
    label = "d90 of the grains" if args.d_rm == "grains" else "paper's d90 = 43 mm"
    plot_design_charts(table, args.out_dir / "design_charts.png", label)
    if (table["group"] == "drm").any():
        plot_drm_chart(table, args.out_dir / "drm_chart.png", label)
    print(table.to_string(index=False))
    files.write_csv(paper_statements_parts(summary), args.out_dir / "statements.csv")
    statements = statements_markdown(paper_statements(summary))
    files.write_text(args.out_dir / "statements.md", statements)
    print(statements)
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
