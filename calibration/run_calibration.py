#!/usr/bin/env python3
"""Runs the calibration suite (or a part of it), skipping runs that are already done, and
writes calibration/summary.md and calibration/summary.csv: each calibrated quantity, the
paper's value, ours, the spread over seeds, and the decks and seeds that gave it.

Parts:
  sand_pile   the conical sand-pile test (Section 3.1) for the four (mu_r, mu_s) pairs of
              Table 1, each with several seeds; measured with postprocess/repose_angle.py.

  sliding     the column sliding test (Section 3.2): the tilt at which a column of grains
              slides continuously on the steel plate with the paper's mu_sc = 0.488 (the paper
              measured 21 deg), several seeds; measured with postprocess/sliding_angle.py.

  amplification  the particle/mesh amplification tests of Table 2 (Section 3.3) on the
              scale-down domain of cases/demo/in.barrier: C1-1, C1-2 (original sizes, 50 mm
              mesh) and C2-1 ... C2-4 (amplified 1.5-1.8 times, 75 mm mesh), their final P
              (mean and spread over --seeds grain seeds, at most 3) and which amplified case
              retains like the original system (the paper: C2-3); P(t) of all six (first
              seed) in calibration/amplification/passing_ratio.png.

  stiffness   the sand pile of one Table 1 pair (--mu-r, --mu-s) at the deck's grain stiffness
              (E_scale, the barrier cases' reduced moduli) and at --stiffer times it (the time
              step shortened by the Hertz contact time's factor stiffer**-0.4), several seeds
              each: the angles' means must agree within --stiffness-tolerance degrees.

  invert      the inverse calibration, by bisection over --range to within --tolerance
              degrees, each value measured as the mean over --seeds seeds: with --test
              sand_pile (default) the mu_s that gives a sand pile of the target angle
              (--target, deg) with a given mu_r (--mu-r); with --test sliding the mu_sc whose
              column slides at the target tilt.

Run from the repository root:
  /usr/bin/python3 calibration/run_calibration.py sand_pile --seeds 3
  /usr/bin/python3 calibration/run_calibration.py sand_pile --var base_spheres 0 --var base_own 0
  /usr/bin/python3 calibration/run_calibration.py sliding --seeds 3
  /usr/bin/python3 calibration/run_calibration.py invert --test sliding --target 21 --range 0.2 0.6
  /usr/bin/python3 calibration/run_calibration.py stiffness --mu-r 0.068 --mu-s 0.6 --seeds 2
  /usr/bin/python3 calibration/run_calibration.py invert --target 22 --range 0.364 0.6

Each run goes to calibration/<part>/output/<case>_seed<seed>[_<var><value>...]/; a run whose
result file exists, or (sand piles) whose angles are in sand_pile/angles.csv while its
folder has gone, is not run again unless --redo is given. --var settings (deck variables)
apply to every run and are named in the summary.
"""
import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "postprocess"))
import repose_angle  # noqa: E402
import sliding_angle  # noqa: E402
from dumps import read_last  # noqa: E402
sys.path.insert(0, str(ROOT / "cases/parametric"))
from run_sweep import deck_variables  # noqa: E402

# Table 1 of the paper: (mu_r, mu_s) and the angle of repose the paper's piles gave
TABLE1 = [(0.068, 0.233, 19.0), (0.068, 0.364, 24.0), (0.068, 0.6, 30.0), (0.1, 0.8, 35.0)]
# silhouette bins of the side view (m): below the smallest real-size grain (37 mm)
SILHOUETTE_BIN = 0.03
# insertion seeds (primes > 10000), one per repetition
SEEDS = [15485863, 32452867, 49979693, 67867979, 86028157]


def mpirun(nprocs):
    if nprocs <= 1:
        return []
    cmd = ["mpirun", "-np", str(nprocs)]
    if os.geteuid() == 0:
        cmd.append("--allow-run-as-root")
    return cmd


