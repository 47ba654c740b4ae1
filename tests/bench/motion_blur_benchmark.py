#!/usr/bin/env python3
"""Motion blur and depth of field cost, on the sphere benchmark.

Renders scenes/bench/spheres4000.rib (1280x720, PixelSamples 4 4) three ways
with `reyes --threads 1`, the whole process pinned to one core (taskset):
  static   the scene as it is;
  moving   every sphere moving 20 pixels to the right during the shutter
           (MotionBegin [0 1] around its Translate, Shutter 0 1);
  defocus  the static scene through a lens (DepthOfField 8 1 30: a 1/16 unit
           lens radius focused on the middle of the field).
With --baseline DIR (another build's bin/, say main's) it also renders the
static scene with that binary, alternating with this one's in the same run,
so that the two are compared under the same load. Medians of --runs, of
wall time and of CPU time (steadier than wall time on a shared machine),
and the median of each round's moving/static ratio.

    python3 tests/bench/motion_blur_benchmark.py [--runs 3] [--build build] [--baseline /path/to/main/build/bin]

The target (issue 11): moving within 2x of static; static no slower than the
baseline.
"""
import argparse
import math
import os
import re
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import process_timing  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BLUR_PIXELS = 20.0
# The scene's camera: fov 40 over the frame's 720 rows (the shorter side),
# and Translate 0 0 30 before WorldBegin.
PIXELS_PER_UNIT_AT_DEPTH_1 = 360.0 / math.tan(math.radians(20.0))
CAMERA_Z = 30.0

TRANSLATE = re.compile(r"^Translate (\S+) (\S+) (\S+)$", re.M)


def moving(scene):
    """Every sphere's Translate becomes a motion block 20 pixels long."""
    def blur(m):
        x, y, z = (float(v) for v in m.groups())
        dx = BLUR_PIXELS * (z + CAMERA_Z) / PIXELS_PER_UNIT_AT_DEPTH_1
        return f"MotionBegin [0 1]\nTranslate {x:.4f} {y} {z}\nTranslate {x + dx:.4f} {y} {z}\nMotionEnd"

    head, world = scene.split("WorldBegin\n", 1)
    return "Shutter 0 1\n" + head + "WorldBegin\n" + TRANSLATE.sub(blur, world)


def defocused(scene):
    return "DepthOfField 8 1 30\n" + scene


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--baseline", help="another build's bin/ directory, to time the static scene against")
    args = parser.parse_args()
    reyes = os.path.join(args.build, "bin", "reyes")
    with open(os.path.join(ROOT, "scenes", "bench", "spheres4000.rib")) as f:
        scene = f.read()
    variants = {"static": (reyes, scene), "moving": (reyes, moving(scene)), "defocus": (reyes, defocused(scene))}
    if args.baseline:
        variants["static (baseline)"] = (os.path.join(args.baseline, "reyes"), scene)
    times = {name: [] for name in variants}
    cpu = {name: [] for name in variants}
    with tempfile.TemporaryDirectory() as work:
        for name, (_, text) in variants.items():
            with open(os.path.join(work, name.split()[0] + ".rib"), "w") as f:
                f.write(text)
        for run in range(args.runs):  # alternating, so load changes hit every variant alike
            for name, (binary, _) in variants.items():
                rib = os.path.join(work, name.split()[0] + ".rib")
                out = os.path.join(work, f"{name.split()[0]}{run}.exr")
                t = process_timing.run([binary, rib, "-o", out, "--threads", "1", "--quiet"])
                times[name].append(t.wall)
                cpu[name].append(t.cpu)
                print(f"run {run}: {name:18s} {t.wall:7.3f} s  (CPU {t.cpu:.3f} s)", flush=True)
    median = {name: statistics.median(v) for name, v in times.items()}
    median_cpu = {name: statistics.median(v) for name, v in cpu.items()}
    print()
    print(f"{'scene':18s} {'median s':>9s} {'CPU s':>7s}  runs")
    for name, m in median.items():
        print(f"{name:18s} {m:9.3f} {median_cpu[name]:7.3f}  " + " ".join(f"{t:.3f}" for t in times[name]))
    print()
    for label, med in (("wall", median), ("CPU", median_cpu)):
        print(f"{label:4s} moving / static:   {med['moving'] / med['static']:.2f}x (target: within 2x)")
        print(f"{label:4s} defocus / static:  {med['defocus'] / med['static']:.2f}x")
        if args.baseline:
            print(f"{label:4s} static / baseline: {med['static'] / med['static (baseline)']:.3f}x (target: not slower)")
    # Each round's moving frame against the static frame just before it: the
    # host's speed drifts between rounds more than within one.
    paired = [m / s for m, s in zip(cpu["moving"], cpu["static"])]
    print(f"CPU  moving / static, round by round: median {statistics.median(paired):.2f}x  (" +
          " ".join(f"{r:.2f}" for r in paired) + ")")


if __name__ == "__main__":
    main()
