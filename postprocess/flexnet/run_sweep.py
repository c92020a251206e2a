#!/usr/bin/env python3
"""Runs the parametric study of Table 5 (cases/parametric/in.<case>), or a chosen subset, on
this machine or as one Slurm job per case, and writes cases/parametric/output/summary.csv. Here
it keeps the cores busy by itself: with at least as many runs (cases times seeds) as cores, one
run per core at a time (--np 1, --jobs cores), else each run on all cores; --np and --jobs set
either.

Resumable: a finished case (its time series reaches the end of the flow, or its flow ended
early at rest: `--var rest_v V`, see cases/common/in.barrier_run) is skipped unless --redo;
an interrupted one continues from the newest of its restart files (restart.end, restart.a,
restart.b). While a case runs, a progress line every --every seconds gives the case,
simulated time, P so far and the estimated wall time left.

Cases (Table 5; 2-1 has the settings of 1-2 and is the same run):
  1-1 1-2 1-3 1-4      Group 1: angle of repose 35, 30, 24, 19 deg, 75 mm flexible net
  2-2 2-3 150_flexible Group 2: 105, 135, 150 mm flexible nets, 30 deg
  150_rnb              Group 2: 150 mm rigid netting barrier (RNB), 30 deg
and the D_rm family (the paper's D_rm 1.74, 2.44, 3.14, 3.49 for our grains, DRM_FAMILY):
  2-3 drm_195 drm_240 drm_270   135, 195, 240, 270 mm flexible nets, 30 deg
  drm_270_rnb                   270 mm RNB, 30 deg

With --seeds S1 S2 ... each case runs once per grain seed (seed_grains), in its own folder
output/<case>_seed<seed>, resumable as one run is; the summary keeps one row per case and
seed, those of earlier calls included, so that a later seed adds to the statistics.

Summary columns: case, tests (Table 5 numbers), seed_grains, material, phi_deg, mu_s, mu_r, mesh_mm, rigid,
d90_mm (of the grains the run generated), D_rm = d_m/d90 (Eq. 5) with that d90 and
D_rm_paper with the paper's d90 of 43 mm, t_contact_s, P_final_percent, t_stable_s (time from
first contact until P grows by less than STABLE_RATE percentage points per second over every
later STABLE_WINDOW, see stabilisation_time; NaN while it still leaks at the end of the run),
deflection_max_m, deposit_final_m, t_end_s (simulated), wall_s (the run's wall time over all
the calls that ran it, see wall_seconds), finished (at the end of the flow or at rest),
resumed and resumed_from_steps (how many times a call continued the run from a restart file,
and from which steps: a resumed run is another realisation of the flow, counted like a seed),
t_P95_s and t_P99_s (from first contact until P reaches 95 / 99 % of its final value), with
crossings_every P_under/through/over_percent (P by route), and once finished the deposit's
wedge_net_m, wedge_upstream_m, wedge_angle_deg (its surface at the net and 1 m upstream, and
its slope) and small_low_minus_high_points (segregation; postprocess/run_statistics.py).

  flexnet sweep                    # all, each on all cores
  flexnet sweep 1-3 2-3 --np 2     # a subset on 2 ranks
  flexnet sweep --slurm --np 16    # one sbatch job per case
  flexnet sweep --collect     # collect what is there
  flexnet sweep 1-2 --seeds 1000003 1000033 1000037 --var rest_v 0.02
"""
import argparse
import concurrent.futures
import os
import shlex
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet import barrier_plots, crossings, dumps, files, grading, paper, run_statistics, runs, slurm
from flexnet.decks import ROOT, deck_variables, t_end
from flexnet.plotting import guarded

HERE = ROOT / "cases" / "parametric"   # the sweep's decks and its output folder
# The D_rm family (paper.DRM_FAMILY): the paper's D_rm values (paper.D_RM_OF_MESH) given to our
# grains, whose d90 (77.4 mm, amplified) is 1.8 times the paper's, mesh = D_rm x d90 rounded to
# a whole number of the net's 15 mm spacing (drm_mesh_mm); D_rm 1.74 gives 135 mm, case 2-3's
# mesh, so 2-3 is also the family's first member.
DRM_D90_MM = 77.4
DRM_FAMILY = paper.DRM_FAMILY
CASES = [c.case for c in paper.TABLE5] + [c for c in DRM_FAMILY if c not in {t.case for t in paper.TABLE5}]
TESTS = {c.case: c.tests for c in paper.TABLE5}   # Table 5 numbers of a case
# s between the records of a call's wall time (runs.record_wall): a call killed mid-run is
# counted to within this
WALL_EVERY = 30.0


