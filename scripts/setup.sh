#!/usr/bin/env bash
# Sets everything up on a fresh Debian machine: installs the dependencies with apt-get, extracts
# CGAL's sample data into data/, and builds Release into build/ (examples in build/bin/, tests
# runnable by ctest in build/). Idempotent: a second run installs nothing and rebuilds only what changed.
#
#   scripts/setup.sh [--no-build]   (--no-build: the packages and the data only)
#
# Environment: DS_CMAKE_ARGS       extra arguments for the CMake configuration
#              DS_JOBS             parallel build jobs (default 2)
#              DS_EXTRA_PACKAGES   more Debian packages to install (scripts/fuzz.sh: clang)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"

packages=(
  build-essential cmake ccache
  libcgal-dev libcgal-demo libeigen3-dev libboost-dev libtbb-dev libgmp-dev libmpfr-dev zlib1g-dev
  catch2 doxygen
  python3-matplotlib python3-numpy python3-skimage
)
# shellcheck disable=SC2206
packages+=(${DS_EXTRA_PACKAGES:-})
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# CGAL's sample data (meshes, point sets, 3D images), shipped by libcgal-demo.
archive=/usr/share/doc/libcgal-dev/data.tar.gz
if [ ! -f data/.extracted ] || [ "$archive" -nt data/.extracted ]; then
  echo "setup: extracting $archive into data/" >&2
  tar xzf "$archive" -C "$root"
  touch data/.extracted
fi
# 2D sample pictures, shipped with scikit-image (coins: the 2D level-set example's default;
# astronaut: the snake example's; camera: the snake benchmark's)
for picture in coins astronaut camera; do
  src=/usr/lib/python3/dist-packages/skimage/data/$picture.png
  if [ -f "$src" ] && [ ! -f "data/images/$picture.png" ]; then
    cp "$src" "data/images/$picture.png"
  fi
done

[ "${1:-}" = "--no-build" ] && exit 0

export CCACHE_DIR=${CCACHE_DIR:-$HOME/.ccache}
# shellcheck disable=SC2086
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release ${DS_CMAKE_ARGS:-} >/dev/null
cmake --build "$root/build" -j "${DS_JOBS:-2}"
echo "setup: built into $root/build" >&2
