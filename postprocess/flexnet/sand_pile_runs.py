"""The sand pile's runs for calibration/run_calibration.py: one pile measured (its angles and
runout), the amplified (mu_s, mu_r) grid with its map and picked pairs, and the named material
sets, in the amplified or the real-size pile."""
import pandas as pd

from flexnet import compare_settings, pile_map, repose_angle
from flexnet.calibration_runs import (ROOT, is_done, output, recorded_run, run_folder, run_unless_done, runs_table,
                                      save_runs, seed_list, variables_label, variables_tag)
from flexnet.dumps import read_last
from flexnet.decks import deck_variables
from flexnet import files

SAND_PILE_DECK = "calibration/sand_pile/in.sand_pile"
# silhouette bins of the side view (m): below the smallest real-size grain (37 mm)
SILHOUETTE_BIN = 0.03
# insertion seeds (primes > 10000), one per repetition
SEEDS = [15485863, 32452867, 49979693, 67867979, 86028157]


def pile_geometry(variables):
    """For these deck variables: the height of the sand pile's base (m; the top of the layer of
    fixed spheres with base_spheres 1, the plane z = 0 without it), the silhouette's bin width
    (m; SILHOUETTE_BIN at the real grains' size, scaled with ampl) and the base's half-width (m)."""
    values = deck_variables(ROOT / SAND_PILE_DECK, variables.items())
    return (float(values["base_spheres"]) * float(values["base_d"]), SILHOUETTE_BIN * float(values["ampl"]),
            0.5 * float(values["base_w"]))


def pile_angles(opts, mu_r, mu_s, seed, plot=False, variables=None, record="angles.csv", run=True):
    """One sand pile (run unless its dump exists or opts.redo) with the variables (default
    opts.variables): its angles (postprocess/repose_angle.py) and how far it ran out (r99_m,
    pile_map.runout, against the base's half-width base_half_m), with mu_r, mu_s, seed and the variables' label;
    a pile in the record (its part's runs CSV) whose folder has gone is taken from there; one
    neither done nor recorded is run, or without run skipped (None). With plot, its side view
    with the fitted shoulders as calibration/sand_pile/output/pile_<pair><variables>.png."""
    given = opts.variables if variables is None else variables
    out = run_folder("sand_pile", f"mur{mu_r}_mus{mu_s}_seed{seed}", given)
    variables = dict(given, mu_r=mu_r, mu_s=mu_s, seed=seed)
    what = f"sand pile: mu_r {mu_r}, mu_s {mu_s}, seed {seed}"
    if not opts.redo and not is_done(out, "pile.dump"):
        row = recorded_run(record, "sand_pile",
                           {"mu_r": mu_r, "mu_s": mu_s, "seed": seed,
                            "settings": variables_label(given)})
        if row is not None:
            print(f"{what}: done before ({record}; its output folder is gone)", flush=True)
            return row
        if not run:
            return None
    run_unless_done(opts, SAND_PILE_DECK, out, "pile.dump", what, variables)
    atoms = read_last(out / "pile.dump")
    base_z, bin_width, base_half = pile_geometry(variables)
    result = repose_angle.repose_angles(atoms, bin_width=bin_width, base_z=base_z)
    if plot:
        output("sand_pile").mkdir(parents=True, exist_ok=True)
        repose_angle.plot(repose_angle.above_base(atoms, base_z), "x", bin_width, result,
                          output("sand_pile") / f"pile_mur{mu_r}_mus{mu_s}{variables_tag(given)}.png")
    result.update({"mu_r": mu_r, "mu_s": mu_s, "seed": seed, "settings": variables_label(given),
                   "r99_m": pile_map.runout(atoms, base_z), "base_half_m": base_half})
    return result


