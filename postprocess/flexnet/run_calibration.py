#!/usr/bin/env python3
"""Runs the calibration suite (or a part of it), skipping runs that are already done, and
writes calibration/output/summary.md and summary.csv: each calibrated quantity, the paper's
value, ours, the spread over seeds, and the decks and seeds that gave it.

Parts:
  sand_pile   the conical sand-pile test (Section 3.1) for the four (mu_r, mu_s) pairs of
              Table 1, each with several seeds; measured with postprocess/repose_angle.py.

  sliding     the column sliding test (Section 3.2): the tilt at which a column of grains
              slides continuously on the steel plate with the paper's mu_sc = 0.488 (the paper
              measured 21 deg), several seeds; measured with postprocess/sliding_angle.py.

  amplification  the particle/mesh amplification tests of Table 2 (Section 3.3) on the
              scale-down domain of cases/demo/in.barrier: C1-1, C1-2 (original sizes, 50 mm
              mesh) and C2-1 ... C2-4 (amplified 1.5-1.8 times, 75 mm mesh), their final P
              (mean and spread over --repeats grain seeds, at most 3, or the --seeds given) and which amplified case
              retains like the original system (the paper: C2-3); P(t) of all six (first
              seed) in calibration/amplification/output/passing_ratio.png.

  stiffness   the sand pile of one Table 1 pair (--mu-r, --mu-s) at the deck's grain stiffness
              (E_scale, the barrier cases' reduced moduli) and at --stiffer times it (the time
              step shortened by the Hertz contact time's factor stiffer**-0.4), several seeds
              each: the angles' means must agree within --stiffness-tolerance degrees.

  invert      the inverse calibration, by bisection over --range to within --tolerance
              degrees, each value measured as the mean over --repeats seeds: with --test
              sand_pile (default) the mu_s that gives a sand pile of the target angle
              (--target, deg) with a given mu_r (--mu-r); with --test sliding the mu_sc whose
              column slides at the target tilt.

Run from the repository root:
  flexnet calibrate sand_pile --repeats 3
  flexnet calibrate sand_pile --var base_spheres 0 --var base_own 0
  flexnet calibrate sliding --repeats 3
  flexnet calibrate invert --test sliding --target 21 --range 0.2 0.6
  flexnet calibrate stiffness --mu-r 0.068 --mu-s 0.6 --repeats 2
  flexnet calibrate invert --target 22 --range 0.364 0.6

  grid        the amplified grains' sand pile (calibration/pile_map.py: tube, base, lift and
              step scaled with the grains) over a (--grid-mu-s, --grid-mu-r) grid, --repeats
              seeds per point: the map of the mean angle with its 95 % interval (grid_map.csv
              and .png in sand_pile/output/) and the pair picked per Table 1 angle on its
              iso-angle curve (grid_pairs.csv); invert --test sand_pile_mu_r then finds the
              mu_r of a target angle at a held mu_s (the second parameter).

  materials   named material sets (--materials phi30 ..., cases/common/in.materials) in the
              amplified scaled pile, or with --real-size in the real-size one, --repeats seeds:
              the check of a calibrated set (sand_pile/output/material_piles.csv), and its
              scale effect (material_piles_real.csv; scale_effect.csv: each set's real-size
              angle against its amplified one, the difference with its 95 % interval).

  reference   copies the results of the calls before (each part's CSV, Markdown and PNG
              files at the top of its output folder, and the summary) into the committed
              reference folders: the one deliberate step that changes the repository's data.

Run from the repository root:
  flexnet calibrate grid --repeats 3
  flexnet calibrate invert --test sand_pile_mu_r --mu-s 0.6 --target 30 \
      --range 0.1 0.2 --var ampl 1.8 ...   (the grid's AMPLIFIED_PILE variables)
  flexnet calibrate reference

Each run goes to calibration/<part>/output/<case>_seed<seed>[_<var><value>...]/ and each
part's results to calibration/<part>/output/ (angles.csv, inverse.csv, the plots; git ignores
output/); a run whose result file exists, or (sand piles) whose angles are in sand_pile's
output/angles.csv or reference/angles.csv while its folder has gone, is not run again unless
--redo is given. --var variables (deck variables) apply to every run and are named in the
summary.
"""
import argparse
import sys
from pathlib import Path
from dataclasses import dataclass

