"""flexnet.pairing on samples with known answers: a shift shared by every seed is resolved by
the pairing where the seeds' own scatter hides it from the unpaired comparison."""
import math

import pytest

from flexnet import pairing


def test_a_shared_shift_is_resolved_by_pairing_only():
    a = {1: 10.0, 2: 14.0, 3: 18.0, 4: 12.0}
    b = {seed: value + 0.5 + 0.01 * seed for seed, value in a.items()}
    result = pairing.compare(a, b)
    assert result["pairs"] == 4
    assert result["paired_mean"] == pytest.approx(0.525)
    assert 0.4 < result["paired_low"] < 0.525 < result["paired_high"] < 0.65
    assert result["unpaired_low"] < 0 < result["unpaired_high"]  # the scatter of 4 points hides it
    assert result["width_ratio"] < 0.05
    assert result["verdict"] == "higher" and result["basis"] == "paired"
    # seeds whose differences scatter more than the samples (anti-correlated): the unpaired
    # interval is the narrower one, and the verdict's basis
    wide = pairing.compare({1: 1.0, 2: 1.2, 3: 1.1}, {1: 2.2, 2: 1.0, 3: 2.0})
    assert wide["basis"] == "unpaired" and wide["width_ratio"] > 1


def test_unmatched_seeds_and_nan_are_left_out():
    a = {1: 1.0, 2: 2.0, 3: float("nan")}
    b = {1: 0.0, 2: 1.0, 3: 5.0, 4: 9.0}
    paired = pairing.paired_difference(a, b)
    assert paired["pairs"] == 2 and paired["mean"] == pytest.approx(-1.0)
    assert paired["low"] == pytest.approx(-1.0) and paired["high"] == pytest.approx(-1.0)  # no scatter
    one = pairing.compare({1: 1.0}, {1: 2.0})
    assert one["pairs"] == 1 and math.isnan(one["paired_low"]) and one["verdict"] == "not resolved"
    assert pairing.verdict(-0.2, -0.1) == "lower"
