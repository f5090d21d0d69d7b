#!/usr/bin/python3
"""Render how edits stretch a relief: every relief triangle of each edited mesh
coloured by the mean length ratio after/before of its edges, seen from above.

    render_edge_stretch.py BEFORE.off LABELS.txt PICTURE.png \
        --edit AFTER.off CORRESPONDENCE.txt TITLE [--edit ...] [--range R]

LABELS: one 1/0 per BEFORE vertex (`relief extract --labels`); CORRESPONDENCE:
`relief rotate ... --correspondence`. The colour scale is 1 - R to 1 + R (R 0.05
by default); background triangles are grey.
Needs python3-matplotlib and python3-numpy (Debian packages).
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402

from render_edit import read_off  # noqa: E402  (beside this script)
from render_relief import view_axes  # noqa: E402


def stretch(before, after, faces, source, relief):
    """Per face of AFTER: the mean after/before ratio of its three edges when all
    three vertices come from relief vertices of BEFORE, NaN otherwise."""
    src = source[faces]
    known = (src >= 0).all(axis=1)
    on_relief = np.zeros(len(faces), dtype=bool)
    on_relief[known] = relief[src[known]].all(axis=1)
    ratio = np.full(len(faces), np.nan)
    f, s = faces[on_relief], src[on_relief]
    total = np.zeros(len(f))
    for a, b in ((0, 1), (1, 2), (2, 0)):
        now = np.linalg.norm(after[f[:, a]] - after[f[:, b]], axis=1)
        rest = np.linalg.norm(before[s[:, a]] - before[s[:, b]], axis=1)
        total += now / rest
    ratio[on_relief] = total / 3.0
    return ratio


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("before")
    ap.add_argument("labels")
    ap.add_argument("png")
    ap.add_argument("--edit", nargs=3, action="append", required=True, metavar=("AFTER", "CORRESPONDENCE", "TITLE"))
    ap.add_argument("--range", type=float, default=0.05)
    args = ap.parse_args()
    before, fb = read_off(args.before)
    relief = np.loadtxt(args.labels, dtype=int) == 1
    axes = view_axes(before, fb)
    u, v, _ = axes
    fig, ax = plt.subplots(1, len(args.edit), figsize=(6 * len(args.edit), 6), squeeze=False)
    for k, (after_path, correspondence, title) in enumerate(args.edit):
        after, fa = read_off(after_path)
        source = np.loadtxt(correspondence, dtype=int)
        ratio = stretch(before, after, fa, source, relief)
        tri = mtri.Triangulation(after @ u, after @ v, fa)
        a = ax[0][k]
        a.tripcolor(tri, facecolors=np.zeros(len(fa)), cmap="gray", vmin=-1.0, vmax=2.0)
        shown = ~np.isnan(ratio)
        picture = a.tripcolor(mtri.Triangulation(after @ u, after @ v, fa[shown]), facecolors=ratio[shown],
                              cmap="coolwarm", vmin=1.0 - args.range, vmax=1.0 + args.range)
        values = ratio[shown]
        a.set_title(f"{title}\nrelief triangles, mean edge ratio: SD {values.std() / values.mean():.4f}")
        a.set_aspect("equal")
        a.set_axis_off()
        fig.colorbar(picture, ax=a, shrink=0.7, label="edge length after / before")
    fig.tight_layout()
    fig.savefig(args.png, dpi=100)


if __name__ == "__main__":
    main()
