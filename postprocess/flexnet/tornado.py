#!/usr/bin/env python3
"""What moves P: a tornado chart of the change in the final passing ratio when one guessed
input of the barrier case changes alone, with its 95 % interval over the grain seeds, against
the gap between the paper's P and ours.

Reads the rows per run that postprocess/run_statistics.py writes (--runs-csv; several files
are joined). Runs with the same settings (every setting_* column: the run description's
fields but the seed) are one setting; a baseline is the setting of a run named by
--baseline. Each other setting is compared with the baseline from which it differs in the
fewest fields (the inputs changed on purpose): the chart's bar for it is labelled by those
fields ("mu_sc 0.4 -> 0.3") and is

  delta = mean P of the setting - mean P of its baseline   (percentage points)

with Welch's 95 % interval (flexnet.stats.welch_difference; a setting or baseline of one run
has no interval). Bars are sorted by |delta|, the largest on top. The gap is the first
baseline's mean P minus the paper's (--paper, default 1.7 %): the first baseline is the case
compared with the paper. A setting "moves P by more than the gap" when its whole interval lies
beyond the gap's size (verdict "more than the gap"), "less than the gap" when it lies wholly
within +-gap, and "not resolved" otherwise.

With --relative, delta and its interval are in per cent of the baseline's mean P and the gap
is the first baseline's gap in per cent of its P: a smaller stand-in deck (another baseline,
say the demo's scale-down domain with its own P) can then be read against the full scale's
gap, on the assumption, stated with the chart, that an input changes P by the same fraction
there. The interval divides Welch's by the baseline's mean, whose own scatter (a few per
cent with eight seeds) it leaves out.

  flexnet tornado runs.csv --baseline phi30_seed1000003 \\
      --csv tornado.csv --out tornado.png
  flexnet tornado full.csv demo.csv --relative \\
      --baseline full_base_seed1000003 --baseline demo_base_seed1000003 --out tornado.png
"""
import sys
import textwrap
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet import files, stats
from flexnet.plotting import command_line, guarded, pyplot, save

PAPER_P = 1.7   # %: the paper's full-scale final P (Section 4)


# the run description's fields as a reader of the chart names them (the CSV keeps the fields)
FIELD_NAMES = {"E_scale": "contact stiffness, x Table 4's moduli", "dt_s": "time step (s)",
               "e_grain": "restitution", "lambda_wire": "bond radius / net particle radius",
               "mass_kg": "grain mass (kg)", "mu_r_net": "rolling friction on the net",
               "mu_r_wall": "rolling friction on the walls", "net_h_m": "net height (m)",
               "out_every_steps": "output interval (steps)", "x_tank_m": "storage tank length (m)",
               "mu_s": "sliding friction", "mu_r": "rolling friction", "mu_sc": "grain-bed friction",
               "mesh_m": "mesh size (m)", "E_wire_Pa": "wire modulus (Pa)", "material": "material set",
               "gap_m": "basal gap (m)", "e_net": "restitution with the net", "ampl": "amplification factor"}


def readable(change):
    """A change as the chart labels it: "x_tank_m 1.6 -> 2.0" -> "storage tank length (m) 1.6 -> 2.0"."""
    parts = []
    for part in change.split(", "):
        field, _, rest = part.partition(" ")
        parts.append(f"{FIELD_NAMES.get(field, field)} {rest}".strip())
    return ", ".join(parts)


def setting_key(row, columns):
    return tuple("" if pd.isna(row[c]) else str(row[c]) for c in columns)


def changed_fields(setting, baseline, columns):
    """The fields (without the setting_ prefix) in which a setting differs from the baseline,
    as "name old -> new"."""
    return ", ".join(f"{c[len('setting_'):]} {b or '-'} -> {s or '-'}"
                     for c, s, b in zip(columns, setting, baseline) if s != b)


def classify(low, high, gap):
    """Does a change of P with interval [low, high] move P by more than |gap|?"""
    if np.isnan(low):
        return "not resolved"
    size = abs(gap)
    if low > size or high < -size:
        return "more than the gap"
    if -size <= low and high <= size:
        return "less than the gap"
    return "not resolved"


