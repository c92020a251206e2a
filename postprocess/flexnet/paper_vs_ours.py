#!/usr/bin/env python3
"""The one validation table: every comparison of ours with the paper, made from the committed
reference results (never typed by hand), as cases/paper_vs_ours.csv with the columns
quantity, paper, ours, ci_low, ci_high, runs, tolerance, verdict, source.

ours is the mean over the runs (seeds) and [ci_low, ci_high] its 95 % Student's t interval
(flexnet.stats). The verdict: "agrees" when the interval lies within what the paper's words
allow, "disagrees" when it lies wholly outside, "not resolved" otherwise (more seeds narrow it)
or with one run only; how each kind of words is read ("around 1.7 %": within 0.5 points;
"about 4 s": within 0.5 s; "within 2 s": a bound with no tolerance; "never stabilises") is
one rule per kind, in flexnet.paper. "not measured" where the committed data have no run yet
(the row says which file will hold it); "no number in the paper" where the paper shows the
quantity only in a figure.

  flexnet table              # writes cases/paper_vs_ours.csv
  flexnet table --check      # exit 1 if the file is not current
"""
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet import files, paper, parametric_plots, stats
from flexnet.decks import ROOT, deck_variables
from flexnet.plotting import command_line, guarded

COLUMNS = ["quantity", "paper", "ours", "ci_low", "ci_high", "runs", "tolerance", "verdict", "source"]
TABLE = ROOT / "cases" / "paper_vs_ours.csv"
# the real-size pile protocol whose piles the issue and calibration/README.md quote for Table 1's
# pairs as printed (a tube of the paper's size on a base of fixed spheres)
TABLE1_PROTOCOL = "ampl=1.0 lift_v=0.05 t_max=45 base_spheres=1 base_own=1 base_w=1.6"
ANGLE_TOLERANCE = 1.0       # deg: the calibration's target
# how the paper's words are read, the same rule in every row (flexnet.paper): "around X %"
# within AROUND_POINTS, a bound ("within 2 s") with no tolerance
P_TOLERANCE = paper.AROUND_POINTS
BOUND_TOLERANCE = 0.0
FULL_P, FULL_WITHIN = paper.FULL_SCALE_P_PERCENT, paper.FULL_SCALE_STABLE_WITHIN_S
MATERIALS = ROOT / "calibration/sand_pile/reference/material_piles.csv"


def verdict(paper_value, ci_low, ci_high, tolerance, runs, upper_bound=False):
    """agrees / disagrees / not resolved / not measured / no number in the paper (see above);
    with upper_bound the paper's value is a bound the quantity stays below."""
    if runs == 0:
        return "not measured"
    if paper_value is None or (isinstance(paper_value, float) and math.isnan(paper_value)):
        return "no number in the paper"
    if runs < 2 or math.isnan(ci_low):
        return "not resolved"
    if upper_bound:
        if ci_high <= paper_value + tolerance:
            return "agrees"
        return "disagrees" if ci_low > paper_value + tolerance else "not resolved"
    if paper_value - tolerance <= ci_low and ci_high <= paper_value + tolerance:
        return "agrees"
    if ci_high < paper_value - tolerance or ci_low > paper_value + tolerance:
        return "disagrees"
    return "not resolved"


def row(quantity, paper_value, values, tolerance, source, upper_bound=False):
    """A row from the runs' values of one quantity (upper_bound: see verdict)."""
    values = [v for v in values if not pd.isna(v)]
    mean, low, high = stats.mean_interval(values) if values else (float("nan"),) * 3
    return {"quantity": quantity, "paper": paper_value, "ours": mean, "ci_low": low, "ci_high": high,
            "runs": len(values), "tolerance": tolerance,
            "verdict": verdict(paper_value, low, high, tolerance, len(values), upper_bound), "source": source}


def relative(path):
    return str(Path(path).relative_to(ROOT))


