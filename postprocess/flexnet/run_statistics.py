#!/usr/bin/env python3
"""The numbers of barrier runs, one row per run, and their statistics over the runs of one
setting (grain seeds): mean, standard deviation and 95 % interval (Student's t) of each.

Per run, from its output folder (run.json, timeseries.csv, and where they exist crossings.dump
and grains.final.dump):
  t_contact_s            first contact with the net (postprocess/barrier_plots.py)
  P_final_percent        the particle passing ratio at the run's end
  P_under/through/over_percent  P by route (postprocess/crossings.py; runs with crossings_every)
  t_stable_s             time from first contact to a stable deposit, the project's criterion
                         (barrier_plots.stabilisation_time: P grows by less than 0.1 points/s
                         over every later 0.5 s)
  t_P95_s, t_P99_s       time from first contact until P first reaches 95 % / 99 % of its final value
  deflection_max_m       the net's largest deflection (every-step peak)
  deposit_final_m        deposit height at the net at the end (the time series' deposit_m)
  wedge_net_m, wedge_upstream_m, wedge_angle_deg   the wedge's surface (grains at rest,
                         postprocess/deposit_profile.py) at the net, at --length upstream of it,
                         and its mean slope over that length relative to the bed
  small_low_minus_high_points   the small groups' (types 1-2) share of the mass in the lower
                         half of the wedge minus that in its upper half (percentage points;
                         > 0: small grains low, the reverse segregation of Fig. 10b)
Runs are grouped into a setting by every run.json field except the seed and the output folder.

  flexnet statistics cases/full_scale/output/phi30_seed* \\
      --runs-csv runs.csv --csv statistics.csv
"""
import sys
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet import barrier_plots, crossings, deposit_profile
from flexnet.dumps import read_last
from flexnet import files, run_description, stats
from flexnet.plotting import command_line, guarded

# run.json fields that tell runs of one setting apart without making another setting: the
# seed, where and how the run was started, and the intervals of the dumps that change nothing
# of the flow (a run with the crossings dump is the same run to the bit: cases/full_scale/
# results.md, the reference run; the restart and time-series intervals stay, the one rebuilds
# the neighbour lists and the other sets what the statistics can resolve)
PER_RUN = ("seed_grains", "out", "command_line_vars", "resume", "input", "dump_every_steps", "vtk_every_steps",
           "contacts_every_steps", "crossings_every_steps")
QUANTITIES = ("t_contact_s", "P_final_percent", "P_under_percent", "P_through_percent", "P_over_percent",
              "t_stable_s", "t_P95_s", "t_P99_s", "deflection_max_m", "deposit_final_m", "wedge_net_m",
              "wedge_upstream_m", "wedge_angle_deg", "small_low_minus_high_points")


def time_to_share(frame, share):
    """Time (s) from first contact until P first reaches `share` (%) of its final value; 0 if
    nothing passes; NaN without contact."""
    t0 = barrier_plots.first_contact_time(frame)
    if np.isnan(t0):
        return float("nan")
    after = frame[frame["time_s"] >= t0]
    final = float(after["P_percent"].iloc[-1])
    if final <= 0.0:
        return 0.0
    reached = after[after["P_percent"] >= 0.01 * share * final - 1e-12]
    return float(reached["time_s"].iloc[0] - t0)


def wedge_numbers(profile):
    """The wedge's surface at the net and at the far end of the profile (m), and its mean slope
    (deg) between them: the least-squares line of height against distance to the net."""
    if profile.empty:
        return {"wedge_net_m": float("nan"), "wedge_upstream_m": float("nan"), "wedge_angle_deg": float("nan")}
    ordered = profile.sort_values("distance_to_net_m")
    slope = np.polyfit(ordered["distance_to_net_m"], ordered["height_m"], 1)[0] if len(ordered) > 1 else np.nan
    return {"wedge_net_m": float(ordered["height_m"].iloc[0]),
            "wedge_upstream_m": float(ordered["height_m"].iloc[-1]),
            "wedge_angle_deg": float(np.degrees(np.arctan(-slope)))}


def small_low_minus_high(atoms, x_net, length):
    """Small groups' mass share (%) in the lower half of the wedge's height minus that in its
    upper half, over the `length` (m) upstream of the net; NaN if either half is empty."""
    zone = atoms[(atoms["x"] >= x_net - length) & (atoms["x"] < x_net)]
    if zone.empty:
        return float("nan")
    half = 0.5 * float((zone["z"] + zone["radius"]).max())
    shares = []
    for part in (zone[zone["z"] < half], zone[zone["z"] >= half]):
        total = part["mass"].sum()
        if total <= 0.0:
            return float("nan")
        shares.append(100.0 * part[part["type"].isin(deposit_profile.SMALL_TYPES)]["mass"].sum() / total)
    return shares[0] - shares[1]


def deposit_numbers(dump, x_net, length=1.0, bin_width=0.05, v_rest=0.05):
    """The wedge (wedge_numbers) and segregation (small_low_minus_high) of the grains at rest
    in a run's final dump (path), over `length` (m) upstream of the net at x_net (m)."""
    atoms = deposit_profile.at_rest(read_last(dump), v_rest)
    numbers = wedge_numbers(deposit_profile.wedge_profile(atoms, x_net, length, bin_width))
    numbers["small_low_minus_high_points"] = small_low_minus_high(atoms, x_net, length)
    return numbers


