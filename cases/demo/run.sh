#!/usr/bin/env bash
# The default demo (README's first command): set-up if needed, then the scale-down barrier
# case (cases/demo/in.barrier) on all cores with a progress line on the terminal (the full
# screen output goes to screen.txt), then its plots (side, front and deposit views, P(t),
# deposition, deposit profile), the grading table and a film (film.mp4, from grains dumps every
# 0.1 s; DEMO_FILM=0 switches both off), all into cases/demo/output/ (or $DEMO_OUT). Extra
# arguments go to lmp_auto (e.g. -var t_flow 1.0; not -var out, nor -var dump_every with the
# film: LIGGGHTS keeps the first -var of a name, and this script gives those first).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
with=(--with film)   # ffmpeg, for the film
[ "${DEMO_FILM:-1}" = 0 ] && with=()
python="$(bash "$root/src_plugin/setup.sh" "${with[@]}")"
lmp="${FLEXNET_PREFIX:-${FLEXNET_VENV:-$root/.venv}}/bin/lmp_auto"   # where src_plugin/setup.sh put it
cd "$root"
out="${DEMO_OUT:-cases/demo/output}"
mkdir -p "$out"
nprocs="$(nproc)"
read -r -a mpi <<< "$("$python" -m flexnet.runs mpirun-prefix "$nprocs")"
echo "demo: running cases/demo/in.barrier on $nprocs rank(s); screen output in $out/screen.txt"
# the film's frames: the grains every 0.1 s (DEMO_FILM=0: no film, no dumps)
film=("-var" "dump_every" "10000")
[ "${DEMO_FILM:-1}" = 0 ] && film=()
"${mpi[@]}" "$lmp" -in cases/demo/in.barrier -var out "$out" "${film[@]}" "$@" > "$out/screen.txt" 2>&1 &
run=$!
"$python" -m flexnet progress "$out" --pid "$run" || true
if ! wait "$run"; then
  echo "demo: the run failed; its last lines ($out/screen.txt):" >&2
  tail -n 15 "$out/screen.txt" >&2
  exit 1
fi
echo "demo: run finished; plotting"
"$python" -m flexnet plot "$out/timeseries.csv" --labels demo --out "$out"
"$python" -m flexnet deposit "$out/grains.final.dump" --out "$out"
"$python" -m flexnet grading "$out/grains.initial.dump" --csv "$out/grading.csv"
"$python" -m flexnet side "$out/grains.final.dump" --out "$out/side_view.png" > /dev/null
"$python" -m flexnet side "$out/grains.final.dump" --deposit --out "$out/deposit_view.png" > /dev/null
"$python" -m flexnet front "$out/grains.final.dump" --out "$out/front_view.png" > /dev/null
pictures="side_view.png, front_view.png, deposit_view.png, passing_ratio.png, deposition.png, deposit_profile.png"
if [ "${DEMO_FILM:-1}" != 0 ]; then
  "$python" -m flexnet film "$out" --out "$out/film.mp4" > /dev/null
  pictures="$pictures, film.mp4"
fi
echo "demo: plots in $out/ ($pictures)"
