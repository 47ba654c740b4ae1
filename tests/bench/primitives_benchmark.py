#!/usr/bin/env python3
"""Points, hair and subdivision surfaces at scale: time and peak memory.

Renders, with `reyes --threads 1` pinned to one core (the whole process:
parse, render, image write), a field of N camera-facing points
(N = 10^4, 10^5, 10^6 by default), a head of H cubic hairs (Bezier, 4
control points each, H = 10^4 and 10^5) and a lumpy Catmull-Clark "cube
sphere" of F faces (F = 10^4 and 10^5: a character-sized mesh, with the
eight extraordinary vertices of its cube), each at two image sizes, and
prints wall time, CPU time and peak resident memory (/usr/bin/time's
maximum resident set size) for each, with the cost per primitive.

Writes out/bench/primitives_benchmark.md.

    python3 tests/bench/primitives_benchmark.py [--build build] [--points 10000,100000,1000000]
        [--hairs 10000,100000] [--faces 10000,100000] [--sizes 320x240,640x480]
"""
import math
import argparse
import os
import random
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import process_timing  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def header(width, height):
    return (f'Format {width} {height} 1\nPixelSamples 4 4\nShadingRate 1\n'
            'Projection "perspective" "fov" [40]\nTranslate 0 0 8\nWorldBegin\n'
            'LightSource "ambientlight" 1 "intensity" [0.3]\n'
            'LightSource "distantlight" 2 "from" [-1 1 -1] "to" [0 0 0]\n'
            'Surface "matte"\n')


def points_scene(count, width, height, seed=1):
    rng = random.Random(seed)
    coords = []
    for _ in range(count):
        coords.append(f"{rng.uniform(-3, 3):.4f} {rng.uniform(-2.2, 2.2):.4f} {rng.uniform(-1, 1):.4f}")
    return (header(width, height) + 'Points "P" [' + " ".join(coords) + '] "constantwidth" [0.01]\nWorldEnd\n')


def hair_scene(count, width, height, seed=2):
    rng = random.Random(seed)
    coords = []
    for _ in range(count):
        x, y, z = rng.uniform(-2, 2), rng.uniform(-2, 0), rng.uniform(-1, 1)
        dx, dz = rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)
        for k in range(4):
            coords.append(f"{x + dx * k * k / 9:.4f} {y + 0.6 * k:.4f} {z + dz * k / 3:.4f}")
    nverts = " ".join(["4"] * count)
    return (header(width, height) + 'Basis "bezier" 3 "bezier" 3\n'
            f'Curves "cubic" [{nverts}] "nonperiodic" "P" [' + " ".join(coords) +
            '] "width" ' + "[" + " ".join(["0.01 0.004"] * count) + "]\nWorldEnd\n")


def subdivision_scene(faces, width, height, seed=3):
    """A cube's six faces cut into k x k quads each (about `faces` in all),
    pushed onto a sphere of radius 2 with lumps, as one SubdivisionMesh."""
    k = max(1, round(math.sqrt(faces / 6)))
    rng = random.Random(seed)
    lumps = [(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.05, 0.15)) for _ in range(40)]
    index = {}
    points = []

    def vertex(p):
        key = tuple(round(c * 2 * k) for c in p)
        if key not in index:
            x, y, z = p
            r = math.sqrt(x * x + y * y + z * z)
            d = [c / r for c in p]
            bump = sum(h * math.exp(-((d[0] - a) ** 2 + (d[1] - b) ** 2 + (d[2] - c) ** 2) * 20)
                       for a, b, c, h in lumps)
            index[key] = len(points)
            points.append(" ".join(f"{2 * (1 + bump) * c:.5f}" for c in d))
        return index[key]

    indices = []
    for axis in range(3):
        for sign in (-1, 1):
            for j in range(k):
                for i in range(k):
                    corners = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)) if sign > 0 else ((0, 0), (0, 1), (1, 1), (1, 0)):
                        a, b = -1 + 2 * (i + di) / k, -1 + 2 * (j + dj) / k
                        p = [0.0, 0.0, 0.0]
                        p[axis], p[(axis + 1) % 3], p[(axis + 2) % 3] = sign, a, b
                        corners.append(vertex(p))
                    indices.extend(corners)
    nfaces = len(indices) // 4
    return (header(width, height) + 'Rotate 30 1 1 0\nSubdivisionMesh "catmull-clark" [' + " ".join(["4"] * nfaces) +
            "] [" + " ".join(map(str, indices)) + '] "P" [' + " ".join(points) + "]\nWorldEnd\n")


def measure(reyes, rib_text, tmp):
    rib = os.path.join(tmp, "scene.rib")
    with open(rib, "w") as f:
        f.write(rib_text)
    out = os.path.join(tmp, "out.exr")
    timing = process_timing.run(["/usr/bin/time", "-f", "maxrss %M", reyes, rib, "-o", out, "--threads", "1",
                                 "--quiet"], capture_output=True, text=True)
    match = re.search(r"maxrss (\d+)", timing.completed.stderr)
    peak_mib = int(match.group(1)) / 1024 if match else float("nan")
    return timing.wall, timing.cpu, peak_mib


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--points", default="10000,100000,1000000")
    parser.add_argument("--hairs", default="10000,100000")
    parser.add_argument("--faces", default="10000,100000")
    parser.add_argument("--sizes", default="320x240,640x480")
    args = parser.parse_args()
    reyes = os.path.join(args.build, "bin", "reyes")
    sizes = [tuple(int(v) for v in s.split("x")) for s in args.sizes.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for kind, counts, make in (("points", args.points, points_scene), ("cubic hairs", args.hairs, hair_scene),
                                   ("subdivision faces", args.faces, subdivision_scene)):
            for count in [int(c) for c in counts.split(",") if c]:
                for width, height in sizes:
                    wall, cpu, peak = measure(reyes, make(count, width, height), tmp)
                    rows.append((kind, count, f"{width}x{height}", wall, cpu, peak))
                    print(f"{kind:17s} {count:>8d} {width}x{height:<5d} wall {wall:7.2f} s  cpu {cpu:7.2f} s  "
                          f"peak {peak:8.1f} MiB  {1e6 * wall / count:8.2f} us and "
                          f"{peak * 1024 / count:6.2f} KiB a primitive", flush=True)
    os.makedirs(os.path.join(ROOT, "out", "bench"), exist_ok=True)
    with open(os.path.join(ROOT, "out", "bench", "primitives_benchmark.md"), "w") as f:
        f.write("| primitive | count | image | wall (s) | CPU (s) | peak memory (MiB) |\n|---|---|---|---|---|---|\n")
        for kind, count, size, wall, cpu, peak in rows:
            f.write(f"| {kind} | {count} | {size} | {wall:.2f} | {cpu:.2f} | {peak:.1f} |\n")


if __name__ == "__main__":
    main()
