"""LIGGGHTS custom dumps (`dump custom`, `write_dump ... custom`) and local dumps (`dump local`,
whose rows are entries such as bonds or contacts) as pandas DataFrames: the one reader of the
text format that every script here uses."""
import re
from pathlib import Path

import numpy as np
import pandas as pd


def step_files(folder, pattern):
    """{step: path}, in step order, of the files in folder whose names match pattern (a regular
    expression with one (\\d+) group for the step), e.g. r"grains\\.(\\d+)\\.dump"."""
    regex = re.compile(pattern)
    found = {}
    for path in Path(folder).iterdir():
        match = regex.fullmatch(path.name)
        if match:
            found[int(match.group(1))] = path
    return dict(sorted(found.items()))


def snapshots(path):
    """Each snapshot of the dump in file order, as (step, DataFrame of its atoms or entries)."""
    def table():
        return pd.DataFrame(np.array(rows, dtype=float).reshape(-1, len(columns)), columns=columns)

    step, columns, rows = None, None, []
    lines = iter(open(path).read().splitlines())
    for line in lines:
        if line.startswith("ITEM: TIMESTEP"):
            if columns is not None:
                yield step, table()
            step, columns, rows = int(next(lines)), None, []
        elif line.startswith("ITEM: ATOMS") or line.startswith("ITEM: ENTRIES"):
            columns = line.split()[2:]
        elif columns is not None and line.strip():
            rows.append(line.split())
    if columns is not None:
        yield step, table()


def last_snapshot(path):
    """(step, atoms) of the dump's last snapshot."""
    last = None
    for last in snapshots(path):
        pass
    if last is None:
        raise ValueError(f"{path}: no ITEM: ATOMS section")
    return last


def read_last(path):
    """The atoms of the dump's last snapshot."""
    return last_snapshot(path)[1]


def read_frames(path):
    """Every snapshot as one DataFrame with a `step` column; a step written twice (a resumed
    run repeats its first) is kept once."""
    frames = [atoms.assign(step=step) for step, atoms in snapshots(path)]
    if not frames:
        raise ValueError(f"{path}: no ITEM: ATOMS section")
    table = pd.concat(frames, ignore_index=True)
    table = table[["step"] + [c for c in table.columns if c != "step"]]
    table["id"] = table["id"].astype(int)
    return table.drop_duplicates(["id", "step"], keep="last").reset_index(drop=True)