def drm_mesh_mm(d_rm, d90_mm=DRM_D90_MM, spacing_mm=15.0):
    """The mesh (mm) that gives grains of this d90 the relative mesh size d_rm, rounded to a
    whole number of the net's particle spacings."""
    return spacing_mm * round(d_rm * d90_mm / spacing_mm)


def case_variables(case, variables):
    """The --var settings for one case: ${test} in a value stands for the case's name."""
    return [(key, str(value).replace("${test}", case)) for key, value in variables]


def seed_variables(variables, seed):
    """The --var settings of one grain seed of a case: seed_grains, and its own output folder
    (the default cases/parametric/output/<case>_seed<seed>, or --var out's with _seed<seed>)."""
    variables = list(variables)
    if seed is None:
        return variables
    out = dict(variables).get("out", "cases/parametric/output/${test}")
    return [(k, v) for k, v in variables if k != "out"] + [("out", runs.seed_folder(out, seed)), ("seed_grains", str(seed))]


def output_dir(case, values):
    return ROOT / values.get("out", f"cases/parametric/output/{case}").replace("${test}", case)


def latest(out):
    """(simulated time, P) of the last row of a run's time series; NaNs while there is none
    (no file yet, or one the run has only just opened)."""
    try:
        frame = barrier_plots.read_timeseries(Path(out) / "timeseries.csv")
    except (FileNotFoundError, pd.errors.EmptyDataError, ValueError):
        return float("nan"), float("nan")
    if not len(frame):
        return float("nan"), float("nan")
    return float(frame["time_s"].iloc[-1]), float(frame["P_percent"].iloc[-1])


def last_time(out):
    return latest(out)[0]


def case_state(out, values):
    """'done' (restart.end written and the time series at the end of the flow, or the flow
    ended at rest), 'interrupted' (a restart file to continue from) or 'new'."""
    out = Path(out)
    step = float(values["dt"]) * float(values["out_every"])
    if (out / "restart.end").exists() and (last_time(out) >= t_end(values) - 1.5 * step
                                          or runs.ended_at_rest(out)):
        return "done"
    if runs.resume_file(out) is not None:
        return "interrupted"
    return "new"


def case_deck(case):
    """The deck of a Table 5 case; any other name runs the study's in.barrier (with the
    settings given as --var variables, as the mesh advisor does)."""
    deck = HERE / f"in.{case}"
    return deck if deck.exists() else HERE / "in.barrier"


def case_run(case, state, out, variables):
    """(deck, variables) that run (or continue, recording the resume) one case from the
    repository root."""
    variables = list(variables)
    if state == "interrupted":
        runs.record_resume(out, runs.resume_file(out))
        variables += runs.resume_variables(out, ROOT)
    return os.path.relpath(case_deck(case), HERE.parents[1]), variables


def case_command(case, nprocs, exe, state, out, variables):
    """The command line that runs (or continues) one case from the repository root."""
    deck, variables = case_run(case, state, out, variables)
    return runs.deck_command(exe, deck, variables, nprocs)


def run_local(case, nprocs, exe, redo, variables, every):
    variables = case_variables(case, variables)
    values = deck_variables(case_deck(case), variables)
    out = output_dir(case, values)
    state = "new" if redo else case_state(out, values)
    if state == "done":
        print(f"{case}: done before", flush=True)
        return
    if redo:
        for name in ("timeseries.csv", "restart.end", "restart.a", "restart.b", runs.WALL_FILE):
            (out / name).unlink(missing_ok=True)
    out.mkdir(parents=True, exist_ok=True)
    cmd = case_command(case, nprocs, exe, state, out, variables)
    print(f"{case}: {'continuing' if state == 'interrupted' else 'starting'}: {shlex.join(cmd)}",
          flush=True)
    t_start = last_time(out)
    samples = [(0.0, 0.0 if np.isnan(t_start) else t_start)]
    t_stop = t_end(values)
    start = time.time()
    printed = start
    with open(out / "screen.txt", "a") as screen:
        proc = subprocess.Popen(cmd, cwd=ROOT, stdout=screen, stderr=subprocess.STDOUT)
        while True:
            try:  # back as soon as the run ends, so that its wall time is not rounded up
                proc.wait(timeout=min(every, WALL_EVERY))
                break
            except subprocess.TimeoutExpired:
                pass
            # recorded more often than the progress lines, so that a call killed before its
            # first progress line still counts
            runs.record_wall(out, start, time.time() - start)
            if time.time() - printed < every:
                continue
            printed = time.time()
            t_now, p_now = latest(out)
            if not np.isnan(t_now):
                samples.append((time.time() - start, t_now))
                print(runs.progress_line(case, t_now, t_stop, p_now, samples[-1][0],
                                    runs.recent_rate(samples)), flush=True)
    runs.record_wall(out, start, time.time() - start)
    if proc.returncode != 0:
        raise RuntimeError(f"{case}: {shlex.join(cmd)} failed (exit {proc.returncode}); "
                           f"see {out / 'screen.txt'}")
    print(f"{case}: finished in {(time.time() - start) / 60:.1f} min", flush=True)