ROUTES_FILE = "routes.csv"   # P by route, kept beside a committed run's time series


def run_routes(folder, description, total_kg):
    """P by route (P_under_percent, P_through_percent, P_over_percent) of the run in folder:
    from its crossings dump, else from the routes.csv its committed copy keeps (write_routes);
    {} with neither. description: its run.json; total_kg: the grains' mass."""
    folder = Path(folder)
    if (folder / "crossings.dump").exists():
        return crossings.route_percentages(folder / "crossings.dump", description["x_pass_m"],
                                           run_description.value(description, "net_bottom_m"),
                                           run_description.value(description, "net_top_m"),
                                           description["rho_grain_kg_per_m3"], total_kg)
    if (folder / ROUTES_FILE).exists():
        return read_routes(folder / ROUTES_FILE)
    return {}


def total_mass(frame):
    """The grains' mass (kg) of a time series: what has passed plus what is retained."""
    return float(frame["passed_kg"].iloc[0] + frame["retained_kg"].iloc[0])


def write_routes(folder, target):
    """routes.csv in target: the run's P by route (run_routes), so that the committed copy of a
    run (its run.json and time series, without the dump) keeps them; nothing without them."""
    frame = barrier_plots.read_timeseries(Path(folder) / "timeseries.csv")
    routes = run_routes(folder, run_description.load(folder), total_mass(frame))
    if routes:
        files.write_csv(pd.DataFrame([routes]), Path(target) / ROUTES_FILE, index=False)
    return routes


def read_routes(path):
    """The P by route of a routes.csv (write_routes)."""
    frame = pd.read_csv(path)
    if len(frame) != 1:
        raise ValueError(f"{path}: one row of P by route expected, got {len(frame)}")
    return {key: float(value) for key, value in frame.iloc[0].items()}


def run_row(folder, length=1.0, bin_width=0.05, v_rest=0.05):
    """The numbers of the run in `folder` (see the module's text), with its setting's fields."""
    folder = Path(folder)
    description = run_description.load(folder)
    frame = barrier_plots.read_timeseries(folder / "timeseries.csv")
    basic = barrier_plots.summary_row(folder.name, frame)
    row = {"run": folder.name, "seed_grains": description.get("seed_grains"),
           "t_end_s": float(frame["time_s"].iloc[-1]),
           "t_contact_s": basic["t_contact_s"], "P_final_percent": basic["P_final_percent"],
           "t_stable_s": barrier_plots.stabilisation_time(frame),
           "t_P95_s": time_to_share(frame, 95.0), "t_P99_s": time_to_share(frame, 99.0),
           "deflection_max_m": basic["deflection_max_m"], "deposit_final_m": basic["deposit_final_m"]}
    row.update(run_routes(folder, description, total_mass(frame)))
    if (folder / "grains.final.dump").exists():
        row.update(deposit_numbers(folder / "grains.final.dump", description["x_net_m"], length, bin_width, v_rest))
    setting = {key: value for key, value in description.items() if key not in PER_RUN}
    setting = {key: (" ".join(map(str, value)) if isinstance(value, list) else value)
               for key, value in setting.items()}
    return dict(row, **{f"setting_{key}": value for key, value in setting.items()})


def setting_columns(table):
    return [column for column in table.columns if column.startswith("setting_")]


def statistics(table):
    """Per setting and quantity: runs, mean, sd, and the 95 % interval of the mean (Student's
    t; NaN with a single run), from run rows (run_row)."""
    rows = []
    keys = setting_columns(table)
    # one key by name, not as a list of one: pandas then gives its value, not a 1-tuple
    groups = table.groupby(keys if len(keys) > 1 else keys[0], dropna=False, sort=False) if keys else [((), table)]
    for key, group in groups:
        label = {"setting": ", ".join(f"{k[len('setting_'):]}={v}" for k, v in zip(keys, np.atleast_1d(key)))
                 if keys else ""}
        for quantity in QUANTITIES:
            if quantity not in group:
                continue
            values = group[quantity].dropna().to_numpy(dtype=float)
            if not len(values):
                continue
            mean, low, high = stats.mean_interval(values)
            rows.append(dict(label, material=group.get("setting_material", pd.Series([""])).iloc[0],
                             quantity=quantity, runs=len(values), mean=mean,
                             sd=float(np.std(values, ddof=1)) if len(values) > 1 else float("nan"),
                             ci_low=low, ci_high=high, seeds=" ".join(str(s) for s in group["seed_grains"])))
    return pd.DataFrame(rows)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("runs", nargs="+", type=Path, help="output folders of barrier runs")
    parser.add_argument("--length", type=float, default=1.0, help="wedge length upstream of the net (m, default 1)")
    parser.add_argument("--runs-csv", type=Path, help="write the rows per run here")
    parser.add_argument("--csv", type=Path, help="write the statistics per setting here")
    args = parser.parse_args(argv)
    table = pd.DataFrame([run_row(folder, args.length) for folder in args.runs])
    result = statistics(table)
    if args.runs_csv:
        files.write_csv(table, args.runs_csv, index=False)
    if args.csv:
        files.write_csv(result, args.csv, index=False)
    shown = result.drop(columns=["setting", "seeds"])
    print(shown.to_string(index=False, float_format=lambda v: f"{v:.4g}"))
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
