#!/usr/bin/env python3
"""Mesh-size advisor: for a grading of your own (a CSV of four sizes and their mass fractions)
and a friction angle, runs the parametric study's reduced case (cases/parametric/in.barrier:
the full-scale channel with 3012.5 kg and a 0.9667 m net) with a flexible net of each mesh size
asked for, and reports P and the stabilisation time of each and the largest mesh that still
clogs (stable) with a final P at or below the target.

  flexnet advise my_gravel.csv --phi 30 --target 5 \
      --meshes 0.075 0.105 0.135 0.15 --np 2 --label my_gravel --seeds 1000003 1000033 1000037

The grading CSV has the columns diameter_mm and mass_fraction, four rows (the decks' four size
groups; the diameters are those of the real material: the deck multiplies them by its
amplification factor, 1.8 by default, --var ampl 1.0 to simulate them as they are), fractions
summing to 1. The friction angle gives (mu_s, mu_r) by linear interpolation between the four
material sets calibrated in this engine to 19, 24, 30 and 35 degrees (phi19 ... phi35 of
cases/common/in.materials: the amplified grains' pile stands at the angle; --pairs paper
interpolates Table 1's printed EDEM pairs instead; outside 19-35 deg the advisor refuses). D_rm = d_m /
d90 uses the d90 of the simulated grains (the smallest group diameter, times the amplification,
with 90 % of the mass at or below it).

Cost and limits, honestly: every mesh size is one full run of the reduced case (about half the
full-scale case's grains for 8 s of flow); runs are resumable and skipped when done, exactly as
run_sweep.py's. The answer is as good as the model's calibration: the calibrated sets' piles
stand at their angles within about 1 degree at the mean, with 95 % intervals of up to +-5
degrees (calibration/README.md), and between two sets the pair is an interpolation, not a
calibrated pile; the grains' interface friction is the sets' mu_sc 0.4; one run per mesh size is one realisation of a
chaotic flow (the demo's P varied by about 2 points between seeds); mesh sizes must be whole
multiples of the net's particle spacing (15 mm); the geometry, slope and barrier height are the
study's, not your site's.

How sure: with --seeds S1 S2 ... each mesh runs once per grain seed, and per mesh the final
P's mean and 95 % interval decide whether it clogs with P at most the target: yes (every run
stabilised and the interval lies at or below the target), no (a run never stabilised, or the
interval lies above), or not sure. The advice names the largest mesh that is sure and, where
it differs, the largest whose mean meets the target.

Output: cases/parametric/output/advisor_<label>/advice.csv (one row per run),
verdicts.csv (one row per mesh size) and the advice printed.

From runs already made: with --from-summary SUMMARY (and no grading) it runs nothing and
advises from the flexible nets of a sweep's summary (run_sweep.py's, one row per run) at the
angle --phi, finished runs only: for the study's own grading, the committed sweep
(cases/parametric/reference/summary.csv: Group 2 and the D_rm family at 30 deg) answers at once.

  flexnet advise --from-summary \
      cases/parametric/reference/summary.csv --phi 30 --target 5 --label study
"""
import argparse
import math
import sys
from pathlib import Path

import pandas as pd

from flexnet import files, paper, parametric_plots, run_sweep, runs, stats
from flexnet.decks import ROOT
from flexnet.plotting import guarded

HERE = ROOT / "cases" / "parametric"   # the sweep's decks and output

# the material sets calibrated in this engine to Table 1's angles (cases/common/in.materials)
CALIBRATED_SETS = ("phi19", "phi24", "phi30", "phi35")


def friction_pairs(kind="calibrated"):
    """[(angle of repose in deg, mu_s, mu_r)], by angle: the calibrated sets' pairs as the decks
    read them ("calibrated") or Table 1's printed pairs ("paper")."""
    if kind == "paper":
        return [tuple(pair) for pair in paper.TABLE1]
    if kind != "calibrated":
        raise ValueError(f"unknown pairs '{kind}' (calibrated or paper)")
    pairs = []
    for name in CALIBRATED_SETS:
        values = run_sweep.deck_variables(HERE / "in.barrier", [("material", name)])
        pairs.append((float(values["phi_deg"]), float(values["mu_s"]), float(values["mu_r"])))
    return sorted(pairs)


def read_grading(path):
    """[(diameter in m, mass fraction)] of a grading CSV, smallest first; four rows whose
    fractions sum to 1 within 1e-3."""
    frame = pd.read_csv(path)
    missing = {"diameter_mm", "mass_fraction"} - set(frame.columns)
    if missing:
        raise ValueError(f"{path}: missing columns {sorted(missing)} (need diameter_mm, mass_fraction)")
    if len(frame) != 4:
        raise ValueError(f"{path}: {len(frame)} rows; the decks have four size groups")
    frame = frame.sort_values("diameter_mm")
    if (frame["diameter_mm"] <= 0).any() or (frame["mass_fraction"] <= 0).any():
        raise ValueError(f"{path}: diameters and mass fractions must be positive")
    total = float(frame["mass_fraction"].sum())
    if abs(total - 1.0) > 1e-3:
        raise ValueError(f"{path}: mass fractions sum to {total:g}, not 1")
    return [(d / 1e3, w) for d, w in zip(frame["diameter_mm"], frame["mass_fraction"])]


