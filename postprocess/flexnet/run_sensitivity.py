#!/usr/bin/env python3
"""What moves P: runs each setting of cases/sensitivity/settings.csv (one guessed input of the
barrier case changed alone, with the reason for its value) once per grain seed, then writes
the rows per run and the tornado chart of the change in P against the gap to the paper.

Each run goes to cases/sensitivity/output/<setting>_seed<seed>/ (git-ignored). Resumable: a
run with restart.end is done and skipped; one with restart.a or restart.b continues from the
newer. The demo deck (the scale-down domain, about a minute a run on one core) stands in for
the inputs that act where grains meet the net; the full-scale deck (about 14 minutes a run on
two ranks) is needed for the net's height and the release (README.md).

--collect (after or without runs) reads every finished run folder with
postprocess/run_statistics.py's rows, keeps the committed rows (reference/runs.csv) of runs
whose folders are not here (another machine, an earlier session), and writes output/runs.csv,
output/statistics.csv and,
with postprocess/tornado.py in per cent of each baseline's P, output/tornado.csv and
output/tornado.png. Its first baseline, whose P is compared with the paper's 1.7 %, is
full_base if it has runs, else the committed full-scale runs (--full-scale-runs).

  flexnet sensitivity demo_base demo_e_grain0.6 --seeds 1000003 1000033
  flexnet sensitivity --collect
"""
import argparse
import shlex
import sys
import time
from pathlib import Path

import pandas as pd

from flexnet import files, run_statistics, runs, tornado
from flexnet.decks import ROOT
from flexnet.plotting import guarded

HERE = ROOT / "cases" / "sensitivity"   # the study's settings, output and reference
SETTINGS = HERE / "settings.csv"
OUTPUT = HERE / "output"
REFERENCE_RUNS = HERE / "reference" / "runs.csv"
FULL_SCALE_RUNS = ROOT / "cases/full_scale/reference/phi30/runs.csv"
# the demo ensembles' first eight grain seeds (cases/demo/reference/contact_ensemble_runs.csv)
SEEDS = [1000003, 1000033, 1000037, 1000039, 1000081, 1000099, 1000117, 1000121]


def parse_variables(text):
    """'a=1 b=x' -> [('a', '1'), ('b', 'x')]; refuses a word without '='."""
    pairs = []
    for word in str(text or "").split():
        name, sep, value = word.partition("=")
        if not sep or not name or not value:
            raise ValueError(f"settings.csv: '{word}' is not NAME=VALUE")
        pairs.append((name, value))
    return pairs


def read_settings(path=SETTINGS):
    """setting -> (deck, variables, why), in the file's order."""
    table = pd.read_csv(path, dtype=str, keep_default_na=False)
    return {row.setting: (row.deck, parse_variables(row.variables), row.why) for row in table.itertuples()}


def run_folder(setting, seed, output=OUTPUT):
    return Path(output) / runs.seed_folder(setting, seed)


def setting_of(run):
    """The setting of a run by its name (its folder's, run_folder)."""
    return str(run).rsplit("_seed", 1)[0]


def run_state(out):
    """'done' (restart.end written), 'interrupted' (restart.a or .b to continue) or 'new'."""
    if (Path(out) / "restart.end").exists():
        return "done"
    return "interrupted" if runs.resume_file(out) is not None else "new"


def run_variables(variables, seed, state, out, extra=()):
    """The deck variables of one run: the setting's, then --var's, the seed, and on a resume
    the newest restart file (LIGGGHTS keeps the first value given)."""
    pairs = list(variables) + list(extra) + [("seed_grains", str(seed))]
    if state == "interrupted":
        pairs += runs.resume_variables(out)
    return pairs


def run_one(setting, deck, variables, seed, exe, nprocs, extra=(), output=OUTPUT):
    out = run_folder(setting, seed, output)
    state = run_state(out)
    if state == "done":
        print(f"{out.name}: done before", flush=True)
        return
    pairs = run_variables(variables, seed, state, out, extra)
    print(f"{out.name}: {'continuing' if state == 'interrupted' else 'starting'}: "
          f"{shlex.join(runs.deck_command(exe, deck, pairs, nprocs))}", flush=True)
    start = time.time()
    runs.run_deck(exe, deck, out, pairs, nprocs)
    print(f"{out.name}: finished in {(time.time() - start) / 60:.1f} min", flush=True)


