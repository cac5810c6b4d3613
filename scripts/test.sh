#!/usr/bin/env bash
# Sets everything up, builds the documentation (doxygen, warnings are errors), and runs the whole
# test suite through ctest; with DS_SANITIZERS=1, then builds the tests again at -O1 under
# AddressSanitizer and UndefinedBehaviorSanitizer (a second tree, build-asan/) and runs them
# there: any report fails. That second run is off by default. Measured on a clean clone, two cores:
# the Release stage takes 45 minutes and the sanitizer stage 33 more (its build about 1.2 times the
# Release compile of each test: CMakeLists.txt, DS_SANITIZE, the lean set of checks), 78 of CI's
# 90 minutes, which is no margin.
#
# Environment: DS_JOBS        parallel jobs (default 2)
#              DS_SANITIZERS  1 for the sanitizer run (default 0)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
cmake --build "$root/build" --target doc
(cd "$root/build" && ctest --output-on-failure -j "${DS_JOBS:-2}")

if [ "${DS_SANITIZERS:-0}" != 0 ]; then
  echo "test: the test suite under AddressSanitizer and UndefinedBehaviorSanitizer (build-asan/)" >&2
  export CCACHE_DIR=${CCACHE_DIR:-$HOME/.ccache}
  cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=Release -DDS_SANITIZE=ON \
    -DDS_BUILD_EXAMPLES=OFF -DDS_BUILD_DOC=OFF >/dev/null
  cmake --build "$root/build-asan" -j "${DS_JOBS:-2}"
  cd "$root/build-asan"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions="$root/test/DeformableSurface/fuzz/ubsan.supp" \
    ctest --output-on-failure -j "${DS_JOBS:-2}"
fi