def run_deck(exe, deck, out, variables, nprocs):
    """Runs a deck from the repository root into `out`; returns the wall time (s)."""
    out.mkdir(parents=True, exist_ok=True)
    cmd = mpirun(nprocs) + [exe, "-in", deck, "-var", "out", str(out.relative_to(ROOT))]
    for key, value in variables.items():
        cmd += ["-var", key, str(value)]
    start = time.time()
    with open(out / "screen.txt", "w") as screen:
        proc = subprocess.run(cmd, cwd=ROOT, stdout=screen, stderr=subprocess.STDOUT)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed; see {out / 'screen.txt'}")
    return time.time() - start


SAND_PILE_DECK = "calibration/sand_pile/in.sand_pile"


def settings_label(settings):
    """The --var settings as the summary names them: "name=value name=value"."""
    return " ".join(f"{key}={value}" for key, value in settings)


def run_unless_done(exe, deck, out, marker, what, variables, nprocs, redo):
    """Runs a deck into `out` unless out/marker exists (or redo), saying which."""
    if redo or not (out / marker).exists():
        print(f"{what} ...", flush=True)
        wall = run_deck(exe, deck, out, variables, nprocs)
        print(f"  done in {wall:.0f} s", flush=True)
    else:
        print(f"{what}: done before", flush=True)


def settings_tag(settings):
    """'_<var><value>...' of the settings, for file and folder names."""
    return "".join(f"_{key}{value}" for key, value in settings)


def run_folder(part, name, settings):
    """calibration/<part>/output/<name>[_<var><value>...]: one run's folder."""
    return ROOT / "calibration" / part / "output" / f"{name}{settings_tag(settings)}"


def save_runs(path, runs, replace_label=None, keys=None):
    """Appends these runs to a runs CSV; with replace_label, earlier runs of the same
    settings label are replaced by them; with keys (column names), earlier runs that equal
    a new one in all of them."""
    previous = pd.read_csv(path, dtype={"settings": str}) if path.exists() else pd.DataFrame()
    if replace_label is not None and not previous.empty and "settings" in previous:
        previous = previous[previous["settings"].fillna("") != replace_label]
    if keys and not previous.empty:
        old = previous[keys].fillna("").astype(str).agg("|".join, axis=1)
        new = pd.DataFrame(runs)[keys].fillna("").astype(str).agg("|".join, axis=1)
        previous = previous[~old.isin(set(new))]
    pd.concat([previous, pd.DataFrame(runs)], ignore_index=True).to_csv(path, index=False)


def recorded_run(path, match):
    """The last row of a runs CSV (angles.csv) whose columns equal match (a dict), as a dict;
    None if there is none. The result of a run whose output folder has gone (a new machine),
    so that the suite does not run it again."""
    if not path.exists():
        return None
    table = pd.read_csv(path, dtype={"settings": str})
    table["settings"] = table["settings"].fillna("")
    hit = pd.Series(True, index=table.index)
    for key, value in match.items():
        hit &= table[key] == value if isinstance(value, str) else np.isclose(table[key], value)
    return table[hit].iloc[-1].to_dict() if hit.any() else None


def base_top(variables):
    """Height of the sand pile's base (m) for these deck settings: the top of the layer of
    fixed spheres with base_spheres 1, the plane z = 0 without it."""
    values = deck_variables(ROOT / SAND_PILE_DECK, variables.items())
    return float(values["base_spheres"]) * float(values["base_d"])


def pile_angles(exe, mu_r, mu_s, seed, nprocs, redo, settings, plot=False):
    """One sand pile (run unless its dump exists or redo): its angles (postprocess/
    repose_angle.py), with mu_r, mu_s, seed and the settings' label; with plot, its side view
    with the fitted shoulders as calibration/sand_pile/pile_<pair><settings>.png."""
    out = run_folder("sand_pile", f"mur{mu_r}_mus{mu_s}_seed{seed}", settings)
    variables = dict(settings, mu_r=mu_r, mu_s=mu_s, seed=seed)
    what = f"sand pile: mu_r {mu_r}, mu_s {mu_s}, seed {seed}"
    if not redo and not (out / "pile.dump").exists():
        row = recorded_run(ROOT / "calibration/sand_pile/angles.csv",
                           {"mu_r": mu_r, "mu_s": mu_s, "seed": seed,
                            "settings": settings_label(settings)})
        if row is not None:
            print(f"{what}: done before (angles.csv; its output folder is gone)", flush=True)
            return row
    run_unless_done(exe, SAND_PILE_DECK, out, "pile.dump", what, variables, nprocs, redo)
    atoms, base_z = read_last(out / "pile.dump"), base_top(variables)
    result = repose_angle.repose_angles(atoms, bin_width=SILHOUETTE_BIN, base_z=base_z)
    if plot:
        repose_angle.plot(repose_angle.above_base(atoms, base_z), "x", SILHOUETTE_BIN, result, ROOT / "calibration/sand_pile" /
                          f"pile_mur{mu_r}_mus{mu_s}{settings_tag(settings)}.png")
    result.update({"mu_r": mu_r, "mu_s": mu_s, "seed": seed,
                   "settings": settings_label(settings)})
    return result


