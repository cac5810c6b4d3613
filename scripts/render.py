#!/usr/bin/python3
"""Render a triangle mesh (OFF, PLY) or a point set (XYZ, PLY without faces) to a PNG.

    render.py INPUT OUTPUT.png [--view ELEV,AZIM] [--wireframe] [--color normal|height|uniform]
              [--size W,H] [--title TEXT] [--point-size S] [--no-highlight] [--zoom Z]
              [--particles axes|discs] [--particle-size L]

Meshes are flat-shaded with a light at the camera; boundary edges (used by one face) are drawn in
red and non-manifold edges (used by three faces or more) in blue, over the faces, unless --no-highlight. Point sets
are coloured by their normals (when the file has them), by height, or uniformly; a point set with
normals can also be drawn as oriented particles, each as its local frame (--particles axes: the
normal in blue, two tangent axes in red and green) or as a small disc in its tangent plane
(--particles discs), as in Szeliski and Tonnesen's figures. Uses Debian's
python3-matplotlib; run it with /usr/bin/python3.
"""
import argparse
import struct
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection  # noqa: E402


def read_off(path):
    with open(path) as f:
        tokens = []
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                tokens.extend(line.split())
    head = tokens[0]
    if not head.endswith("OFF"):
        raise ValueError(f"{path}: not an OFF file")
    i = 1
    nv, nf = int(tokens[i]), int(tokens[i + 1])
    i += 3
    dim = 6 if head.startswith("N") else 3
    if head.startswith("C"):
        dim = 7
    verts = np.array(tokens[i:i + nv * dim], dtype=float).reshape(nv, dim)[:, :3]
    i += nv * dim
    faces = []
    for _ in range(nf):
        n = int(tokens[i])
        faces.append([int(t) for t in tokens[i + 1:i + 1 + n]])
        i += 1 + n
        # skip optional colour values up to the next face: OFF faces may carry colours
        while i < len(tokens) and _is_float_not_int(tokens[i]):
            i += 1
    return verts, None, faces


def _is_float_not_int(t):
    return ("." in t or "e" in t.lower()) and not t.lstrip("-").isdigit()


PLY_TYPES = {"char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
             "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I", "uint32": "I",
             "float": "f", "float32": "f", "double": "d", "float64": "d"}


def read_ply(path):
    with open(path, "rb") as f:
        if f.readline().strip() != b"ply":
            raise ValueError(f"{path}: not a PLY file")
        fmt, elements = None, []
        while True:
            line = f.readline().decode("ascii", "replace").strip()
            if not line:
                continue
            parts = line.split()
            if parts[0] == "format":
                fmt = parts[1]
            elif parts[0] == "element":
                elements.append((parts[1], int(parts[2]), []))
            elif parts[0] == "property":
                elements[-1][2].append(parts[1:])
            elif parts[0] == "end_header":
                break
        data = {}
        if fmt == "ascii":
            rest = f.read().decode("ascii").split()
            pos = 0
            for name, count, props in elements:
                rows = []
                for _ in range(count):
                    row = []
                    for p in props:
                        if p[0] == "list":
                            n = int(rest[pos])
                            row.append([float(x) for x in rest[pos + 1:pos + 1 + n]])
                            pos += 1 + n
                        else:
                            row.append(float(rest[pos]))
                            pos += 1
                    rows.append(row)
                data[name] = (props, rows)
        else:
            endian = "<" if fmt == "binary_little_endian" else ">"
            for name, count, props in elements:
                rows = []
                for _ in range(count):
                    row = []
                    for p in props:
                        if p[0] == "list":
                            ct, it = PLY_TYPES[p[1]], PLY_TYPES[p[2]]
                            (n,) = struct.unpack(endian + ct, f.read(struct.calcsize(ct)))
                            row.append(list(struct.unpack(endian + it * n, f.read(struct.calcsize(it) * n))))
                        else:
                            t = PLY_TYPES[p[0]]
                            (v,) = struct.unpack(endian + t, f.read(struct.calcsize(t)))
                            row.append(v)
                    rows.append(row)
                data[name] = (props, rows)
    props, rows = data["vertex"]
    names = [p[-1] for p in props]
    arr = np.array([[r[names.index(c)] for c in ("x", "y", "z")] for r in rows], dtype=float)
    normals = None
    if all(c in names for c in ("nx", "ny", "nz")):
        normals = np.array([[r[names.index(c)] for c in ("nx", "ny", "nz")] for r in rows], dtype=float)
    faces = []
    if "face" in data:
        fprops, frows = data["face"]
        li = [i for i, p in enumerate(fprops) if p[0] == "list"][0]
        faces = [[int(x) for x in r[li]] for r in frows]
    return arr, normals, faces