def calibrated_angle_rows(path=MATERIALS, real_size=ROOT / "calibration/sand_pile/reference/material_piles_real.csv"):
    """The angle of repose of each calibrated set (its verification piles) against its target,
    and of the sets piled at real size too (the scale effect: the real material stands at 30)."""
    def piles(file):
        return pd.read_csv(file) if Path(file).exists() else pd.DataFrame(columns=["material", "repose_deg"])

    amplified, real = piles(path), piles(real_size)
    rows = [row(f"angle of repose of material phi{target:g}, amplified pile (deg)", target,
                amplified[amplified["material"] == f"phi{target:g}"]["repose_deg"].tolist(), ANGLE_TOLERANCE,
                relative(path)) for target in (p.phi_deg for p in paper.TABLE1)]
    for name in sorted(real["material"].unique()):
        target = float(name[3:]) if name.startswith("phi") else float("nan")
        rows.append(row(f"angle of repose of material {name}, real-size pile (deg)", target,
                        real[real["material"] == name]["repose_deg"].tolist(), ANGLE_TOLERANCE, relative(real_size)))
    return rows


def calibrated_sliding_row(path=ROOT / "calibration/column_sliding/reference/inverse.csv", material="phi30"):
    """The column of the amplified grains sliding at the calibrated set's mu_sc."""
    mu_sc = float(deck_variables(ROOT / "calibration/column_sliding/in.column_sliding", [("material", material)])["mu_sc"])
    runs = pd.read_csv(path, dtype={"settings": str}) if Path(path).exists() else pd.DataFrame(
        columns=["mu_sc", "settings", "sliding_deg"])
    runs = runs[np.isclose(runs["mu_sc"].astype(float), mu_sc) & runs["settings"].fillna("").str.contains("ampl=1.8")]
    return row(f"column sliding angle at material {material}'s mu_sc {mu_sc:g}, amplified grains (deg)",
               paper.INTERFACE_FRICTION_DEG, runs["sliding_deg"].tolist(), ANGLE_TOLERANCE, relative(path))


def table1_rows(path=ROOT / "calibration/sand_pile/reference/angles.csv"):
    """Table 1's pairs as printed: our real-size piles against the paper's angles."""
    piles = pd.read_csv(path, dtype={"settings": str})
    piles = piles[piles["settings"].fillna("") == TABLE1_PROTOCOL]
    rows = []
    for pair in paper.TABLE1:
        hit = piles[np.isclose(piles["mu_s"], pair.mu_s) & np.isclose(piles["mu_r"], pair.mu_r)]
        rows.append(row(f"angle of repose at Table 1's mu_s {pair.mu_s:g}, mu_r {pair.mu_r:g}, real-size pile (deg)",
                        pair.phi_deg, hit["repose_deg"].tolist(), ANGLE_TOLERANCE, relative(path)))
    return rows


def sliding_row(path=ROOT / "calibration/column_sliding/reference/angles.csv"):
    """The column's continuous-sliding tilt at the paper's mu_sc (deck defaults, real-size grains)."""
    runs = pd.read_csv(path, dtype={"settings": str})
    runs = runs[(runs["settings"].fillna("") == "") & np.isclose(runs["mu_sc"], paper.SLIDING_MU_SC)]
    return row(f"column sliding angle at mu_sc {paper.SLIDING_MU_SC:g}, real-size grains (deg)",
               paper.INTERFACE_FRICTION_DEG, runs["sliding_deg"].tolist(), ANGLE_TOLERANCE, relative(path))


def amplification_rows(path=ROOT / "calibration/reference/summary.csv"):
    """Table 2 on the scale-down domain: each test's final P minus the original-size system's
    (C1-2), with its Welch interval from the summary's means and standard deviations. The
    paper's choice (C2-3: particles x1.8 with the mesh x1.5) retains like C1-2 (0 within the P
    tolerance); the other pairs are Fig. 6's, with no number in the paper."""
    summary = pd.read_csv(path)

    def case(test):
        hit = summary[summary["quantity"].str.startswith(f"final P of {test} ")]
        return hit.iloc[-1] if len(hit) else None

    original = "C1-2"
    rows = []
    for spec in paper.TABLE2:
        test = spec.test
        if test == original:
            continue
        chosen = test == paper.AMPLIFICATION_CHOICE
        what = "the paper's choice, " if chosen else ""
        quantity = (f"final P of {test} ({what}mesh {spec.mesh_m * 1e3:g} mm, {spec.mass_kg:g} kg, particles "
                    f"x{spec.ampl:g}) minus {original} (original size), scale-down domain (points"
                    + ("" if chosen else "; the paper: Fig. 6 only") + ")")
        paper_value = 0.0 if chosen else float("nan")
        tolerance = P_TOLERANCE if chosen else float("nan")
        a, b = case(test), case(original)
        if a is None or b is None:
            rows.append(row(quantity, paper_value, [], tolerance, relative(path)))
            continue
        diff, _, _, low, high = stats.welch_difference(b["ours"], b["spread"], b["runs"], a["ours"], a["spread"],
                                                       a["runs"])
        runs = int(min(a["runs"], b["runs"]))
        rows.append({"quantity": quantity, "paper": paper_value, "ours": diff, "ci_low": low, "ci_high": high,
                     "runs": runs, "tolerance": tolerance,
                     "verdict": verdict(paper_value, low, high, tolerance, runs), "source": relative(path)})
    return rows


