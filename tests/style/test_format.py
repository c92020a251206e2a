"""The layout stays applied: every C++ source of src_plugin/ and tests/unit/ is as clang-format
leaves it with src_plugin/.clang-format, and pyflakes finds nothing in the Python (no unused
import or name, no undefined name). Both tools come from Debian (clang-format,
python3-pyflakes; src_plugin/setup.sh installs them). To fix a failure:
  clang-format --style=file:src_plugin/.clang-format -i src_plugin/*.h src_plugin/*.cpp tests/unit/*.cpp
  pyflakes3 postprocess cases calibration tests"""
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
STYLE = ROOT / "src_plugin" / ".clang-format"


def cpp_sources():
    return sorted(list((ROOT / "src_plugin").glob("*.h")) + list((ROOT / "src_plugin").glob("*.cpp"))
                  + list((ROOT / "tests" / "unit").glob("*.cpp")))


def test_cpp_is_clang_formatted():
    exe = shutil.which("clang-format")
    if exe is None:
        pytest.fail("clang-format is not installed: apt-get install clang-format (or bash src_plugin/setup.sh --with test)")
    files = cpp_sources()
    assert len(files) > 30
    proc = subprocess.run([exe, f"--style=file:{STYLE}", "--dry-run", "--Werror"] + [str(f) for f in files],
                          capture_output=True, text=True)
    unformatted = sorted({line.split(":")[0] for line in proc.stderr.splitlines() if ": error:" in line})
    assert proc.returncode == 0 and not unformatted, unformatted or proc.stderr[-2000:]


def test_python_has_no_pyflakes_findings():
    proc = subprocess.run([sys.executable, "-m", "pyflakes", "postprocess", "cases", "calibration", "tests"],
                          cwd=ROOT, capture_output=True, text=True)
    if "No module named pyflakes" in proc.stderr:
        pytest.fail("pyflakes is not installed: apt-get install python3-pyflakes (or bash src_plugin/setup.sh --with test)")
    assert proc.returncode == 0 and proc.stdout == "", proc.stdout[-3000:] + proc.stderr[-1000:]
