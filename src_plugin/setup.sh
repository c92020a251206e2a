#!/usr/bin/env bash
# Set-up for liggghts-flexnet on Debian 12, idempotent: installs the Debian packages that are
# missing (sudo only when not root), configures and builds with CMake into build/, and installs
# lmp_auto into /usr/local/bin (on PATH). Prints the Python used for tests and postprocessing.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(liggghts libliggghts-dev liggghts-doc libopenmpi-dev openmpi-bin cmake g++ make
          libgtest-dev python3-pandas python3-matplotlib python3-pytest)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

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
