"""A deck's variables as LIGGGHTS sets them (without running it), and what follows from them."""
import re
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]  # the repository
VARIABLE = re.compile(r"^\s*variable\s+(\S+)\s+index\s+(\S+)")
INCLUDE = re.compile(r"^\s*include\s+(\S+)")


def deck_variables(deck, variables=(), root=ROOT):
    """The index-style variables of a deck and the decks it includes, as LIGGGHTS sets them:
    the command line's -var settings (variables: pairs or a dict) first, then the first
    definition met (later ones are ignored)."""
    values = dict(variables)

    def read(path):
        for line in Path(path).read_text().splitlines():
            line = line.split("#", 1)[0]
            match = VARIABLE.match(line)
            if match:
                values.setdefault(match.group(1), match.group(2).strip('"'))
                continue
            match = INCLUDE.match(line)
            if match:
                target = match.group(1).replace("${root}", str(root))
                if "$" not in target:
                    read(target)

    values.setdefault("root", str(root))
    read(deck)
    return values


def t_end(values):
    """Simulated end time (s) of a barrier run: settling plus flow, in whole steps."""
    dt = float(values["dt"])
    return dt * (np.ceil(float(values["t_settle"]) / dt) + np.ceil(float(values["t_flow"]) / dt))
