#!/usr/bin/env python3
"""The grading the barrier decks generated, next to Table 3 of the paper.

Reads a LIGGGHTS dump of the grains (the decks write output/grains.initial.dump with id, type,
radius) and reports count, mass, D10, D30, D50, D60, D90, Cu = D60/D10 and Cc = D30^2/(D10 D60).

The four size groups stand for sieve fractions (cases/common/in.barrier_grading): before
amplification [19, 22], [22, 28], [28, 34.8], [34.8, 45.73] mm. Each sphere is put in the
fraction its diameter / amplification falls into; the passing curve is linear inside each
fraction with the generated mass fractions, and the D values are read off it, in Table 3's
(unamplified) millimetres and, times the amplification, in the simulated sizes.
"""
import sys

import numpy as np
import pandas as pd

from flexnet.dumps import read_last
from flexnet.plotting import command_line, guarded
from flexnet import files, run_description

# sieve fractions before amplification (m)
GROUP_BOUNDS = np.array([0.019, 0.022, 0.028, 0.0348, 0.04573])
DECK_AMPL, DECK_DENSITY = 1.8, 2650.0   # the barrier decks' defaults (cases/common/in.barrier_case)
TABLE3 = {"D10": 22.0, "D30": 28.0, "D50": 32.8, "D60": 34.8, "D90": 43.0, "Cu": 1.58,
          "Cc": 1.02}


def passing_curve(diameters, density, ampl):
    """(bounds in m before amplification, cumulative mass passing in %) of the sieve curve."""
    d = np.asarray(diameters, dtype=float) / ampl
    mass = density * np.pi / 6.0 * (np.asarray(diameters, dtype=float)) ** 3
    group = np.searchsorted(GROUP_BOUNDS, d, side="right") - 1
    if (group < 0).any() or (group > 3).any():
        raise ValueError("a sphere lies outside the four sieve fractions: wrong amplification?")
    per_group = np.bincount(group, weights=mass, minlength=4)
    cumulative = np.concatenate([[0.0], np.cumsum(per_group)]) / mass.sum() * 100.0
    return GROUP_BOUNDS, cumulative


def d_value(bounds, cumulative, percent):
    """Diameter with `percent` of the mass passing, by linear interpolation of the curve."""
    return float(np.interp(percent, cumulative, bounds))


def grading(diameters, density, ampl):
    """Count, mass (kg) and the D values (mm, unamplified), Cu and Cc."""
    bounds, cumulative = passing_curve(diameters, density, ampl)
    result = {"count": len(diameters),
              "mass_kg": float((density * np.pi / 6.0 * np.asarray(diameters) ** 3).sum())}
    for p in (10, 30, 50, 60, 90):
        result[f"D{p}"] = 1e3 * d_value(bounds, cumulative, p)
    result["Cu"] = result["D60"] / result["D10"]
    result["Cc"] = result["D30"] ** 2 / (result["D10"] * result["D60"])
    return result


def comparison_table(result, ampl):
    rows = [{"quantity": "count", "Table 3": np.nan, "generated": result["count"],
             "simulated size": np.nan},
            {"quantity": "mass (kg)", "Table 3": np.nan, "generated": result["mass_kg"],
             "simulated size": np.nan}]
    for key in ("D10", "D30", "D50", "D60", "D90"):
        rows.append({"quantity": f"{key} (mm)", "Table 3": TABLE3[key], "generated": result[key],
                     "simulated size": ampl * result[key]})
    for key in ("Cu", "Cc"):
        rows.append({"quantity": key, "Table 3": TABLE3[key], "generated": result[key],
                     "simulated size": result[key]})
    return pd.DataFrame(rows)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("dump", help="the run's output folder (its grains.initial.dump) or a dump of the grains with a radius column")
    parser.add_argument("--ampl", type=float, default=None,
                        help="amplification factor (default: the run's, from run.json next to the dump; "
                             "without one the decks' 1.8)")
    parser.add_argument("--density", type=float, default=None,
                        help="grain density (kg/m^3; default: the run's; without one the decks' 2650)")
    parser.add_argument("--csv", help="also write the table here")
    args = parser.parse_args(argv)
    args.dump = run_description.run_file(args.dump, "grains.initial.dump")
    try:
        description = run_description.load(args.dump)
    except FileNotFoundError:
        description = {}   # a dump of another deck: the barrier decks' defaults
    if args.ampl is None:
        args.ampl = float(description.get("ampl", DECK_AMPL))
    if args.density is None:
        args.density = float(description.get("rho_grain_kg_per_m3", DECK_DENSITY))
    atoms = read_last(args.dump)
    table = comparison_table(grading(2.0 * atoms["radius"].to_numpy(), args.density, args.ampl),
                             args.ampl)
    print(table.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    if args.csv:
        files.write_csv(table, args.csv, index=False)
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
