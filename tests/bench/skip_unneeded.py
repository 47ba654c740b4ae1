#!/usr/bin/env python3
"""What a scene doesn't need costs nothing: a benchmark.

Each case renders a pair of scenes with `reyes --threads 1`: one without the
feature and one with something the image does not need (50 opaque layers
hidden behind the first, primitives outside the view, lights that reach
nothing), or, where the feature is one a scene may ask for (depth output,
transparency), the scene with and without it, to show what skipping it saves.
Runs alternate between the two scenes and the median of each is compared, so
load on the machine affects both alike. Time is the whole process on one
pinned core (taskset), wall with CPU beside it: parsing what the image does
not need counts too. The in-process render time (parse and image write
excluded) is kept as detail.

Writes out/bench/skip_unneeded.json and out/bench/skip_unneeded.md.

    python3 tests/bench/skip_unneeded.py [--runs 5] [--build build]
"""
import argparse
import json
import os
import random
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import process_timing  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

HEADER = """Format 640 480 1
PixelSamples 4 4
ShadingRate 1
Projection "perspective" "fov" [45]
Display "skip.exr" "openexr" "{mode}"
Translate 0 0 10
WorldBegin
LightSource "ambientlight" 1 "intensity" [0.2]
LightSource "distantlight" 2 "intensity" [1.0] "from" [-1 1 -1] "to" [0 0 0]
"""


def spheres(count, seed, spread, z0, z1, opacity=None):
    rng = random.Random(seed)
    out = []
    for _ in range(count):
        x, y = rng.uniform(-spread, spread), rng.uniform(-spread * 0.75, spread * 0.75)
        z, r = rng.uniform(z0, z1), rng.uniform(0.2, 0.6)
        c = [round(rng.uniform(0.2, 0.9), 3) for _ in range(3)]
        out.append("AttributeBegin\n")
        out.append(f"Color [{c[0]} {c[1]} {c[2]}]\n")
        if opacity is not None:
            out.append(f"Opacity [{opacity} {opacity} {opacity}]\n")
        out.append('Surface "plastic"\n')
        out.append(f"Translate {x:.3f} {y:.3f} {z:.3f}\nSphere {r:.3f} {-r:.3f} {r:.3f} 360\nAttributeEnd\n")
    return "".join(out)


def layers(count):
    # Full-screen opaque squares, listed back to front (the worst order for a
    # painter): only the nearest, z = 0, is visible.
    out = []
    for k in reversed(range(count)):
        z, s, g = 0.2 * k, 6 + 0.2 * k, 0.3 + 0.6 * k / max(1, count - 1)
        out.append(f'AttributeBegin\nColor [{g:.3f} 0.5 0.4]\nSurface "matte"\n'
                   f"Polygon \"P\" [{-s} {-s} {z} {s} {-s} {z} {s} {s} {z} {-s} {s} {z}]\nAttributeEnd\n")
    return "".join(out)


def scene(body, mode="rgba", lights=""):
    return HEADER.format(mode=mode) + lights + body + "WorldEnd\n"


UNREACHABLE_SPOTS = "".join(
    # Aimed away from the scene (towards the camera's back, +z is into the screen).
    f'LightSource "spotlight" {10 + k} "intensity" [50] "from" [{k - 4} 3 -12] "to" [{k - 4} 3 -20] '
    f'"coneangle" [0.3]\n' for k in range(8))

# (name, what is skipped, scene without, scene with, kind)
#   kind "free": the second scene adds only what the image does not need; its
#   cost should be zero within noise.  kind "saving": the second scene asks
#   for the feature; the ratio is what not asking saves.
CASES = [
    ("occlusion", "50 full-screen opaque layers behind the first (culled before dicing)",
     scene(layers(1)), scene(layers(50)), "free"),
    ("off-screen", "20000 spheres outside the view (culled at their bounds)",
     scene(spheres(300, 1, 4, -2, 6)), scene(spheres(300, 1, 4, -2, 6) + spheres(20000, 2, 4, -30, -20)), "free"),
    ("lights", "8 spotlights aimed away from everything (left out of every grid's shading)",
     scene(spheres(300, 1, 4, -2, 6)), scene(spheres(300, 1, 4, -2, 6), lights=UNREACHABLE_SPOTS), "free"),
    ("depth output", "no Display asks for z: no depth per sample or pixel is kept",
     scene(spheres(300, 1, 4, -2, 6)), scene(spheres(300, 1, 4, -2, 6), mode="rgbaz"), "saving"),
    ("visible-point lists", "opaque samples keep only the nearest point (the opaque fast path)",
     scene(spheres(300, 1, 4, -2, 6)), scene(spheres(300, 1, 4, -2, 6, opacity=0.999)), "saving"),
]


def render(reyes, text, work, tag):
    rib = os.path.join(work, tag + ".rib")
    with open(rib, "w") as f:
        f.write(text)
    stats = os.path.join(work, tag + ".json")
    t = process_timing.run([reyes, rib, "-o", os.path.join(work, tag + ".exr"), "--threads", "1", "--stats", stats,
                            "--quiet"])
    with open(stats) as f:
        s = json.load(f)
    render_seconds = sum(fr["seconds"] - fr["write_seconds"] for fr in s["frames"])
    return {"wall": t.wall, "cpu": t.cpu, "render": render_seconds, "parse": s["parse_seconds"],
            "totals": s["totals"]}


