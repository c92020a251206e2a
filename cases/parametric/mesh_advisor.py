#!/usr/bin/env python3
"""`flexnet advise` under its old name: the command is postprocess/flexnet/mesh_advisor.py (its
--help says what it does)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "postprocess"))   # this checkout's package, never another's
from flexnet.launch import run  # noqa: E402

sys.exit(run("mesh_advisor"))
