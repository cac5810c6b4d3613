#!/usr/bin/env bash
# Sets everything up, builds the documentation (doxygen, warnings are errors), and runs the whole
# test suite through ctest.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
cmake --build "$root/build" --target doc
cd "$root/build"
ctest --output-on-failure -j "${DS_JOBS:-2}"
