#!/usr/bin/env python3
"""`make demo`: one frame across a local farm, with 1 and then 2 servers.

Renders scenes/demo.rib with `reyes-dispatch --local 2` to its Display
files, out/demo.png and out/demo.exr, and before that with `--local 1` to
out/demo-1server.png and .exr (out/demo-1server.rib: the scene with those
Display names, so that both runs write the same images), checks that the
two runs' images are bit-identical, prints a short report (also written to
out/demo-report.txt) and draws both runs' timelines into
out/demo-timeline.png (tests/bench/farm_timeline.py).

    python3 tests/bench/farm_demo.py [--build build | --bin-dir DIR] [--dir DIR]

--dir is where the scene's out/ paths land (default: the source tree).
Exit status 1 when a render fails or the images differ; the speedup is
reported, never checked (it depends on what else the machine is doing).
"""
import argparse
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import farm_timeline  # noqa: E402  (re-executes under Debian's python3 where matplotlib is)

import numpy as np  # noqa: E402
import OpenImageIO as oiio  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "scenes", "demo.rib")


def one_server_scene(out):
    """The demo scene writing out/demo-1server.*: the same images as the
    2-server run (the dispatcher writes them, at a cost), kept apart."""
    with open(SCENE) as f:
        text = f.read()
    text, displays = re.subn(r'^(Display\s+"\+?out/demo)\.', r"\1-1server.", text, flags=re.M)
    if displays != 2:
        raise RuntimeError(f"{SCENE}: expected 2 Display lines writing out/demo.*, found {displays}")
    path = os.path.join(out, "demo-1server.rib")
    with open(path, "w") as f:
        f.write(text)
    return path


def render(dispatch, scene, servers, stats, cwd):
    cmd = [dispatch, scene, "--local", str(servers), "--stats", stats, "--quiet"]
    if sys.stderr.isatty():
        cmd.append("--progress")
    r = subprocess.run(cmd, cwd=cwd)
    if r.returncode != 0:
        raise RuntimeError(f"exit status {r.returncode}: {' '.join(cmd)}")


def pixels(path):
    """The image's spec and pixels, as they are stored (no conversion)."""
    image = oiio.ImageInput.open(path)
    if image is None:
        raise RuntimeError(f"cannot read {path}: {oiio.geterror()}")
    spec = image.spec()
    data = image.read_image(spec.format)
    image.close()
    return (spec.width, spec.height, spec.nchannels, str(spec.format)), np.ascontiguousarray(data)


def bit_identical(a, b):
    (spec_a, pixels_a), (spec_b, pixels_b) = pixels(a), pixels(b)
    return spec_a == spec_b and pixels_a.tobytes() == pixels_b.tobytes()


def report(one, two, identical, picture, load):
    a, b = farm_timeline.summary(one), farm_timeline.summary(two)
    frame = two["timeline"]["frames"][-1] if two["timeline"]["frames"] else None
    speedup = a["wall_seconds"] / b["wall_seconds"]
    cores = os.cpu_count()
    lines = [f"demo: {os.path.relpath(SCENE, ROOT)}"
             + (f", {frame['columns'] * frame['rows']} buckets" if frame else "")
             + f", on a {cores}-core machine",
             "             wall     CPU: servers  dispatcher   buckets per server (time busy)"]
    for name, s in (("1 server ", a), ("2 servers", b)):
        per = "  ".join(f"{v['buckets']} ({100 * v['busy']:.0f}%)" for v in s["servers"])
        lines.append(f"  {name}  {s['wall_seconds']:6.2f} s  {s['server_cpu_seconds']:9.2f} s"
                     f"  {s['dispatcher_cpu_seconds']:8.2f} s   {per}")
    lines.append(f"  speedup {speedup:.2f}x, parallel efficiency {100 * speedup / 2:.0f}% (2 servers on {cores} cores)")
    lines.append("  images: out/demo-1server.png, .exr and out/demo.png, .exr are "
                 + ("bit-identical" if identical else "DIFFERENT (the farm is broken)"))
    lines.append(f"  timeline: {picture}")
    if load > cores / 2:
        lines.append(f"  (the machine was busy, load average {load:.1f}: the times say little about the farm)")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build"), help="CMake build directory")
    parser.add_argument("--bin-dir", help="directory of reyes-dispatch and reyes-server (default BUILD/bin)")
    parser.add_argument("--dir", default=ROOT, help="directory the scene's out/ paths are relative to")
    args = parser.parse_args()
    dispatch = os.path.join(os.path.abspath(args.bin_dir or os.path.join(args.build, "bin")), "reyes-dispatch")
    out = os.path.join(os.path.abspath(args.dir), "out")
    os.makedirs(out, exist_ok=True)
    stats1, stats2 = os.path.join(out, "demo-stats-1server.json"), os.path.join(out, "demo-stats.json")
    picture = os.path.join(out, "demo-timeline.png")
    load = os.getloadavg()[0]  # other work on the cores skews every time below
    try:
        render(dispatch, one_server_scene(out), 1, stats1, args.dir)
        render(dispatch, SCENE, 2, stats2, args.dir)
        one, two = farm_timeline.load(stats1), farm_timeline.load(stats2)
        identical = all(bit_identical(os.path.join(out, f"demo-1server.{ext}"), os.path.join(out, f"demo.{ext}"))
                        for ext in ("png", "exr"))
    except (OSError, RuntimeError, ValueError) as e:
        print(f"demo: {e}", file=sys.stderr)
        return 1
    farm_timeline.draw([("1 server", one), ("2 servers", two)], picture,
                       title="make demo: scenes/demo.rib on a local farm")
    text = report(one, two, identical, os.path.relpath(picture, args.dir), load)
    with open(os.path.join(out, "demo-report.txt"), "w") as f:
        f.write(text)
    print(text, end="")
    return 0 if identical else 1


if __name__ == "__main__":
    sys.exit(main())
