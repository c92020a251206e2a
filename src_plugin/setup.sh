#!/usr/bin/env bash
# Set-up for liggghts-flexnet on Debian 12, idempotent: installs the Debian packages that are
# missing (sudo only when not root), configures and builds with CMake into build/, and installs
# lmp_auto into /usr/local/bin (on PATH). Prints the Python used for tests and postprocessing.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(liggghts libliggghts-dev liggghts-doc libopenmpi-dev openmpi-bin cmake g++ make
          libgtest-dev python3-pandas python3-matplotlib python3-pytest)
# the parametric sweep's Slurm path is tested against a single-node Slurm
cluster=(slurm-wlm munge)
missing() {
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
updated=0
apt_install() {  # apt_install [apt-get options] -- packages...
  local opts=() pkgs=()
  while [ "$1" != "--" ]; do opts+=("$1"); shift; done
  shift
  mapfile -t pkgs < <(missing "$@")
  [ ${#pkgs[@]} -gt 0 ] || return 0
  echo "setup: installing ${pkgs[*]}"
  [ $updated -eq 1 ] || { $sudo apt-get update -qq; updated=1; }
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${opts[@]}" "${pkgs[@]}" >/dev/null
}
apt_install -- "${packages[@]}"
apt_install --no-install-recommends -- "${cluster[@]}"

cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j"$(nproc)" >/dev/null
prefix=/usr/local
if [ -w "$prefix/bin" ]; then
  cmake --install "$root/build" --prefix "$prefix" >/dev/null
else
  $sudo cmake --install "$root/build" --prefix "$prefix" >/dev/null
fi
command -v lmp_auto >/dev/null || { echo "setup: $prefix/bin is not on PATH" >&2; exit 1; }
sed -n 's/^FLEXNET_PYTHON:FILEPATH=//p' "$root/build/CMakeCache.txt"
