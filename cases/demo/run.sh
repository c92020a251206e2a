#!/usr/bin/env bash
# The default demo (README's first command): set-up if needed, then the scale-down barrier
# case (cases/demo/in.barrier) on all cores with a progress line on the terminal (the full
# screen output goes to screen.txt), then its plots and grading table, all into
# cases/demo/output/ (or $DEMO_OUT). Extra arguments go to lmp_auto (e.g. -var t_flow 1.0;
# not -var out: LIGGGHTS keeps the first -var of a name, and this script gives out first).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
python="$(bash "$root/src_plugin/setup.sh")"
lmp="${FLEXNET_PREFIX:-/usr/local}/bin/lmp_auto"
cd "$root"
out="${DEMO_OUT:-cases/demo/output}"
mkdir -p "$out"
nprocs="$(nproc)"
read -r -a mpi <<< "$("$python" -m flexnet.runs mpirun-prefix "$nprocs")"
echo "demo: running cases/demo/in.barrier on $nprocs rank(s); screen output in $out/screen.txt"
"${mpi[@]}" "$lmp" -in cases/demo/in.barrier -var out "$out" "$@" > "$out/screen.txt" 2>&1 &
run=$!
"$python" postprocess/progress.py "$out" --pid "$run" || true
if ! wait "$run"; then
  echo "demo: the run failed; its last lines ($out/screen.txt):" >&2
  tail -n 15 "$out/screen.txt" >&2
  exit 1
fi
echo "demo: run finished; plotting"
"$python" postprocess/barrier_plots.py "$out/timeseries.csv" --labels demo --out-dir "$out"
"$python" postprocess/deposit_profile.py "$out/grains.final.dump" --out-dir "$out"
"$python" postprocess/grading.py "$out/grains.initial.dump" --csv "$out/grading.csv"
"$python" postprocess/side_view.py "$out/grains.final.dump" --out "$out/side_view.png" > /dev/null
echo "demo: plots in $out/ (side_view.png, passing_ratio.png, deposition.png, deposit_profile.png)"
