#!/usr/bin/env bash
# Default demo: set-up if needed, run cases/demo/in.demo with lmp_auto, then plot its output
# into cases/demo/output/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
python="$(bash "$root/src_plugin/setup.sh")"
cd "$root"
mkdir -p cases/demo/output
lmp_auto -in cases/demo/in.demo -log cases/demo/output/log.lammps "$@" >/dev/null
"$python" postprocess/plot_rolling_demo.py cases/demo/output/rolling.csv \
  --mu-r 0.02 0.05 0.1 --out cases/demo/output/rolling.png
