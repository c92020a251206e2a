#!/usr/bin/env python3
"""`flexnet parametric` under its old name: the command is postprocess/flexnet/parametric_plots.py (its
--help says what it does)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))   # this checkout's package, never another's
from flexnet.launch import run  # noqa: E402

sys.exit(run("parametric_plots"))
