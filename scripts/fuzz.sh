#!/usr/bin/env bash
# Builds the libFuzzer targets (Debian's clang, under AddressSanitizer and UndefinedBehaviorSanitizer;
# once, then only what changed) into build-fuzz/fuzz/ and runs each for SECONDS seconds, from its
# seeds and regression inputs (test/DeformableSurface/fuzz/corpus/NAME, .../regressions/NAME) and
# the corpus it grew before (build-fuzz/corpus/NAME). A failing input is written to
# build-fuzz/crashes/NAME/; copy it into test/DeformableSurface/fuzz/regressions/NAME/ once fixed,
# so that the test suite runs it from then on. Exits non-zero when a target failed.
#
#   scripts/fuzz.sh [SECONDS]   (default 60)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
case "$seconds" in ''|*[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number, not '$seconds'" >&2; exit 2;; esac
DS_EXTRA_PACKAGES="clang libclang-rt-14-dev" bash "$root/scripts/setup.sh" --no-build
build="$root/build-fuzz"
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.ccache}
if [ ! -f "$build/CMakeCache.txt" ]; then
  CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DDS_FUZZ=ON >/dev/null
fi
cmake --build "$build" -j "${DS_JOBS:-2}"
src="$root/test/DeformableSurface/fuzz"
failed=()
for target in "$build"/fuzz/fuzz_*; do
  name=$(basename "$target"); name=${name#fuzz_}
  mkdir -p "$build/corpus/$name" "$build/crashes/$name"
  echo "fuzz.sh: $name for $seconds s" >&2
  if ! (cd "$build/crashes/$name" && ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 \
        UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1:suppressions="$src/ubsan.supp" \
        "$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=4096 \
        -print_final_stats=1 "$build/corpus/$name" "$src/corpus/$name" "$src/regressions/$name" \
        > "$build/$name.log" 2>&1); then
    failed+=("$name")
    echo "fuzz.sh: $name FAILED (see $build/$name.log and $build/crashes/$name/)" >&2
  fi
  grep -E '^stat::number_of_executed_units|^#[0-9]+.*DONE' "$build/$name.log" | tail -2 >&2 || true
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz.sh: failures in ${failed[*]}" >&2
  exit 1
fi
echo "fuzz.sh: no failure in $seconds s per target" >&2