FULL_SCALE_QUANTITIES = ("P_final_percent", "t_stable_s", "t_P95_s", "t_P99_s", "deflection_max_m", "deposit_final_m")


def calibrated_full_scale_rows(path=ROOT / "cases/full_scale/reference/phi30/runs.csv", material="phi30", net="bars",
                               quantities=FULL_SCALE_QUANTITIES):
    """The full-scale case with a material set (phi30, the calibrated one; paper30, Table 1's
    printed pair) and a net (bars, the deck's default until the calibrated wire_mesh replaced
    it): one row per quantity of `quantities` over its runs to rest (postprocess/
    run_statistics.py's rows, one per grain seed); "not measured" rows while the file does not
    exist."""
    runs = pd.read_csv(path) if Path(path).exists() else pd.DataFrame(columns=list(FULL_SCALE_QUANTITIES))
    source = relative(path)
    quantity = "full-scale {} with " + material + " and net " + net + " ({})"
    within = f"the paper: within {FULL_WITHIN:g} s"
    rows = {"P_final_percent": row(quantity.format("final P", "%"), FULL_P, runs["P_final_percent"], P_TOLERANCE,
                                   source),
            "t_stable_s": row(quantity.format("time from first contact to a stable deposit",
                                              f"s; the project's criterion; {within}"),
                              FULL_WITHIN, runs["t_stable_s"], BOUND_TOLERANCE, source, upper_bound=True),
            "t_P95_s": row(quantity.format("time from first contact until P reaches 95 % of its final value",
                                           f"s; {within}"),
                           FULL_WITHIN, runs["t_P95_s"], BOUND_TOLERANCE, source, upper_bound=True),
            "t_P99_s": row(quantity.format("time from first contact until P reaches 99 % of its final value",
                                           f"s; {within}"),
                           FULL_WITHIN, runs["t_P99_s"], BOUND_TOLERANCE, source, upper_bound=True),
            "deflection_max_m": row(quantity.format("peak net deflection", "m; the paper: Fig. 9a only"),
                                    float("nan"), runs["deflection_max_m"], float("nan"), source),
            "deposit_final_m": row(quantity.format("final deposit height at the net", "m; the paper: Fig. 9b only"),
                                   float("nan"), runs["deposit_final_m"], float("nan"), source)}
    return [rows[q] for q in quantities]


def statement_rows(path=ROOT / "cases/parametric/reference/summary.csv"):
    """Section 5's statements, one row per comparison they need (parametric_plots
    .paper_statements_parts, judged by 95 % intervals over each case's seeds) from the
    parametric sweep's committed summary (one row per run)."""
    parts = parametric_plots.paper_statements_parts(pd.read_csv(path))
    source = relative(path)
    return [{"quantity": f"Section 5, {p.statement}: {p.comparison}", "paper": p.paper, "ours": p.mean,
             "ci_low": p.ci_low, "ci_high": p.ci_high, "runs": p.runs, "tolerance": p.tolerance, "verdict": p.verdict,
             "source": source} for p in parts.itertuples()]


