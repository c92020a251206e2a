"""What the postprocessing scripts share: a headless pyplot, one way to save a figure, one
way to start a command line and one way to end it on a bad input file."""
import argparse
import sys
import textwrap
from pathlib import Path


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display needed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def wrapped(text, width_inch, fontsize_pt):
    """text broken into lines that fit width_inch at fontsize_pt (a character of the default
    sans-serif font is about 0.55 of the font size wide); its own line breaks kept."""
    per_line = max(10, int(width_inch * 72.0 / (0.55 * fontsize_pt)))
    return "\n".join(textwrap.fill(line, per_line) for line in text.split("\n"))


def fit_titles(fig):
    """The figure's title and each axes' title wrapped to the width they have, so that no
    title runs off the picture or into its neighbour's."""
    width = fig.get_figwidth()
    titles = [(getattr(fig, "_suptitle", None), width)]
    for ax in fig.axes:
        box = ax.get_position()
        titles += [(ax.title, width * box.width), (ax._left_title, width * box.width),
                   (ax._right_title, width * box.width)]
    for title, inches in titles:
        if title is not None and title.get_text():
            title.set_text(wrapped(title.get_text(), inches, title.get_fontsize()))


def save(fig, path):
    """Titles fitted to their width, tight layout, 200 dpi PNG, figure closed."""
    fit_titles(fig)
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
