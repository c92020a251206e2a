#!/usr/bin/env python3
"""Compares barrier runs (cases/*/in.barrier) with a reference run of the same case, from the
time series each deck writes (output/timeseries.csv): is a cheaper setting (sub-stepping, a
larger time step, more ranks) as good as the expensive one?

For each run against the reference, on the reference's time grid since first contact with the
net (postprocess/barrier_plots.py's definition):
  dP_max_pp        the largest |P(t) - P_ref(t)| (percentage points)
  dP_final_pp      P - P_ref at the reference's last time (percentage points)
  deflection_rel   max deflection / the reference's max deflection - 1
  deposit_rel      final deposit height / the reference's - 1
and, with --tolerance-P and --tolerance-deflection, whether each run is within them (the exit
code is 1 if one is not). Writes a CSV (--csv) and prints a table.

  flexnet compare REF.csv RUN.csv [RUN.csv ...] --labels ref a b

A granular flow is chaotic: another time step or seed is another realisation, and two single
runs differ by the realisations' spread (in the demo, about 2 points of P). With --ensemble N
the first N files are runs of the reference setting (different seeds) and the rest runs of
the compared one, and the two settings are compared by their means: for the final P, the
largest deflection and the final deposit height, the difference of the means, its 95 %
confidence interval (Welch: standard error sqrt(s1^2/n1 + s2^2/n2), Student's t with the
Welch-Satterthwaite degrees of freedom) and a verdict against the tolerance (P in points,
deflection and deposit relative to the reference's mean): "equivalent" when the whole interval
lies within the tolerance, "different" when it lies wholly outside it, "not resolved"
otherwise (more seeds narrow the interval). The exit code is 1 unless every quantity with a
tolerance is equivalent.

  flexnet compare --ensemble 3 A1.csv A2.csv A3.csv B1.csv B2.csv \
      --tolerance-P 1.0 --tolerance-deflection 0.1 --tolerance-deposit 0.05
"""
import sys

import numpy as np
import pandas as pd

from flexnet.barrier_plots import largest_deflection, read_timeseries, since_contact
from flexnet import files
from flexnet.stats import welch_difference
from flexnet.plotting import command_line, guarded


def compare(reference, run):
    """Differences of one run's time series from the reference's (both DataFrames as written
    by the decks), on the reference's rows since first contact."""
    ref, other = since_contact(reference), since_contact(run)
    t = ref["t_impact_s"].to_numpy()
    inside = t <= other["t_impact_s"].iloc[-1]
    p_other = np.interp(t[inside], other["t_impact_s"], other["P_percent"])
    dp = p_other - ref["P_percent"].to_numpy()[inside]
    ref_defl = largest_deflection(ref)
    defl = largest_deflection(other)
    ref_dep = ref["deposit_m"].iloc[-1]
    return {"dP_max_pp": float(np.abs(dp).max()),
            "dP_final_pp": float(dp[-1]),
            "compared_until_s": float(t[inside][-1]),
            "deflection_max_m": defl,
            "deflection_rel": defl / ref_defl - 1.0 if ref_defl > 0 else np.nan,
            "deposit_final_m": float(other["deposit_m"].iloc[-1]),
            "deposit_rel": float(other["deposit_m"].iloc[-1] / ref_dep - 1.0) if ref_dep > 0 else np.nan}


def within(row, tolerance_p=None, tolerance_deflection=None):
    """Whether a comparison row is within the tolerances (None: not checked)."""
    ok = True
    if tolerance_p is not None:
        ok = ok and row["dP_max_pp"] <= tolerance_p
    if tolerance_deflection is not None:
        ok = ok and abs(row["deflection_rel"]) <= tolerance_deflection
    return bool(ok)


def run_figures(frame):
    """The figures an ensemble compares, of one run: final P (%), largest deflection (m),
    final deposit height (m)."""
    return {"P_final_percent": float(frame["P_percent"].iloc[-1]),
            "deflection_max_m": largest_deflection(frame),
            "deposit_final_m": float(frame["deposit_m"].iloc[-1])}


