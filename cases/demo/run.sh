#!/usr/bin/env bash
# The default demo (README's first command): set-up if needed, then the scale-down barrier
# case (cases/demo/in.barrier) on all cores, then its plots and grading table, all into
# cases/demo/output/ (or $DEMO_OUT). Extra arguments go to lmp_auto (e.g. -var t_flow 1.0;
# not -var out: LIGGGHTS keeps the first -var of a name, and this script gives out first).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
python="$(bash "$root/src_plugin/setup.sh")"
cd "$root"
out="${DEMO_OUT:-cases/demo/output}"
mkdir -p "$out"
nprocs="$(nproc)"
mpi=()
if [ "$nprocs" -gt 1 ]; then
  mpi=(mpirun -np "$nprocs")
  [ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
fi
echo "demo: running cases/demo/in.barrier on $nprocs rank(s); progress in $out/log.liggghts"
"${mpi[@]}" lmp_auto -in cases/demo/in.barrier -var out "$out" "$@" > "$out/screen.txt"
"$python" postprocess/barrier_plots.py "$out/timeseries.csv" --labels demo --out-dir "$out"
"$python" postprocess/deposit_profile.py "$out/grains.final.dump" --x-net 2.5 --out-dir "$out"
"$python" postprocess/grading.py "$out/grains.initial.dump" --csv "$out/grading.csv"
echo "demo: plots in $out/ (passing_ratio.png, deposition.png, deposit_profile.png, snap.*.jpg)"
