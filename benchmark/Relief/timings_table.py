#!/usr/bin/python3
# Copyright (c) 2026 CGAL Relief contributors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Turns the JSON outputs of bench_extraction into the Markdown table of
reference_timings.md and a log-log plot of time against vertex count. Where a
benchmark was repeated, its median is taken.

    timings_table.py PLOT.png PEAK_KB TIMINGS.json [TIMINGS.json ...]
"""
import json
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

STAGES = ["s_smooth_normals", "s_reconstruct_base", "s_heights", "s_refine"]
REFERENCES = [("LaplacianLDLT", "LDLT of L"), ("FairKnownRegion", "PMP::fair, known region"),
              ("SmoothShapeStep", "PMP::smooth_shape, 1 step")]


def print_table(runs, sides, suffix):
    """One row per size of the benchmarks whose names end with `suffix`."""
    print("| vertices | extraction | smooth normals | base | heights | refine | LDLT of L | fair, known region "
          "| smooth_shape step | extraction / LDLT | extraction / fair | IoU | base error |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for side in sides:
        r = {k[:len(k) - len(suffix)]: v for k, v in runs[side].items() if suffix == "" or k.endswith(suffix)}
        if "Extraction" not in r:
            continue
        ext, b = r["Extraction"]
        row = ["{:,}".format(int(b["vertices"])), "%.3f s" % ext]
        row += ["%.3f s" % b[s] for s in STAGES]
        row += ["%.3f s" % r[k][0] if k in r else "-" for k, _ in REFERENCES]
        row += ["%.2fx" % (ext / r[k][0]) if k in r else "-" for k in ("LaplacianLDLT", "FairKnownRegion")]
        row += ["%.4f" % b["iou"] if "iou" in b else "-", "%.2f%%" % (100. * b["base_error"]) if "base_error" in b else "-"]
        print("| " + " | ".join(row) + " |")


def main():
    runs = {}
    medians = set()
    for path in sys.argv[3:]:
        for b in json.load(open(path))["benchmarks"]:
            median = b.get("run_type") == "aggregate"
            if median and b.get("aggregate_name") != "median":
                continue
            name, side = b["name"].split("/")[0][3:], int(b["name"].split("/")[1])
            if (side, name) in medians:
                continue
            if median:
                medians.add((side, name))
            seconds = b["real_time"] * {"s": 1., "ms": 1e-3, "us": 1e-6, "ns": 1e-9}[b["time_unit"]]
            runs.setdefault(side, {})[name] = (seconds, b)
    sides = sorted(runs)
    print_table(runs, sides, "")
    if len(sides) >= 2 and all("Extraction" in runs[s] for s in sides[-2:]):
        a, b = (runs[s]["Extraction"][0] for s in sides[-2:])
        print("\nGrowth of the extraction from %s to %s vertices: %.2fx" %
              tuple(["{:,}".format(int(runs[s]["Extraction"][1]["vertices"])) for s in sides[-2:]] + [b / a]))
    print("\nPeak resident memory of the extraction run at the largest size: %.0f MB" % (int(sys.argv[2]) / 1024.))
    curved = [s for s in sides if "ExtractionSphere" in runs[s]]
    if curved:
        print("\nThe same disc on a patch of a sphere (its normals vary around the relief, so the normal fills solve "
              "their systems; over the plane they are the background's normal and need none):\n")
        print_table(runs, curved, "Sphere")

    plt.figure(figsize=(6.4, 4.2))
    for key, label in [("Extraction", "extraction (whole pipeline)")] + REFERENCES:
        xs = [runs[s][key][1]["vertices"] for s in sides if key in runs[s]]
        ys = [runs[s][key][0] for s in sides if key in runs[s]]
        plt.loglog(xs, ys, marker="o", label=label)
    plt.xlabel("vertices")
    plt.ylabel("seconds")
    plt.grid(True, which="both", alpha=0.3)
    plt.legend()
    plt.tight_layout()
    plt.savefig(sys.argv[1], dpi=110)


if __name__ == "__main__":
    main()