def friction_pair(phi, pairs):
    """(mu_s, mu_r) for an angle of repose, linear between the pairs (friction_pairs)."""
    if not pairs[0][0] <= phi <= pairs[-1][0]:
        raise ValueError(f"phi {phi:g} deg is outside the pairs' {pairs[0][0]:g}-{pairs[-1][0]:g} deg")
    for (p0, s0, r0), (p1, s1, r1) in zip(pairs, pairs[1:]):
        if phi <= p1:
            a = (phi - p0) / (p1 - p0)
            return s0 + a * (s1 - s0), r0 + a * (r1 - r0)
    raise AssertionError("unreachable")


def d90(grading, ampl):
    """The smallest group diameter (m, times ampl) with 90 % of the mass at or below it."""
    cumulative = 0.0
    for diameter, fraction in grading:
        cumulative += fraction
        if cumulative >= 0.9 - 1e-12:
            return ampl * diameter
    return ampl * grading[-1][0]


def mesh_verdicts(rows, target):
    """One row per mesh (mm) from its runs (one per grain seed): runs, P's mean and 95 %
    interval, stabilised (how many runs reached their end and stabilised) and the verdict on
    "it clogs with a final P at most target": "yes" when every run stabilised and the interval
    lies at or below target, "no" when a run never stabilised or the interval lies above it,
    "not sure" otherwise (one run, or an interval across target)."""
    table = pd.DataFrame(rows)
    out = []
    for mesh, group in table.groupby("mesh_mm", sort=True):
        p = group["P_final_percent"].to_numpy(dtype=float)
        stable = int((group["finished"].astype(bool) & group["t_stable_s"].notna()).sum())
        mean, low, high = stats.mean_interval(p) if len(p) > 1 else (float(p[0]), math.nan, math.nan)
        if stable < len(p) or (len(p) > 1 and low > target):
            verdict = "no"
        elif len(p) > 1 and high <= target:
            verdict = "yes"
        else:
            verdict = "not sure"
        out.append({"mesh_mm": mesh, "runs": len(p), "P_mean_percent": mean, "P_ci_low": low, "P_ci_high": high,
                    "stabilised": stable, "verdict": verdict})
    return pd.DataFrame(out)


def advice(rows, target):
    """(sure, likely): the largest mesh (mm) that clogs with P at most target by the 95 %
    interval over its seeds (mesh_verdicts "yes"), and the largest whose every run stabilised
    with a mean P at most target (the best guess, "yes" or "not sure"); None where none does."""
    verdicts = mesh_verdicts(rows, target)
    sure = verdicts[verdicts["verdict"] == "yes"]["mesh_mm"]
    likely = verdicts[(verdicts["verdict"] != "no") & (verdicts["P_mean_percent"] <= target)]["mesh_mm"]
    return (float(sure.max()) if len(sure) else None, float(likely.max()) if len(likely) else None)


def summary_runs(summary, phi):
    """The rows of a sweep's summary that advise on a flexible net at the angle phi (deg):
    flexible nets, that angle, runs that reached their end (a run still going has no final P)."""
    chosen = summary[parametric_plots.finished_mask(summary) & (summary["rigid"].astype(int) == 0)
                     & (summary["phi_deg"].astype(float) == phi)]
    return chosen.to_dict("records")


