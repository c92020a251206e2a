"""fix wirenet builds the paper's full-scale net (Table 4) on any number of ranks: the same
3485 particles (the topology's count, see doc/fix_wirenet.md for the paper's 3310) with the
mass 3485 * 7650 * 4/3 pi (0.005 m)^3 and the extent of the 1.5 m x 1.45 m rectangle; a mesh size
that is not a multiple of the spacing is an error naming the style and both values."""
import math

import pytest

from conftest import run_deck

COUNT = 3485


@pytest.mark.parametrize("nprocs", [1, 2, 3])
def test_paper_net_on_any_number_of_ranks(tmp_path, nprocs):
    run = run_deck("in.wirenet", tmp_path, nprocs=nprocs)
    row = run.blocks[-1][-1]
    assert row["Atoms"] == COUNT
    assert row["m"] == pytest.approx(COUNT * 7650 * 4.0 / 3.0 * math.pi * 0.005**3, rel=1e-9)
    # particle centres: a knot at the origin corner, all within the rectangle
    assert row["ymin"] == pytest.approx(0.0, abs=1e-12)
    assert 1.5 - 0.015 < row["ymax"] <= 1.5 + 1e-12
    assert 1.45 - 0.015 < row["zmax"] <= 1.45 + 1e-12
    assert "created 3485 particles" in run.output


@pytest.mark.parametrize("anchor, anchored", [("none", 0), ("all", COUNT)])
def test_anchor_groups_and_rigid_barrier(tmp_path, anchor, anchored):
    # anchor all is the rigid netting barrier: every particle held, none integrated
    row = run_deck("in.wirenet", tmp_path, {"anchor": anchor}).blocks[-1][-1]
    assert row["nanch"] == anchored and row["nfree"] == COUNT - anchored


@pytest.mark.parametrize("anchor, anchored", [("left", 14), ("right", 27), ("bottom", 15),
                                              ("top", 28), ("left right bottom top", 83)])
def test_anchored_edges_are_the_wire_ends(tmp_path, anchor, anchored):
    # Counted from the topology: on the left edge (u = 0) the two wire families meet in knots
    # every 2 * 0.075 / sqrt(2) = 0.106 m of height (14 particles), on the right edge
    # (u = 141 * 0.015 / sqrt(2)) they end separately (27); bottom 15, top 28; one corner
    # particle is on two edges, so all four edges hold 83.
    row = run_deck("in.wirenet", tmp_path, {"anchor": anchor}).blocks[-1][-1]
    assert row["nanch"] == anchored and row["nfree"] == COUNT - anchored


def test_basal_gap_lifts_the_net(tmp_path):
    row = run_deck("in.wirenet", tmp_path, {"gap": 0.05, "height": 1.4}).blocks[-1][-1]
    assert row["zmin"] == pytest.approx(0.05, abs=1e-12)
    assert 1.45 - 0.015 < row["zmax"] <= 1.45 + 1e-12


def test_mesh_not_multiple_of_spacing(tmp_path):
    run = run_deck("in.wirenet", tmp_path, {"mesh": 0.08}, expect_ok=False)
    assert run.returncode == 1
    assert ("fix wirenet: mesh size 0.08 is not a multiple of the particle spacing 0.015"
            in run.output)


def test_net_larger_than_box(tmp_path):
    run = run_deck("in.wirenet", tmp_path, {"height": 1.8}, expect_ok=False)
    assert run.returncode == 1
    assert "fix wirenet: the net does not fit in the simulation box" in run.output
