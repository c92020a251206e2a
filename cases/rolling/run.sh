#!/usr/bin/env bash
# Rolling-model demo: set-up if needed, run cases/rolling/in.rolling with lmp_auto, then plot its output
# into cases/rolling/output/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
python="$(bash "$root/src_plugin/setup.sh")"
lmp="${FLEXNET_PREFIX:-${FLEXNET_VENV:-$root/.venv}}/bin/lmp_auto"   # where src_plugin/setup.sh put it
cd "$root"
mkdir -p cases/rolling/output
"$lmp" -in cases/rolling/in.rolling -log cases/rolling/output/log.lammps "$@" >/dev/null
"$python" -m flexnet rolling cases/rolling/output/rolling.csv \
  --mu-r 0.02 0.05 0.1 --out cases/rolling/output/rolling.png
