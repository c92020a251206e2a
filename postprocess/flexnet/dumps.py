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
    """Each snapshot of the dump in file order, as (step, DataFrame of its atoms or entries).
    ValueError naming the file for a snapshot with fewer rows than its header counts (a run
    killed while writing it), a row of another length than the header's, or a value that is
    not a number."""
    def table():
        if count is not None and len(rows) != count:
            raise ValueError(f"{path}: truncated dump: the snapshot of step {step} has {len(rows)} of its "
                             f"{count} rows")
        if any(len(row) != len(columns) for row in rows):
            raise ValueError(f"{path}: a row of the snapshot of step {step} has not the {len(columns)} "
                             f"values its header names")
        try:
            values = np.array(rows, dtype=float)
        except ValueError:
            raise ValueError(f"{path}: the snapshot of step {step} holds a value that is not a number") from None
        return pd.DataFrame(values.reshape(-1, len(columns)), columns=columns)

    step, columns, rows, count = None, None, [], None
    lines = iter(open(path).read().splitlines())
    for line in lines:
        if line.startswith("ITEM: TIMESTEP"):
            if columns is not None:
                yield step, table()
            try:
                step = int(next(lines))
            except (StopIteration, ValueError):
                raise ValueError(f"{path}: truncated dump: a TIMESTEP item without its step") from None
            columns, rows, count = None, [], None
        elif line.startswith("ITEM: NUMBER OF"):
            try:
                count = int(next(lines))
            except (StopIteration, ValueError):
                raise ValueError(f"{path}: truncated dump: a NUMBER item without its count") from None
        elif line.startswith("ITEM: ATOMS") or line.startswith("ITEM: ENTRIES"):
            columns = line.split()[2:]
        elif columns is not None and line.strip():
            rows.append(line.split())
    if columns is not None:
        yield step, table()
    elif step is not None:
        raise ValueError(f"{path}: truncated dump: the snapshot of step {step} has no ITEM: ATOMS section")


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
