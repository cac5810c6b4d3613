#!/usr/bin/env bash
# Sets everything up and runs the package's main job on the default data: the local tangent planes
# of CGAL's kitten point set, written to build/demo/ with a picture of the result.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
out="$root/build/demo"
mkdir -p "$out"
"$root/build/bin/point_set_tangent_planes" "$root/data/points_3/kitten.xyz" "$out/kitten_tangent_planes.xyz" \
  | tee "$out/kitten_tangent_planes.txt"
/usr/bin/python3 "$root/scripts/render.py" "$out/kitten_tangent_planes.xyz" "$out/kitten_tangent_planes.png" \
  --color normal --view 20,-60
echo "demo: results in $out (kitten_tangent_planes.xyz, kitten_tangent_planes.png)" >&2
