"""What calibration/run_calibration.py's parts share: how runs are made (RunOptions), where
they and their results go (output/, git-ignored) and the committed references (reference/,
update_references), the runs' CSV records that let a new machine skip what is done, and the
summary."""
import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from flexnet import files, runs
from flexnet.decks import ROOT


@dataclass
class RunOptions:
    """How every run of a call is made: the lmp_auto, MPI ranks per run, whether runs that are
    done run again, the deck variables (--var pairs) every run gets, seeds per case: the
    first `seeds` of a part's own seed list, or exactly `chosen` (--seeds) when given."""
    exe: str = field(default_factory=runs.default_exe)
    nprocs: int = 1
    redo: bool = False
    variables: list = field(default_factory=list)
    seeds: int = 3
    chosen: list = None


def seed_list(opts, own):
    """The seeds a part runs: opts.chosen if given, else the first opts.seeds of its own list."""
    return list(opts.chosen) if opts.chosen else list(own[:opts.seeds])


# where the parts' runs and results go instead of calibration/<part>/output (run_calibration's
# --out: OUTPUT/<part>/, the summary in OUTPUT/)
OUTPUT = None


def output(part=""):
    """calibration/[<part>/]output, or OUTPUT[/<part>]: where a part's runs and results go."""
    if OUTPUT is not None:
        return Path(OUTPUT) / part if part else Path(OUTPUT)
    return ROOT / "calibration" / part / "output" if part else ROOT / "calibration" / "output"


def reference(part=""):
    """calibration/[<part>/]reference: the committed results (run_calibration.py reference)."""
    return ROOT / "calibration" / part / "reference" if part else ROOT / "calibration" / "reference"


PARTS = ("sand_pile", "column_sliding", "amplification")


# the columns that name one result of a results CSV: a newer row with the same values replaces
# it (floats that a CSV round trip changes in the last digit are no names); tables made from
# another file (the grid's map and picks, the scale effect) are replaced whole
REFERENCE_KEYS = {"summary.csv": ["quantity", "deck"]}
DERIVED = {"grid_map.csv", "grid_pairs.csv", "scale_effect.csv"}


def result_keys(name, columns):
    """The columns naming one row of the results CSV name (with these columns)."""
    if name in REFERENCE_KEYS:
        return REFERENCE_KEYS[name]
    for keys in (["material", "seed", "settings"], ["mu_r", "mu_s", "seed", "settings"],
                 ["mu_r", "mu_sc", "seed", "settings"]):
        if set(keys) <= set(columns):
            return keys
    return None


def update_references():
    """Copies each part's results (the CSV, Markdown and PNG files at the top of its output
    folder, not the runs) and the summary into the reference folders; a CSV is merged into the
    reference's (its rows added, a row equal to one there, or of the same quantity and deck in
    the summary, replacing it), so that runs made elsewhere stay. Returns what was written."""
    copied = []
    for part in ("",) + PARTS:
        if not output(part).is_dir():
            continue
        for path in sorted(output(part).iterdir()):
            if not (path.is_file() and path.suffix in (".csv", ".md", ".png")):
                continue
            target = reference(part) / path.name
            reference(part).mkdir(parents=True, exist_ok=True)
            if path.name == "summary.md":
                continue                       # made from the merged summary.csv below
            if path.suffix == ".csv" and target.exists() and path.name not in DERIVED:
                merged = pd.concat([pd.read_csv(target, dtype={"settings": str}),
                                    pd.read_csv(path, dtype={"settings": str})], ignore_index=True)
                keys = result_keys(path.name, merged.columns)
                if keys and "settings" in keys:
                    merged["settings"] = merged["settings"].fillna("")
                files.write_csv(merged.drop_duplicates(subset=keys, keep="last"), target)
            else:
                shutil.copy2(path, target)
            copied.append(target)
    summary = reference() / "summary.csv"
    if summary.exists() and (output() / "summary.csv").exists():
        files.write_text(reference() / "summary.md", summary_markdown(
            pd.read_csv(summary), f"Merged by `calibration/run_calibration.py reference` on {time.strftime('%Y-%m-%d')} "
                                  "from the runs of every machine."))
        copied.append(reference() / "summary.md")
    return copied


def variables_label(variables):
    """The --var variables as the summary and the runs' "settings" column name them:
    "name=value name=value"."""
    return " ".join(f"{key}={value}" for key, value in variables)


def is_done(out, marker):
    """A run's folder holds a finished run: its marker (the file the deck writes last) exists,
    and the run ended (runs.run_deck's run.done; a folder without the screen file of a run made
    here, results copied from elsewhere, counts by its marker alone). A run killed while it
    wrote its marker is not done."""
    out = Path(out)
    return (out / marker).exists() and ((out / runs.DONE).exists() or not (out / "screen.txt").exists())


def run_unless_done(opts, deck, out, marker, what, variables):
    """Runs a deck into `out` with these variables unless it is done (is_done; or opts.redo),
    saying which."""
    if opts.redo or not is_done(out, marker):
        print(f"{what} ...", flush=True)
        wall = runs.run_deck(opts.exe, deck, out, variables, opts.nprocs)
        print(f"  done in {wall:.0f} s", flush=True)
    else:
        print(f"{what}: done before", flush=True)


def variables_tag(variables):
    """'_<var><value>...' of the variables, for file and folder names."""
    return "".join(f"_{key}{value}" for key, value in variables)


def run_folder(part, name, variables):
    """calibration/<part>/output/<name>[_<var><value>...]: one run's folder."""
    return output(part) / f"{name}{variables_tag(variables)}"