def finished_folders(settings, output=OUTPUT):
    """The run folders of the settings that have restart.end, setting by setting."""
    return [folder for name in settings for folder in sorted(Path(output).glob(f"{name}_seed*"))
            if run_state(folder) == "done"]


def baselines(table, full_scale_runs=FULL_SCALE_RUNS):
    """The tornado's baselines: a run of full_base (or of the committed full-scale runs, which
    are then added to the table) first, then one of each other *_base setting."""
    names = table["run"].astype(str) if len(table) else pd.Series([], dtype=str)
    full = sorted(n for n in names if n.startswith("full_base_seed"))
    if not full:
        committed = pd.read_csv(full_scale_runs)
        table = pd.concat([table, committed], ignore_index=True)
        full = [str(committed["run"].iloc[0])]
    others = sorted({setting_of(n) for n in names if setting_of(n).endswith("_base")}
                    - {"full_base"})
    return table, full[:1] + [sorted(n for n in names if n.startswith(f"{o}_seed"))[0] for o in others]


def with_committed(table, settings, committed=REFERENCE_RUNS):
    """The rows of these runs, plus the committed rows (a runs CSV) of the settings' runs that
    are not among them: runs whose folders are elsewhere keep their place in the statistics."""
    if not Path(committed).exists():
        return table
    earlier = pd.read_csv(committed)
    here = set(table["run"]) if len(table) else set()
    keep = [run not in here and setting_of(run) in settings for run in earlier["run"]]
    return pd.concat([table, earlier[keep]], ignore_index=True)


def collect(settings, output=OUTPUT, full_scale_runs=FULL_SCALE_RUNS, committed=REFERENCE_RUNS):
    folders = finished_folders(settings, output)
    table = with_committed(pd.DataFrame([run_statistics.run_row(folder) for folder in folders]), settings,
                           committed)
    if table.empty:
        raise SystemExit(f"no finished runs in {output} and none committed in {committed}")
    files.write_csv(table, Path(output) / "runs.csv", index=False)
    files.write_csv(run_statistics.statistics(table), Path(output) / "statistics.csv")
    joined, names = baselines(table, full_scale_runs)
    result = tornado.tornado_table(joined, names, relative=True)
    files.write_csv(result, Path(output) / "tornado.csv", index=False)
    tornado.plot_tornado(result, Path(output) / "tornado.png", relative=True)
    print(result.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    return result


def main(argv=None):
    settings = read_settings()
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("settings", nargs="*", help="settings to run (default: none; see settings.csv)")
    parser.add_argument("--seeds", nargs="+", type=int, default=SEEDS,
                        help="grain seeds (default: the demo ensembles' first eight)")
    parser.add_argument("--np", type=int, default=runs.default_np(),
                        help="MPI ranks per run (default: all cores, the one default of every runner)")
    parser.add_argument("--exe", default=runs.default_exe(),
                        help="the lmp_auto to use (default: this checkout's, .venv/bin/lmp_auto, else the one on PATH)")
    parser.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"),
                        help="a deck variable for every run (repeatable)")
    parser.add_argument("--collect", action="store_true", help="write runs.csv, statistics.csv, tornado.csv/png")
    parser.add_argument("--full-scale-runs", type=Path, default=FULL_SCALE_RUNS,
                        help="run_statistics rows of the full-scale case, the first baseline while "
                             "full_base has no runs (default: the committed phi30 runs)")
    parser.add_argument("--out", type=Path, default=OUTPUT,
                        help="folder for the runs and the tables (default cases/sensitivity/output)")
    args = parser.parse_args(argv)
    unknown = [name for name in args.settings if name not in settings]
    if unknown:
        parser.error(f"unknown setting(s) {' '.join(unknown)}: choose from {' '.join(settings)}")
    for name in args.settings:
        deck, variables, _ = settings[name]
        for seed in args.seeds:
            run_one(name, deck, variables, seed, args.exe, args.np, [tuple(v) for v in args.var], args.out)
    if args.collect:
        collect(settings, args.out, args.full_scale_runs)
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
