#!/usr/bin/env python3
"""scikit-image's peer of bench_level_set: morphological_geodesic_active_contour (MorphGAC) on the
edge-stopping field g that `bench_level_set --export` wrote, from a seed ball. Prints key=value
lines (as itk_gac does) and writes the segmented region (u == 1) as raw uint8, x-fastest.

    bench_level_set_skimage.py --g FILE --dims NX,NY[,NZ] --center X,Y[,Z] --radius R
                               --seed-radius R0 [--iterations N] [--max-iterations M]
                               [--threshold T] [--balloon V] [--smoothing S] [--mask FILE]

Two runs: N steps from the seed for the time per step, then a run until the region is stationary
(at most M steps) for the total. MorphGAC has no convergence test of its own: the run stops when u
equals u of two steps before (its smoothing alternates two operators, so a stationary front may
flip with period 2), tested in iter_callback, which is timed with the steps.

MorphGAC takes g itself (inverse_gaussian_gradient is its own g): it gets the package's g, so all
methods segment the same field. The balloon acts where g > threshold / |balloon|; skimage's
threshold='auto' (the 40th percentile of g) is 1 here, where g is 1 on most of the image, and
would switch the balloon off everywhere: the threshold is a value (default 0.5, the middle of g's
range: the balloon stops where |grad(G * I)| > lambda).
"""
import argparse
import sys
import time

import numpy as np
from skimage.segmentation import morphological_geodesic_active_contour


class Stationary(Exception):
    """Raised by the callback to end the run: the region no longer changes."""


def numbers(s):
    return [float(x) for x in s.split(",")]


def squared_distance(shape_xyz, center):
    # numpy's C order is the reverse of x-fastest: arrays are indexed [z, y, x]
    axes = [np.arange(n, dtype=np.float64) - c for n, c in zip(shape_xyz, center)]
    grids = np.meshgrid(*reversed(axes), indexing="ij")
    return sum(g * g for g in grids)


def run(g, d2, args, num_iter, until_stationary):
    """One MorphGAC run; returns (u, steps, start, first callback, last callback, end, stationary)."""
    times, history = [], []

    def callback(u):
        times.append(time.perf_counter())
        if until_stationary:
            history.append(u.copy())
            if len(history) > 3:
                history.pop(0)
            if len(history) == 3 and np.array_equal(history[0], history[2]):
                raise Stationary()

    start = time.perf_counter()
    init = (d2 < args.seed_radius**2).astype(np.int8)  # the seed ball (in the setup)
    stationary = False
    try:
        u = morphological_geodesic_active_contour(g, num_iter, init_level_set=init, smoothing=args.smoothing,
                                                  threshold=args.threshold, balloon=args.balloon,
                                                  iter_callback=callback)
    except Stationary:
        stationary = True
        u = history[-1]
    end = time.perf_counter()
    # the callback runs once before the first step, then after each
    return u, len(times) - 1, start, times[0], times[-1], end, stationary


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--g", required=True)
    p.add_argument("--dims", required=True, type=numbers)
    p.add_argument("--center", required=True, type=numbers)
    p.add_argument("--radius", required=True, type=float)
    p.add_argument("--seed-radius", required=True, type=float)
    p.add_argument("--iterations", type=int, default=50)
    p.add_argument("--max-iterations", type=int, default=2000)
    p.add_argument("--threshold", type=float, default=0.5)
    p.add_argument("--balloon", type=float, default=1.0)
    p.add_argument("--smoothing", type=int, default=1)
    p.add_argument("--mask", default="")
    args = p.parse_args()
    if len(args.dims) != len(args.center) or len(args.dims) not in (2, 3) or args.iterations < 1:
        p.error("--dims and --center need 2 or 3 values each, --iterations at least 1")

    shape_xyz = [int(n) for n in args.dims]
    g = np.fromfile(args.g, dtype=np.float64).reshape(tuple(reversed(shape_xyz)))  # the input (not timed)
    d2 = squared_distance(shape_xyz, args.center)

    _, steps, _, first, last, _, _ = run(g, d2, args, args.iterations, False)
    per_step = (last - first) / max(steps, 1)
    u, steps, start, first, last, end, stationary = run(g, d2, args, args.max_iterations, True)
    per_step_converge = (last - first) / max(steps, 1)

    region = u != 0
    truth = d2 < args.radius**2
    dice = 2.0 * np.count_nonzero(region & truth) / (np.count_nonzero(region) + np.count_nonzero(truth))
    if args.mask:
        region.astype(np.uint8).tofile(args.mask)
    print(f"iterations={steps}")
    print(f"seconds_per_iteration={per_step}")
    print(f"seconds_per_iteration_converge={per_step_converge}")
    print(f"setup_seconds={first - start}")
    print(f"total_seconds={end - start}")
    print(f"converged={'yes' if stationary else 'no'}")
    print(f"dice={dice}")
    print(f"notes=threshold={args.threshold} timing_steps={args.iterations} region_voxels={np.count_nonzero(region)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
