#!/usr/bin/env python3
"""Turns raster_bench's JSON output into the docs/BENCHMARKS.md table of medians.

Usage:
  ./build/bench/raster_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
      --benchmark_out=raster.json --benchmark_out_format=json
  python3 bench/raster_table.py raster.json

Prints one row per scene and shading mode: median ms per frame and triangles/s at 1 and 2 threads,
and the 1 -> 2 thread speed-up (ratio of the medians).
"""
import json
import sys


def medians(path):
    with open(path) as f:
        data = json.load(f)
    out = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        # e.g. "sphere1M_1920x1080/phong/threads:2/real_time_median"
        scene, mode, threads = b["run_name"].split("/")[:3]
        out[(scene, mode, int(threads.split(":")[1]))] = (b["real_time"], b["tri/s"])
    return data.get("context", {}), out


def rate(r):
    """Triangles per second with an SI prefix: 1.98M, 300."""
    for scale, prefix in ((1e9, "G"), (1e6, "M"), (1e3, "k")):
        if r >= scale:
            return f"{r / scale:.2f}{prefix}"
    return f"{r:.0f}"


def main():
    context, m = medians(sys.argv[1])
    print(f"<!-- {context.get('date', '')}, load average {context.get('load_avg', '')} -->")
    print("| scene | shading | 1 thread ms | 1 thread tri/s | 2 threads ms | 2 threads tri/s | 1→2 speed-up |")
    print("|---|---|---:|---:|---:|---:|---:|")
    scenes = sorted({k[0] for k in m})
    for scene in scenes:
        for mode in ("flat", "gouraud", "phong"):
            if (scene, mode, 1) not in m or (scene, mode, 2) not in m:
                continue
            t1, r1 = m[(scene, mode, 1)]
            t2, r2 = m[(scene, mode, 2)]
            print(f"| {scene} | {mode} | {t1:.1f} | {rate(r1)} | {t2:.1f} | {rate(r2)} | {t1 / t2:.2f}× |")


if __name__ == "__main__":
    main()
