"""The angle of repose over a (mu_s, mu_r) grid of sand piles, and the rule that picks one pair
per target angle (issue 27: mu_s alone saturates, so the calibration is a two-parameter search).

The piles are those of calibration/sand_pile/in.sand_pile with the barrier cases' amplified
grains in a pile test scaled with them (AMPLIFIED_PILE): tube, base bumps and grains 1.8 times
the real-size test's, so that the tube holds as many grains (850-880) as the paper's 1.5 m x
0.2 m tube holds real ones; the lift speed and the filling time sqrt(1.8) times (the Froude
number v^2 / (g d) kept); the time step 8.8e-6 s, the real-size test's 5e-6 s times about
1.8^0.9 (the Hertz contact time scales as R^0.9 at impact speeds that scale as sqrt(R); 1.8^0.9
gives 8.5e-6 s, and the 4 % more was kept from the first probes). The base is 3.6 m wide in a
+-1.9 m box (the piles at mu_r 0.05 ran out to a radius of 1.75 m on a 2.88 m base).

Pure functions on the runs' table (one row per pile: mu_s, mu_r, seed, repose_deg, r99_m,
base_half_m); calibration/run_calibration.py's `grid` part runs the piles and calls them.
"""
import numpy as np
import pandas as pd

from flexnet import paper, stats
from flexnet.plotting import pyplot, save

AMPLIFIED_PILE = [("ampl", "1.8"), ("tube_d", "0.36"), ("tube_l", "2.7"), ("lift_v", "0.0671"),
                  ("base_d", "0.036774"), ("base_w", "3.6"), ("box_half", "1.9"), ("dt", "8.8e-6"),
                  ("t_fill", "1.34"), ("t_max", "60")]
TARGETS = [pair.phi_deg for pair in paper.TABLE1]


def runout(atoms, base_z, share=99.0):
    """How far the pile ran out: the horizontal distance (m) from the tube's axis within which
    share percent of the grains on the base lie (a grain or two bouncing away is not the pile)."""
    on = atoms[atoms["z"] > base_z]
    return float(np.percentile(np.hypot(on["x"], on["y"]), share)) if len(on) else float("nan")


def angle_map(runs):
    """One row per (mu_s, mu_r): piles, mean angle with its 95 % t interval and standard
    deviation, and how many piles ran beyond their base (r99_m, the radius of 99 % of the grains, past the
    base's half-width: their angle is not a pile's)."""
    rows = []
    for (mu_s, mu_r), group in runs.groupby(["mu_s", "mu_r"]):
        angles = group["repose_deg"].to_numpy(dtype=float)
        mean, low, high = stats.mean_interval(angles)
        rows.append({"mu_s": mu_s, "mu_r": mu_r, "piles": len(angles), "repose_deg": mean,
                     "ci_low": low, "ci_high": high,
                     "sd": float(np.std(angles, ddof=1)) if len(angles) > 1 else float("nan"),
                     "ran_off": int((group["r99_m"] > group["base_half_m"]).sum())})
    return pd.DataFrame(rows).sort_values(["mu_s", "mu_r"], ignore_index=True)


def iso_mu_r(table, mu_s, target):
    """The mu_r at which the mean angle of the column mu_s of an angle_map crosses the target,
    linear between the neighbouring grid points (NaN where the column does not reach it); the
    first crossing from the lowest mu_r, since the angle rises with mu_r."""
    column = table[(table["mu_s"] == mu_s) & (table["ran_off"] == 0)].sort_values("mu_r")
    r, a = column["mu_r"].to_numpy(), column["repose_deg"].to_numpy()
    for k in range(len(r) - 1):
        if (a[k] - target) * (a[k + 1] - target) <= 0 and a[k] != a[k + 1]:
            return float(r[k] + (target - a[k]) * (r[k + 1] - r[k]) / (a[k + 1] - a[k]))
    return float("nan")


