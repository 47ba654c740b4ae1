#!/usr/bin/env python3
"""The sphere benchmark shaded by the built-in C++ shaders and by the same
standard shaders compiled from shaders/*.sl and run by the interpreter:
whole-process wall and CPU time on one pinned core, the two alternating,
with the shade phase from --stats. Prints the ratios.

    python3 tests/bench/sl_shading_benchmark.py [BUILD_DIR] [SPHERES] [RUNS]
"""
import json
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import process_timing  # noqa: E402

NAMES = ["matte", "plastic", "ambientlight", "distantlight"]


def main():
    build = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else "build")
    count = sys.argv[2] if len(sys.argv) > 2 else "4000"
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    here = os.path.dirname(os.path.abspath(__file__))
    rib = subprocess.run([sys.executable, os.path.join(here, "make_spheres_scene.py"), count],
                         capture_output=True, text=True, check=True).stdout
    shaders = os.path.join(build, "shaders")
    pattern = re.compile(r'\b(Surface|LightSource)\s+"(' + "|".join(NAMES) + r')"')
    sl_rib = pattern.sub(lambda m: f'{m.group(1)} "{shaders}/{m.group(2)}"', rib)
    results = {"built-in": [], "interpreted": []}
    with tempfile.TemporaryDirectory() as tmp:
        paths = {}
        for kind, text in (("built-in", rib), ("interpreted", sl_rib)):
            paths[kind] = os.path.join(tmp, kind + ".rib")
            with open(paths[kind], "w") as f:
                f.write(text)
        for _ in range(runs):
            for kind in results:
                stats = os.path.join(tmp, kind + ".json")
                t = process_timing.run([os.path.join(build, "bin", "reyes"), paths[kind], "-o",
                                        os.path.join(tmp, kind + ".exr"), "-q", "--threads", "1", "--stats", stats],
                                       capture_output=True)
                with open(stats) as f:
                    s = json.load(f)
                shade = s["totals"]["phase_seconds"]["shade"] if "totals" in s else s["frames"][0]["phase_seconds"]["shade"]
                results[kind].append((t.wall, t.cpu, shade))
    print(f"sphere benchmark, {count} spheres, 1 thread on one pinned core, {runs} runs each, alternating")
    best = {}
    for kind, rows in results.items():
        wall = min(r[0] for r in rows)
        cpu = min(r[1] for r in rows)
        shade = min(r[2] for r in rows)
        best[kind] = (wall, cpu, shade)
        print(f"  {kind:12s} wall {wall:6.2f} s  CPU {cpu:6.2f} s  shade phase {shade:6.2f} s (best of {runs})")
    b, i = best["built-in"], best["interpreted"]
    print(f"  interpreted / built-in: whole frame {i[0] / b[0]:.2f}x, shade phase {i[2] / b[2]:.2f}x")


if __name__ == "__main__":
    main()