def fig10b_rows(path=ROOT / "cases/parametric/reference/summary.csv",
                wedges=ROOT / "cases/parametric/reference"):
    """Fig. 10b's statements on Group 1's final deposits, each step of friction a difference of
    two cases' means with its Welch interval (parametric_plots.difference_part): the wedge's
    height at the net (the sweep's summary), its length to where the surface falls below 0.1 m
    (wedges_group1_seed<seed>.csv, postprocess/wedge_overlay.py) and the share that passed over
    it; and the reverse segregation in each case (the small groups' share low in the wedge minus
    high, > 0)."""
    summary = pd.read_csv(path)
    label_case = {f"{p.phi_deg:g} deg": p.case for p in paper.TABLE5 if p.case in parametric_plots.GROUP1}
    frames = [pd.read_csv(f).assign(seed_grains=int(f.stem.rsplit("seed", 1)[1]))
              for f in sorted(Path(wedges).glob("wedges_group1_seed*.csv"))]
    lengths = pd.concat(frames) if frames else pd.DataFrame(columns=["run", "length_m", "seed_grains"])
    lengths = lengths.assign(case=lengths["run"].map(label_case), finished=True)
    s = paper.STATEMENTS
    steps = list(zip(parametric_plots.GROUP1, parametric_plots.GROUP1[1:]))   # (higher, lower friction)
    parts = []
    for high, low in steps:
        parts.append((parametric_plots.difference_part(summary, s["wedge_higher"], high, low,
                                                       f"H({low}) - H({high}) > 0", column="wedge_net_m", unit="m"),
                      path))
    for high, low in steps:
        parts.append((parametric_plots.difference_part(lengths, s["wedge_shorter"], low, high,
                                                       f"L({high}) - L({low}) > 0", column="length_m", unit="m"),
                      Path(wedges) / "wedges_group1_seed*.csv"))
    for high, low in steps:
        parts.append((parametric_plots.difference_part(summary, s["over_top"], high, low,
                                                       f"P_over({low}) - P_over({high}) > 0",
                                                       column="P_over_percent", unit="%"), path))
    for case in parametric_plots.GROUP1:
        parts.append((parametric_plots.band_part(summary, s["reverse_segregation"], case,
                                                 "small_low_minus_high_points", 0.0, np.inf, "points",
                                                 f"small share low - high ({case}) > 0"), path))
    return [{"quantity": f"{p['statement']}: {p['comparison']}", "paper": 0.0, "ours": p["mean"],
             "ci_low": p["ci_low"], "ci_high": p["ci_high"], "runs": p["runs"], "tolerance": 0.0,
             "verdict": "not measured" if p["verdict"] == "not run" else p["verdict"],
             "source": relative(source.parent) + "/" + source.name} for p, source in parts]


# What flexibility does (issue 41): postprocess/flexibility.py's runs per net, committed here
FLEXIBILITY = {"150": ROOT / "cases/parametric/reference/flexibility_150/runs.csv",
               "135": ROOT / "cases/parametric/reference/flexibility_135/runs.csv",
               "full": ROOT / "cases/full_scale/reference/flexibility/runs.csv"}
NAMED_NETS = ("bars", "thin_welded", "wire_mesh")   # cases/common/in.nets
# the full-scale deck's default (phi30, wire_mesh): run_statistics' rows of its three seeds
FULL_SCALE_DEFAULT_RUNS = ROOT / "cases/full_scale/reference/flexibility/wire_mesh/runs.csv"


def flexibility_runs(path, net, case):
    """The runs of one net in a flexibility study's runs.csv as a summary of case `case` (what
    parametric_plots' statement parts read); no rows while the file does not exist."""
    columns = ["case", "seed_grains", "P_final_percent", "t_stable_s", "deflection_max_m", "deflection_1s_m",
               "finished"]
    if not Path(path).exists():
        return pd.DataFrame(columns=columns)
    runs = pd.read_csv(path)
    runs = runs[runs["group"] == net].copy()
    runs["case"] = case
    return runs[[c for c in columns if c in runs]]


