#!/usr/bin/env python3
"""Start-up benchmark: what a small test frame costs, whole process.

Lighting and shading artists render hundreds of small test frames, where
start-up is most of the time. This times the whole command on one core
(taskset), median of --runs runs, wall and CPU time:

- an empty 64x64 frame written as .exr, .tif and .png;
- a small real frame: 256x256, three spheres on a floor under four lights;
- `reyes --help`, the floor of any run, and /bin/true, the floor of any
  process on this machine;

for `reyes --threads 1`, `reyes-dispatch --local 1` (whose local server is
a second process) and `reyes-dispatch --listen` served by a persistent
`reyes-server` started once, pinned to the same core (a farm of short
frames, one dispatcher per frame, run back to back: the wall time includes
the server's work on the core, the CPU time is the dispatcher's alone). The goal: an empty 64x64 frame in at most 0.015 s
(openRender's time; Aqsis takes 0.025 s). It also counts the shared
libraries each run loads (LD_DEBUG=files, one extra run).

--compare BUILD times another build's binaries too, run for run in
alternation with this one (A/B under the same load).

Writes out/bench/startup_benchmark.json and out/bench/startup_benchmark.md.

    python3 tests/bench/startup_benchmark.py [--runs 7] [--build build] [--compare OTHER_BUILD]
"""
import argparse
import json
import os
import re
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import process_timing  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GOAL_SECONDS = 0.015
PEERS = {"openRender": 0.015, "Aqsis": 0.025}

EMPTY = "Format 64 64 1\nWorldBegin\nWorldEnd\n"
SMALL = """Format 256 256 1
PixelSamples 3 3
ShadingRate 1
Projection "perspective" "fov" [35]
Translate 0 -0.3 6
Rotate -15 1 0 0
WorldBegin
LightSource "ambientlight" 1 "intensity" [0.15]
LightSource "distantlight" 2 "intensity" [0.8] "from" [-2 3 -2] "to" [0 0 0]
LightSource "pointlight" 3 "intensity" [6] "from" [2 2 -1]
LightSource "spotlight" 4 "intensity" [20] "from" [0 4 -2] "to" [0 0 0] "coneangle" [0.5]
AttributeBegin
  Color [0.8 0.8 0.8] Surface "matte"
  Polygon "P" [-4 -1 -4  4 -1 -4  4 -1 4  -4 -1 4]
AttributeEnd
AttributeBegin
  Color [0.9 0.3 0.2] Surface "plastic" Translate -1.3 0 0 Sphere 1 -1 1 360
AttributeEnd
AttributeBegin
  Color [0.3 0.8 0.3] Surface "metal" Sphere 0.8 -0.8 0.8 360
AttributeEnd
AttributeBegin
  Color [0.2 0.4 0.9] Opacity [0.5 0.5 0.5] Surface "plastic" Translate 1.3 0 0 Sphere 0.7 -0.7 0.7 360
AttributeEnd
WorldEnd
"""
# (name, scene, output extension or None for --help)
CASES = [("help", None, None), ("empty 64x64 .exr", EMPTY, "exr"), ("empty 64x64 .tif", EMPTY, "tif"),
         ("empty 64x64 .png", EMPTY, "png"), ("small 256x256 .exr", SMALL, "exr")]
PERSISTENT = "reyes-dispatch, persistent server"
PROGRAMS = [("reyes --threads 1", "reyes", ["--threads", "1"]),
            ("reyes-dispatch --local 1", "reyes-dispatch", ["--local", "1"]),
            (PERSISTENT, "reyes-dispatch", ["--listen"])]  # + the server's endpoint


def command(bin_dir, program, flags, rib, out, endpoint=None):
    if rib is None:
        return [os.path.join(bin_dir, program), "--help"]
    if flags == ["--listen"]:
        flags = ["--listen", endpoint]
    return [os.path.join(bin_dir, program), rib, "-o", out, *flags, "-q"]


