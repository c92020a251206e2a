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

  /usr/bin/python3 postprocess/compare_runs.py REF.csv RUN.csv [RUN.csv ...] --labels ref a b
"""
import sys

import numpy as np
import pandas as pd

from barrier_plots import largest_deflection, read_timeseries, since_contact
from plotting import command_line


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


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("reference", help="timeseries.csv of the reference run")
    parser.add_argument("runs", nargs="+", help="timeseries.csv of the runs compared with it")
    parser.add_argument("--labels", nargs="+", help="names: the reference's, then the runs'")
    parser.add_argument("--tolerance-P", type=float, help="largest |dP| allowed (percentage points)")
    parser.add_argument("--tolerance-deflection", type=float,
                        help="largest relative deflection difference allowed (e.g. 0.02)")
    parser.add_argument("--csv", help="write the comparison table here")
    args = parser.parse_args(argv)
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
        table.to_csv(args.csv, index=False)
    print(table.to_string(index=False))
    return 0 if table["within_tolerance"].all() else 1


if __name__ == "__main__":
    sys.exit(main())