def run_all(tasks, args):
    """The (case, seed) runs, args.jobs at a time (each on args.np ranks), in the order given;
    a failed run stops no other, and the first failure is raised once all have ended."""
    def one(task):
        case, seed = task
        run_local(case, args.np, args.exe, args.redo, seed_variables(args.var, seed), args.every)

    if args.jobs == 1:
        for task in tasks:
            one(task)
        return
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(one, task) for task in tasks]
    errors = [f.exception() for f in futures if f.exception() is not None]
    if errors:
        raise errors[0]


def submit_slurm(case, nprocs, exe, redo, variables, limits=None):
    """Submits one case as an sbatch job through the project's job script (unless it is done or
    its job still runs; limits: sbatch's time, partition and account, when given); returns the
    job id or None."""
    variables = case_variables(case, variables)
    values = deck_variables(case_deck(case), variables)
    out = output_dir(case, values)
    out.mkdir(parents=True, exist_ok=True)
    id_file = out / "slurm_job_id"
    if id_file.exists() and slurm.active(id_file.read_text().strip()):
        print(f"{case}: Slurm job {id_file.read_text().strip()} still queued or running", flush=True)
        return id_file.read_text().strip()
    state = "new" if redo else case_state(out, values)
    if state == "done":
        print(f"{case}: done before", flush=True)
        return None
    # the job script starts the ranks with srun inside the allocation: the deck and its -var
    # arguments, from the repository root
    deck, variables = case_run(case, state, out, variables)
    deck_args = [deck] + runs.var_args(variables)
    cmd = slurm.sbatch_command(f"flexnet-{case}", nprocs, deck_args, out / "slurm.out", ROOT,
                               Path(exe).resolve() if Path(exe).exists() else exe, **(limits or {}))
    (out / "job.sh").write_text("#!/bin/sh\n# how this case was submitted (flexnet sweep --slurm)\ncd "
                                + shlex.quote(str(ROOT)) + "\n" + shlex.join(str(c) for c in cmd) + "\n")
    job_id = slurm.submit(cmd)
    id_file.write_text(job_id + "\n")
    print(f"{case}: submitted as Slurm job {job_id} ({nprocs} ranks)", flush=True)
    return job_id


def wait_slurm(jobs, every):
    """Progress lines until every submitted job has left the queue."""
    start = time.time()
    samples = {case: [] for case in jobs}
    while True:
        states = {case: slurm.state(job) for case, (job, _) in jobs.items()}
        active = {case for case, state in states.items() if state}
        for case, (job, values) in jobs.items():
            t_now, p_now = latest(output_dir(case, values))
            if not np.isnan(t_now):
                state = "running" if case in active else "ended"
                samples[case].append((time.time() - start, t_now))
                rate = runs.recent_rate(samples[case]) if case in active else float("nan")
                print(f"[{state}] " + runs.progress_line(case, t_now, t_end(values), p_now,
                                                    samples[case][-1][0], rate), flush=True)
            elif case in active:
                # not started yet, or held: say why, as squeue does
                print(f"[queued] {case}: Slurm job {job} {states[case]}", flush=True)
        if not active:
            return
        time.sleep(every)


def d90_of_run(out, values):
    """d90 (m) of the grains a run generated (grains.initial.dump), NaN without the dump."""
    dump = Path(out) / "grains.initial.dump"
    if not dump.exists():
        return float("nan")
    atoms = dumps.read_last(dump)
    ampl = float(values["ampl"])
    result = grading.grading(2.0 * atoms["radius"].to_numpy(), float(values["rho_grain"]), ampl)
    return ampl * result["D90"] / 1e3