def variables_for(grading, phi, mesh, label, pairs):
    mu_s, mu_r = friction_pair(phi, pairs)
    values = [("test", f"advisor_{label}_mesh{round(mesh * 1e3)}"), ("mesh", mesh),
              ("rigid", 0), ("mu_s", round(mu_s, 6)), ("mu_r", round(mu_r, 6)), ("phi_deg", phi),
              ("out", f"cases/parametric/output/advisor_{label}/mesh{round(mesh * 1e3)}")]
    for k, (diameter, fraction) in enumerate(grading, start=1):
        values += [(f"g{k}", diameter), (f"w{k}", fraction)]
    return [(key, str(value)) for key, value in values]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("grading", type=Path, nargs="?",
                        help="CSV: diameter_mm, mass_fraction (4 rows); not with --from-summary")
    parser.add_argument("--from-summary", type=Path, metavar="SUMMARY",
                        help="advise from the flexible nets at --phi of this sweep summary; runs nothing")
    parser.add_argument("--phi", type=float, required=True, help="angle of repose (deg, 19-35)")
    parser.add_argument("--target", type=float, required=True, help="largest acceptable final P (%%)")
    parser.add_argument("--pairs", choices=("calibrated", "paper"), default="calibrated",
                        help="the (mu_s, mu_r) pairs --phi is interpolated between: the sets calibrated in "
                             "this engine (default) or Table 1's printed ones")
    parser.add_argument("--meshes", nargs="+", type=float, default=[0.075, 0.105, 0.135, 0.15],
                        help="mesh sizes to try (m, multiples of the net's 0.015 m spacing; default 0.075 0.105 "
                             "0.135 0.15)")
    parser.add_argument("--label", default="custom", help="name of this study's output folder")
    parser.add_argument("--np", type=int, default=runs.default_np(),
                        help="MPI ranks per run (default: all cores, the one default of every runner; one run on 2 ranks "
                             "makes as many steps per hour as two on 1 rank each, tests/benchmarks/results.md)")
    parser.add_argument("--exe", default=runs.default_exe(),
                        help="the lmp_auto to use (default: this checkout's, .venv/bin/lmp_auto, else the one on PATH)")
    parser.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                        help="another deck variable for every run (repeatable; ${test} in VALUE "
                             "is the run's name)")
    parser.add_argument("--seeds", nargs="+", type=int, default=[],
                        help="grain seeds (primes above 10000): each mesh is run once per seed, and the "
                             "advice says how sure it is from the 95 %% interval over them (default: "
                             "the deck's seed, one run per mesh, which cannot be sure)")
    parser.add_argument("--every", type=float, default=60.0, help="seconds between progress lines")
    args = parser.parse_args(argv)
    if (args.grading is None) == (args.from_summary is None):
        parser.error("give a grading CSV to run, or --from-summary SUMMARY to advise from runs already made")
    if args.from_summary is not None:
        if not args.from_summary.exists():
            parser.error(f"--from-summary: {args.from_summary} does not exist")
        rows = summary_runs(pd.read_csv(args.from_summary, dtype={"case": str}), args.phi)
        if not rows:
            parser.error(f"--from-summary: {args.from_summary} has no finished flexible-net run at phi {args.phi:g} deg")
        return report(rows, args.target, args.label)
    try:
        grading = read_grading(args.grading)
        pairs = friction_pairs(args.pairs)
        friction_pair(args.phi, pairs)
    except ValueError as err:
        parser.error(str(err))
    meshes_mm = []
    for mesh in args.meshes:
        if mesh >= 1.0:
            parser.error(f"--meshes {mesh:g}: mesh sizes are in m, as every length on the command line "
                         f"({mesh / 1e3:g} for {mesh:g} mm)")
        if abs(mesh / 0.015 - round(mesh / 0.015)) > 1e-6:
            parser.error(f"mesh {mesh:g} m is not a whole number of 0.015 m spacings")
        meshes_mm.append(15 * round(mesh / 0.015))
    rows = []
    for mesh_mm in sorted(meshes_mm):
        # the user's --var first: LIGGGHTS keeps the first definition of a variable
        mine = variables_for(grading, args.phi, mesh_mm / 1e3, args.label, pairs)
        user = [(key, value) for key, value in args.var]
        variables = user + [(k, v) for k, v in mine if k not in dict(user)]
        name = dict(variables)["test"]
        for seed in args.seeds or [None]:
            seeded = run_sweep.seed_variables(variables, seed)
            run_sweep.run_local(name, args.np, args.exe, False, seeded, args.every)
            ampl = float(run_sweep.deck_variables(run_sweep.case_deck(name), seeded)["ampl"])
            rows.append(run_sweep.case_row(name, seeded, d90(grading, ampl)))
    return report(rows, args.target, args.label)


def report(rows, target, label):
    """advice.csv and verdicts.csv in output/advisor_<label>/, and the advice printed."""
    table = pd.DataFrame(rows)
    folder = run_sweep.ROOT / "cases/parametric/output" / f"advisor_{label}"
    folder.mkdir(parents=True, exist_ok=True)
    files.write_csv(table, folder / "advice.csv", index=False)
    verdicts = mesh_verdicts(rows, target)
    files.write_csv(verdicts, folder / "verdicts.csv", index=False)
    print(table[["mesh_mm", "seed_grains", "D_rm", "P_final_percent", "t_stable_s", "deflection_max_m",
                 "wall_s"]].to_string(index=False))
    print(verdicts.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    sure, likely = advice(rows, target)
    seeds = int(verdicts["runs"].min())
    if likely is None:
        print(f"advice: none of the meshes clogged with P <= {target} %")
    elif sure == likely:
        print(f"advice: the largest mesh that clogs with P <= {target} % is {likely:g} mm "
              f"(sure: the 95 % interval over its seeds, {seeds} or more per mesh, lies below the target)")
    else:
        held = f"; sure at 95 %: {sure:g} mm" if sure is not None else "; no mesh is sure at 95 %"
        print(f"advice: the largest mesh that clogs with P <= {target} % is {likely:g} mm by the mean, "
              f"not sure{held} (more seeds with --seeds narrow the interval)")
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
