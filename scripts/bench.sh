#!/usr/bin/env bash
# Builds and runs every benchmark: each prints one table side by side with its peers and writes it
# as CSV under build/bench/. bench_reconstruction's table also holds Open3D's reconstructions of
# the same clouds (scripts/bench_open3d.py; Debian's python3-open3d, installed here if missing);
# bench_level_set's holds ITK's and scikit-image's segmentations (scripts/bench_level_set.sh),
# bench_snake's scikit-image's active_contour (scripts/bench_snake.sh). bench_robustness runs the
# reconstructions on spoiled clouds (about 40 minutes on two cores: several runs stop at 300 s);
# bench_scale runs last, at 1M and 5M points / vertices by default (the better part of an hour;
# DS_BENCH_SCALE_SIZES=100000,500000 for a quick run).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
DS_CMAKE_ARGS="${DS_CMAKE_ARGS:-} -DDS_BUILD_BENCHMARKS=ON" bash "$root/scripts/setup.sh"
out="$root/build/bench"
mkdir -p "$out"
for b in "$root"/build/bin/bench_*; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  [ "$name" = bench_reconstruction ] && continue # below, with its Open3D peers
  [ "$name" = bench_level_set ] && continue      # below, with its ITK and scikit-image peers
  [ "$name" = bench_snake ] && continue          # below, with its scikit-image peer
  [ "$name" = bench_scale ] && continue          # last: the longest
  echo "== $name" >&2
  "$b" --csv "$out/$name.csv"
done

recon="$root/build/bin/bench_reconstruction"
if [ -x "$recon" ]; then
  echo "== bench_reconstruction" >&2
  has_open3d() { /usr/bin/python3 -c "import open3d" >/dev/null 2>&1; }
  if ! has_open3d; then
    # only the benchmark needs Open3D, so setup.sh does not install it
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    echo "bench: installing python3-open3d" >&2
    { $sudo apt-get update -qq &&
      DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends python3-open3d >/dev/null; } ||
      true
  fi
  peers=()
  if has_open3d; then
    rm -rf "$out/clouds" "$out/open3d"
    "$recon" --export-clouds "$out/clouds"
    if /usr/bin/python3 "$root/scripts/bench_open3d.py" "$out/clouds" "$out/open3d"; then
      peers=(--peer-meshes "$out/open3d")
    else
      echo "bench: bench_open3d.py failed: the Open3D rows of bench_reconstruction are skipped" >&2
    fi
  else
    echo "bench: Open3D is not available (python3-open3d): its rows of bench_reconstruction are skipped" >&2
  fi
  # (the fastest of three runs of each method: one run's time varies by tens of percent on a shared machine)
  "$recon" --repeat 3 --csv "$out/bench_reconstruction.csv" "${peers[@]}"
fi

if [ -x "$root/build/bin/bench_level_set" ]; then
  echo "== bench_level_set" >&2
  DS_SKIP_SETUP=1 bash "$root/scripts/bench_level_set.sh"
fi
if [ -x "$root/build/bin/bench_snake" ]; then
  echo "== bench_snake" >&2
  DS_SKIP_SETUP=1 bash "$root/scripts/bench_snake.sh"
fi
if [ -x "$root/build/bin/bench_scale" ]; then
  echo "== bench_scale" >&2
  "$root/build/bin/bench_scale" --sizes "${DS_BENCH_SCALE_SIZES:-1000000,5000000}" --csv "$out/bench_scale.csv"
fi
echo "bench: tables in $out" >&2