def summary_row(case, values, frame, d90, wall, at_rest=False):
    mesh = float(values["mesh"])
    basic = barrier_plots.summary_row(case, frame)
    return {"case": case, "tests": TESTS.get(case, case), "seed_grains": int(values["seed_grains"]),
            "material": values.get("material", ""), "phi_deg": float(values["phi_deg"]),
            "mu_s": float(values["mu_s"]), "mu_r": float(values["mu_r"]), "mesh_mm": 1e3 * mesh,
            "rigid": int(values["rigid"]), "d90_mm": 1e3 * d90, "D_rm": mesh / d90,
            "D_rm_paper": mesh / paper.D90_M, "t_contact_s": basic["t_contact_s"],
            "P_final_percent": basic["P_final_percent"],
            "t_stable_s": barrier_plots.stabilisation_time(frame),
            "deflection_max_m": basic["deflection_max_m"],
            "deposit_final_m": basic["deposit_final_m"],
            "t_end_s": float(frame["time_s"].iloc[-1]), "wall_s": wall,
            "finished": bool(at_rest or frame["time_s"].iloc[-1] >= t_end(values) - 1e-6)}


def route_percentages(path, values, total_kg):
    """P split by where the grains passed (postprocess/crossings.py: under the net, through it,
    over its top), in % of the total grain mass, from a run's crossings.dump."""
    bottom = float(values["gap"])
    return crossings.route_percentages(path, float(values["x_net"]) + float(values["pass_margin"]), bottom,
                                       bottom + float(values["net_h"]), float(values["rho_grain"]), total_kg)


def case_row(case, variables, d90=None):
    """The summary row of one run from its output folder, None if it has no time series yet;
    d90 (m) defaults to that of the grains it generated. With it the times until P reaches 95
    and 99 % of its final value; a run with -var crossings_every N also gets P split by route
    (route_percentages), a finished one the wedge and segregation of its deposit at rest
    (run_statistics.deposit_numbers, over 1 m upstream of the net)."""
    values = deck_variables(case_deck(case), case_variables(case, variables))
    out = output_dir(case, values)
    if not (out / "timeseries.csv").exists():
        return None
    frame = barrier_plots.read_timeseries(out / "timeseries.csv")
    row = summary_row(case, values, frame, d90_of_run(out, values) if d90 is None else d90,
                      runs.wall_seconds(out), runs.ended_at_rest(out))
    # a resumed run is another realisation of the chaotic flow (its atoms and sums ordered
    # afresh from the restart file): counted as a sample like any seed, and said so here
    row["resumed"], row["resumed_from_steps"] = runs.resumes(out)
    row["t_P95_s"] = run_statistics.time_to_share(frame, 95.0)
    row["t_P99_s"] = run_statistics.time_to_share(frame, 99.0)
    if (out / "crossings.dump").exists():
        total = float(frame["passed_kg"].iloc[0] + frame["retained_kg"].iloc[0])
        row.update(route_percentages(out / "crossings.dump", values, total))
    if row["finished"] and (out / "grains.final.dump").exists():
        row.update(run_statistics.deposit_numbers(out / "grains.final.dump", float(values["x_net"])))
    return row


def row_key(row):
    """A summary row's run: its case and grain seed (None in summaries written before seeds)."""
    seed = row.get("seed_grains")
    return row["case"], (None if seed is None or pd.isna(seed) else int(seed))


def earlier_rows(path):
    """The rows of an earlier summary at path, by (case, seed) ({} if there is none)."""
    if not Path(path).exists():
        return {}
    table = pd.read_csv(path, dtype={"case": str})
    return {row_key(row): row for row in table.to_dict("records")}


