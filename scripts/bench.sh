#!/usr/bin/env bash
# Builds and runs every benchmark: each prints one table side by side with its peers and writes it
# as CSV under build/bench/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
DS_CMAKE_ARGS="${DS_CMAKE_ARGS:-} -DDS_BUILD_BENCHMARKS=ON" bash "$root/scripts/setup.sh"
mkdir -p "$root/build/bench"
for b in "$root"/build/bin/bench_*; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  echo "== $name" >&2
  "$b" --csv "$root/build/bench/$name.csv"
done
echo "bench: tables in $root/build/bench" >&2
