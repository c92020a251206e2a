#!/usr/bin/env bash
# Set-up for liggghts-flexnet on Debian 12, idempotent: installs the Debian packages that are
# missing (sudo only when not root), configures and builds with CMake, and makes the checkout's
# own environment, .venv/ (git-ignored): lmp_auto, the flexnet command and the Python package
# of this checkout, so that two checkouts never run each other's code and nothing of the
# project is written outside the checkout (apt's packages apart).
#
# Usage: bash src_plugin/setup.sh [--with test,view,film,cluster|all]   (what the build and the
# postprocessing need, plus the packages of the groups named: the test suite's checks, ParaView,
# ffmpeg, Slurm; tests/run.sh asks for all)
#
# Contract (scripts capture it: python="$(bash src_plugin/setup.sh)"):
#   standard output  exactly one line, the path of a Python that imports pandas, matplotlib,
#                    pytest and this checkout's flexnet package (.venv/bin/python: a virtual
#                    environment over the Python CMake found, with its Debian packages);
#   standard error   a few progress lines ("setup: ..."), and on failure the last lines of the
#                    log and where the whole log is;
#   the log          every command's own output (apt-get, cmake, the compiler) goes to
#                    <build>/setup.log, never to the terminal;
#   exit status      0 on success, non-zero on any failure.
# tests/setup/test_setup.py holds it to this with packages reported missing.
#
# Environment (all optional):
#   FLEXNET_BUILD_DIR   build folder (default: build/ at the repository root)
#   FLEXNET_VENV        the checkout's environment (default: .venv/ at the repository root)
#   FLEXNET_PREFIX      where lmp_auto goes, as <prefix>/bin/lmp_auto (default: the environment,
#                       .venv/bin/lmp_auto; /usr/local or $HOME/.local to have it for everyone)
#   FLEXNET_CMAKE_ARGS  extra arguments for cmake's configure step (split on spaces), e.g.
#                       "-DLIGGGHTS_INCLUDE_DIR=/opt/liggghts/include -DFLEXNET_WERROR=ON"
#   FLEXNET_NO_APT=1    do not install packages (a machine without apt-get or root): only
#                       check and build
#   FLEXNET_LMP_AUTO    an lmp_auto built already (by another checkout of the same sources):
#                       no build, the environment links it; the Python is then
#                       $FLEXNET_PYTHON (default /usr/bin/python3)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${FLEXNET_BUILD_DIR:-$root/build}"
venv="${FLEXNET_VENV:-$root/.venv}"
prefix="${FLEXNET_PREFIX:-$venv}"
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
          libgtest-dev python3-pandas python3-matplotlib python3-pytest python3-scipy)
# what only some commands need, installed with --with GROUP[,GROUP...] (all: every group)
declare -A extras=(
  [test]="clang-format python3-pyflakes"       # the test suite's layout checks
  [view]="paraview python3-paraview xvfb"      # flexnet scene's ParaView state, rendered headless
  [film]="ffmpeg"                              # flexnet film (the demo's film)
  [cluster]="slurm-wlm munge")                 # flexnet sweep --slurm, tested on a one-node Slurm
declare -A why=([test]="the test suite's layout checks" [view]="ParaView scenes" [film]="films"
                [cluster]="Slurm runs of the sweep")
wanted=()
while [ $# -gt 0 ]; do
  case "$1" in
    --with) [ $# -ge 2 ] || { say "--with needs a list: test, view, film, cluster or all"; exit 2; }
            IFS=, read -r -a groups <<< "$2"; shift 2
            for g in "${groups[@]}"; do
              if [ "$g" = all ]; then wanted+=(test view film cluster)
              elif [ -n "${extras[$g]:-}" ]; then wanted+=("$g")
              else say "--with $g: no such group (test, view, film, cluster, all)"; exit 2; fi
            done ;;
    *) say "unknown argument $1 (the only option is --with test,view,film,cluster or all)"; exit 2 ;;
  esac
