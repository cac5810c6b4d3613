#!/usr/bin/env bash
# The level-set benchmark: the package's geodesic active contour against ITK's
# GeodesicActiveContourLevelSetImageFilter (benchmark/DeformableSurface/itk_peer, a CMake project
# of its own, built into build/bench/itk_peer) and scikit-image's
# morphological_geodesic_active_contour (scripts/bench_level_set_skimage.py), on the same images
# and the same g. Prints one table and writes it as build/bench/bench_level_set.csv.
#
# Installs Debian's libinsighttoolkit5-dev and python3-skimage if missing (only this benchmark needs
# them); a peer that cannot be installed, built or run loses its rows, the rest goes on.
#
# Environment: DS_CMAKE_ARGS  extra arguments for the CMake configuration (setup.sh)
#              DS_JOBS        parallel build jobs (default 2)
#              DS_SKIP_SETUP  1: the package's build is done already (scripts/bench.sh)
#              DS_BENCH_REPEAT runs of the package and of ITK, the fastest kept (default 2; one run's
#                             time varies by tens of percent on a shared machine)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out="$root/build/bench"
work="$out/level_set"
bench="$root/build/bin/bench_level_set"
iterations=50 # steps of the timing runs
repeat=${DS_BENCH_REPEAT:-2}

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'install ok installed'; }
missing=()
for p in libinsighttoolkit5-dev python3-skimage; do
  installed "$p" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "bench_level_set: installing ${missing[*]}" >&2
  { $sudo apt-get update -qq &&
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; } ||
    echo "bench_level_set: could not install ${missing[*]}: their rows are skipped" >&2
fi

if [ "${DS_SKIP_SETUP:-0}" != 1 ]; then
  # (its build log on stderr: stdout is the table)
  DS_CMAKE_ARGS="${DS_CMAKE_ARGS:-} -DDS_BUILD_BENCHMARKS=ON" bash "$root/scripts/setup.sh" >&2
fi
[ -x "$bench" ] || { echo "bench_level_set: $bench was not built" >&2; exit 1; }

# ITK's peer, out of the package's build (ITK is no dependency of the package)
itk="$out/itk_peer/itk_gac"
if installed libinsighttoolkit5-dev; then
  echo "bench_level_set: building the ITK peer into $out/itk_peer" >&2
  { cmake -S "$root/benchmark/DeformableSurface/itk_peer" -B "$out/itk_peer" -DCMAKE_BUILD_TYPE=Release >/dev/null &&
    cmake --build "$out/itk_peer" -j "${DS_JOBS:-2}" >/dev/null; } ||
    { echo "bench_level_set: the ITK peer did not build: its rows are skipped" >&2; rm -f "$itk"; }
fi
has_skimage() { /usr/bin/python3 -c "import skimage.segmentation" >/dev/null 2>&1; }

# g and the cases, as the package computes them; then each peer in turn (never two at once: timings)
rm -rf "$work"
mkdir -p "$work/peers"
"$bench" --export "$work/input" >&2
# runs one peer on one case: its key=value lines become peers/<case>.<method>.summary, kept on success only
run_peer() {
  local case=$1 method=$2
  shift 2
  echo "bench_level_set: $method on $case" >&2
  if "$@" --mask "$work/peers/$case.$method.mask" >"$work/peers/$case.$method.tmp"; then
    mv "$work/peers/$case.$method.tmp" "$work/peers/$case.$method.summary"
  else
    echo "bench_level_set: $method failed on $case: its row is skipped" >&2
    rm -f "$work/peers/$case.$method.tmp" "$work/peers/$case.$method.mask"
  fi
}
while read -r case dims center radius seed_radius; do
  args=(--g "$work/input/$case.g.f64" --dims "$dims" --center "$center" --radius "$radius" --seed-radius "$seed_radius")
  if [ -x "$itk" ]; then
    # the package's weights: v = 1, advection 1; the curvature weight is itk_gac's default, 1/2 in 3D
    # (ITK's curvature is the sum of the principal curvatures, the package's H their mean)
    run_peer "$case" itk_gac "$itk" "${args[@]}" --iterations "$iterations" --propagation 1 --advection 1 \
      --repeat "$repeat"
  fi
  if has_skimage; then
    # (a MorphGAC step costs the whole grid whatever the front: 10 steps time it as well as 50)
    run_peer "$case" skimage_mgac /usr/bin/python3 "$root/scripts/bench_level_set_skimage.py" "${args[@]}" \
      --iterations 10 --balloon 1 --smoothing 1 --threshold 0.5
  fi
done <"$work/input/cases.txt"
has_skimage || echo "bench_level_set: scikit-image is not available (python3-skimage): its rows are skipped" >&2

"$bench" --iterations "$iterations" --repeat "$repeat" --peers "$work/peers" --csv "$out/bench_level_set.csv"
