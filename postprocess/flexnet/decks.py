"""A deck's variables as LIGGGHTS sets them (without running it), and what follows from them."""
import re
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]  # the repository
VARIABLE = re.compile(r"^\s*variable\s+(\S+)\s+index\s+(\S+)")
INCLUDE = re.compile(r"^\s*include\s+(\S+)")
JUMP = re.compile(r"^\s*jump\s+SELF\s+(\S+)")
LABEL = re.compile(r"^\s*label\s+(\S+)")
REFERENCE = re.compile(r"\$\{(\w+)\}")


def deck_variables(deck, variables=(), root=ROOT):
    """The index-style variables of a deck and the decks it includes, as LIGGGHTS sets them:
    the command line's -var settings (variables: pairs or a dict) first, then the first
    definition met (later ones are ignored). A bare `jump SELF label` skips ahead to its label
    (how cases/common/in.materials picks a set); one whose label is not ahead (a loop) is not
    followed, and one whose label the file does not have stops with ValueError, as LIGGGHTS
    stops ("Label wasn't found"), rather than reading on into the wrong set."""
    values = dict(variables)

    def read(path):
        lines = [line.split("#", 1)[0] for line in Path(path).read_text().splitlines()]
        k = 0
        while k < len(lines):
            line = lines[k]
            k += 1
            jump = JUMP.match(line)
            if jump:
                target = REFERENCE.sub(lambda m: str(values.get(m.group(1), m.group(0))), jump.group(1))
                labels = [j for j in range(len(lines)) if (LABEL.match(lines[j]) or [None, None])[1] == target]
                if not labels and "$" not in target:
                    raise ValueError(f"{path}: jump SELF {target}: no label {target} in the file")
                ahead = [j for j in labels if j >= k]
                if ahead:
                    k = ahead[0] + 1
                continue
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