def sand_pile(exe, seeds, nprocs, redo, settings):
    """Rows of the sand-pile part: one per Table 1 pair, with mean and spread over seeds."""
    deck = SAND_PILE_DECK
    label = settings_label(settings)
    rows, runs = [], []
    for mu_r, mu_s, paper in TABLE1:
        angles = []
        for seed in SEEDS[:seeds]:
            result = pile_angles(exe, mu_r, mu_s, seed, nprocs, redo, settings,
                                 plot=seed == SEEDS[0])
            runs.append(result)
            angles.append(result["repose_deg"])
        series = pd.Series(angles)
        rows.append({"quantity": f"angle of repose, mu_r {mu_r}, mu_s {mu_s} (deg)",
                     "paper": paper, "ours": series.mean(),
                     "spread": series.std() if len(series) > 1 else float("nan"),
                     "runs": len(series), "deck": f"{deck} {label}".strip(),
                     "seeds": " ".join(str(s) for s in SEEDS[:seeds])})
    save_runs(ROOT / "calibration/sand_pile/angles.csv", runs, label)
    return rows


def stiffer_settings(settings, factor):
    """The settings with the grains' moduli times factor (E_scale) and the time step shortened
    as the Hertz contact time, t_c ~ E**-0.4, so the step stays the same fraction of a contact."""
    values = deck_variables(ROOT / SAND_PILE_DECK, settings)
    e_scale, dt = float(values["E_scale"]), float(values["dt"])
    rest = [(k, v) for k, v in settings if k not in ("E_scale", "dt")]
    return rest + [("E_scale", f"{e_scale * factor:.3g}"), ("dt", f"{dt * factor ** -0.4:.3g}")]


def stiffness(exe, mu_r, mu_s, factor, tolerance, seeds, nprocs, redo, settings):
    """Rows of the stiffness part: the angle of repose of one (mu_r, mu_s) pair at the settings'
    stiffness and at `factor` times it, and the difference of their means, which passes when
    within `tolerance` degrees."""
    paper = {(r, s): a for r, s, a in TABLE1}.get((mu_r, mu_s), float("nan"))
    stiff = stiffer_settings(settings, factor)
    means, rows = {}, []
    for which in (settings, stiff):
        runs = [pile_angles(exe, mu_r, mu_s, seed, nprocs, redo, which) for seed in SEEDS[:seeds]]
        # kept with the other piles, so that a new machine does not build them again
        save_runs(ROOT / "calibration/sand_pile/angles.csv", runs,
                  keys=["mu_r", "mu_s", "seed", "settings"])
        angles = pd.Series([run["repose_deg"] for run in runs])
        e_scale = deck_variables(ROOT / SAND_PILE_DECK, which)["E_scale"]
        means[e_scale] = angles.mean()
        rows.append({"quantity": f"angle of repose, mu_r {mu_r}, mu_s {mu_s}, E_scale {e_scale} (deg)",
                     "paper": paper, "ours": angles.mean(),
                     "spread": angles.std() if len(angles) > 1 else float("nan"),
                     "runs": len(angles), "deck": f"{SAND_PILE_DECK} {settings_label(which)}".strip(),
                     "seeds": " ".join(str(s) for s in SEEDS[:seeds])})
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
                 "runs": 2 * seeds, "deck": f"{SAND_PILE_DECK} {settings_label(settings)}".strip(),
                 "seeds": " ".join(str(s) for s in SEEDS[:seeds])})
    return rows


SLIDING_DECK = "calibration/column_sliding/in.column_sliding"
# the paper's column sliding test: mu_sc and the interface friction angle it gave (deg)
PAPER_SLIDING = (0.488, 21.0)


