#!/usr/bin/env bash
# Set-up for liggghts-flexnet on Debian 12, idempotent: installs the Debian packages that are
# missing (sudo only when not root), configures and builds with CMake, and installs lmp_auto.
#
# Contract (scripts capture it: python="$(bash src_plugin/setup.sh)"):
#   standard output  exactly one line, the path of a Python that imports pandas, matplotlib
#                    and pytest (the one CMake found; tests and postprocessing use it);
#   standard error   a few progress lines ("setup: ..."), and on failure the last lines of the
#                    log and where the whole log is;
#   the log          every command's own output (apt-get, cmake, the compiler) goes to
#                    <build>/setup.log, never to the terminal;
#   exit status      0 on success, non-zero on any failure.
# tests/setup/test_setup.py holds it to this with packages reported missing.
#
# Environment (all optional):
#   FLEXNET_BUILD_DIR   build folder (default: build/ at the repository root)
#   FLEXNET_PREFIX      where lmp_auto goes, as <prefix>/bin/lmp_auto (default /usr/local;
#                       a prefix you can write to, e.g. $HOME/.local, needs no root)
#   FLEXNET_CMAKE_ARGS  extra arguments for cmake's configure step (split on spaces), e.g.
#                       "-DLIGGGHTS_INCLUDE_DIR=/opt/liggghts/include -DFLEXNET_WERROR=ON"
#   FLEXNET_NO_APT=1    do not install packages (a machine without apt-get or root): only
#                       check and build
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FLEXNET_BUILD_DIR:-$root/build}"
prefix="${FLEXNET_PREFIX:-/usr/local}"
read -r -a cmake_args <<< "${FLEXNET_CMAKE_ARGS:-}"
mkdir -p "$build"
log="$build/setup.log"
: > "$log"

say() { echo "setup: $*" >&2; }
# run_logged WHAT command...: the command's output goes to the log; on failure its tail and
# the log's path go to standard error and the set-up stops.
run_logged() {
  local what="$1"; shift
  echo "+ $*" >> "$log"
  if ! "$@" >> "$log" 2>&1; then
    say "$what failed; the last lines of $log:"
    tail -n 25 "$log" | sed 's/^/  /' >&2
    say "the whole log: $log"
    exit 1
  fi
}

packages=(liggghts libliggghts-dev liggghts-doc libopenmpi-dev openmpi-bin cmake g++ make
          libgtest-dev python3-pandas python3-matplotlib python3-pytest python3-scipy
          clang-format python3-pyflakes  # the test suite's layout checks
          paraview python3-paraview xvfb  # the scene for ParaView, and rendering it headless
          ffmpeg)  # the demo's film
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
  if [ "${FLEXNET_NO_APT:-0}" = 1 ]; then
    say "missing Debian packages (FLEXNET_NO_APT=1, not installing): ${pkgs[*]}"
    return 0
  fi
  say "installing ${pkgs[*]} (a few minutes on a fresh machine)"
  [ $updated -eq 1 ] || { run_logged "apt-get update" $sudo apt-get update -qq; updated=1; }
  run_logged "installing ${pkgs[*]}" $sudo env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y -qq "${opts[@]}" "${pkgs[@]}"
}
apt_install -- "${packages[@]}"
apt_install --no-install-recommends -- "${cluster[@]}"

say "configuring in $build"
run_logged "configuring" cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "${cmake_args[@]}"
say "building lmp_auto and the unit tests ($(nproc) cores)"
run_logged "building" cmake --build "$build" -j"$(nproc)"
if [ -w "$prefix/bin" ] || { [ ! -e "$prefix/bin" ] && mkdir -p "$prefix/bin" 2>/dev/null; }; then
  run_logged "installing lmp_auto" cmake --install "$build" --prefix "$prefix"
else
  run_logged "installing lmp_auto" $sudo cmake --install "$build" --prefix "$prefix"
fi
say "installed $prefix/bin/lmp_auto"
case ":$PATH:" in
  *":$prefix/bin:"*) ;;
  *) say "note: $prefix/bin is not on PATH; add it (export PATH=\"$prefix/bin:\$PATH\")" ;;
esac
python="$(sed -n 's/^FLEXNET_PYTHON:FILEPATH=//p' "$build/CMakeCache.txt")"
[ -n "$python" ] || { say "no Python found (see $log)"; exit 1; }
# The drivers import the project's Python package (postprocess/flexnet) and modules by name:
# a .pth file in that Python's site-packages (the user's with a prefix other than /usr/local)
# names this checkout's postprocess/, as an editable install does.
if [ "$prefix" = /usr/local ]; then
  site="$("$python" -c 'import site; print(site.getsitepackages()[0])')"
else
  site="$("$python" -c 'import site; print(site.getusersitepackages())')"
fi
pth="$site/liggghts_flexnet.pth"
if mkdir -p "$site" 2>/dev/null && [ -w "$site" ]; then
  echo "$root/postprocess" > "$pth"
else
  echo "$root/postprocess" | $sudo tee "$pth" > /dev/null
fi
(cd / && "$python" -c "import flexnet.runs, barrier_plots") >> "$log" 2>&1 ||
  { say "the Python package does not import through $pth (see $log)"; exit 1; }
say "Python modules of $root/postprocess importable ($pth)"
echo "$python"
