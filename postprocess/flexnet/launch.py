"""Starting one of the package's commands (from the `flexnet` command or an old script name):
when the Python running it lacks a package the command needs, one line says which and how to
get it, instead of a traceback; a bad input file ends in one line too (plotting.guarded)."""
import importlib
import sys

# the third-party packages the commands import, and the Debian package of each
DEBIAN_PACKAGES = {"numpy": "python3-numpy", "pandas": "python3-pandas", "matplotlib": "python3-matplotlib",
                   "scipy": "python3-scipy"}


def missing_line(name, module):
    """The one line for a command `name` whose Python has no `module` (a top-level name)."""
    return (f"{name}: {sys.executable} cannot import {module}: install Debian's {DEBIAN_PACKAGES[module]} "
            f"(bash src_plugin/setup.sh installs everything and makes .venv/bin/flexnet), or run with a "
            f"Python that has it (/usr/bin/python3)")


def run(module, argv=None, name=None):
    """The exit status of flexnet.<module>.main(argv), named `name` in its messages."""
    name = name or module
    try:
        command = importlib.import_module(f"flexnet.{module}")
    except ModuleNotFoundError as error:
        top = (error.name or "").split(".")[0]
        if top not in DEBIAN_PACKAGES:
            raise
        print(missing_line(name, top), file=sys.stderr)
        return 1
    from flexnet.plotting import guarded
    return guarded(command.main, argv, name)