def sliding_run(exe, mu_r, mu_sc, seed, nprocs, redo, settings, plot=False):
    """One column sliding test (run unless its final dump exists or redo): the tilts of first
    slip and of continuous sliding (postprocess/sliding_angle.py), with mu_r, mu_sc, seed and
    the settings' label. A column that never slid continuously has sliding_deg NaN. With plot,
    its velocity against tilt as calibration/column_sliding/sliding_musc<mu_sc><settings>.png."""
    out = run_folder("column_sliding", f"mur{mu_r}_musc{mu_sc}_seed{seed}", settings)
    variables = dict(settings, mu_r=mu_r, mu_sc=mu_sc, seed=seed)
    run_unless_done(exe, SLIDING_DECK, out, "column.dump",
                    f"column sliding: mu_r {mu_r}, mu_sc {mu_sc}, seed {seed}", variables, nprocs, redo)
    record = sliding_angle.read_record(out / "sliding.csv")
    result = sliding_angle.sliding_angle(record)
    if plot:
        sliding_angle.plot_record(record, result, ROOT / "calibration/column_sliding" /
                                  f"sliding_musc{mu_sc}{settings_tag(settings)}.png")
    result.update({"mu_r": mu_r, "mu_sc": mu_sc, "seed": seed,
                   "settings": settings_label(settings)})
    return result


def sliding(exe, seeds, nprocs, redo, settings):
    """The row of the sliding part: the continuous-sliding tilt with the paper's mu_sc, mean
    and spread over seeds (a column that never slid counts as missing and is named)."""
    mu_sc, paper = PAPER_SLIDING
    mu_r = float(dict(settings).get("mu_r", 0.068))
    runs = [sliding_run(exe, mu_r, mu_sc, seed, nprocs, redo, settings, plot=seed == SEEDS[0])
            for seed in SEEDS[:seeds]]
    angles = pd.Series([r["sliding_deg"] for r in runs]).dropna()
    for r in runs:
        print(f"column sliding: seed {r['seed']}: first slip {r['first_slip_deg']:.1f} deg, "
              f"continuous sliding {r['sliding_deg']:.1f} deg")
    label = settings_label(settings)
    save_runs(ROOT / "calibration/column_sliding/angles.csv", runs, label)
    return [{"quantity": f"interface friction angle, mu_sc {mu_sc} (deg)", "paper": paper,
             "ours": angles.mean() if len(angles) else float("nan"),
             "spread": angles.std() if len(angles) > 1 else float("nan"),
             "runs": len(angles), "deck": f"{SLIDING_DECK} {label}".strip(),
             "seeds": " ".join(str(r["seed"]) for r in runs if not pd.isna(r["sliding_deg"]))}]


def invert_increasing(measure, target, lo, hi, tolerance, max_runs=8):
    """Bisection for x in [lo, hi] with measure(x) = target, for a measure that increases with
    x (the angle of repose with the sliding friction): ends when a measurement is within
    `tolerance` of the target or after max_runs measurements (the two ends included).
    Returns {"x", "value", "converged", "bracketed", "history": [(x, value), ...]}; when the
    target lies outside [measure(lo), measure(hi)] it stops there (bracketed False) and
    returns the nearer end."""
    history = []

    def run(x):
        value = measure(x)
        history.append((x, value))
        return value

    f_lo, f_hi = run(lo), run(hi)
    for x, value in ((lo, f_lo), (hi, f_hi)):
        if abs(value - target) <= tolerance:
            return {"x": x, "value": value, "converged": True, "bracketed": True, "history": history}
    if not f_lo < target < f_hi:
        x, value = (lo, f_lo) if abs(f_lo - target) <= abs(f_hi - target) else (hi, f_hi)
        return {"x": x, "value": value, "converged": False, "bracketed": False, "history": history}
    while len(history) < max_runs:
        mid = 0.5 * (lo + hi)
        value = run(mid)
        if abs(value - target) <= tolerance:
            return {"x": mid, "value": value, "converged": True, "bracketed": True, "history": history}
        if value < target:
            lo = mid
        else:
            hi = mid
    x, value = min(history, key=lambda h: abs(h[1] - target))
    return {"x": x, "value": value, "converged": False, "bracketed": True, "history": history}


