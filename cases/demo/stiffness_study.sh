#!/usr/bin/env bash
# The demo at three contact stiffnesses (E_scale 0.003, 0.01 = default, 0.03 of Table 4's
# moduli), all at dt = 5e-6 s (half the deck's default, so that the stiffest contacts, 1.55
# times shorter than the default's, still last 30 steps), and their P(t), deposition height and deflection
# side by side in cases/demo/output/stiffness/ (summary.csv, passing_ratio.png, deposition.png).
# Shows how much the softened contacts change the results (cases/demo/results.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
python="$(bash "$root/src_plugin/setup.sh")"
lmp="${FLEXNET_PREFIX:-${FLEXNET_VENV:-$root/.venv}}/bin/lmp_auto"   # where src_plugin/setup.sh put it
cd "$root"
base=cases/demo/output/stiffness
mkdir -p "$base"
read -r -a mpi <<< "$("$python" -m flexnet.runs mpirun-prefix "$(nproc)")"
series=()
for scale in 0.003 0.01 0.03; do
  out="$base/E_scale_$scale"
  mkdir -p "$out"
  if [ ! -f "$out/restart.end" ]; then
    echo "stiffness study: E_scale $scale"
    "${mpi[@]}" "$lmp" -in cases/demo/in.barrier -var out "$out" -var E_scale "$scale" \
      -var dt 5e-6 -var snap_every 0 > "$out/screen.txt"
  fi
  series+=("$out/timeseries.csv")
done
"$python" -m flexnet plot "${series[@]}" --labels "E_scale 0.003" "E_scale 0.01" \
  "E_scale 0.03" --out "$base"
