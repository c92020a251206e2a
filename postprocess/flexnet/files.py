"""Writing the project's result files whole or not at all: each is written to a temporary file
beside it and renamed over it, so that a reader (or a run killed while writing) never sees half
a file, and a file that was there stays until its replacement is complete."""
import os
from pathlib import Path


def _temporary(path):
    path = Path(path)
    return path.with_name(f".{path.name}.{os.getpid()}.tmp")


def write_text(path, text):
    """path gets text, written to a temporary file that is then renamed over it."""
    tmp = _temporary(path)
    try:
        tmp.write_text(text)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()


def write_csv(frame, path, **options):
    """frame.to_csv(path, **options) (index=False unless given), whole or not at all."""
    options.setdefault("index", False)
    write_text(path, frame.to_csv(**options))
