#!/usr/bin/env bash
# Installs every Debian 12 (bookworm) package smp needs to build, test, benchmark and run its
# examples. Safe to re-run: when everything is already installed it only checks and exits.
#   scripts/setup.sh            install what is missing
#   scripts/setup.sh --check    list what is missing, install nothing (exit 1 if anything is)
# Then scripts/setup_ur_client_library.sh builds UR's client library (not in Debian) for the UR
# driver, from the tree named by SMP_UR_CLIENT_LIBRARY_SOURCE or its release fetched; where it
# cannot, it says so, and smp builds without its UR parts.
set -euo pipefail

packages=(
  # toolchain and build
  build-essential cmake ninja-build git pkg-config
  # libraries
  libeigen3-dev libyaml-cpp-dev libfmt-dev libcli11-dev libssl-dev nlohmann-json3-dev
  # optimizer of `smp tune` (CMA-ES)
  libpagmo-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # simulator: MuJoCo's exported CMake target also needs qhull and OpenGL development files
  libmujoco-dev libqhull-dev libgl-dev libopengl-dev
  # plots, and the state graphs
  gnuplot-nox graphviz
  # videos of runs: MuJoCo's renderer offscreen through EGL on Mesa's software renderer, ffmpeg
  libegl-dev libegl-mesa0 libgl1-mesa-dri ffmpeg
  # the Python module smp (pybind11), its tests (pytest) and its example's plot (matplotlib)
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
  # sweeps on a one-node Slurm cluster (scripts/slurm/local_cluster.sh, its ctest)
  slurm-wlm munge
  # second compiler with its sanitizer runtimes, formatting and static analysis
  clang-14 libclang-rt-14-dev clang-format clang-tidy
)

check_only=0
case "${1:-}" in
  "") ;;
  --check) check_only=1 ;;
  -h | --help)
    sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
  *)
    echo "setup.sh: unknown argument '$1' (try --help)" >&2
    exit 2
    ;;
esac

if [[ -r /etc/os-release ]]; then
  # shellcheck disable=SC1091
  . /etc/os-release
  if [[ "${ID:-}" != "debian" || "${VERSION_ID:-}" != "12" ]]; then
    echo "setup.sh: warning: written for Debian 12, this is ${PRETTY_NAME:-unknown}" >&2
  fi
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "installed" ]] || missing+=("$p")
done

here=$(dirname "${BASH_SOURCE[0]}")
# Debian's python3 gets numpy from python3-numpy; another python3 first on PATH (pyenv, conda)
# does not, and the build then makes the module smp for Debian's (python/find_python.cmake).
path_python=$(command -v python3 || true)
if [[ -n $path_python && $(readlink -f "$path_python") != $(readlink -f /usr/bin/python3) ]] &&
  ! "$path_python" -c "import numpy" >/dev/null 2>&1; then
  echo "setup.sh: note: the python3 first on PATH ($path_python) cannot import numpy: the module" \
    "smp is built for /usr/bin/python3; run its Python code with that one, or install numpy" \
    "for $path_python"
fi
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup.sh: all ${#packages[@]} packages are installed"
  [[ $check_only -eq 1 ]] || "$here/setup_ur_client_library.sh"
  exit 0
fi
echo "setup.sh: missing: ${missing[*]}"
if [[ $check_only -eq 1 ]]; then
  exit 1
fi

as_root=()
if [[ $(id -u) -ne 0 ]]; then
  if ! command -v sudo >/dev/null; then
    echo "setup.sh: not root and no sudo: install as root: apt-get install ${missing[*]}" >&2
    exit 1
  fi
  as_root=(sudo)
fi
apt_get=("${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=300)

"${apt_get[@]}" update </dev/null
"${apt_get[@]}" install -y --no-install-recommends "${missing[@]}" </dev/null
echo "setup.sh: installed ${missing[*]}"
"$here/setup_ur_client_library.sh"