def mean_difference(reference, runs):
    """Difference of the means (runs - reference) of two samples (two values each at least),
    with its Welch standard error, degrees of freedom and 95 % confidence interval."""
    a, b = np.asarray(reference, dtype=float), np.asarray(runs, dtype=float)
    if len(a) < 2 or len(b) < 2:
        raise ValueError("an ensemble needs at least two runs of each setting")
    diff, se, dof, low, high = welch_difference(a.mean(), a.std(ddof=1), len(a), b.mean(), b.std(ddof=1), len(b))
    return {"mean_reference": float(a.mean()), "sd_reference": float(a.std(ddof=1)),
            "mean_runs": float(b.mean()), "sd_runs": float(b.std(ddof=1)),
            "difference": diff, "se": se, "dof": dof, "ci_low": low, "ci_high": high}


def verdict(ci_low, ci_high, tolerance):
    """Equivalent (the interval within +-tolerance), different (wholly outside it) or not
    resolved."""
    if -tolerance <= ci_low and ci_high <= tolerance:
        return "equivalent"
    if ci_low > tolerance or ci_high < -tolerance:
        return "different"
    return "not resolved"


def compare_ensembles(reference_frames, run_frames, tolerances):
    """One row per figure (run_figures): the two settings' means and spreads, the difference
    and its interval (P in points, the others relative to the reference's mean) and, where
    tolerances (same units, by figure) gives one, the verdict."""
    reference = [run_figures(f) for f in reference_frames]
    runs = [run_figures(f) for f in run_frames]
    rows = []
    for key in ("P_final_percent", "deflection_max_m", "deposit_final_m"):
        row = {"figure": key}
        row.update(mean_difference([r[key] for r in reference], [r[key] for r in runs]))
        scale = 1.0 if key == "P_final_percent" else row["mean_reference"]
        row["unit"] = "points" if key == "P_final_percent" else "relative"
        for name in ("difference", "se", "ci_low", "ci_high"):
            row[name] = row[name] / scale
        tolerance = tolerances.get(key)
        row["tolerance"] = tolerance if tolerance is not None else np.nan
        row["verdict"] = verdict(row["ci_low"], row["ci_high"], tolerance) if tolerance is not None else ""
        rows.append(row)
    return pd.DataFrame(rows)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("reference", help="timeseries.csv of the reference run")
    parser.add_argument("runs", nargs="+", help="timeseries.csv of the runs compared with it")
    parser.add_argument("--labels", nargs="+", help="names: the reference's, then the runs'")
    parser.add_argument("--tolerance-P", type=float, help="largest |dP| allowed (percentage points)")
    parser.add_argument("--tolerance-deflection", type=float,
                        help="largest relative deflection difference allowed (e.g. 0.02)")
    parser.add_argument("--tolerance-deposit", type=float,
                        help="with --ensemble: largest relative deposit difference (e.g. 0.05)")
    parser.add_argument("--ensemble", type=int, metavar="N",
                        help="the first N files are the reference setting's runs, the rest the "
                             "compared setting's: compare the means (see above)")
    parser.add_argument("--csv", help="write the comparison table here")
    args = parser.parse_args(argv)
    if args.ensemble is not None:
        paths = [args.reference] + args.runs
        if not 2 <= args.ensemble <= len(paths) - 2:
            parser.error("--ensemble N needs at least two runs on each side of the N-th file")
        frames = [read_timeseries(path) for path in paths]
        table = compare_ensembles(frames[:args.ensemble], frames[args.ensemble:],
                                  {"P_final_percent": args.tolerance_P,
                                   "deflection_max_m": args.tolerance_deflection,
                                   "deposit_final_m": args.tolerance_deposit})
        if args.csv:
            files.write_csv(table, args.csv, index=False)
        print(table.to_string(index=False))
        checked = table[table["verdict"] != ""]
        return 0 if (checked["verdict"] == "equivalent").all() else 1
    labels = args.labels or [args.reference] + args.runs
    if len(labels) != 1 + len(args.runs):
        parser.error("give one label for the reference and one per run")
    reference = read_timeseries(args.reference)
    rows = []
    for label, path in zip(labels[1:], args.runs):
        row = {"run": label, "reference": labels[0]}
        row.update(compare(reference, read_timeseries(path)))
        row["within_tolerance"] = within(row, args.tolerance_P, args.tolerance_deflection)
        rows.append(row)
    table = pd.DataFrame(rows)
    if args.csv:
        files.write_csv(table, args.csv, index=False)
    print(table.to_string(index=False))
    return 0 if table["within_tolerance"].all() else 1


if __name__ == "__main__":
    sys.exit(guarded(main))
