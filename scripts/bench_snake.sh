#!/usr/bin/env bash
# The snake benchmark: the package's Active_contour_2 against scikit-image's active_contour
# (scripts/bench_snake_skimage.py, Debian's python3-skimage with /usr/bin/python3) on the same
# images, initial contours and weights. Prints one table and writes it as build/bench/bench_snake.csv.
#
# Environment: DS_CMAKE_ARGS  extra arguments for the CMake configuration (setup.sh)
#              DS_SKIP_SETUP  1: the package's build is done already (scripts/bench.sh)
#              DS_BENCH_REPEAT runs of the package, the fastest kept (default 3)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out="$root/build/bench"
work="$out/snake"
bench="$root/build/bin/bench_snake"

if [ "${DS_SKIP_SETUP:-0}" != 1 ]; then
  # (its build log on stderr: stdout is the table)
  DS_CMAKE_ARGS="${DS_CMAKE_ARGS:-} -DDS_BUILD_BENCHMARKS=ON" bash "$root/scripts/setup.sh" >&2
fi
[ -x "$bench" ] || { echo "bench_snake: $bench was not built" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work/peers"
"$bench" --export "$work/input" >&2
if /usr/bin/python3 -c "import skimage.segmentation" >/dev/null 2>&1; then
  while read -r case dims circle points alpha beta gamma w_edge sigma iterations; do
    echo "bench_snake: skimage on $case" >&2
    if /usr/bin/python3 "$root/scripts/bench_snake_skimage.py" --image "$work/input/$case.f64" --dims "$dims" \
      --circle "$circle" --points "$points" --alpha "$alpha" --beta "$beta" --gamma "$gamma" --w-edge "$w_edge" \
      --sigma "$sigma" --iterations "$iterations" --out "$work/peers/$case.skimage.txt" \
      >"$work/peers/$case.skimage.tmp"; then
      mv "$work/peers/$case.skimage.tmp" "$work/peers/$case.skimage.summary"
    else
      echo "bench_snake: skimage failed on $case: its row is skipped" >&2
      rm -f "$work/peers/$case.skimage.tmp" "$work/peers/$case.skimage.txt"
    fi
  done <"$work/input/cases.txt"
else
  echo "bench_snake: scikit-image is not available (python3-skimage): its rows are skipped" >&2
fi
"$bench" --repeat "${DS_BENCH_REPEAT:-3}" --peers "$work/peers" --csv "$out/bench_snake.csv"
