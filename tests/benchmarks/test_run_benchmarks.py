"""The benchmark runner's pure parts on synthetic input: reading LIGGGHTS's loop timer and
deriving the net's share and the cost per bond (the benchmarks themselves are not run here)."""
import pytest

from run_benchmarks import (callgrind_total, case_figures, instructions_per_step, last_run_breakdown, median,
                            neighbour_figures, net_cost_figures, pair_seconds, particle_steps,
                            time_to_solution, whole_run_figures)


def test_net_cost_figures():
    pairs = {("flow", 1): (0.010, 0.0103, 1.03), ("net", 1): (100e-6, 200e-6, 2.0)}
    rows = {r["figure"]: r["value"] for r in net_cost_figures(pairs, nbonds=4000)}
    assert rows["net's share of the flow's step, 1 rank(s)"] == pytest.approx(3.0)
    assert rows["bond cost per bond and step, 1 rank(s)"] == pytest.approx(25.0)  # ns
    assert rows["flow step time, 1 rank(s)"] == pytest.approx(10.0)  # ms


def test_median():
    assert median([3.0, 1.0, 2.0]) == 2.0
    assert median([4.0, 1.0, 2.0, 3.0]) == 2.5


def test_net_cost_figures_per_sub_step():
    pairs = {("net", 1): (100e-6, 500e-6, 5.0)}
    rows = {r["figure"]: r["value"] for r in net_cost_figures(pairs, nbonds=4000, label="steel", nsub=10)}
    assert rows["bond cost per bond and step (steel), 1 rank(s)"] == pytest.approx(100.0)  # ns
    assert rows["bond cost per bond and sub-step (steel), 1 rank(s)"] == pytest.approx(10.0)


def test_particle_steps_and_speed_up():
    one = [(1.0, 1, 100, 1000), (3.0, 1, 100, 1000)]        # 2e5 particle-steps in 4 s
    two = [(2.0, 2, 200, 1000)]                              # 2e5 in 2 s
    assert particle_steps(one) == pytest.approx(5e4)
    rows = {r["figure"]: r["value"] for r in case_figures("demo", {1: (one, 5.0), 2: (two, 3.0)})}
    assert rows["demo: particle-steps per second, 2 rank(s)"] == pytest.approx(1e5)
    assert rows["demo: speed-up on 2 ranks"] == pytest.approx(2.0)


def test_time_to_solution():
    # 9.6 s at 5e-6 s: 1.92 million steps at 3 ms
    assert time_to_solution(3e-3, 5e-6, 9.6) == pytest.approx(1.92e6 * 3e-3 / 3600)


def test_callgrind_total_and_instructions_per_step():
    text = "version: 1\ncmd: lmp_auto\nevents: Ir\nsummary: 7298114409\ntotals: 7298114409\n"
    assert callgrind_total(text) == 7298114409
    with pytest.raises(ValueError):
        callgrind_total("events: Ir\n")
    # 1e9 instructions of start-up, 2e7 per step: 50 and 150 steps
    assert instructions_per_step(1e9 + 50 * 2e7, 1e9 + 150 * 2e7, 50, 150) == pytest.approx(2e7)


WHOLE = """Loop time of 300 on 2 procs for 160000 steps with 30666 atoms, finish time ...
door removed at t = 1.6 s
Loop time of 1500 on 2 procs for 800000 steps with 34151 atoms, finish time ...
"""


def test_whole_run_figures_sum_the_runs_and_split_settling_from_flow():
    rows = {r["figure"].split(": ")[1]: r["value"] for r in whole_run_figures(WHOLE, 160000, 960000)}
    assert rows["wall time to solution (loop time)"] == pytest.approx(1800 / 3600)
    assert rows["settling in the tank"] == pytest.approx(5.0)
    assert rows["flow after the door"] == pytest.approx(25.0)


def test_whole_run_figures_refuse_a_partial_or_other_rank_run():
    with pytest.raises(ValueError):
        whole_run_figures(WHOLE.splitlines()[0], 160000, 960000)
    with pytest.raises(ValueError):
        whole_run_figures(WHOLE.replace("on 2 procs", "on 1 procs"), 160000, 960000)


def test_pair_seconds_reads_the_last_runs_breakdown():
    log = ("Loop time of 2.0 on 1 procs for 100 steps with 10 atoms\n\nPair  time (%) = 0.5 (25)\n"
           "Loop time of 4.0 on 1 procs for 100 steps with 10 atoms\n\nPair  time (%) = 1.25 (31.25)\n")
    assert pair_seconds(log) == 1.25
    with pytest.raises(ValueError):
        pair_seconds("Loop time of 2.0 on 1 procs for 100 steps with 10 atoms\n")


def breakdown_log(loop, pair, neigh, builds=40, pairs=70000, steps=1000):
    other = loop - pair - neigh - 0.1
    return (f"Loop time of {loop} on 1 procs for {steps} steps with 34151 atoms\n\n"
            f"Pair  time (%) = {pair} (40)\nNeigh time (%) = {neigh} (20)\nComm  time (%) = 0.1 (1)\n"
            f"Outpt time (%) = 0 (0)\nOther time (%) = {other} (39)\n\n"
            f"Total # of neighbors = {pairs}\nAve neighs/atom = 2.0\nNeighbor list builds = {builds}\n"
            "Dangerous builds = 0\n")


def test_last_run_breakdown_reads_the_last_run_only():
    log = breakdown_log(9.0, 4.0, 2.0, builds=99) + breakdown_log(4.0, 1.5, 1.0, builds=33, pairs=69284)
    got = last_run_breakdown(log)
    assert got["loop"] == 4.0 and got["Pair"] == 1.5 and got["Neigh"] == 1.0 and got["Comm"] == 0.1
    assert got["builds"] == 33 and got["pairs"] == 69284 and got["steps"] == 1000


def test_last_run_breakdown_refuses_a_run_without_statistics():
    with pytest.raises(ValueError):
        last_run_breakdown("no run at all\n")
    # a breakdown of an earlier run does not stand in for the last one's
    with pytest.raises(ValueError):
        last_run_breakdown(breakdown_log(9.0, 4.0, 2.0) + "Loop time of 1.0 on 1 procs for 10 steps with 5 atoms\n")


def test_neighbour_figures_pair_the_rounds_against_the_first_setting():
    base = [last_run_breakdown(breakdown_log(t, 1.0, 1.0, builds=30)) for t in (4.0, 8.0, 4.0)]
    faster = [last_run_breakdown(breakdown_log(t, 1.0, 0.5, builds=15)) for t in (3.0, 6.0, 3.6)]
    rows = {r["figure"]: r["value"] for r in neighbour_figures({(0.01, 0): base, (0.02, 1): faster})}
    # per-round ratios 0.75, 0.75, 0.9: the median holds although round 2 ran at half speed
    assert rows["skin 0.02 m, bins 1 x reach: loop time over the default's (median of 3 rounds)"] == pytest.approx(0.75)
    assert rows["skin 0.01 m, bins LIGGGHTS default: loop time over the default's (median of 3 rounds)"] == 1.0
    assert rows["skin 0.02 m, bins 1 x reach: neighbour-list builds per 1000 steps"] == 15
    assert rows["skin 0.02 m, bins 1 x reach: neighbour lists (Neigh) per step"] == pytest.approx(0.5)
    assert rows["skin 0.01 m, bins LIGGGHTS default: loop time per step, 1 rank"] == pytest.approx(4.0)
