"""Comparing two settings run with the same grain seeds: the paired difference of a quantity
(each seed's flow is the same until it reaches the net, so the seed's own scatter cancels in
the difference) against the unpaired (Welch) difference of the two samples' means, and how much
the pairing narrows the interval."""
import math

import numpy as np

from flexnet import stats


def paired_difference(a, b, level=0.95):
    """a, b: {seed: value} of two settings. The difference b - a over the seeds both have (NaN
    values dropped), as {"pairs", "mean", "low", "high"}: the mean of the per-seed differences
    and its Student's t interval (NaN bounds for fewer than two pairs)."""
    seeds = sorted(seed for seed in set(a) & set(b)
                   if not (math.isnan(float(a[seed])) or math.isnan(float(b[seed]))))
    differences = np.array([float(b[seed]) - float(a[seed]) for seed in seeds])
    mean, low, high = stats.mean_interval(differences, level)
    return {"pairs": len(seeds), "mean": mean, "low": low, "high": high}


def unpaired_difference(a, b, level=0.95):
    """The same difference from the two samples as if independent (Welch): {"n_a", "n_b",
    "mean", "low", "high"}; NaN bounds with fewer than two values on either side."""
    va = np.array([float(v) for v in a.values() if not math.isnan(float(v))])
    vb = np.array([float(v) for v in b.values() if not math.isnan(float(v))])
    out = {"n_a": len(va), "n_b": len(vb), "mean": float(vb.mean() - va.mean()) if len(va) and len(vb) else math.nan,
           "low": math.nan, "high": math.nan}
    if len(va) >= 2 and len(vb) >= 2:
        _, _, _, low, high = stats.welch_difference(va.mean(), va.std(ddof=1), len(va), vb.mean(), vb.std(ddof=1),
                                                    len(vb), level)
        out["low"], out["high"] = low, high
    return out


def verdict(low, high):
    """'higher', 'lower' or 'not resolved' for an interval of b - a."""
    if math.isnan(low) or math.isnan(high):
        return "not resolved"
    if low > 0:
        return "higher"
    if high < 0:
        return "lower"
    return "not resolved"


def compare(a, b, level=0.95):
    """Paired and unpaired b - a and the ratio of their interval widths (paired over unpaired:
    below 1, the pairing narrows it); the verdict from the paired interval where it is the
    narrower (basis "paired"), else from the unpaired one (few pairs have a wide t quantile:
    two pairs one degree of freedom, 12.7)."""
    paired, unpaired = paired_difference(a, b, level), unpaired_difference(a, b, level)
    width_p, width_u = paired["high"] - paired["low"], unpaired["high"] - unpaired["low"]
    ratio = width_p / width_u if width_u > 0 else math.nan
    basis = "paired" if paired["pairs"] >= 2 and (math.isnan(width_u) or width_p < width_u) else "unpaired"
    use = paired if basis == "paired" else unpaired
    return {"pairs": paired["pairs"], "paired_mean": paired["mean"], "paired_low": paired["low"],
            "paired_high": paired["high"], "unpaired_mean": unpaired["mean"], "unpaired_low": unpaired["low"],
            "unpaired_high": unpaired["high"], "width_ratio": ratio, "basis": basis,
            "verdict": verdict(use["low"], use["high"])}
