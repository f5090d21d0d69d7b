#!/usr/bin/python3
"""Render a relief edit: the mesh before and after, shaded, seen from above.

    render_edit.py BEFORE.off AFTER.off PICTURE.png [--title TEXT] [--edges]

Faces are shaded by a light from the upper left; with --edges the triangles are
drawn, to show the seam where the moved relief meets the background.
Needs python3-matplotlib and python3-numpy (Debian packages).
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402

from render_relief import view_axes  # noqa: E402  (beside this script)


def read_off(path):
    with open(path, "r", encoding="ascii") as f:
        words = f.read().split()
    if not words or words[0] != "OFF":
        sys.exit(f"{path}: not an OFF file")
    nv, nf = int(words[1]), int(words[2])
    pos = 4
    xyz = np.array(words[pos:pos + 3 * nv], dtype=float).reshape(nv, 3)
    pos += 3 * nv
    faces = []
    for _ in range(nf):
        k = int(words[pos])
        faces.append([int(w) for w in words[pos + 1:pos + 1 + k]])
        pos += 1 + k
    return xyz, np.array(faces, dtype=int)


def shade(ax, xyz, faces, axes, edges):
    u, v, n = axes
    fn = np.cross(xyz[faces[:, 1]] - xyz[faces[:, 0]], xyz[faces[:, 2]] - xyz[faces[:, 0]])
    fn /= np.linalg.norm(fn, axis=1)[:, None] + 1e-300
    light = -0.5 * u + 0.5 * v + 0.7 * n
    light /= np.linalg.norm(light)
    tri = mtri.Triangulation(xyz @ u, xyz @ v, faces)
    ax.tripcolor(tri, facecolors=np.clip(fn @ light, 0.0, 1.0), cmap="gray", vmin=0.0, vmax=1.0,
                 edgecolors="k" if edges else "none", linewidth=0.1)
    ax.set_aspect("equal")
    ax.set_axis_off()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("before")
    ap.add_argument("after")
    ap.add_argument("png")
    ap.add_argument("--title", default="")
    ap.add_argument("--edges", action="store_true")
    args = ap.parse_args()
    before, fb = read_off(args.before)
    after, fa = read_off(args.after)
    axes = view_axes(before, fb)
    fig, ax = plt.subplots(1, 2, figsize=(12, 6))
    shade(ax[0], before, fb, axes, args.edges)
    ax[0].set_title(f"before: {len(before)} vertices")
    shade(ax[1], after, fa, axes, args.edges)
    ax[1].set_title(f"after: {len(after)} vertices")
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(args.png, dpi=100)


if __name__ == "__main__":
    main()