def cases_of(prog_label):
    """A persistent server's dispatcher is the --local one's for --help."""
    return [c for c in CASES if not (prog_label == PERSISTENT and c[1] is None)]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_persistent_server(bin_dir):
    """A reyes-server on this benchmark's core that serves each dispatcher in turn."""
    endpoint = f"tcp://127.0.0.1:{free_port()}"
    server = subprocess.Popen(process_timing.one_core() + [os.path.join(bin_dir, "reyes-server"), "--connect", endpoint,
                                                           "--threads", "1", "--quiet"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return server, endpoint


def libraries_loaded(cmd):
    """Distinct shared objects the run (and its children) loaded."""
    env = dict(os.environ, LD_DEBUG="files")
    r = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True)
    return len(set(re.findall(r"file=(\S+?)\s+\[\d+\];\s+generating link map", r.stderr)))


def measure(builds, runs, work):
    """Every (build, program, case): medians over runs taken in rounds, so a
    change of the machine's load touches all of them alike."""
    ribs = {}
    for name, scene, _ in CASES:
        if scene is not None:
            ribs[name] = os.path.join(work, re.sub(r"\W+", "_", name) + ".rib")
            with open(ribs[name], "w") as f:
                f.write(scene)
    samples = {}
    floor = []
    servers = {label: start_persistent_server(bin_dir) for label, bin_dir in builds}
    try:
        for _ in range(runs):
            t = process_timing.run([shutil.which("true")])
            floor.append((t.wall, t.cpu))
            for label, bin_dir in builds:
                for prog_label, program, flags in PROGRAMS:
                    if prog_label == PERSISTENT:
                        # One dispatcher after another, as a farm of short frames
                        # runs them: a first, unrecorded frame starts the sequence
                        # (the server has been backing off its reconnects since the
                        # last one, a round ago).
                        process_timing.run(command(bin_dir, program, flags, ribs[CASES[1][0]],
                                                   os.path.join(work, "out.exr"), servers[label][1]),
                                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                    for name, scene, ext in cases_of(prog_label):
                        out = os.path.join(work, f"out.{ext}")
                        cmd = command(bin_dir, program, flags, ribs.get(name), out, servers[label][1])
                        t = process_timing.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                        samples.setdefault((label, prog_label, name), []).append((t.wall, t.cpu))
        rows = [{"build": "", "program": "/bin/true", "case": "the floor of any process", "libraries": 1,
                 "wall_seconds": statistics.median(w for w, _ in floor), "cpu_seconds": statistics.median(c for _, c in floor),
                 "runs_wall_seconds": [w for w, _ in floor]}]
        for label, bin_dir in builds:
            for prog_label, program, flags in PROGRAMS:
                for name, scene, ext in cases_of(prog_label):
                    s = samples[(label, prog_label, name)]
                    cmd = command(bin_dir, program, flags, ribs.get(name), os.path.join(work, f"out.{ext}"),
                                  servers[label][1])
                    rows.append({"build": label, "program": prog_label, "case": name,
                                 "wall_seconds": statistics.median(w for w, _ in s),
                                 "cpu_seconds": statistics.median(c for _, c in s),
                                 "runs_wall_seconds": [w for w, _ in s], "libraries": libraries_loaded(cmd)})
        return rows
    finally:
        for server, _ in servers.values():
            server.kill()
            server.wait()


def markdown(report):
    lines = ["# Start-up: small frames, whole process on one core", "",
             f"`python3 tests/bench/startup_benchmark.py --runs {report['runs']}`: each command confined to one "
             f"core (`taskset -c N`), median of {report['runs']} runs taken in rounds; wall and CPU seconds "
             "(user + system, the local server included; a persistent server's is not) of the whole process; "
             "libraries: shared objects the program loaded "
             f"(LD_DEBUG=files). 1-minute load average at the start: {report['load_average_before']:.2f}.", ""]
    floor = report["rows"][0]
    lines += [f"The floor of any process here, `taskset -c N /bin/true`: {floor['wall_seconds']:.4f} s wall, "
              f"{floor['cpu_seconds']:.4f} s CPU.", ""]
    builds = list(dict.fromkeys(r["build"] for r in report["rows"][1:]))
    for build in builds:
        if len(builds) > 1:
            lines += [f"## {build}", ""]
        lines += ["| program | case | wall (s) | CPU (s) | libraries |", "|---|---|---|---|---|"]
        for r in report["rows"][1:]:
            if r["build"] == build:
                lines.append(f"| {r['program']} | {r['case']} | {r['wall_seconds']:.4f} | {r['cpu_seconds']:.4f} | "
                             f"{r['libraries']} |")
        lines.append("")
    for build in builds:
        empties = [r for r in report["rows"] if r["build"] == build and r["case"].startswith("empty")]
        worst = max(r["wall_seconds"] for r in empties)
        lines.append(f"- {build}: goal, an empty 64x64 frame in at most {GOAL_SECONDS} s for every format and "
                     f"program: {'met' if worst <= GOAL_SECONDS else 'NOT met'} (slowest {worst:.4f} s).")
    lines.append("- Quoted for the peers, the same frame: " + ", ".join(f"{k} {v} s" for k, v in PEERS.items()) + ".")
    if report["load_average_before"] > 0.5:
        lines.append(f"- WARNING: the machine was busy (load average {report['load_average_before']:.1f}): "
                     "wall times include waiting for the core; rerun on an idle machine.")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--compare", help="another build directory, timed in alternation with --build")
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "bench"))
    args = parser.parse_args()
    builds = [(os.path.relpath(args.build, ROOT) if args.build.startswith(ROOT) else args.build,
               os.path.join(args.build, "bin"))]
    if args.compare:
        builds.append((args.compare, os.path.join(args.compare, "bin")))
    for _, bin_dir in builds:
        for program in [p for _, p, _ in PROGRAMS] + ["reyes-server"]:
            if not os.access(os.path.join(bin_dir, program), os.X_OK):
                sys.exit(f"startup_benchmark: no {os.path.join(bin_dir, program)}; build first")
    os.makedirs(args.out, exist_ok=True)
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="startup-") as work:
        rows = measure(builds, args.runs, work)
    report = {"runs": args.runs, "load_average_before": load, "goal_seconds": GOAL_SECONDS, "peers_seconds": PEERS,
              "rows": rows}
    with open(os.path.join(args.out, "startup_benchmark.json"), "w") as f:
        json.dump(report, f, indent=2)
    text = markdown(report)
    with open(os.path.join(args.out, "startup_benchmark.md"), "w") as f:
        f.write(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
