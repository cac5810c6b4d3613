#!/usr/bin/env python3
"""scikit-image's peer of bench_snake: gaussian() then active_contour() on the image that
`bench_snake --export` wrote, from the same initial circle, with the same weights and no early stop
(convergence=0). Prints key=value lines (seconds= with the blur, blur_seconds=, iterations=) and
writes the result as one "x y" line per point (x = column, y = row).

    bench_snake_skimage.py --image FILE --dims NX,NY --circle CX,CY,R --points N --alpha A
                           --beta B --gamma G --w-edge W --sigma S --iterations N --out FILE
"""
import argparse
import sys
import time

import numpy as np
from skimage.filters import gaussian
from skimage.segmentation import active_contour


def numbers(s):
    return [float(x) for x in s.split(",")]


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--image", required=True)
    p.add_argument("--dims", required=True, type=numbers)
    p.add_argument("--circle", required=True, type=numbers)
    p.add_argument("--points", type=int, default=400)
    p.add_argument("--alpha", type=float, default=0.015)
    p.add_argument("--beta", type=float, default=10)
    p.add_argument("--gamma", type=float, default=0.001)
    p.add_argument("--w-edge", type=float, default=1)
    p.add_argument("--sigma", type=float, default=3)
    p.add_argument("--iterations", type=int, default=2500)
    p.add_argument("--out", required=True)
    args = p.parse_args()
    if len(args.dims) != 2 or len(args.circle) != 3 or args.points < 3 or args.iterations < 1:
        p.error("--dims needs 2 values, --circle 3, --points at least 3, --iterations at least 1")

    nx, ny = int(args.dims[0]), int(args.dims[1])
    image = np.fromfile(args.image, dtype=np.float64).reshape(ny, nx)  # rows, columns (not timed)
    cx, cy, r = args.circle
    t = 2 * np.pi * np.arange(args.points) / args.points
    init = np.stack([cy + r * np.sin(t), cx + r * np.cos(t)], axis=1)  # (row, col)

    start = time.perf_counter()
    blurred = gaussian(image, args.sigma, preserve_range=False)
    blurred_at = time.perf_counter()
    snake = active_contour(blurred, init, alpha=args.alpha, beta=args.beta, gamma=args.gamma, w_line=0,
                           w_edge=args.w_edge, max_px_move=1.0, max_num_iter=args.iterations, convergence=0,
                           boundary_condition="periodic")
    end = time.perf_counter()
    with open(args.out, "w") as f:
        for row, col in snake:
            f.write(f"{col:.17g} {row:.17g}\n")
    print(f"iterations={args.iterations}")
    print(f"seconds={end - start}")
    print(f"blur_seconds={blurred_at - start}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
