"""What the postprocessing scripts share: a headless pyplot, one way to save a figure, one
way to start a command line and one way to end it on a bad input file."""
import argparse
import sys
from pathlib import Path


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display needed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def save(fig, path):
    """Tight layout, 200 dpi PNG, figure closed."""
    fig.tight_layout()
    fig.savefig(path, dpi=200)
    pyplot().close(fig)


def command_line(doc):
    """An argument parser whose --help prints the script's docstring as written."""
    return argparse.ArgumentParser(description=doc,
                                   formatter_class=argparse.RawDescriptionHelpFormatter)


def guarded(main, argv=None, name=None):
    """main(argv), or, when it stops on a bad or missing input (ValueError, OSError, KeyError:
    a truncated dump, an empty time series, a run.json of another format...), one line on
    standard error naming the command (name, else the script's) and the problem, and exit
    status 1: never a traceback."""
    name = name or Path(sys.argv[0]).stem
    try:
        return main(argv)
    except KeyError as error:
        print(f"{name}: a field it needs is missing: {error}", file=sys.stderr)
    except (ValueError, OSError) as error:
        print(f"{name}: {error}", file=sys.stderr)
    return 1