import pandas as pd

from flexnet import calibration_runs, paper, runs, sliding_angle
from flexnet.sand_pile_runs import SAND_PILE_DECK, SEEDS, grid, materials, pile_angles
from flexnet.calibration_runs import (ROOT, RunOptions, invert_increasing, output, run_folder, run_unless_done,
                                      save_runs, seed_list, update_references, variables_label, variables_tag,
                                      write_summary)
from flexnet.decks import deck_variables
from flexnet.plotting import guarded


# Table 1 of the paper: (mu_r, mu_s) and the angle of repose the paper's piles gave
TABLE1 = [(pair.mu_r, pair.mu_s, pair.phi_deg) for pair in paper.TABLE1]


def sand_pile(opts):
    """Rows of the sand-pile part: one per Table 1 pair, with mean and spread over seeds."""
    deck = SAND_PILE_DECK
    label = variables_label(opts.variables)
    seeds = seed_list(opts, SEEDS)
    rows, piles = [], []
    for mu_r, mu_s, paper_deg in TABLE1:
        angles = []
        for seed in seeds:
            result = pile_angles(opts, mu_r, mu_s, seed, plot=seed == seeds[0])
            piles.append(result)
            angles.append(result["repose_deg"])
        series = pd.Series(angles)
        rows.append({"quantity": f"angle of repose, mu_r {mu_r}, mu_s {mu_s} (deg)",
                     "paper": paper_deg, "ours": series.mean(),
                     "spread": series.std() if len(series) > 1 else float("nan"),
                     "runs": len(series), "deck": f"{deck} {label}".strip(),
                     "seeds": " ".join(str(s) for s in seeds)})
    save_runs(output("sand_pile") / "angles.csv", piles, label)
    return rows


def stiffer_variables(variables, factor):
    """The variables with the grains' moduli times factor (E_scale) and the time step shortened
    as the Hertz contact time, t_c ~ E**-0.4, so the step stays the same fraction of a contact."""
    values = deck_variables(ROOT / SAND_PILE_DECK, variables)
    e_scale, dt = float(values["E_scale"]), float(values["dt"])
    rest = [(k, v) for k, v in variables if k not in ("E_scale", "dt")]
    return rest + [("E_scale", f"{e_scale * factor:.3g}"), ("dt", f"{dt * factor ** -0.4:.3g}")]


def stiffness(opts, mu_r, mu_s, factor, tolerance):
    """Rows of the stiffness part: the angle of repose of one (mu_r, mu_s) pair at the
    variables' stiffness and at `factor` times it, and the difference of their means, which
    passes when within `tolerance` degrees."""
    paper_deg = {(r, s): a for r, s, a in TABLE1}.get((mu_r, mu_s), float("nan"))
    stiff = stiffer_variables(opts.variables, factor)
    seeds = seed_list(opts, SEEDS)
    means, rows = {}, []
    for which in (opts.variables, stiff):
        piles = [pile_angles(opts, mu_r, mu_s, seed, variables=which) for seed in seeds]
        # kept with the other piles, so that a new machine does not build them again
        save_runs(output("sand_pile") / "angles.csv", piles, keys=["mu_r", "mu_s", "seed", "settings"])
        angles = pd.Series([pile["repose_deg"] for pile in piles])
        e_scale = deck_variables(ROOT / SAND_PILE_DECK, which)["E_scale"]
        means[e_scale] = angles.mean()
        rows.append({"quantity": f"angle of repose, mu_r {mu_r}, mu_s {mu_s}, E_scale {e_scale} (deg)",
                     "paper": paper_deg, "ours": angles.mean(),
                     "spread": angles.std() if len(angles) > 1 else float("nan"),
                     "runs": len(angles), "deck": f"{SAND_PILE_DECK} {variables_label(which)}".strip(),
                     "seeds": " ".join(str(s) for s in seeds)})
        print(f"stiffness: E_scale {e_scale}: angles {', '.join(f'{a:.2f}' for a in angles)} deg, "
              f"mean {angles.mean():.2f}", flush=True)
    (soft, soft_mean), (hard, hard_mean) = means.items()
    difference = hard_mean - soft_mean
    verdict = "within" if abs(difference) <= tolerance else "NOT within"
    print(f"stiffness: E_scale {hard} minus {soft}: {difference:+.2f} deg, {verdict} the "
          f"tolerance of {tolerance} deg")
    rows.append({"quantity": f"angle of repose at E_scale {hard} minus at {soft}, mu_s {mu_s} "
                             f"(deg; tolerance {tolerance:g})",
                 "paper": float("nan"), "ours": difference, "spread": float("nan"),
                 "runs": 2 * len(seeds), "deck": f"{SAND_PILE_DECK} {variables_label(opts.variables)}".strip(),
                 "seeds": " ".join(str(s) for s in seeds)})
    return rows


