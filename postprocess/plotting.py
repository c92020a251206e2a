"""What the postprocessing scripts share: a headless pyplot, one way to save a figure, one
way to start a command line."""
import argparse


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