def pick_pair(table, target, mu_s=None):
    """The pair for a target angle on its iso-angle curve: at the paper's mu_s for that angle
    (Table 1; or the mu_s given), the curve's mu_r interpolated linearly in mu_s between the
    grid's columns; where the curve does not reach that mu_s, the smallest mu_r on it (at the
    column that gives it). Returns (mu_s, mu_r, rule), or NaNs if no column reaches the target."""
    if mu_s is None:
        mu_s = {pair.phi_deg: pair.mu_s for pair in paper.TABLE1}[target]
    curve = {s: iso_mu_r(table, s, target) for s in sorted(table["mu_s"].unique())}
    reached = {s: r for s, r in curve.items() if not np.isnan(r)}
    if not reached:
        return float("nan"), float("nan"), "not reached"
    below = [s for s in curve if s <= mu_s]
    above = [s for s in curve if s >= mu_s]
    if below and above and max(below) in reached and min(above) in reached:
        s0, s1 = max(below), min(above)
        r = reached[s0] if s0 == s1 else reached[s0] + (mu_s - s0) * (reached[s1] - reached[s0]) / (s1 - s0)
        return float(mu_s), float(r), "paper's mu_s"
    s0 = min(reached, key=reached.get)
    return float(s0), float(reached[s0]), "smallest mu_r"


def plot_map(table, picks, path, title="Sand-pile grid of the amplified grains"):
    """Left: the mean angle against mu_r, one line per mu_s, with its interval, the targets
    dashed, and a cross on a point where a pile ran beyond the base; right: the iso-angle
    curves in the (mu_s, mu_r) plane and the picked pairs (stars). A marker is named in a
    legend only where one is drawn."""
    fig, (left, right) = pyplot().subplots(1, 2, figsize=(11, 4.5))
    ran_off = table[table["ran_off"] > 0]
    for mu_s, column in table.groupby("mu_s"):
        column = column.sort_values("mu_r")
        err = np.vstack([column["repose_deg"] - column["ci_low"], column["ci_high"] - column["repose_deg"]])
        left.errorbar(column["mu_r"], column["repose_deg"], yerr=np.nan_to_num(err), marker="o", capsize=3,
                      label=f"mu_s {mu_s:g}")
    if len(ran_off):
        left.scatter(ran_off["mu_r"], ran_off["repose_deg"], marker="x", color="k", zorder=5,
                     label="a pile ran beyond the base")
    for target in TARGETS:
        left.axhline(target, color="grey", ls="--", lw=0.8)
        curve = [(s, iso_mu_r(table, s, target)) for s in sorted(table["mu_s"].unique())]
        curve = [(s, r) for s, r in curve if not np.isnan(r)]
        if curve:
            # a curve of one point (the angle reached at one mu_s only) as a ring that shows
            # around the star of its picked pair
            one = len(curve) == 1
            style = dict(marker="o", markersize=14, markerfacecolor="none", markeredgewidth=2) if one else \
                dict(marker=".")
            right.plot([r for _, r in curve], [s for s, _ in curve], **style,
                       label=f"{target:g} deg" + (" (one point)" if one else ""))
    picked = [(target, mu_s, mu_r) for target, (mu_s, mu_r, _) in picks.items() if not np.isnan(mu_r)]
    for k, (target, mu_s, mu_r) in enumerate(picked):
        right.scatter([mu_r], [mu_s], marker="*", s=120, color="k", zorder=5, label="picked pair" if k == 0 else None)
        right.annotate(f"phi{target:g}", (mu_r, mu_s), textcoords="offset points", xytext=(5, 5))
    # intervals of two seeds can be tens of degrees wide: the axis follows the means
    means = table["repose_deg"].dropna()
    if len(means):
        left.set_ylim(min(means.min(), min(TARGETS)) - 4.0, max(means.max(), max(TARGETS)) + 4.0)
    left.set_xlabel("rolling friction mu_r (-)")
    left.set_ylabel("angle of repose (deg), mean and 95 % interval")
    left.set_title("the mean angle of each point (dashed: Table 1's angles)", fontsize=9)
    left.legend(fontsize=8, loc="best")
    right.set_xlabel("rolling friction mu_r (-)")
    right.set_ylabel("sliding friction mu_s (-)")
    right.set_title("where each of Table 1's angles is reached" if right.lines else
                    "no point reaches Table 1's angles", fontsize=9)
    if right.lines or picked:
        right.legend(fontsize=8, loc="best")
    fig.suptitle(f"{title} ({int(table['piles'].sum()) if 'piles' in table else len(table)} piles)")
    save(fig, path)