def instructions(reyes, text, work, tag):
    """Instructions executed by the whole run (callgrind): immune to load."""
    rib = os.path.join(work, tag + ".rib")
    with open(rib, "w") as f:
        f.write(text)
    run = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + os.path.join(work, tag + ".cg"),
                          reyes, rib, "-o", os.path.join(work, tag + ".exr"), "--threads", "1", "--quiet"],
                         capture_output=True, text=True, check=True)
    m = re.search(r"refs:\s+([\d,]+)", run.stderr)
    return int(m.group(1).replace(",", "")) if m else None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "bench"))
    parser.add_argument("--no-instructions", action="store_true", help="skip the callgrind instruction counts")
    args = parser.parse_args()
    count_instructions = not args.no_instructions and shutil.which("valgrind") is not None
    reyes = os.path.join(args.build, "bin", "reyes")
    os.makedirs(args.out, exist_ok=True)
    load = os.getloadavg()[0]
    results = []
    with tempfile.TemporaryDirectory() as work:
        for name, what, without, with_, kind in CASES:
            a, b = [], []
            for k in range(args.runs):  # alternate, so load drifts hit both
                a.append(render(reyes, without, work, "a"))
                b.append(render(reyes, with_, work, "b"))
            wa = statistics.median(r["wall"] for r in a)
            wb = statistics.median(r["wall"] for r in b)
            ca = statistics.median(r["cpu"] for r in a)
            cb = statistics.median(r["cpu"] for r in b)
            ra = statistics.median(r["render"] for r in a)
            rb = statistics.median(r["render"] for r in b)
            pa = statistics.median(r["parse"] for r in a)
            pb = statistics.median(r["parse"] for r in b)
            ta, tb = a[0]["totals"], b[0]["totals"]
            ia = instructions(reyes, without, work, "ia") if count_instructions else None
            ib = instructions(reyes, with_, work, "ib") if count_instructions else None
            results.append({
                "case": name, "skipped": what, "kind": kind, "wall_seconds_without": wa, "wall_seconds_with": wb,
                "ratio": wb / wa, "cpu_seconds_without": ca, "cpu_seconds_with": cb, "render_seconds_without": ra,
                "render_seconds_with": rb, "render_ratio": rb / ra, "parse_seconds_without": pa,
                "parse_seconds_with": pb, "micropolygons_without": ta["micropolygons"],
                "micropolygons_with": tb["micropolygons"], "culled_with": tb["culled"],
                "occlusion_culled_with": tb["occlusion_culled"], "grids_with": tb["grids"],
                "instructions_without": ia, "instructions_with": ib,
                "instruction_ratio": ib / ia if ia and ib else None})
            r = results[-1]
            ir = f"{r['instruction_ratio']:.3f}" if r["instruction_ratio"] else "n/a"
            print(f"{name:22s} {wa:7.3f} s -> {wb:7.3f} s  ratio {r['ratio']:.3f}  instructions {ir}  "
                  f"micropolygons {r['micropolygons_without']} -> {r['micropolygons_with']}", flush=True)

    with open(os.path.join(args.out, "skip_unneeded.json"), "w") as f:
        json.dump({"runs": args.runs, "load_average_at_start": load, "cases": results}, f, indent=2)
    lines = [
        "# What a scene doesn't need costs nothing",
        "",
        f"`python3 tests/bench/skip_unneeded.py --runs {args.runs}`: `reyes --threads 1`, 640x480, "
        f"PixelSamples 4 4, ShadingRate 1; the whole process on one core (`taskset`), median of "
        f"{args.runs} alternating runs: wall (CPU beside it). Load average at start: {load:.2f}.",
        "",
        "| case | what is skipped | without (s) | with (s) | with / without | CPU without / with (s) | "
        "render only, with / without | instructions with / without | micropolygons without → with |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        lines.append(f"| {r['case']} | {r['skipped']} | {r['wall_seconds_without']:.3f} | "
                     f"{r['wall_seconds_with']:.3f} | {r['ratio']:.3f} | "
                     f"{r['cpu_seconds_without']:.3f} / {r['cpu_seconds_with']:.3f} | {r['render_ratio']:.3f} | "
                     f"{(format(r['instruction_ratio'], '.3f') if r['instruction_ratio'] else 'n/a')} | "
                     f"{r['micropolygons_without']} → {r['micropolygons_with']} |")
    lines += [
        "",
        "Render only: the in-process render time (parse and image write excluded), as detail. "
        "Instructions: the whole run (start-up, parse, render, write) under callgrind, once per "
        "scene; unlike wall time they do not move with the machine's load.",
        "",
        "Rows whose second scene adds only what the image does not need (occlusion, off-screen, "
        "lights) should cost nothing: a ratio of 1 within noise (the goal for 50 hidden layers: "
        "within 5 %). For depth output and visible-point lists the second scene asks for the "
        "feature, and the ratio is what a scene that doesn't ask saves.",
        "",
        "Not measured: motion blur and depth of field are not implemented yet, so no scene can ask "
        "for them; every sample carries a constant time and lens position and no code reads them.",
    ]
    with open(os.path.join(args.out, "skip_unneeded.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("wrote", os.path.join(args.out, "skip_unneeded.md"))


if __name__ == "__main__":
    main()
