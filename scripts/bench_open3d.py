#!/usr/bin/python3
"""Open3D's ball pivoting and screened Poisson reconstructions of every CLOUD_DIR/*.xyz cloud, the
peer meshes that bench_reconstruction --peer-meshes OUT_DIR evaluates.

usage: bench_open3d.py CLOUD_DIR OUT_DIR [--depth D] [--quantile Q]

For each cloud, writes OUT_DIR/<cloud>_open3d_bpa.ply and OUT_DIR/<cloud>_open3d_poisson.ply and,
next to each, <cloud>_<method>.summary (key=value lines: seconds=, memory_mib=, notes=), and prints
one line per run. Both methods need oriented normals: each run estimates them (PCA of a hybrid
KD-tree neighbourhood, radius 4 average nearest-neighbour distances, at most 30 points) and
orients them consistently (Open3D's tangent-plane MST, 30 neighbours), and its seconds include
that, as bench_reconstruction's cgal_poisson does. Reading the cloud and writing the mesh are not
timed. Ball pivoting uses the radii 1, 2 and 4 times the average nearest-neighbour distance;
screened Poisson uses octree depth D (default 9) and then drops the vertices whose density is
below the Q quantile (default 0.01), as Open3D's documentation does. memory_mib is the peak
resident growth of the run (Linux; the free heap is trimmed before). Open3D runs its parallel
parts on every core.
"""
import argparse
import ctypes
import glob
import os
import sys
import time

import numpy as np
import open3d as o3d


def resident_kib(key):
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(key + ":"):
                return float(line.split()[1])
    return 0.0


def reset_peak():
    """Gives the free heap back to the system and resets the peak resident size (Linux)."""
    try:
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):
        pass
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


def oriented_normals(pcd):
    """Estimates and orients the normals of pcd in place; returns the average NN distance."""
    spacing = float(np.mean(pcd.compute_nearest_neighbor_distance()))
    pcd.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=4 * spacing, max_nn=30))
    pcd.orient_normals_consistent_tangent_plane(30)
    return spacing


def ball_pivoting(pcd):
    spacing = oriented_normals(pcd)
    radii = o3d.utility.DoubleVector([spacing, 2 * spacing, 4 * spacing])
    mesh = o3d.geometry.TriangleMesh.create_from_point_cloud_ball_pivoting(pcd, radii)
    return mesh, "radii=%.5g/%.5g/%.5g" % (spacing, 2 * spacing, 4 * spacing)


def screened_poisson(pcd, depth, quantile):
    oriented_normals(pcd)
    mesh, densities = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(pcd, depth=depth)
    densities = np.asarray(densities)
    threshold = np.quantile(densities, quantile)
    mesh.remove_vertices_by_mask(densities < threshold)
    return mesh, "depth=%d density_quantile=%g" % (depth, quantile)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("cloud_dir")
    parser.add_argument("out_dir")
    parser.add_argument("--depth", type=int, default=9, help="screened Poisson octree depth (default 9)")
    parser.add_argument("--quantile", type=float, default=0.01,
                        help="density quantile below which Poisson vertices are dropped (default 0.01)")
    args = parser.parse_args()
    clouds = sorted(glob.glob(os.path.join(args.cloud_dir, "*.xyz")))
    if not clouds:
        sys.exit("bench_open3d.py: no .xyz cloud in '%s'" % args.cloud_dir)
    os.makedirs(args.out_dir, exist_ok=True)
    o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
    methods = [("open3d_bpa", ball_pivoting),
               ("open3d_poisson", lambda pcd: screened_poisson(pcd, args.depth, args.quantile))]
    for path in clouds:
        name = os.path.splitext(os.path.basename(path))[0]
        for method, run in methods:
            pcd = o3d.io.read_point_cloud(path, format="xyz")
            if not pcd.has_points():
                sys.exit("bench_open3d.py: cannot read '%s'" % path)
            peak_ok = reset_peak()
            rss0 = resident_kib("VmRSS")
            t0 = time.perf_counter()
            mesh, notes = run(pcd)
            seconds = time.perf_counter() - t0
            mib = (resident_kib("VmHWM") - rss0) / 1024.0 if peak_ok else float("nan")
            stem = os.path.join(args.out_dir, "%s_%s" % (name, method))
            if not o3d.io.write_triangle_mesh(stem + ".ply", mesh, write_ascii=False):
                sys.exit("bench_open3d.py: cannot write '%s.ply'" % stem)
            with open(stem + ".summary", "w") as f:
                f.write("seconds=%.6f\nmemory_mib=%.1f\nnotes=%s\n" % (seconds, mib, notes))
            print("open3d: %s %s %.3f s, %d points, %d triangles" %
                  (name, method, seconds, len(pcd.points), len(mesh.triangles)), flush=True)


if __name__ == "__main__":
    main()
