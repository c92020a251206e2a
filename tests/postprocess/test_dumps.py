"""postprocess/dumps.py on a small hand-written dump: three snapshots, the second written twice
as a resumed run does; the last snapshot, all of them with their steps, and a file without
atoms."""
from pathlib import Path

import pytest

from flexnet import dumps

ROOT = Path(__file__).resolve().parents[2]


def snapshot(step, rows):
    head = (f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(rows)}\n"
            "ITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\nITEM: ATOMS id type x z\n")
    return head + "".join(" ".join(str(v) for v in row) + "\n" for row in rows)


def test_snapshots_last_and_frames(tmp_path):
    path = tmp_path / "a.dump"
    path.write_text(snapshot(0, [(1, 1, 0.1, 0.5), (2, 3, 0.2, 0.6)])
                    + snapshot(100, [(1, 1, 0.15, 0.5)])
                    + snapshot(100, [(1, 1, 0.15, 0.5)])      # the resumed run's first step
                    + snapshot(200, [(2, 3, 0.4, 0.7), (1, 1, 0.2, 0.5)]))
    assert [step for step, _ in dumps.snapshots(path)] == [0, 100, 100, 200]
    last = dumps.read_last(path)
    assert list(last.columns) == ["id", "type", "x", "z"]
    assert list(last["id"]) == [2, 1] and last["x"].tolist() == [0.4, 0.2]
    frames = dumps.read_frames(path)
    assert list(frames.columns) == ["step", "id", "type", "x", "z"]
    assert frames["step"].tolist() == [0, 0, 100, 200, 200]
    assert frames["id"].dtype.kind == "i"


def test_no_atoms(tmp_path):
    path = tmp_path / "empty.dump"
    path.write_text("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n0\n")
    with pytest.raises(ValueError, match="no ITEM: ATOMS"):
        dumps.read_last(path)
    with pytest.raises(ValueError, match="no ITEM: ATOMS"):
        dumps.read_frames(path)
