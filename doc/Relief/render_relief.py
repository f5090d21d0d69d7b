#!/usr/bin/python3
"""Render the result of `relief extract -o OUT.ply` to a PNG.

    render_relief.py OUT.ply PICTURE.png [--title TEXT]

Left: the labels (relief in red, background in grey) seen from above the
mean normal; right: the signed height over the base surface. A closed
surface, whose normals cancel out, is seen from a corner of its bounding box,
its faces turned away from the viewer left out.
Needs python3-matplotlib and python3-numpy (Debian packages).
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402


def read_relief_ply(path):
    with open(path, "r", encoding="ascii") as f:
        if f.readline().strip() != "ply":
            sys.exit(f"{path}: not a PLY file")
        nv = nf = 0
        props = []
        element = None
        for line in f:
            words = line.split()
            if words[:1] == ["element"]:
                element = words[1]
                if element == "vertex":
                    nv = int(words[2])
                elif element == "face":
                    nf = int(words[2])
            elif words[:1] == ["property"] and element == "vertex":
                props.append(words[-1])
            elif words[:1] == ["end_header"]:
                break
        if "height" not in props or "label" not in props:
            sys.exit(f"{path}: expected the 'height' and 'label' properties written by 'relief extract -o'")
        verts = np.array([f.readline().split() for _ in range(nv)], dtype=float)
        faces = np.array([f.readline().split()[1:4] for _ in range(nf)], dtype=int)
    col = {name: i for i, name in enumerate(props)}
    xyz = verts[:, [col["x"], col["y"], col["z"]]]
    return xyz, faces, verts[:, col["height"]], verts[:, col["label"]].astype(int)


def face_normals(xyz, faces):
    """Area-weighted (unnormalised) normal of every face."""
    return np.cross(xyz[faces[:, 1]] - xyz[faces[:, 0]], xyz[faces[:, 2]] - xyz[faces[:, 0]])


def normals_cancel_out(normals):
    """True for a closed surface: its face normals sum to almost nothing."""
    return np.linalg.norm(normals.sum(axis=0)) < 0.05 * np.linalg.norm(normals, axis=1).sum()


def view_axes(xyz, faces, normals=None):
    """Two axes orthogonal to the view direction, and that direction: the
    area-weighted mean normal, or a bounding-box diagonal when the normals
    cancel out (a closed surface). `normals`: the faces' own, when known."""
    if normals is None:
        normals = face_normals(xyz, faces)
    n = normals.sum(axis=0)
    if normals_cancel_out(normals):
        n = np.array([1.0, 0.8, 0.6])
    n /= np.linalg.norm(n)
    a = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(n, a)
    u /= np.linalg.norm(u)
    return u, np.cross(n, u), n


def view_frame(xyz, faces):
    """The vertices seen along the view direction, and the faces that face it
    (all of them on an open surface), farthest first."""
    normals = face_normals(xyz, faces)
    u, v, n = view_axes(xyz, faces, normals)
    if normals_cancel_out(normals):
        faces = faces[normals @ n > 0.0]
        # far faces first, so that the near ones are drawn over them
        faces = faces[np.argsort((xyz[faces] @ n).mean(axis=1))]
    return xyz @ u, xyz @ v, faces


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ply")
    ap.add_argument("png")
    ap.add_argument("--title", default="")
    args = ap.parse_args()
    xyz, faces, height, label = read_relief_ply(args.ply)
    x, y, faces = view_frame(xyz, faces)
    tri = mtri.Triangulation(x, y, faces)
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.6))
    face_label = label[faces].min(axis=1)
    axes[0].tripcolor(tri, facecolors=face_label, cmap=matplotlib.colors.ListedColormap(["#b4b4b4", "#d7301f"]),
                      vmin=0, vmax=1, edgecolors="none")
    axes[0].set_title(f"labels: {int(label.sum())} of {len(label)} vertices relief")
    lim = np.abs(height).max() or 1.0
    im = axes[1].tripcolor(tri, height, cmap="RdBu_r", vmin=-lim, vmax=lim, shading="gouraud")
    axes[1].set_title("height over the base surface")
    fig.colorbar(im, ax=axes[1], shrink=0.8)
    for ax in axes:
        ax.set_aspect("equal")
        ax.set_axis_off()
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    fig.savefig(args.png, dpi=90)


if __name__ == "__main__":
    main()
