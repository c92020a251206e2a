#!/usr/bin/env bash
# The whole test suite: set-up if needed (src_plugin/setup.sh --with all: the layout checks,
# ParaView, ffmpeg and Slurm are tested too), then every unit, verification
# and regression test through ctest on all cores. Extra arguments go to ctest (-L unit, -R name).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/src_plugin/setup.sh" --with all >/dev/null
cd "${FLEXNET_BUILD_DIR:-$root/build}"
ctest -j"$(nproc)" --output-on-failure "$@"