# what `invert` varies and measures, per test: (deck variable, result key, inverse.csv)
INVERSIONS = {"sand_pile": ("mu_s", "repose_deg", "calibration/sand_pile/inverse.csv"),
              "sliding": ("mu_sc", "sliding_deg", "calibration/column_sliding/inverse.csv")}


def invert(exe, test, target, mu_r, lo, hi, tolerance, max_runs, seeds, nprocs, redo, settings):
    """The friction (mu_s of a sand pile, or mu_sc of the column sliding test) that gives the
    target angle with this mu_r (the mean over `seeds` seeds per value); prints and returns
    the result and appends every run to the test's inverse.csv. A column that never slid
    continuously counts as sliding at an infinite angle (its mu_sc is too high)."""
    name, key, csv = INVERSIONS[test]
    runs = []

    def measure(x):
        x = round(x, 4)
        angles = []
        for seed in SEEDS[:seeds]:
            if test == "sand_pile":
                result = pile_angles(exe, mu_r, x, seed, nprocs, redo, settings)
            else:
                result = sliding_run(exe, mu_r, x, seed, nprocs, redo, settings)
            result["target_deg"] = target
            runs.append(result)
            angles.append(float("inf") if pd.isna(result[key]) else result[key])
        mean = sum(angles) / len(angles)
        print(f"  {name} {x}: angle {mean:.2f} deg (target {target})", flush=True)
        return mean

    result = invert_increasing(measure, target, lo, hi, tolerance, max_runs)
    save_runs(ROOT / csv, runs)
    what = f"inverse calibration ({test}): mu_r {mu_r}, target {target} deg"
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
TABLE2 = [("C1-1", 0.05, 100, 1.0), ("C1-2", 0.05, 120, 1.0), ("C2-1", 0.075, 120, 1.5),
          ("C2-2", 0.075, 120, 1.7), ("C2-3", 0.075, 120, 1.8), ("C2-4", 0.075, 100, 1.8)]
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


def amplification(exe, seeds, nprocs, redo, settings):
    """Rows of the amplification part: the final P of each Table 2 case (mean and spread over
    `seeds` grain seeds) and the difference of the means from the original-size system's; P(t)
    of the first seed's runs in amplification/passing_ratio.png."""
    import barrier_plots
    mean_p, series, labels, rows = {}, [], [], []
    label = settings_label(settings)
    for test, mesh, mass, ampl in TABLE2:
        finals = []
        for seed in GRAIN_SEEDS[:seeds]:
            out = run_folder("amplification", f"{test}_seed{seed}", settings)
            variables = dict(settings)
            variables.update(amplification_variables(mesh, mass, ampl), seed_grains=seed)
            run_unless_done(exe, AMPLIFICATION_DECK, out, "restart.end",
                            f"amplification: {test} (mesh {mesh} m, {mass} kg, factor {ampl}), "
                            f"grain seed {seed}", variables, nprocs, redo)
            frame = barrier_plots.read_timeseries(out / "timeseries.csv")
            finals.append(float(frame["P_percent"].iloc[-1]))
            if seed == GRAIN_SEEDS[0]:
                series.append(barrier_plots.since_contact(frame))
                labels.append(f"{test}: {mesh * 1000:.0f} mm, {mass} kg, x{ampl}")
        finals = pd.Series(finals)
        mean_p[test] = finals.mean()
        rows.append({"quantity": f"final P of {test} ({mesh * 1000:.0f} mm, {mass} kg, x{ampl}) (%)",
                     "paper": float("nan"), "ours": finals.mean(),
                     "spread": finals.std() if len(finals) > 1 else float("nan"),
                     "runs": len(finals), "deck": f"{AMPLIFICATION_DECK} {label}".strip(),
                     "seeds": " ".join(str(s) for s in GRAIN_SEEDS[:seeds])})
    barrier_plots.plot_passing_ratio(list(zip(labels, series)),
                                     ROOT / "calibration/amplification/passing_ratio.png")
    differences, best = closest_to_original(mean_p)
    for test, difference in differences.items():
        print(f"amplification: {test} mean final P differs from the original system's by "
              f"{difference:+.2f} points")
    if best:
        print(f"amplification: closest to the original 120 kg system: {best} (the paper: C2-3, x1.8)")
    return rows


