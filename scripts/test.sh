#!/usr/bin/env bash
# Sets everything up, builds the documentation (doxygen, warnings are errors), and runs the whole
# test suite through ctest; with DS_SANITIZERS=1, then builds the tests again at -O1 under
# AddressSanitizer and UndefinedBehaviorSanitizer (a second tree, build-asan/) and runs them
# there: any report fails. That second run is off by default: on two cores its build alone takes
# longer than the first stage (2.4 to 3.6 times the compile time of a Release test), which would
# take CI past its 90 minutes.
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