done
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
    say "missing Debian packages (${reason:+$reason; }FLEXNET_NO_APT=1, not installing): ${pkgs[*]}"
    return 0
  fi
  say "installing ${pkgs[*]} (${reason:+$reason; }a few minutes on a fresh machine)"
  [ $updated -eq 1 ] || { run_logged "apt-get update" $sudo apt-get update -qq; updated=1; }
  run_logged "installing ${pkgs[*]}" $sudo env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y -qq "${opts[@]}" "${pkgs[@]}"
}
apt_install -- "${packages[@]}"
declare -A done_groups=()
for g in "${wanted[@]}"; do
  [ -z "${done_groups[$g]:-}" ] || continue
  done_groups[$g]=1
  read -r -a pkgs <<< "${extras[$g]}"
  opts=()
  [ "$g" = cluster ] && opts=(--no-install-recommends)
  reason="--with $g: ${why[$g]}" apt_install "${opts[@]}" -- "${pkgs[@]}"
done

if [ -z "${FLEXNET_LMP_AUTO:-}" ]; then
  say "configuring in $build"
  run_logged "configuring" cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "${cmake_args[@]}"
  say "building lmp_auto and the unit tests ($(nproc) cores)"
  run_logged "building" cmake --build "$build" -j"$(nproc)"
  python="$(sed -n 's/^FLEXNET_PYTHON:FILEPATH=//p' "$build/CMakeCache.txt")"
else
  [ -x "$FLEXNET_LMP_AUTO" ] || { say "FLEXNET_LMP_AUTO=$FLEXNET_LMP_AUTO is not an executable"; exit 1; }
  python="${FLEXNET_PYTHON:-/usr/bin/python3}"
fi
[ -n "$python" ] || { say "no Python found (see $log)"; exit 1; }
# The checkout's environment: a virtual environment that sees the Debian packages (pandas,
# matplotlib, scipy, pytest), with this checkout's postprocess/flexnet linked into it (an
# editable install of the one package: no other module of postprocess/ becomes importable)
# and the flexnet command. No pip, no network.
if [ ! -x "$venv/bin/python" ]; then
  run_logged "making the environment $venv" "$python" -m venv --system-site-packages --without-pip "$venv"
fi
site="$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')"
ln -sfn "$root/postprocess/flexnet" "$site/flexnet"
printf '#!%s\nimport sys\n\nfrom flexnet.cli import main\n\nsys.exit(main())\n' "$venv/bin/python" > "$venv/bin/flexnet"
chmod +x "$venv/bin/flexnet"
if [ -n "${FLEXNET_LMP_AUTO:-}" ]; then
  mkdir -p "$prefix/bin" && ln -sfn "$(cd "$(dirname "$FLEXNET_LMP_AUTO")" && pwd)/$(basename "$FLEXNET_LMP_AUTO")" "$prefix/bin/lmp_auto"
elif [ -w "$prefix/bin" ] || { [ ! -e "$prefix/bin" ] && mkdir -p "$prefix/bin" 2>/dev/null; }; then
  run_logged "installing lmp_auto" cmake --install "$build" --prefix "$prefix"
else
  run_logged "installing lmp_auto" $sudo cmake --install "$build" --prefix "$prefix"
fi
say "installed $prefix/bin/lmp_auto"
if [ "$prefix" != "$venv" ]; then
  case ":$PATH:" in
    *":$prefix/bin:"*) ;;
    *) say "note: $prefix/bin is not on PATH; add it (export PATH=\"$prefix/bin:\$PATH\")" ;;
  esac
fi
# an earlier set-up of this project wrote a .pth naming a checkout into the Python's own
# site-packages, which put that checkout's modules on every path: remove it
for old in "$("$python" -c 'import site; print(site.getsitepackages()[0])')" \
           "$("$python" -c 'import site; print(site.getusersitepackages())')"; do
  if [ -f "$old/liggghts_flexnet.pth" ]; then
    rm -f "$old/liggghts_flexnet.pth" 2>/dev/null || $sudo rm -f "$old/liggghts_flexnet.pth"
    say "removed $old/liggghts_flexnet.pth, an earlier set-up's path to a checkout"
  fi
done
(cd / && "$venv/bin/python" -c "import flexnet.decks, pandas, matplotlib
assert str(flexnet.decks.ROOT) == '$root', flexnet.decks.ROOT") >> "$log" 2>&1 ||
  { say "the environment's Python does not import this checkout's package (see $log)"; exit 1; }
say "environment $venv: flexnet and this checkout's package (source $venv/bin/activate puts them on PATH)"
echo "$venv/bin/python"