def grid(opts, mu_s_values, mu_r_values, collect_only=False):
    """The grid part: a sand pile of the amplified grains in the scaled test (pile_map's
    AMPLIFIED_PILE, with opts.variables over it) at every (mu_s, mu_r) and seed; the runs in
    sand_pile/output/grid.csv, the map (mean angle and its interval per point) in grid_map.csv
    and grid_map.png, and the pair picked per Table 1 angle (pile_map.pick_pair) in
    grid_pairs.csv. With collect_only, the piles not done yet are left out rather than run (a
    campaign's state so far). Returns the picks {target: (mu_s, mu_r, rule)}."""
    variables = list(dict(pile_map.AMPLIFIED_PILE, **dict(opts.variables)).items())
    piles = [pile_angles(opts, mu_r, mu_s, seed, variables=variables, record="grid.csv", run=not collect_only)
             for seed in seed_list(opts, SEEDS) for mu_r in mu_r_values for mu_s in mu_s_values]
    piles = [pile for pile in piles if pile is not None]
    out = output("sand_pile")
    out.mkdir(parents=True, exist_ok=True)
    save_runs(out / "grid.csv", piles, keys=["mu_r", "mu_s", "seed", "settings"])
    table = pile_map.angle_map(pd.DataFrame(piles))
    files.write_csv(table, out / "grid_map.csv", index=False)
    picks = {target: pile_map.pick_pair(table, target) for target in pile_map.TARGETS}
    files.write_csv(pd.DataFrame([{"target_deg": t, "mu_s": p[0], "mu_r": p[1], "rule": p[2]} for t, p in picks.items()]),
                    out / "grid_pairs.csv")
    pile_map.plot_map(table, picks, out / "grid_map.png")
    print(table.to_string(index=False))
    for target, (mu_s, mu_r, rule) in picks.items():
        print(f"grid: {target:g} deg: mu_s {mu_s:.3g}, mu_r {mu_r:.3g} ({rule})")
    return picks


# the real-size pile protocol of Table 1's piles (calibration/README.md): the scale effect of a
# material set is its angle here against its angle in the amplified test
REAL_SIZE_PILE = [("ampl", "1.0"), ("lift_v", "0.05"), ("t_max", "45"), ("base_spheres", "1"), ("base_own", "1"),
                  ("base_w", "1.6")]


def materials(opts, names, real_size=False):
    """The materials part: each named set of cases/common/in.materials (its mu_s, mu_r) in the
    amplified scaled pile (pile_map.AMPLIFIED_PILE), or with real_size in the real-size one,
    opts.seeds seeds; the piles in sand_pile/output/material_piles.csv (or
    material_piles_real.csv) with the set's name, and one summary row per set."""
    rows, piles = [], []
    protocol = REAL_SIZE_PILE if real_size else pile_map.AMPLIFIED_PILE
    record = "material_piles_real.csv" if real_size else "material_piles.csv"
    variables = list(dict(protocol, **dict(opts.variables)).items())
    seeds = seed_list(opts, SEEDS)
    for name in names:
        values = deck_variables(ROOT / SAND_PILE_DECK, [("material", name)])
        mu_s, mu_r, target = float(values["mu_s"]), float(values["mu_r"]), float(values["phi_deg"])
        angles = []
        for seed in seeds:
            pile = pile_angles(opts, mu_r, mu_s, seed, variables=variables, record=record)
            pile["material"] = name
            piles.append(pile)
            angles.append(pile["repose_deg"])
        series = pd.Series(angles)
        rows.append({"quantity": f"angle of repose of material {name} (mu_s {mu_s:g}, mu_r {mu_r:g}), "
                                 f"{'real-size' if real_size else 'amplified'} pile (deg)",
                     "paper": target, "ours": series.mean(),
                     "spread": series.std() if len(series) > 1 else float("nan"), "runs": len(series),
                     "deck": f"{SAND_PILE_DECK} {variables_label(variables)}", "seeds": " ".join(
                         str(seed) for seed in seeds)})
    out = output("sand_pile")
    out.mkdir(parents=True, exist_ok=True)
    save_runs(out / record, piles, keys=["material", "seed", "settings"])
    if real_size:
        effect = scale_effect(recorded_runs("material_piles.csv"), recorded_runs(record))
        files.write_csv(effect, out / "scale_effect.csv", index=False)
        print(effect[["material", "reference_mean", "mean", "difference", "difference_ci_low",
                      "difference_ci_high", "verdict"]].to_string(index=False))
    return rows


def recorded_runs(name):
    """Every pile of the sand pile's runs CSV name, from its output and its reference folder
    (a pile in both once, the output's)."""
    table = runs_table(name, "sand_pile")
    if table is None:
        return pd.DataFrame(columns=["material", "seed", "settings", "repose_deg"])
    return table.drop_duplicates(subset=["material", "seed", "settings"], keep="first")


def scale_effect(amplified, real):
    """Per material set piled both ways: its real-size piles' angle against its amplified
    piles' (compare_settings.compare: both means with their 95 % intervals, the difference
    real-size minus amplified with Welch's interval and whether it is resolved); the column
    material names the set."""
    frames = [compare_settings.compare(amplified[amplified["material"] == name], real[real["material"] == name],
                                       name, quantities=("repose_deg",))
              for name in sorted(set(amplified["material"]) & set(real["material"]))]
    frames = [f for f in frames if not f.empty]
    if not frames:
        return pd.DataFrame(columns=["material"] + compare_settings.COLUMNS[1:])
    return pd.concat(frames, ignore_index=True).rename(columns={"reference": "material"})