def flexibility_rows():
    """The paper's statements on flexibility judged net by net (Section 5.2: the 150 mm flexible
    net never stabilises while the RNB does within 3 s; 135 mm needs about 4 s; Section 4.2: the
    full-scale P of 1.7 % and a stable deposit within 2 s; Fig. 9a: a large deformation in the
    first second), from the committed flexibility studies; "not run" while a study has no runs
    of the net."""
    rows = []
    t135, about = paper.MESH_135_ABOUT_S, paper.ABOUT_SECONDS
    for net in NAMED_NETS:
        parts = [parametric_plots.never_part(flexibility_runs(FLEXIBILITY["150"], net, f"150_flexible:{net}"),
                                             f"the 150 mm flexible net never stabilises (net {net})",
                                             f"150_flexible:{net}"),
                 parametric_plots.band_part(flexibility_runs(FLEXIBILITY["135"], net, f"2-3:{net}"),
                                            f"{paper.STATEMENTS['mesh_135']} (within {about:g} s; net {net})",
                                            f"2-3:{net}", "t_stable_s", t135 - about, t135 + about, "s",
                                            f"t_stable(2-3, {net}) in {t135:g} +- {about:g} s")]
        for part, key in zip(parts, ("150", "135")):
            rows.append({"quantity": f"Section 5.2, {part['statement']}: {part['comparison']}", "paper": part["paper"],
                         "ours": part["mean"], "ci_low": part["ci_low"], "ci_high": part["ci_high"],
                         "runs": part["runs"], "tolerance": part["tolerance"],
                         "verdict": "not measured" if part["verdict"] == "not run" else part["verdict"],
                         "source": relative(FLEXIBILITY[key])})
        full = flexibility_runs(FLEXIBILITY["full"], net, "full")
        full = full[parametric_plots.finished_mask(full)] if len(full) else full
        source = relative(FLEXIBILITY["full"])
        rows.append(row(f"full-scale final P with net {net} (%)", FULL_P, full["P_final_percent"], P_TOLERANCE, source))
        rows.append(row(f"full-scale time from first contact to a stable deposit with net {net} (s; the paper: "
                        f"within {FULL_WITHIN:g} s)", FULL_WITHIN, full["t_stable_s"], BOUND_TOLERANCE, source,
                        upper_bound=True))
        rows.append(row(f"full-scale largest deflection in the first second after contact with net {net} (m; the "
                        "paper: a large deformation in the first second, Fig. 9a only)", float("nan"),
                        full["deflection_1s_m"], float("nan"), source))
    return rows


VERDICTS = (("agrees", "agree"), ("disagrees", "disagree"), ("not resolved", "not resolved"),
            ("not measured", "not measured"), ("no number in the paper", "with no number in the paper"))


def verdict_counts(counts):
    """The table's verdicts in one line, as the README quotes them (counts: verdict -> rows)."""
    parts = [f"{int(counts.get(verdict, 0))} {words}" for verdict, words in VERDICTS]
    return ", ".join(parts) + f" ({int(sum(counts.values))} rows)"


def comparison_table():
    rows = (calibrated_angle_rows() + [calibrated_sliding_row()] + table1_rows() + [sliding_row()] + amplification_rows()
            + calibrated_full_scale_rows()
            + calibrated_full_scale_rows(ROOT / "cases/full_scale/reference/paper30/runs.csv", "paper30")
            # the deck's default net: its P, stabilisation and first second are flexibility_rows'
            + calibrated_full_scale_rows(FULL_SCALE_DEFAULT_RUNS, "phi30", "wire_mesh",
                                         ("t_P95_s", "t_P99_s", "deflection_max_m", "deposit_final_m"))
            + statement_rows() + fig10b_rows() + flexibility_rows())
    return pd.DataFrame(rows, columns=COLUMNS)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("--out", type=Path, default=TABLE, help="the CSV to write (default cases/paper_vs_ours.csv)")
    parser.add_argument("--check", action="store_true", help="only check that --out is what the data give")
    args = parser.parse_args(argv)
    table = comparison_table()
    text = table.to_csv(index=False, float_format="%.6g")
    if args.check:
        current = args.out.exists() and args.out.read_text() == text
        print(f"{args.out}: {'current' if current else 'NOT current: run flexnet table'}")
        return 0 if current else 1
    files.write_text(args.out, text)
    print(table.to_string(index=False))
    print(f"verdicts: {verdict_counts(table['verdict'].value_counts())}")
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
