"""The run description a barrier deck writes next to its outputs (run.json: the time step, the
net's position and size, the plane where P is counted, seeds, material, the command line's
-vars; cases/common/in.barrier_describe), and how a script takes its defaults from it: a value
given on the command line wins, else the run's, else the script stops and names the option."""
import json
from pathlib import Path

FILE_NAME = "run.json"
FORMAT = "liggghts-flexnet run description 1"  # cases/common/in.barrier_describe


def find(path):
    """The run.json of the run that `path` (an output folder or a file in one) belongs to, or
    None when there is none."""
    path = Path(path)
    folder = path if path.is_dir() else path.parent
    candidate = folder / FILE_NAME
    return candidate if candidate.exists() else None


def load(path):
    """The description as a dict; `path` is a run.json, an output folder or a file in one.
    Raises FileNotFoundError when there is no description."""
    path = Path(path)
    found = path if path.name == FILE_NAME and path.exists() else find(path)
    if found is None:
        raise FileNotFoundError(f"no {FILE_NAME} next to {path}")
    try:
        description = json.loads(found.read_text())
    except ValueError as error:
        raise ValueError(f"{found}: not a run description (truncated, or not JSON: {error})") from None
    if not isinstance(description, dict) or description.get("format") != FORMAT:
        got = description.get("format") if isinstance(description, dict) else type(description).__name__
        raise ValueError(f"{found}: a run description of format {got!r}, not {FORMAT!r}")
    return description


# derived values the scripts ask for, from the description's own fields
DERIVED = {
    "net_bottom_m": lambda d: d["gap_m"],
    "net_top_m": lambda d: d["gap_m"] + d["net_h_m"],
}


def value(description, key):
    """A field of the description, or one derived from its fields (DERIVED)."""
    if key in description:
        return description[key]
    if key in DERIVED:
        return DERIVED[key](description)
    raise KeyError(key)


def fill_from_run(args, parser, options, run_path):
    """For each (attribute, key) of `options` whose args.<attribute> is None, set it from the
    run description found at `run_path` (run.json, or a run's folder or file); stops through
    parser.error, naming the option, when neither the command line nor the run gives it.
    Returns the description (or None when none was found)."""
    try:
        description = load(run_path)
    except FileNotFoundError:
        description = None
    for attribute, key in options:
        if getattr(args, attribute) is not None:
            continue
        if description is None:
            parser.error(f"--{attribute.replace('_', '-')} is needed: no {FILE_NAME} next to {run_path}")
        try:
            setattr(args, attribute, value(description, key))
        except KeyError:
            parser.error(f"--{attribute.replace('_', '-')} is needed: {FILE_NAME} has no {key}")
    return description


def run_file(path, name):
    """A command's input given as a run's output folder or as the file itself: the folder's
    file `name` (grains.final.dump, crossings.dump, timeseries.csv, ...), else the path as given."""
    path = Path(path)
    return path / name if path.is_dir() else path
