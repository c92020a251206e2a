"""flexnet.files: a result file is replaced whole or not at all; a failed write leaves the old
file and no temporary file behind."""
import os

import pandas as pd
import pytest

from flexnet import files


def test_replaced_whole(tmp_path):
    path = tmp_path / "summary.csv"
    files.write_csv(pd.DataFrame({"a": [1, 2]}), path)
    assert path.read_text() == "a\n1\n2\n"
    files.write_csv(pd.DataFrame({"b": [3]}), path)
    assert path.read_text() == "b\n3\n"
    assert [p.name for p in tmp_path.iterdir()] == ["summary.csv"]


def test_a_failed_write_keeps_the_old_file(tmp_path, monkeypatch):
    path = tmp_path / "summary.csv"
    files.write_text(path, "old\n")

    def broken(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken)
    with pytest.raises(OSError):
        files.write_text(path, "new\n")
    assert path.read_text() == "old\n"
    assert [p.name for p in tmp_path.iterdir()] == ["summary.csv"]