SLIDING_DECK = "calibration/column_sliding/in.column_sliding"
# the paper's column sliding test: mu_sc and the interface friction angle it gave (deg)
PAPER_SLIDING = (paper.SLIDING_MU_SC, paper.INTERFACE_FRICTION_DEG)


def sliding_run(opts, mu_r, mu_sc, seed, plot=False):
    """One column sliding test (run unless its final dump exists or redo): the tilts of first
    slip and of continuous sliding (postprocess/sliding_angle.py), with mu_r, mu_sc, seed and
    the settings' label. A column that never slid continuously has sliding_deg NaN. With plot,
    its velocity against tilt as calibration/column_sliding/output/sliding_musc<mu_sc><variables>.png."""
    out = run_folder("column_sliding", f"mur{mu_r}_musc{mu_sc}_seed{seed}", opts.variables)
    variables = dict(opts.variables, mu_r=mu_r, mu_sc=mu_sc, seed=seed)
    run_unless_done(opts, SLIDING_DECK, out, "column.dump",
                    f"column sliding: mu_r {mu_r}, mu_sc {mu_sc}, seed {seed}", variables)
    record = sliding_angle.read_record(out / "sliding.csv")
    result = sliding_angle.sliding_angle(record)
    if plot:
        sliding_angle.plot_record(record, result, output("column_sliding") /
                                  f"sliding_musc{mu_sc}{variables_tag(opts.variables)}.png")
    result.update({"mu_r": mu_r, "mu_sc": mu_sc, "seed": seed, "settings": variables_label(opts.variables)})
    return result


def sliding(opts):
    """The row of the sliding part: the continuous-sliding tilt with the paper's mu_sc, mean
    and spread over seeds (a column that never slid counts as missing and is named)."""
    mu_sc, paper_deg = PAPER_SLIDING
    mu_r = float(dict(opts.variables).get("mu_r", 0.068))
    seeds = seed_list(opts, SEEDS)
    columns = [sliding_run(opts, mu_r, mu_sc, seed, plot=seed == seeds[0]) for seed in seeds]
    angles = pd.Series([r["sliding_deg"] for r in columns]).dropna()
    for r in columns:
        print(f"column sliding: seed {r['seed']}: first slip {r['first_slip_deg']:.1f} deg, "
              f"continuous sliding {r['sliding_deg']:.1f} deg")
    label = variables_label(opts.variables)
    save_runs(output("column_sliding") / "angles.csv", columns, label)
    return [{"quantity": f"interface friction angle, mu_sc {mu_sc} (deg)", "paper": paper_deg,
             "ours": angles.mean() if len(angles) else float("nan"),
             "spread": angles.std() if len(angles) > 1 else float("nan"),
             "runs": len(angles), "deck": f"{SLIDING_DECK} {label}".strip(),
             "seeds": " ".join(str(r["seed"]) for r in columns if not pd.isna(r["sliding_deg"]))}]


# what `invert` varies and measures, per test: (deck variable, result key, part)
INVERSIONS = {"sand_pile": ("mu_s", "repose_deg", "sand_pile"),
              "sand_pile_mu_r": ("mu_r", "repose_deg", "sand_pile"),
              "sliding": ("mu_sc", "sliding_deg", "column_sliding")}


