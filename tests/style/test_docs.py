"""The documentation names only what exists: every file path in backquotes in the READMEs,
tests/benchmarks/results.md and the doc pages that names a file of the repository (a path with a
folder, ending in a file suffix, without wildcards or placeholders, not in a run's output/ folder)
is a file of this checkout,
and no page sends the reader to a folder outside it (the paper's text is not part of the
repository)."""
import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SUFFIXES = (".csv", ".png", ".md", ".py", ".txt", ".h", ".cpp", ".sh", ".json")
TOP = ("cases/", "calibration/", "postprocess/", "src_plugin/", "tests/")


def pages():
    names = subprocess.run(["git", "ls-files", "*.md"], cwd=ROOT, capture_output=True, text=True).stdout.split()
    return [ROOT / name for name in names if (ROOT / name).exists()]


def named_files(text):
    """The repository paths in backquotes: from a top-level folder, with a file suffix, no
    wildcard, no placeholder (<case>, {a,b}, ...)."""
    for quoted in re.findall(r"`([^`\n]+)`", text):
        for word in quoted.split():
            word = word.strip("(),;:")
            if (word.startswith(TOP) and word.endswith(SUFFIXES) and "/output/" not in word
                    and not re.search(r"[*?<>{}\[\]$]", word)):
                yield word


def test_every_file_a_page_names_exists():
    missing = [f"{page.relative_to(ROOT)}: {name}" for page in pages() for name in named_files(page.read_text())
               if not (ROOT / name).exists()]
    assert missing == []


def test_no_page_points_outside_the_repository():
    outside = [str(page.relative_to(ROOT)) for page in pages() if "shared/paper" in page.read_text()]
    assert outside == []