def summary(variables, path, seeds=()):
    """One row per run (case and grain seed) that has an output folder, or a row in the summary
    already at path (a run whose folder has gone: moved, cleaned, another machine), as
    summary.csv at path: not only the runs this call made, so that a sweep done in several
    calls, or seeds added later, keep all their rows. seeds: the grain seeds of this call
    (their folders <case>_seed<seed>); without, the deck's own seed in the case's folder."""
    kept = earlier_rows(path)
    rows = []
    for case in CASES:
        seeds_here = list(seeds) or [None]
        seeds_here += [seed for (c, seed) in kept if c == case and seed is not None and seed not in seeds_here]
        done = set()
        for seed in seeds_here:
            row = case_row(case, seed_variables(variables, seed))
            if row is None and (case, seed) in kept:
                row = kept[(case, seed)]
                print(f"{case}{'' if seed is None else f' seed {seed}'}: no output folder; its row is kept from {path}")
            if row is not None and row_key(row) not in done:
                rows.append(row)
                done.add(row_key(row))
    table = pd.DataFrame(rows)
    if rows:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        files.write_csv(table, path, index=False)
        print(table.to_string(index=False))
    return table


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("cases", nargs="*", default=CASES,
                        help="cases to run (default: all of Table 5); 2-1 means 1-2")
    parser.add_argument("--np", type=int, default=None,
                        help="MPI ranks per run (default: all cores, shared among the runs at once: 1 "
                             "when there are at least as many runs, cases times seeds, as cores; with --slurm 1)")
    parser.add_argument("--jobs", type=int, default=None,
                        help="runs at once on this machine (default: as many as fill the cores at --np "
                             "ranks each, one when there is one run): the sweep keeps the cores busy by "
                             "itself")
    parser.add_argument("--exe", default=runs.default_exe(),
                        help="the lmp_auto to use (default: this checkout's, .venv/bin/lmp_auto, else the one on PATH)")
    parser.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                        help="a deck variable for every case (repeatable; ${test} in VALUE "
                             "is the case's name)")
    parser.add_argument("--seeds", nargs="+", type=int, default=[],
                        help="grain seeds (seed_grains): each case once per seed, in its own folder "
                             "<case>_seed<seed>, a summary row each (default: the deck's seed)")
    parser.add_argument("--redo", action="store_true", help="start finished cases again")
    parser.add_argument("--slurm", action="store_true",
                        help="submit one sbatch job per case instead of running here")
    parser.add_argument("--time", help="with --slurm: each job's time limit (Slurm's format, e.g. 02:00:00; "
                                       "default the job script's, 4 hours)")
    parser.add_argument("--partition", help="with --slurm: the partition (default: the cluster's)")
    parser.add_argument("--account", help="with --slurm: the account to charge (default: the cluster's)")
    parser.add_argument("--no-wait", action="store_true",
                        help="with --slurm: submit and return (collect later with --collect)")
    parser.add_argument("--collect", "--summary-only", dest="summary_only", action="store_true",
                        help="run nothing: collect the summary from the run folders (--summary-only: the old spelling)")
    parser.add_argument("--every", type=float, default=60.0,
                        help="seconds between progress lines (default 60)")
    parser.add_argument("--summary", default=str(HERE / "output" / "summary.csv"),
                        help="summary CSV (default cases/parametric/output/summary.csv)")
    args = parser.parse_args(argv)
    cores = runs.default_np()
    n_runs = len(set("1-2" if c == "2-1" else c for c in args.cases)) * max(1, len(args.seeds))
    if args.np is None:
        args.np = 1 if (args.slurm or n_runs >= cores) else cores
    if args.jobs is None:
        args.jobs = max(1, min(n_runs, cores // max(1, args.np)))
    if args.np < 1 or args.jobs < 1:
        parser.error("--np and --jobs must be at least 1")
    for key, value in args.var:
        if key == "out" and "${test}" not in value:
            parser.error("--var out needs ${test} in its value, so that each case has its own "
                         "folder (e.g. --var out 'runs/${test}'); without it every case would "
                         "read the one run's results")
    cases = []
    for case in args.cases:
        case = "1-2" if case == "2-1" else case
        if case not in CASES:
            parser.error(f"unknown case {case}: choose from {' '.join(CASES)} (or 2-1)")
        if case not in cases:
            cases.append(case)
    if not args.summary_only:
        if args.slurm:
            jobs = {}
            for case in cases:
                for seed in args.seeds or [None]:
                    variables = seed_variables(args.var, seed)
                    job = submit_slurm(case, args.np, args.exe, args.redo, variables,
                                       {"time": args.time, "partition": args.partition, "account": args.account})
                    if job:
                        label = runs.seed_folder(case, seed)
                        jobs[label] = (job, deck_variables(case_deck(case), case_variables(case, variables)))
            if args.no_wait:
                return 0
            wait_slurm(jobs, args.every)
        else:
            tasks = [(case, seed) for case in cases for seed in args.seeds or [None]]
            run_all(tasks, args)
    summary(args.var, args.summary, args.seeds)
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
