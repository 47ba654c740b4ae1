#!/usr/bin/env python3
"""Single-process render benchmark.

Renders the sphere benchmark scene (scenes/bench/spheres4000.rib: 4000 matte
and plastic spheres, 1280x720, PixelSamples 4 4, ShadingRate 1) with
`reyes --threads 1`, several times, and reports the median wall time of the
whole process on one pinned core (taskset: start-up, parse, render and the
image write all count), with its CPU time beside it, against the peers'
figures on this kind of machine (openRender 3.7 s, Aqsis 6.3 s). The
in-process figures of --stats (phase times, the write's tail) are kept as
detail. It also renders the scene at 4x and 16x the pixel count to show that
peak memory grows only by the image buffers, not by the work in flight.

Writes out/bench/render_benchmark.json and out/bench/render_benchmark.md.

    python3 tests/bench/render_benchmark.py [--runs N] [--build build]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import process_timing  # noqa: E402

PEERS = {"openRender": 3.7, "Aqsis": 6.3}
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def render(reyes, scene_text, threads, workdir, tag):
    rib = os.path.join(workdir, tag + ".rib")
    with open(rib, "w") as f:
        f.write(scene_text)
    stats = os.path.join(workdir, tag + ".json")
    out = os.path.join(workdir, tag + ".exr")
    t = process_timing.run([reyes, rib, "-o", out, "--threads", str(threads), "--stats", stats, "--quiet"])
    with open(stats) as f:
        report = json.load(f)
    # The whole process on one core: what the user waits for.
    report["command_seconds"], report["command_cpu_seconds"] = t.wall, t.cpu
    return report


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "bench"))
    args = parser.parse_args()
    reyes = os.path.join(args.build, "bin", "reyes")
    with open(os.path.join(ROOT, "scenes", "bench", "spheres4000.rib")) as f:
        scene = f.read()
    os.makedirs(args.out, exist_ok=True)

    with tempfile.TemporaryDirectory() as work:
        runs = [render(reyes, scene, 1, work, f"run{k}") for k in range(args.runs)]
        walls = [r["command_seconds"] for r in runs]
        median = statistics.median(walls)
        cpu = statistics.median(r["command_cpu_seconds"] for r in runs)
        in_process = statistics.median(r["wall_seconds"] for r in runs)
        # Without what is left of writing the EXR after the last bucket.
        render_only = statistics.median(r["wall_seconds"] - sum(f["write_seconds"] for f in r["frames"]) for r in runs)
        base = runs[0]
        sizes = []
        for scale, (w, h) in (("1x", (1280, 720)), ("4x", (2560, 1440)), ("16x", (5120, 2880))):
            s = render(reyes, scene.replace("Format 1280 720 1", f"Format {w} {h} 1"), 1, work, "mem" + scale)
            # The film streams rows to the file: memory should follow the work in
            # flight (buckets, split trees), not the pixel count.
            sizes.append({"resolution": f"{w}x{h}", "pixels": w * h, "peak_memory_mib": s["peak_memory_bytes"] / 2**20,
                          "wall_seconds": s["command_seconds"], "cpu_seconds": s["command_cpu_seconds"]})

    t = base["totals"]
    report = {
        "scene": "scenes/bench/spheres4000.rib",
        "threads": 1,
        "timing": "whole process on one pinned core (taskset), median",
        "runs_wall_seconds": walls,
        "median_wall_seconds": median,
        "median_cpu_seconds": cpu,
        "median_in_process_wall_seconds": in_process,
        "median_render_seconds_without_output": render_only,
        "peak_memory_mib": base["peak_memory_bytes"] / 2**20,
        "micropolygons": t["micropolygons"],
        "grids": t["grids"],
        "phase_seconds": t["phase_seconds"],
        "peers_seconds": PEERS,
        "speedup_vs_peers": {k: v / median for k, v in PEERS.items()},
        "goal": "at most half of openRender's time: <= %.2f s" % (PEERS["openRender"] / 2),
        "goal_met": median <= PEERS["openRender"] / 2,
        "memory_by_resolution": sizes,
    }
    with open(os.path.join(args.out, "render_benchmark.json"), "w") as f:
        json.dump(report, f, indent=2)
    lines = [
        "# Render benchmark: 4000 spheres, 1280x720, PixelSamples 4 4, ShadingRate 1, one thread",
        "",
        f"`reyes --threads 1`, the whole process on one core (`taskset`), median of {len(walls)} runs.",
        "",
        "| renderer | wall time (s) | CPU time (s) | relative |",
        "|---|---|---|---|",
        f"| NetReyes, whole process on one core | {median:.2f} | {cpu:.2f} | 1.00 |",
        f"| NetReyes, in-process wall_seconds (detail) | {in_process:.2f} | | |",
        f"| NetReyes, in-process, without the EXR's tail after the last bucket (detail) | {render_only:.2f} | | |",
    ]
    for name, secs in PEERS.items():
        lines.append(f"| {name} (quoted) | {secs:.2f} | | {secs / median:.2f}x slower |")
    lines += ["", f"Goal: at most {PEERS['openRender'] / 2:.2f} s for the whole process on one core: "
              f"{'met' if report['goal_met'] else 'NOT met'}.",
              f"Micropolygons: {t['micropolygons']}, grids: {t['grids']}, peak memory {report['peak_memory_mib']:.0f} MiB.",
              "", "Phase times (s): " + ", ".join(f"{k} {v:.2f}" for k, v in t["phase_seconds"].items()),
              "", "One run at each resolution, whole process on one core:", "",
              "| resolution | pixels | peak memory (MiB) | wall (s) | CPU (s) |", "|---|---|---|---|---|"]
    for s in sizes:
        lines.append(f"| {s['resolution']} | {s['pixels']} | {s['peak_memory_mib']:.0f} | {s['wall_seconds']:.2f} | "
                     f"{s['cpu_seconds']:.2f} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "render_benchmark.md"), "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    sys.exit(main())
