#!/usr/bin/env bash
# Sets everything up and runs the package's main job on the default data: the tangential-flow
# reconstruction of CGAL's kitten point cloud, written to build/demo/ with a picture of the result.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
out="$root/build/demo"
mkdir -p "$out"
"$root/build/bin/reconstruct_point_cloud" "$root/data/points_3/kitten.xyz" "$out/kitten_reconstruction.off" \
  | tee "$out/kitten_reconstruction.txt"
/usr/bin/python3 "$root/scripts/render.py" "$out/kitten_reconstruction.off" "$out/kitten_reconstruction.png" \
  --wireframe --view 20,-60 --title "tangential flow: kitten"
echo "demo: results in $out (kitten_reconstruction.off, kitten_reconstruction.png)" >&2