def save_runs(path, records, replace_label=None, keys=None):
    """Appends these runs' records to a runs CSV; with replace_label, earlier runs of the same
    settings label are replaced by them; with keys (column names), earlier runs that equal a
    new one in all of them, and a run listed twice among the new ones is kept once."""
    previous = pd.read_csv(path, dtype={"settings": str}) if path.exists() else pd.DataFrame()
    if replace_label is not None and not previous.empty and "settings" in previous:
        previous = previous[previous["settings"].fillna("") != replace_label]
    records = pd.DataFrame(records)
    if keys:
        label = records[keys].fillna("").astype(str).agg("|".join, axis=1)
        records = records[~label.duplicated(keep="last")]   # one row per run, also among the new
        if not previous.empty:
            old = previous[keys].fillna("").astype(str).agg("|".join, axis=1)
            previous = previous[~old.isin(set(label))]
    files.write_csv(pd.concat([previous, records], ignore_index=True), path)


def runs_table(name, part):
    """A part's runs CSV (name) as one table: the rows of its output folder's, then those of
    its reference folder's, settings as text ("" for none); None if neither folder has it."""
    found = [folder / name for folder in (output(part), reference(part)) if (folder / name).exists()]
    if not found:
        return None
    table = pd.concat([pd.read_csv(path, dtype={"settings": str}) for path in found], ignore_index=True)
    table["settings"] = table["settings"].fillna("")
    return table


def recorded_run(name, part, match):
    """The last row of a part's runs CSV (name, in its output or else its reference folder)
    whose columns equal match (a dict), as a dict; None if there is none. The result of a run
    whose output folder has gone (a new machine, a committed reference run), so that the suite
    does not run it again."""
    table = runs_table(name, part)
    if table is None:
        return None
    hit = pd.Series(True, index=table.index)
    for key, value in match.items():
        hit &= table[key] == value if isinstance(value, str) else np.isclose(table[key], value)
    return table[hit].iloc[-1].to_dict() if hit.any() else None


def write_summary(rows, nprocs):
    """Writes summary.csv and summary.md: these rows, plus earlier rows of other decks or
    settings (a row is identified by its quantity and deck); a new row takes the place of the
    earlier one it replaces, rows new to the summary go at its end."""
    table = pd.DataFrame(rows)
    output().mkdir(parents=True, exist_ok=True)
    path = output() / "summary.csv"
    if path.exists():
        earlier = pd.read_csv(path)
        new = {key: k for k, key in enumerate(zip(table["quantity"], table["deck"]))}
        slots = [new.get(key) for key in zip(earlier["quantity"], earlier["deck"])]
        merged = [table.iloc[[k]] if k is not None else earlier.iloc[[i]]
                  for i, k in enumerate(slots)]
        placed = {k for k in slots if k is not None}
        merged += [table.iloc[[k]] for k in range(len(table)) if k not in placed]
        table = pd.concat(merged, ignore_index=True)
    files.write_csv(table, path, index=False)
    text = summary_markdown(table, f"Written by `calibration/run_calibration.py` on {time.strftime('%Y-%m-%d')}, "
                                   f"{nprocs} MPI rank(s) per run.")
    files.write_text(output() / "summary.md", text)
    print(text)


def summary_markdown(table, written):
    """The summary table as Markdown, after a line saying how it was written."""
    lines = ["# Calibration summary", "", f"{written} Spread: sample standard deviation over the seeds.",
             "", "| quantity | paper | ours | spread | runs | deck | seeds |", "|---|---|---|---|---|---|---|"]
    for _, r in table.iterrows():
        paper = "-" if pd.isna(r["paper"]) else f"{r['paper']:g}"
        lines.append(f"| {r['quantity']} | {paper} | {r['ours']:.1f} | {r['spread']:.1f} "
                     f"| {r['runs']} | `{r['deck']}` | {r['seeds']} |")
    return "\n".join(lines) + "\n"


def invert_increasing(measure, target, lo, hi, tolerance, max_runs=8):
    """Bisection for x in [lo, hi] with measure(x) = target, for a measure that increases with
    x (the angle of repose with the sliding friction): ends when a measurement is within
    `tolerance` of the target or after max_runs measurements (the two ends included).
    Returns {"x", "value", "converged", "bracketed", "history": [(x, value), ...]}; when the
    target lies outside [measure(lo), measure(hi)] it stops there (bracketed False) and
    returns the nearer end."""
    history = []

    def run(x):
        value = measure(x)
        history.append((x, value))
        return value

    f_lo, f_hi = run(lo), run(hi)
    for x, value in ((lo, f_lo), (hi, f_hi)):
        if abs(value - target) <= tolerance:
            return {"x": x, "value": value, "converged": True, "bracketed": True, "history": history}
    if not f_lo < target < f_hi:
        x, value = (lo, f_lo) if abs(f_lo - target) <= abs(f_hi - target) else (hi, f_hi)
        return {"x": x, "value": value, "converged": False, "bracketed": False, "history": history}
    while len(history) < max_runs:
        mid = 0.5 * (lo + hi)
        value = run(mid)
        if abs(value - target) <= tolerance:
            return {"x": mid, "value": value, "converged": True, "bracketed": True, "history": history}
        if value < target:
            lo = mid
        else:
            hi = mid
    x, value = min(history, key=lambda h: abs(h[1] - target))
    return {"x": x, "value": value, "converged": False, "bracketed": True, "history": history}
