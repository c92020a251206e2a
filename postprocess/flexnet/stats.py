"""Means with Student's t confidence intervals (scipy.stats, from Debian's python3-scipy)."""
import math

import numpy as np
from scipy import stats


def t_quantile(dof, level=0.95):
    """The two-sided Student's t quantile for dof degrees of freedom (> 0, not necessarily whole,
    as Welch's gives them): t with P(|T| <= t) = level."""
    if not dof > 0:
        raise ValueError(f"degrees of freedom must be > 0, got {dof}")
    return float(stats.t.ppf(0.5 + 0.5 * level, dof))


def welch_difference(mean_a, sd_a, n_a, mean_b, sd_b, n_b, level=0.95):
    """The difference of two samples' means, b - a, from their means, standard deviations and
    sizes (two values each at least): (difference, standard error, Welch's degrees of freedom,
    low, high) with the t interval at level."""
    va, vb = sd_a ** 2 / n_a, sd_b ** 2 / n_b
    se = math.sqrt(va + vb)
    dof = (va + vb) ** 2 / (va ** 2 / (n_a - 1) + vb ** 2 / (n_b - 1)) if se > 0 else math.inf
    diff = float(mean_b - mean_a)
    half = t_quantile(dof, level) * se
    return diff, se, dof, diff - half, diff + half


def mean_interval(values, level=0.95):
    """(mean, low, high) of a sample: the mean and its t interval; low = high = NaN for fewer
    than two values."""
    values = np.asarray(values, dtype=float)
    mean = float(values.mean()) if len(values) else float("nan")
    if len(values) < 2:
        return mean, float("nan"), float("nan")
    half = t_quantile(len(values) - 1, level) * float(values.std(ddof=1)) / math.sqrt(len(values))
    return mean, mean - half, mean + half