def read_xyz(path):
    rows = []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if len(parts) >= 3:
                try:
                    rows.append([float(x) for x in parts[:6]])
                except ValueError:
                    continue
    width = min(len(r) for r in rows)
    arr = np.array([r[:width] for r in rows], dtype=float)
    normals = arr[:, 3:6] if width >= 6 else None
    return arr[:, :3], normals, []


def read_any(path):
    ext = path.rsplit(".", 1)[-1].lower()
    if ext == "off":
        return read_off(path)
    if ext == "ply":
        return read_ply(path)
    if ext in ("xyz", "pwn", "txt"):
        return read_xyz(path)
    raise ValueError(f"{path}: unknown extension '.{ext}' (OFF, PLY, XYZ)")


def edge_classes(faces):
    count = {}
    for f in faces:
        for a, b in zip(f, f[1:] + f[:1]):
            e = (a, b) if a < b else (b, a)
            count[e] = count.get(e, 0) + 1
    boundary = [e for e, c in count.items() if c == 1]
    nonmanifold = [e for e, c in count.items() if c > 2]
    return boundary, nonmanifold


def view_direction(elev, azim):
    e, a = np.radians(elev), np.radians(azim)
    return np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("input")
    ap.add_argument("output")
    ap.add_argument("--view", default="25,-60", help="elevation,azimuth in degrees")
    ap.add_argument("--wireframe", action="store_true")
    ap.add_argument("--color", default="normal", choices=["normal", "height", "uniform"])
    ap.add_argument("--size", default="8,8", help="figure size in inches W,H (100 dpi)")
    ap.add_argument("--title", default="")
    ap.add_argument("--point-size", type=float, default=0.0, help="marker size (default: from the number of points)")
    ap.add_argument("--no-highlight", action="store_true")
    ap.add_argument("--zoom", type=float, default=1.2, help="magnification of the bounding cube")
    ap.add_argument("--particles", choices=["axes", "discs"], help="draw a point set with normals as oriented particles")
    ap.add_argument("--particle-size", type=float, default=0.0,
                    help="the axis length or disc radius (default: half the median spacing)")
    args = ap.parse_args(argv)

    try:
        verts, normals, faces = read_any(args.input)
    except (OSError, ValueError, IndexError) as e:
        print(f"render.py: cannot read {args.input}: {e}", file=sys.stderr)
        return 1
    if len(verts) == 0:
        print(f"render.py: {args.input} has no vertices", file=sys.stderr)
        return 1
    elev, azim = (float(x) for x in args.view.split(","))
    w, h = (float(x) for x in args.size.split(","))
    fig = plt.figure(figsize=(w, h), dpi=100)
    # the highlighted edges are drawn over the faces, also where faces hide them (matplotlib sorts
    # whole collections by depth, so a junction inside a closed surface would vanish)
    ax = fig.add_subplot(111, projection="3d", computed_zorder=False)
    ax.view_init(elev=elev, azim=azim)
    eye = view_direction(elev, azim)

    if faces:
        tris = [f for f in faces if len(f) >= 3]
        polys = [verts[f] for f in tris]
        fn = np.array([np.cross(p[1] - p[0], p[2] - p[0]) for p in polys])
        ln = np.linalg.norm(fn, axis=1)
        ln[ln == 0] = 1
        shade = np.abs(fn @ eye) / ln
        base = np.array([0.85, 0.75, 0.45])
        colors = np.clip(0.25 + 0.75 * shade[:, None], 0, 1) * base
        coll = Poly3DCollection(polys, facecolors=colors,
                                edgecolors=(0.1, 0.1, 0.1, 0.6) if args.wireframe else colors,
                                linewidths=0.2 if args.wireframe else 0.0)
        ax.add_collection3d(coll)
        if not args.no_highlight:
            boundary, nonmanifold = edge_classes(tris)
            if boundary:
                ax.add_collection3d(Line3DCollection([verts[list(e)] for e in boundary], colors="red", linewidths=1.2, zorder=3))
            if nonmanifold:
                ax.add_collection3d(Line3DCollection([verts[list(e)] for e in nonmanifold], colors="blue", linewidths=2.0, zorder=4))
    elif args.particles:
        if normals is None:
            print(f"render.py: --particles needs normals in {args.input}", file=sys.stderr)
            return 1
        ln = np.linalg.norm(normals, axis=1)
        ln[ln == 0] = 1
        n = normals / ln[:, None]
        # a tangent frame per particle: u perpendicular to n, v = n x u
        helper = np.where(np.abs(n[:, :1]) < 0.9, np.array([[1.0, 0, 0]]), np.array([[0, 1.0, 0]]))
        u = np.cross(n, helper)
        u /= np.linalg.norm(u, axis=1)[:, None]
        v = np.cross(n, u)
        size = args.particle_size
        if size <= 0:
            d = np.sort(np.linalg.norm(verts[:, None, :] - verts[None, ::max(1, len(verts) // 400), :], axis=2), axis=0)
            size = 0.5 * float(np.median(d[1])) if len(verts) > 1 else 1.0
        if args.particles == "axes":
            for axis, colour in ((u, "tab:red"), (v, "tab:green"), (n, "tab:blue")):
                segs = np.stack([verts, verts + size * axis], axis=1)
                ax.add_collection3d(Line3DCollection(segs, colors=colour, linewidths=0.8))
        else:
            t = np.linspace(0, 2 * np.pi, 13)[:-1]
            discs = [p + size * (np.cos(t)[:, None] * a + np.sin(t)[:, None] * b) for p, a, b in zip(verts, u, v)]
            shade = np.abs(n @ eye)
            base = np.array([0.45, 0.65, 0.85])
            colors = np.clip(0.25 + 0.75 * shade[:, None], 0, 1) * base
            ax.add_collection3d(Poly3DCollection(discs, facecolors=colors, edgecolors=(0.1, 0.1, 0.1, 0.4), linewidths=0.2))
    else:
        if args.color == "normal" and normals is not None:
            ln = np.linalg.norm(normals, axis=1)
            ln[ln == 0] = 1
            colors = 0.1 + 0.85 * np.abs(normals / ln[:, None])
        elif args.color in ("height", "normal"):
            z = verts[:, 2]
            colors = plt.cm.viridis((z - z.min()) / max(np.ptp(z), 1e-300))
        else:
            colors = "tab:orange"
        size = args.point_size if args.point_size > 0 else float(np.clip(40000.0 / len(verts), 0.5, 12.0))
        ax.scatter(verts[:, 0], verts[:, 1], verts[:, 2], c=colors, s=size, depthshade=True, linewidths=0)

    lo, hi = verts.min(axis=0), verts.max(axis=0)
    c, r = (lo + hi) / 2, (hi - lo).max() / 2
    ax.set_xlim(c[0] - r, c[0] + r)
    ax.set_ylim(c[1] - r, c[1] + r)
    ax.set_zlim(c[2] - r, c[2] + r)
    ax.set_box_aspect((1, 1, 1), zoom=args.zoom)
    ax.set_axis_off()
    if args.title:
        ax.set_title(args.title)
    fig.tight_layout()
    fig.savefig(args.output)
    print(f"render.py: wrote {args.output}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
