#!/usr/bin/env python3
"""Summarises hatch-viewer --stats-trace CSV files (docs/viewer.md, "What the trace showed").

For each file: the median GPU time of the frames without a re-bake (after the first 3), the
re-bake frames with both timestamps, how many had a GPU time over 2x that median, how many of
those had a render alone (GPU time less the slice's) over 2x and over 1.6x, the slice's share
of the median (median, p95, max), and each TAM level's median cost per sub-step (slices of more
than 2 sub-steps, at the level the job reported when the slice was recorded).

    python3 docs/figures/viewer/trace_summary.py T1.csv [T2.csv ...]
"""
import csv
import statistics
import sys


def number(text):
    return float(text) if text else None


def summarise(path):
    rows = list(csv.DictReader(open(path)))
    idle = [number(r["gpu_ms"]) for r in rows
            if r["rebaking"] == "0" and r["gpu_ms"] and int(r["frame"]) > 3]
    if not idle:
        return f"{path}: no frames without a re-bake"
    median = statistics.median(idle)
    baking = [r for r in rows if r["rebaking"] == "1" and r["gpu_ms"] and r["slice_gpu_ms"]]
    if not baking:
        return f"{path}: no timed re-bake frames"
    gpu = lambda r: number(r["gpu_ms"])
    render = lambda r: gpu(r) - number(r["slice_gpu_ms"])
    over = [r for r in baking if gpu(r) > 2 * median]
    shares = sorted(number(r["slice_gpu_ms"]) / median for r in baking)
    per_level = {}
    for r in baking:
        if r["slice_sub_steps"] and int(r["slice_sub_steps"]) > 2:
            per_level.setdefault(r["tam_level"], []).append(
                number(r["slice_gpu_ms"]) / int(r["slice_sub_steps"]))
    levels = ", ".join(f"level {k} {statistics.median(v):.2f} ms ({len(v)})"
                       for k, v in sorted(per_level.items()))
    return (f"{path}: median gpu without {median:.1f} ms; {len(baking)} timed re-bake frames, "
            f"{len(over)} over 2x (render alone over 2x: "
            f"{sum(render(r) > 2 * median for r in over)}, over 1.6x: "
            f"{sum(render(r) > 1.6 * median for r in over)}); slice share median "
            f"{statistics.median(shares):.2f}, p95 {shares[int(0.95 * len(shares))]:.2f}, "
            f"max {shares[-1]:.2f}; per sub-step: {levels}")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    for name in sys.argv[1:]:
        print(summarise(name))