def tornado_table(runs, baselines, paper_p=PAPER_P, relative=False):
    """One row per setting other than the baselines' (baselines: a run name or a list of them,
    the first giving the gap): change (the fields changed), baseline (the run named for the
    baseline it is compared with), runs, baseline_runs, delta, ci_low, ci_high (percentage
    points, or with relative per cent of the baseline's mean P), gap, verdict; sorted by
    |delta|, the largest first."""
    baselines = [baselines] if isinstance(baselines, str) else list(baselines)
    columns = sorted(c for c in runs.columns if c.startswith("setting_"))
    keys = runs.apply(lambda r: setting_key(r, columns), axis=1)
    names = runs["run"].astype(str)
    bases = []
    for name in baselines:
        if name not in set(names):
            raise ValueError(f"no run named {name!r} among the runs")
        key = keys[names == name].iloc[0]
        bases.append((name, key, runs.loc[keys == key, "P_final_percent"].to_numpy(dtype=float)))
    reference = bases[0][2].mean()
    gap = float(reference - paper_p) * (100.0 / reference if relative else 1.0)
    base_keys = {key for _, key, _ in bases}
    rows = []
    for key in dict.fromkeys(keys):
        if key in base_keys:
            continue
        name, base_key, base = min(bases, key=lambda b: sum(s != t for s, t in zip(key, b[1])))
        p = runs.loc[keys == key, "P_final_percent"].to_numpy(dtype=float)
        delta, low, high = float(p.mean() - base.mean()), float("nan"), float("nan")
        if len(p) > 1 and len(base) > 1:
            delta, _, _, low, high = stats.welch_difference(base.mean(), base.std(ddof=1), len(base),
                                                            p.mean(), p.std(ddof=1), len(p))
        scale = 100.0 / base.mean() if relative else 1.0
        rows.append({"change": changed_fields(key, base_key, columns), "baseline": name, "runs": len(p),
                     "baseline_runs": len(base), "delta": delta * scale, "ci_low": low * scale,
                     "ci_high": high * scale, "gap": gap, "verdict": classify(low * scale, high * scale, gap)})
    table = pd.DataFrame(rows, columns=["change", "baseline", "runs", "baseline_runs", "delta", "ci_low", "ci_high",
                                        "gap", "verdict"])
    return table.reindex(table["delta"].abs().sort_values(ascending=False).index).reset_index(drop=True)


def plot_tornado(table, path, relative=False, title="What moves the final P: each guessed input changed alone"):
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(10, 0.6 * len(table) + 1.5))
    y = np.arange(len(table))[::-1]
    ax.barh(y, table["delta"], color="0.6")
    err = np.nan_to_num(np.vstack([table["delta"] - table["ci_low"], table["ci_high"] - table["delta"]]))
    ax.errorbar(table["delta"], y, xerr=err, fmt="none", color="k", capsize=3)
    if len(table):
        gap = abs(float(table["gap"].iloc[0]))
        ax.axvspan(-gap, gap, color="tab:blue", alpha=0.12, label=f"+- the gap to the paper ({gap:.2f} {'%' if relative else 'points'})")
        ax.legend(loc="lower right", fontsize=8)
    ax.axvline(0.0, color="k", linewidth=0.8)
    ax.set_yticks(y)
    several = table["baseline"].nunique() > 1
    ax.set_yticklabels([textwrap.fill(f"{readable(c)} (against {b.rsplit('_seed', 1)[0]})" if several else readable(c),
                                      48) for c, b in zip(table["change"], table["baseline"])], fontsize=8)
    ax.set_xlabel("change of the final P (" + ("% of the baseline's P" if relative else "percentage points") +
                  ", 95 % interval)")
    ax.grid(axis="x", alpha=0.3)
    ax.set_title(title)
    save(fig, path)


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("runs", nargs="+", type=Path, help="run_statistics.py --runs-csv files")
    parser.add_argument("--baseline", required=True, action="append",
                        help="the name (run column) of a run of a baseline setting (repeatable; the "
                             "first is the case compared with the paper)")
    parser.add_argument("--relative", action="store_true",
                        help="changes in per cent of the baseline's P, the gap in per cent of the first's")
    parser.add_argument("--paper", type=float, default=PAPER_P, help="the paper's P (%%, default 1.7)")
    parser.add_argument("--csv", type=Path, help="write the table here")
    parser.add_argument("--out", type=Path, help="write the chart here (PNG)")
    args = parser.parse_args(argv)
    runs = pd.concat([pd.read_csv(p) for p in args.runs], ignore_index=True)
    table = tornado_table(runs, args.baseline, args.paper, args.relative)
    if args.csv:
        files.write_csv(table, args.csv, index=False)
    if args.out:
        plot_tornado(table, args.out, args.relative)
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