def write_summary(rows, nprocs):
    """Writes summary.csv and summary.md: these rows, plus earlier rows of other decks or
    settings (a row is identified by its quantity and deck); a new row takes the place of the
    earlier one it replaces, rows new to the summary go at its end."""
    table = pd.DataFrame(rows)
    path = ROOT / "calibration/summary.csv"
    if path.exists():
        earlier = pd.read_csv(path)
        new = {key: k for k, key in enumerate(zip(table["quantity"], table["deck"]))}
        slots = [new.get(key) for key in zip(earlier["quantity"], earlier["deck"])]
        merged = [table.iloc[[k]] if k is not None else earlier.iloc[[i]]
                  for i, k in enumerate(slots)]
        placed = {k for k in slots if k is not None}
        merged += [table.iloc[[k]] for k in range(len(table)) if k not in placed]
        table = pd.concat(merged, ignore_index=True)
    table.to_csv(path, index=False)
    lines = ["# Calibration summary", "",
             f"Written by `calibration/run_calibration.py` on {time.strftime('%Y-%m-%d')}, "
             f"{nprocs} MPI rank(s) per run. Spread: sample standard deviation over the seeds.",
             "", "| quantity | paper | ours | spread | runs | deck | seeds |",
             "|---|---|---|---|---|---|---|"]
    for _, r in table.iterrows():
        paper = "-" if pd.isna(r["paper"]) else f"{r['paper']:g}"
        lines.append(f"| {r['quantity']} | {paper} | {r['ours']:.1f} | {r['spread']:.1f} "
                     f"| {r['runs']} | `{r['deck']}` | {r['seeds']} |")
    (ROOT / "calibration/summary.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("parts", nargs="*",
                        default=["sand_pile", "sliding", "amplification"],
                        choices=["sand_pile", "sliding", "stiffness", "invert", "amplification"],
                        help="which parts to run (default: sand_pile sliding amplification); "
                             "invert: the inverse calibration of --test's friction for --target")
    parser.add_argument("--test", choices=sorted(INVERSIONS), default="sand_pile",
                        help="invert: which test's friction to find (default sand_pile: mu_s; "
                             "sliding: mu_sc)")
    parser.add_argument("--target", type=float, help="invert: the angle wanted (deg)")
    parser.add_argument("--mu-r", type=float, default=0.068,
                        help="invert, stiffness: rolling friction (-)")
    parser.add_argument("--mu-s", type=float, default=0.6, help="stiffness: sliding friction (-)")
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
    parser.add_argument("--seeds", type=int, default=3, help="repetitions per case (1-5)")
    parser.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    parser.add_argument("--redo", action="store_true", help="run again what is done")
    parser.add_argument("--exe", default="lmp_auto", help="the lmp_auto to use")
    parser.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                        help="a deck variable for every run (repeatable)")
    args = parser.parse_args(argv)
    if not 1 <= args.seeds <= len(SEEDS):
        parser.error(f"--seeds must be between 1 and {len(SEEDS)}")
    if "invert" in args.parts:
        if args.target is None:
            parser.error("invert needs --target (deg)")
        result = invert(args.exe, args.test, args.target, args.mu_r, args.range[0], args.range[1],
                        args.tolerance, args.max_runs, args.seeds, args.np, args.redo, args.var)
        return 0 if result["converged"] else 1
    rows = []
    if "sand_pile" in args.parts:
        rows += sand_pile(args.exe, args.seeds, args.np, args.redo, args.var)
    if "sliding" in args.parts:
        rows += sliding(args.exe, args.seeds, args.np, args.redo, args.var)
    if "stiffness" in args.parts:
        rows += stiffness(args.exe, args.mu_r, args.mu_s, args.stiffer, args.stiffness_tolerance,
                          args.seeds, args.np, args.redo, args.var)
    if "amplification" in args.parts:
        rows += amplification(args.exe, min(args.seeds, len(GRAIN_SEEDS)), args.np, args.redo, args.var)
    write_summary(rows, args.np)
    return 0


if __name__ == "__main__":
    sys.exit(main())
