#!/usr/bin/env bash
# The whole test suite: set-up if needed (src_plugin/setup.sh), then every unit, verification
# and regression test through ctest on all cores.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/src_plugin/setup.sh" >/dev/null
cd "$root/build"
ctest -j"$(nproc)" --output-on-failure "$@"
