"""calibration/pile_map.py on a synthetic grid whose angle is known everywhere,
phi = 10 + 100 mu_r + 5 mu_s degrees (three seeds of +-1 degree each): the map's means and
intervals, the iso-angle mu_r of each column (exact, the angle being linear in mu_r), the pair
picked by the rule (at the paper's mu_s, else the smallest mu_r), piles that ran beyond their
base left out, and the plot written."""
import math

import numpy as np
import pandas as pd
import pytest

from flexnet import pile_map


def synthetic_runs(ran_off=()):
    rows = []
    for mu_s in (0.3, 0.6, 0.9):
        for mu_r in (0.07, 0.1, 0.15, 0.2):
            for seed, noise in ((1, -1.0), (2, 0.0), (3, 1.0)):
                rows.append({"mu_s": mu_s, "mu_r": mu_r, "seed": seed,
                             "repose_deg": 10.0 + 100.0 * mu_r + 5.0 * mu_s + noise,
                             "r99_m": 2.0 if (mu_s, mu_r) in ran_off else 1.0, "base_half_m": 1.8})
    return pd.DataFrame(rows)


def test_map_means_and_intervals():
    table = pile_map.angle_map(synthetic_runs())
    assert len(table) == 12 and (table["piles"] == 3).all()
    row = table[(table["mu_s"] == 0.6) & (table["mu_r"] == 0.1)].iloc[0]
    assert row["repose_deg"] == pytest.approx(23.0) and row["sd"] == pytest.approx(1.0)
    # t(2 dof, 97.5 %) = 4.303: half-width 4.303 / sqrt(3)
    assert row["ci_high"] - row["repose_deg"] == pytest.approx(4.3027 / math.sqrt(3.0), rel=1e-4)


def test_iso_angle_mu_r_is_exact_for_a_linear_column():
    table = pile_map.angle_map(synthetic_runs())
    # 30 deg at mu_s 0.6: 10 + 100 mu_r + 3 = 30 -> mu_r 0.17
    assert pile_map.iso_mu_r(table, 0.6, 30.0) == pytest.approx(0.17)
    assert math.isnan(pile_map.iso_mu_r(table, 0.6, 50.0))      # beyond the column's 33 deg


def test_pick_pair_at_the_papers_mu_s_between_columns():
    table = pile_map.angle_map(synthetic_runs())
    # 30 deg at the paper's mu_s 0.6 (a grid column); 24 deg at mu_s 0.364 (between 0.3 and 0.6,
    # the curve interpolated): 10 + 100 mu_r + 5 x 0.364 = 24 -> mu_r 0.12180
    assert pile_map.pick_pair(table, 30.0) == pytest.approx((0.6, 0.17, "paper's mu_s"))
    mu_s, mu_r, rule = pile_map.pick_pair(table, 24.0)
    assert (mu_s, rule) == (0.364, "paper's mu_s") and mu_r == pytest.approx(0.1218)
    # 19 deg at mu_s 0.233, outside the grid's 0.3-0.9: only the column 0.3 reaches it within
    # mu_r 0.07-0.2 (at 0.075; 0.6 and 0.9 would need 0.06 and 0.045), so the smallest mu_r is there
    mu_s, mu_r, rule = pile_map.pick_pair(table, 19.0)
    assert (mu_s, rule) == (0.3, "smallest mu_r") and mu_r == pytest.approx(0.075)
    assert pile_map.pick_pair(table, 60.0, mu_s=0.6)[2] == "not reached"


def test_piles_beyond_the_base_are_left_out_of_the_curve(tmp_path):
    table = pile_map.angle_map(synthetic_runs(ran_off={(0.6, 0.15)}))
    assert table[(table["mu_s"] == 0.6) & (table["mu_r"] == 0.15)]["ran_off"].iloc[0] == 3
    # 30 deg now between mu_r 0.1 (23 deg) and 0.2 (33 deg): 0.1 + 7 / 100
    assert pile_map.iso_mu_r(table, 0.6, 30.0) == pytest.approx(0.17)
    picks = {t: pile_map.pick_pair(table, t) for t in pile_map.TARGETS}
    pile_map.plot_map(table, picks, tmp_path / "map.png")
    assert (tmp_path / "map.png").stat().st_size > 20000
    assert np.isfinite(picks[30.0][1])


def test_runout_leaves_a_stray_grain_out():
    # 199 grains within 1 m of the axis and one that bounced 3 m away: the pile's runout is ~1 m
    import pandas as pd
    r = np.concatenate([np.linspace(0.0, 1.0, 199), [3.0]])
    atoms = pd.DataFrame({"x": r, "y": np.zeros_like(r), "z": np.full_like(r, 0.05)})
    assert pile_map.runout(atoms, base_z=0.04) == pytest.approx(1.0, abs=0.02)
    assert pile_map.runout(atoms, base_z=0.04, share=100.0) == 3.0