@dataclass
class Search:
    """An inverse calibration: the test (a key of INVERSIONS), the angle wanted (deg), the
    rolling friction (held, unless the test varies it), the friction range searched, the
    tolerance (deg), the most values measured, and the sliding friction held when the test
    varies mu_r (the second parameter of the pile's two-parameter calibration)."""
    test: str
    target: float
    mu_r: float = 0.068
    lo: float = 0.1
    hi: float = 1.0
    tolerance: float = 1.0
    max_runs: int = 8
    mu_s: float = 0.6


def invert(opts, search):
    """The friction (mu_s of a sand pile, or mu_sc of the column sliding test) that gives the
    search's target angle with its mu_r (the mean over opts.seeds seeds per value); prints and
    returns the result and appends every run to the test's output/inverse.csv. A column that
    never slid continuously counts as sliding at an infinite angle (its mu_sc is too high)."""
    name, key, part = INVERSIONS[search.test]
    test, target, mu_r, lo, hi, tolerance, max_runs = (search.test, search.target, search.mu_r, search.lo,
                                                        search.hi, search.tolerance, search.max_runs)
    measured = []

    def measure(x):
        x = round(x, 4)
        angles = []
        for seed in seed_list(opts, SEEDS):
            if test == "sand_pile":
                result = pile_angles(opts, mu_r, x, seed)
            elif test == "sand_pile_mu_r":
                result = pile_angles(opts, x, search.mu_s, seed)
            else:
                result = sliding_run(opts, mu_r, x, seed)
            result["target_deg"] = target
            measured.append(result)
            angles.append(float("inf") if pd.isna(result[key]) else result[key])
        mean = sum(angles) / len(angles)
        print(f"  {name} {x}: angle {mean:.2f} deg (target {target})", flush=True)
        return mean

    result = invert_increasing(measure, target, lo, hi, tolerance, max_runs)
    output(part).mkdir(parents=True, exist_ok=True)
    # a value measured again (a later call, or both ends of a range at one value) replaces its rows
    friction = "mu_s" if part == "sand_pile" else "mu_sc"
    save_runs(output(part) / "inverse.csv", measured, keys=["mu_r", friction, "seed", "settings"])
    held = f"mu_s {search.mu_s}" if test == "sand_pile_mu_r" else f"mu_r {mu_r}"
    what = f"inverse calibration ({test}): {held}, target {target} deg"
    if result["converged"]:
        print(f"{what}: {name} = {result['x']:.4g} (angle {result['value']:.2f} deg, within "
              f"{tolerance} deg, {len(result['history'])} measurements)")
    elif not result["bracketed"]:
        print(f"{what} is outside the angles at {name} {lo} and {hi} "
              f"({result['history'][0][1]:.2f} and {result['history'][1][1]:.2f} deg): no {name} "
              f"in that range gives it; nearest {name} = {result['x']:.4g}")
    else:
        print(f"{what}: not within {tolerance} deg after {max_runs} measurements; best {name} = "
              f"{result['x']:.4g} ({result['value']:.2f} deg)")
    return result


# Table 2: test, mesh size (m), grain mass (kg), particle amplification factor. The 50 mm
# mesh is 4 spacings of 12.5 mm (not a multiple of the default 15 mm); the others 5 of 15 mm.
TABLE2 = [tuple(test) for test in paper.TABLE2]
AMPLIFICATION_DECK = "cases/demo/in.barrier"


def amplification_variables(mesh, mass, ampl):
    """Deck variables of one Table 2 case on the scale-down domain (cases/demo/in.barrier)."""
    spacing = 0.0125 if abs(mesh - 0.05) < 1e-9 else 0.015
    return {"mesh": mesh, "spacing": spacing, "mass": mass, "ampl": ampl, "snap_every": 0}


def closest_to_original(final_p):
    """final_p: {test: final P (%)}. For each amplified case (C2-*), the difference of its
    final P from the original system's of the same mass (C1-2 for 120 kg, C1-1 for 100 kg),
    as the paper compares them in its Fig. 6; and the 120 kg case that comes closest."""
    mass = {test: m for test, _, m, _ in TABLE2}
    reference = {100: final_p.get("C1-1"), 120: final_p.get("C1-2")}
    differences = {}
    for test, value in final_p.items():
        ref = reference.get(mass[test])
        if test.startswith("C2") and ref is not None:
            differences[test] = value - ref
    candidates = {t: d for t, d in differences.items() if mass[t] == 120}
    best = min(candidates, key=lambda t: abs(candidates[t])) if candidates else None
    return differences, best


# grain seeds of the amplification runs: the demo deck's default and the two other seeds its
# README compares (A, B, C there)
GRAIN_SEEDS = [1000003, 1000033, 1000037]


def amplification(opts):
    """Rows of the amplification part: the final P of each Table 2 case (mean and spread over
    `seeds` grain seeds) and the difference of the means from the original-size system's; P(t)
    of the first seed's runs in amplification/output/passing_ratio.png."""
    from flexnet import barrier_plots
    mean_p, series, labels, rows = {}, [], [], []
    label = variables_label(opts.variables)
    seeds = seed_list(opts, GRAIN_SEEDS)
    for test, mesh, mass, ampl in TABLE2:
        finals = []
        for seed in seeds:
            out = run_folder("amplification", f"{test}_seed{seed}", opts.variables)
            variables = dict(opts.variables)
            variables.update(amplification_variables(mesh, mass, ampl), seed_grains=seed)
            run_unless_done(opts, AMPLIFICATION_DECK, out, "restart.end",
                            f"amplification: {test} (mesh {mesh} m, {mass} kg, factor {ampl}), "
                            f"grain seed {seed}", variables)
            frame = barrier_plots.read_timeseries(out / "timeseries.csv")
            finals.append(float(frame["P_percent"].iloc[-1]))
            if seed == seeds[0]:
                series.append(barrier_plots.since_contact(frame))
                labels.append(f"{test}: {mesh * 1000:.0f} mm, {mass} kg, x{ampl}")
        finals = pd.Series(finals)
        mean_p[test] = finals.mean()
        rows.append({"quantity": f"final P of {test} ({mesh * 1000:.0f} mm, {mass} kg, x{ampl}) (%)",
                     "paper": float("nan"), "ours": finals.mean(),
                     "spread": finals.std() if len(finals) > 1 else float("nan"),
                     "runs": len(finals), "deck": f"{AMPLIFICATION_DECK} {label}".strip(),
                     "seeds": " ".join(str(s) for s in seeds)})
    barrier_plots.plot_passing_ratio(list(zip(labels, series)),
                                     output("amplification") / "passing_ratio.png")
    differences, best = closest_to_original(mean_p)
    for test, difference in differences.items():
        print(f"amplification: {test} mean final P differs from the original system's by "
              f"{difference:+.2f} points")
    if best:
        print(f"amplification: closest to the original 120 kg system: {best} (the paper: C2-3, x1.8)")
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("parts", nargs="*",
                        default=["sand_pile", "sliding", "amplification"],
                        choices=["sand_pile", "sliding", "stiffness", "invert", "amplification", "grid",
                                 "materials", "reference"],
                        help="which parts to run (default: sand_pile sliding amplification); "
                             "invert: the inverse calibration of --test's friction for --target; "
                             "reference: copy the results in the output folders to the committed "
                             "reference folders")
    parser.add_argument("--test", choices=sorted(INVERSIONS), default="sand_pile",
                        help="invert: which test's friction to find (default sand_pile: mu_s at "
                             "--mu-r; sand_pile_mu_r: mu_r at --mu-s; sliding: mu_sc)")
    parser.add_argument("--target", type=float, help="invert: the angle wanted (deg)")
    parser.add_argument("--mu-r", type=float, default=0.068,
                        help="invert, stiffness: rolling friction (-)")
    parser.add_argument("--mu-s", type=float, default=0.6,
                        help="stiffness, invert --test sand_pile_mu_r: sliding friction (-)")
    parser.add_argument("--grid-mu-s", type=float, nargs="+", default=[0.3, 0.6, 0.9],
                        help="grid: the sliding frictions (default 0.3 0.6 0.9)")
    parser.add_argument("--grid-mu-r", type=float, nargs="+", default=[0.07, 0.1, 0.15, 0.2],
                        help="grid: the rolling frictions (default 0.07 0.1 0.15 0.2)")
    parser.add_argument("--collect", "--collect-only", dest="collect_only", action="store_true",
                        help="grid: map the piles done so far, run none")
    parser.add_argument("--materials", nargs="+", default=["phi30"],
                        help="materials: the sets of cases/common/in.materials to pile (default phi30)")
    parser.add_argument("--real-size", action="store_true", help="materials: the real-size pile instead")
    parser.add_argument("--stiffer", type=float, default=10.0,
                        help="stiffness: the stiffer run's moduli times this (default 10)")
    parser.add_argument("--stiffness-tolerance", type=float, default=2.0,
                        help="stiffness: largest accepted difference of the mean angles "
                             "(default 2 deg, the seeds' spread)")
    parser.add_argument("--range", nargs=2, type=float, default=[0.1, 1.0], metavar=("LO", "HI"),
                        help="invert: the friction searched (default 0.1 1.0)")
    parser.add_argument("--tolerance", type=float, default=1.0,
                        help="invert: stop within this many degrees of the target (default 1)")
    parser.add_argument("--max-runs", type=int, default=8,
                        help="invert: most mu_s values measured (default 8)")
    parser.add_argument("--seeds", type=int, nargs="+", default=None,
                        help="the seeds of every case (primes above 10000; default: the first --repeats of "
                             "each part's own seeds)")
    parser.add_argument("--repeats", type=int, default=3,
                        help="without --seeds: how many of each part's own seeds (1-5; the amplification "
                             "part has 3)")
    parser.add_argument("--np", type=int, default=runs.default_np(),
                        help="MPI ranks per run (default: all cores, the one default of every runner)")
    parser.add_argument("--redo", action="store_true", help="run again what is done")
    parser.add_argument("--exe", default=runs.default_exe(),
                        help="the lmp_auto to use (default: this checkout's, .venv/bin/lmp_auto, else the one on PATH)")
    parser.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                        help="a deck variable for every run (repeatable)")
    parser.add_argument("--out", type=Path, default=None,
                        help="folder for the runs and results instead of calibration/<part>/output: "
                             "<out>/<part>/, the summary in <out>/ (reference still copies from the defaults)")
    args = parser.parse_args(argv)
    calibration_runs.OUTPUT = args.out
    if not 1 <= args.repeats <= len(SEEDS):
        parser.error(f"--repeats must be between 1 and {len(SEEDS)}")
    if args.seeds and min(args.seeds) <= 10000:
        parser.error(f"--seeds {' '.join(map(str, args.seeds))}: seeds, not a count (primes above 10000, as every "
                     f"flexnet command takes them); --repeats {args.seeds[0]} runs that many of each part's own")
    if args.parts == ["reference"]:
        for path in update_references():
            print(f"reference: {path.relative_to(ROOT)}")
        return 0
    if "reference" in args.parts:
        parser.error("reference copies what earlier calls left in the output folders: give it alone")
    opts = RunOptions(exe=args.exe, nprocs=args.np, redo=args.redo, variables=args.var,
                      seeds=args.repeats, chosen=args.seeds)
    if "invert" in args.parts:
        if args.target is None:
            parser.error("invert needs --target (deg)")
        result = invert(opts, Search(args.test, args.target, args.mu_r, args.range[0], args.range[1],
                                     args.tolerance, args.max_runs, args.mu_s))
        return 0 if result["converged"] else 1
    rows = []
    if "sand_pile" in args.parts:
        rows += sand_pile(opts)
    if "sliding" in args.parts:
        rows += sliding(opts)
    if "stiffness" in args.parts:
        rows += stiffness(opts, args.mu_r, args.mu_s, args.stiffer, args.stiffness_tolerance)
    if "amplification" in args.parts:
        rows += amplification(opts)
    if "materials" in args.parts:
        rows += materials(opts, args.materials, args.real_size)
    if "grid" in args.parts:
        grid(opts, args.grid_mu_s, args.grid_mu_r, args.collect_only)
    if rows:
        write_summary(rows, args.np)
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
