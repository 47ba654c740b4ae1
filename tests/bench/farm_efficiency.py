#!/usr/bin/env python3
"""Farm efficiency benchmark.

Renders each benchmark scene once with the single process (`reyes --threads 1`)
and with the farm at 1, 2, 4 and 8 single-threaded local servers
(`reyes-dispatch --local N --server-threads 1`), each `--runs` times (median),
and reports for every farm size:

- wall time of the whole command and, beside it, the CPU time the kernel
  counted for it and every process it waited for (the local servers);
- speedup T1/TN, where T1 is the whole `reyes --threads 1` process confined
  to one core (taskset), a one-processor time (unconfined, reyes compresses
  its image on a second core; that run is shown too);
- parallel efficiency T1/(N*TN): only meaningful while N <= the cores of this
  machine (more servers than cores just take turns on the same cores);
- work efficiency: the one-core reyes's CPU time / the farm's (all servers,
  the dispatcher, their start-up included), meaningful for every N because
  it counts work, not time; beside it, against the loaded machine: reyes on
  every core at once, one copy pinned to each, whose CPU per copy is what a
  frame costs any process while every core is busy; and the farm at 8
  servers with the dispatcher and every server on one core (as the one-core
  reyes runs), whose work no second core's process inflates;
- the redundant work split out: scene load and sort in CPU seconds (every server loads and
  sorts the whole scene), grids diced more than once (a grid that straddles
  buckets rendered by different servers is diced by each), bytes moved;
- whether the farm's image equals the single-process image bit for bit.

Writes out/bench/farm_efficiency.json and out/bench/farm_efficiency.md,
prints the table, and draws the timeline of each scene's run at every farm
size (the run of median wall time; tests/bench/farm_timeline.py) into
out/bench/farm_timeline_SCENE.png.

    python3 tests/bench/farm_efficiency.py [--runs R] [--servers 1 2 4 8]
        [--scenes scenes/bench/spheres4000.rib scenes/demo.rib]
        [--build build | --bin-dir DIR] [--out out/bench] [--dry-run] [--instructions]

--dry-run checks that the binaries and scenes exist and prints the commands
without running them. --instructions also counts the instructions of every
process under callgrind (one run each): work efficiency free of the noise and
of the cost of processes sharing cores.
"""
import argparse
import json
import os
import resource
import shlex
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import farm_model  # noqa: E402
import farm_timeline  # noqa: E402  (re-executes under Debian's python3 where matplotlib is)
import process_timing  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# "heavy" is the production-sized frame: the sphere scene at 1920x1080,
# PixelSamples 8 8, ShadingRate 0.5 (written into the work directory).
HEAVY = "heavy"
HEAVY_SOURCE = "scenes/bench/spheres4000.rib"
HEAVY_SETTINGS = {"Format": "Format 1920 1080 1", "PixelSamples": "PixelSamples 8 8", "ShadingRate": "ShadingRate 0.5"}
DEFAULT_SCENES = [HEAVY, "scenes/bench/spheres4000.rib"]
DEFAULT_SERVERS = [1, 2, 4, 8]
# Goals, and what the peers reached on this kind of machine.
# Goals on the heavy frame (where there is none, on every scene).
WORK_GOAL, WORK_GOAL_SERVERS = 0.97, 8
PARALLEL_GOAL, PARALLEL_GOAL_SERVERS = 0.90, 2
DISPATCHER_CPU_GOAL = 0.3  # seconds of the dispatcher's CPU per output megapixel
PEERS = "NetRenderMan reported 70-80% parallel efficiency; openRender's multi-process mode reaches 84% here"

# The dispatcher's --stats keys this script reads; a missing one is reported by name.
DISPATCH_KEYS = ("wall_seconds", "dispatcher_cpu_seconds", "dispatcher_overhead_seconds", "frames", "servers", "totals",
                 "timeline")
SERVER_KEYS = ("name", "threads", "buckets", "cpu_seconds", "wall_seconds", "load_sort_seconds", "bytes_sent",
               "bytes_received", "grids_diced", "micropolygons", "involuntary_switches", "duplicate_tiles",
               "buckets_rendered", "times_lost")
TOTAL_KEYS = ("server_cpu_seconds", "bytes_moved", "grids_diced", "buckets")


PROCESS_START_CPU = [0.0]  # measured once in main()


class RunFailed(Exception):
    pass


def require(mapping, keys, what):
    missing = [k for k in keys if k not in mapping]
    if missing:
        raise RunFailed(f"{what} lacks {', '.join(missing)}")


def group_alive(pgid):
    try:
        os.killpg(pgid, 0)
        return True
    except ProcessLookupError:
        return False


def stop_group(pgid, grace):
    """Ends what the command left running (local servers), which would steal
    the cores from the next measurement. Returns True if anything was left."""
    deadline = time.monotonic() + grace
    while group_alive(pgid) and time.monotonic() < deadline:
        time.sleep(0.05)
    if not group_alive(pgid):
        return False
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(pgid, sig)
        except ProcessLookupError:
            break
        time.sleep(1)
    return True


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def run_timed(cmd, log_path, timeout):
    """Runs cmd in its own process group, output to log_path; returns its wall
    seconds and the CPU seconds of it and the children it waited for (the
    local servers), as the kernel counts them: a check on the stats."""
    cpu_start = children_cpu()
    start = time.monotonic()
    with open(log_path, "w") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, cwd=ROOT, start_new_session=True)
        try:
            status = proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            stop_group(proc.pid, 0)
            proc.wait()
            raise RunFailed(f"timed out after {timeout} s: {shlex.join(cmd)} (--keep keeps the log {log_path})")
    wall = time.monotonic() - start
    if stop_group(proc.pid, 5):
        print(f"farm_efficiency: {os.path.basename(cmd[0])} left processes running; stopped them", file=sys.stderr)
    if status != 0:
        with open(log_path) as log:
            tail = "".join(log.readlines()[-15:])
        raise RunFailed(f"exit status {status}: {shlex.join(cmd)}\n{tail}")
    return wall, children_cpu() - cpu_start


def load_json(path, what):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise RunFailed(f"cannot read the {what} stats {path}: {e}")


def frame_images(stats, fallback):
    """The images a run wrote, frame by frame (a -o override writes one a frame)."""
    images = [img for f in stats.get("frames", []) for img in f.get("images", [])]
    return [img if os.path.isabs(img) else os.path.join(ROOT, img) for img in images] or [fallback]


def images_identical(a, b):
    """True when the two images have exactly the same pixels (float for float)."""
    if not (os.path.exists(a) and os.path.exists(b)):
        return False
    with open(a, "rb") as fa, open(b, "rb") as fb:
        if fa.read() == fb.read():
            return True
    # EXR headers may differ (time stamps, compression); compare the pixels.
    r = subprocess.run(["idiff", "-fail", "0", "-warn", "0", a, b], capture_output=True, text=True)
    return r.returncode == 0


def write_heavy_scene(work):
    """The heavy frame: the sphere scene with HEAVY_SETTINGS in place of its own lines."""
    with open(os.path.join(ROOT, HEAVY_SOURCE)) as f:
        lines = f.read().splitlines()
    out = [HEAVY_SETTINGS.get(line.split(" ", 1)[0], line) for line in lines]
    path = os.path.join(work, "spheres4000_heavy.rib")
    with open(path, "w") as f:
        f.write(f"# {HEAVY_SOURCE} at {', '.join(HEAVY_SETTINGS.values())}\n" + "\n".join(out) + "\n")
    return path


def megapixels(scene):
    """The output's megapixels, from the scene's Format request."""
    with open(scene) as f:
        for line in f:
            words = line.split()
            if words[:1] == ["Format"] and len(words) >= 3:
                return int(words[1]) * int(words[2]) / 1e6
    return 640 * 480 / 1e6  # RISpec's default


def reyes_command(bins, scene, out, stats, threads=1):
    return [bins["reyes"], scene, "-o", out, "--threads", str(threads), "--stats", stats, "--quiet"]


def farm_command(bins, scene, out, stats, servers, heartbeat_timeout=None):
    cmd = [bins["reyes-dispatch"], scene, "-o", out, "--local", str(servers), "--server-threads", "1",
           "--stats", stats]
    return cmd + (["--heartbeat-timeout", str(heartbeat_timeout)] if heartbeat_timeout else [])


def wasted_renders(s):
    """Renders beyond one per bucket (end-of-frame duplicates, and the work
    of a connection the dispatcher gave up on), and how often a server was
    given up on, from a dispatcher's stats."""
    buckets = sum(f["buckets"] for f in s["frames"])
    return (sum(srv["buckets_rendered"] for srv in s["servers"]) - buckets,
            sum(srv["times_lost"] for srv in s["servers"]))


def reyes_run(bins, scene, work, tag, timeout, one_core=False, threads=1):
    out, stats, log = (os.path.join(work, tag + ext) for ext in (".exr", ".json", ".log"))
    cmd = reyes_command(bins, scene, out, stats, threads)
    wall, measured_cpu = run_timed(process_timing.one_core() + cmd if one_core else cmd, log, timeout)
    s = load_json(stats, "reyes")
    require(s, ("wall_seconds", "cpu_seconds", "totals"), f"reyes stats {stats}")
    require(s["totals"], ("diced",), f"reyes stats {stats} totals")
    return {"wall_seconds": wall, "stats_wall_seconds": s["wall_seconds"], "cpu_seconds": s["cpu_seconds"],
            "measured_cpu_seconds": measured_cpu,
            "grids_diced": s["totals"]["diced"], "images": frame_images(s, out)}


def loaded_run(bins, scene, work, tag, timeout):
    """reyes --threads 1 on every core at once, each copy pinned to its own
    core: what one frame costs in CPU seconds when the machine's cores are
    all busy (they share caches, memory and the host), as they are while a
    farm of as many servers as cores, or more, renders."""
    cores = sorted(os.sched_getaffinity(0))
    cpu_start = children_cpu()
    start = time.monotonic()
    procs = []
    for i, core in enumerate(cores):
        out, log = (os.path.join(work, f"{tag}-{i}{ext}") for ext in (".exr", ".log"))
        with open(log, "w") as f:
            procs.append(subprocess.Popen(["taskset", "-c", str(core), bins["reyes"], scene, "-o", out, "--threads",
                                           "1", "--quiet"], stdout=f, stderr=subprocess.STDOUT, cwd=ROOT))
    deadline = start + timeout
    for proc in procs:
        try:
            if proc.wait(timeout=max(1.0, deadline - time.monotonic())) != 0:
                raise RunFailed(f"reyes on every core: exit status {proc.returncode} ({tag})")
        except subprocess.TimeoutExpired:
            for q in procs:
                q.kill()
                q.wait()
            raise RunFailed(f"reyes on every core timed out after {timeout} s ({tag})")
    return {"copies": len(cores), "wall_seconds": time.monotonic() - start,
            "measured_cpu_seconds": (children_cpu() - cpu_start) / len(cores)}


def farm_run(bins, scene, servers, work, tag, timeout, reference_images, one_core=False):
    """The farm at `servers` local servers; with one_core, the dispatcher and
    every server confined to one core (taskset, which the servers inherit)."""
    out, stats, log = (os.path.join(work, tag + ext) for ext in (".exr", ".json", ".log"))
    cmd = farm_command(bins, scene, out, stats, servers)
    wall, measured_cpu = run_timed(process_timing.one_core() + cmd if one_core else cmd, log, timeout)
    s = load_json(stats, "dispatcher")
    require(s, DISPATCH_KEYS, f"dispatcher stats {stats}")
    require(s["totals"], TOTAL_KEYS, f"dispatcher stats {stats} totals")
    for srv in s["servers"]:
        require(srv, SERVER_KEYS, f"dispatcher stats {stats} server entry")
    if len(s["servers"]) != servers:
        raise RunFailed(f"--local {servers} but the stats list {len(s['servers'])} servers ({stats})")
    images = frame_images(s, out)
    identical = len(images) == len(reference_images) and all(
        images_identical(a, b) for a, b in zip(reference_images, images))
    server_cpu = s["totals"]["server_cpu_seconds"]
    renders_wasted, servers_lost = wasted_renders(s)
    return {
        "wall_seconds": wall,
        "stats_path": stats,
        "stats_wall_seconds": s["wall_seconds"],
        "server_cpu_seconds": server_cpu,
        "dispatcher_cpu_seconds": s["dispatcher_cpu_seconds"],
        "dispatcher_overhead_seconds": s["dispatcher_overhead_seconds"],
        "cpu_seconds": server_cpu + s["dispatcher_cpu_seconds"],
        "measured_cpu_seconds": measured_cpu,
        "load_sort_seconds": sum(srv["load_sort_seconds"] for srv in s["servers"]),
        "grids_diced": s["totals"]["grids_diced"],
        "bytes_moved": s["totals"]["bytes_moved"],
        "duplicate_tiles": sum(srv["duplicate_tiles"] for srv in s["servers"]),
        "renders_wasted": renders_wasted,
        "servers_lost": servers_lost,
        "involuntary_switches": sum(srv["involuntary_switches"] for srv in s["servers"]),
        "buckets": s["totals"]["buckets"],
        "buckets_per_server": [srv["buckets"] for srv in s["servers"]],
        "identical": identical,
    }


def median_of(runs):
    """The median of every number over the runs; flags must hold in every run."""
    out = {}
    for key, value in runs[0].items():
        values = [r[key] for r in runs]
        if isinstance(value, bool):
            out[key] = all(values)
        elif isinstance(value, (int, float)):
            out[key] = statistics.median(values)
        else:
            out[key] = value
    out["runs_wall_seconds"] = [r["wall_seconds"] for r in runs]
    return out


def derive(single, one_core, loaded, farm, servers, one_server_load_sort):
    # T1 is reyes confined to one core: `reyes --threads 1` alone compresses
    # its image on a second core while it renders, so its wall time is not a
    # one-processor time.
    t1, tn = one_core["wall_seconds"], farm["wall_seconds"]
    farm["servers"] = servers
    farm["speedup"] = t1 / tn
    farm["parallel_efficiency"] = t1 / (servers * tn)
    farm["parallel_efficiency_meaningful"] = servers <= (os.cpu_count() or 1)
    # Whole processes as the kernel counts them: start-up is work too.
    farm["work_efficiency"] = one_core["measured_cpu_seconds"] / farm["measured_cpu_seconds"]
    if loaded is not None:
        # Against the frame's cost on this machine with every core busy:
        # the farm's own overhead, without what sharing the machine costs.
        farm["work_efficiency_loaded"] = loaded["measured_cpu_seconds"] / farm["measured_cpu_seconds"]
    farm["extra_grids_diced"] = farm["grids_diced"] - single["grids_diced"]
    # N servers and a dispatcher start where the single process starts once.
    farm["extra_process_start_cpu_seconds"] = servers * PROCESS_START_CPU[0]
    if one_server_load_sort is not None:
        farm["extra_load_sort_seconds"] = farm["load_sort_seconds"] - one_server_load_sort
    return farm


def paired(one_cores, runs, servers):
    """Each round's own ratios: its farm run against its own one-core reyes,
    a minute apart at most, so that a drift of the machine's speed between
    rounds (this VM's moves by 30% over minutes) cancels in each ratio; their
    median beside the ratio of the medians."""
    pe = [c["wall_seconds"] / (servers * f["wall_seconds"]) for c, f in zip(one_cores, runs)]
    we = [c["measured_cpu_seconds"] / f["measured_cpu_seconds"] for c, f in zip(one_cores, runs)]
    return {"parallel_efficiency_rounds": pe, "parallel_efficiency_paired": statistics.median(pe),
            "work_efficiency_rounds": we, "work_efficiency_paired": statistics.median(we)}


def machine_efficiency(one_core, loaded):
    """One-core reyes's CPU over each copy's with every core busy: what
    sharing the machine costs any process."""
    return one_core["measured_cpu_seconds"] / loaded["measured_cpu_seconds"]


def loaded_speed(one_core, loaded):
    """A core's speed with every core busy, against one busy alone, for the
    scale model. Sharing a machine can only slow a core; a ratio over 1 (the
    copies ran faster than the one alone: the host's speed moved between the
    runs) is taken as 1."""
    return 1.0 if loaded is None else min(1.0, machine_efficiency(one_core, loaded))


def process_start_cpu(binary, runs=5):
    """CPU seconds a process spends before doing anything (dynamic linking of
    the libraries, static constructors): `BINARY --help`. Every farm process
    pays it once; the single process pays it once in all."""
    samples = []
    for _ in range(runs):
        before = children_cpu()
        subprocess.run([binary, "--help"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=60)
        samples.append(children_cpu() - before)
    return statistics.median(samples)


def bench_scene(bins, scene, args, work):
    """Rounds of reyes and every farm size in turn, so that a change in the
    machine's load (a shared host drifts over minutes) touches all of them
    alike instead of whichever ran at the time; medians over the rounds."""
    name = os.path.splitext(os.path.basename(scene))[0]
    result = {"scene": os.path.relpath(scene, ROOT), "farm": [], "errors": []}
    print(f"farm_efficiency: {result['scene']}: {args.runs} round(s) of reyes --threads 1 and the farm at "
          f"{', '.join(map(str, args.servers))} server(s)", file=sys.stderr)
    singles, one_cores, loadeds, threaded, farms = [], [], [], [], {n: [] for n in args.servers}
    # The farm at the work goal's size with all its processes on one core, as
    # the one-core reyes runs: work counted with no second core beside it.
    pinned_farms = []
    cores = len(os.sched_getaffinity(0))
    pinned_size = WORK_GOAL_SERVERS if WORK_GOAL_SERVERS in args.servers and cores > 1 else None
    reference = []
    for k in range(args.runs):
        try:
            singles.append(reyes_run(bins, scene, work, f"{name}-reyes-{k}", args.timeout))
            one_cores.append(reyes_run(bins, scene, work, f"{name}-reyes1core-{k}", args.timeout, one_core=True))
            if cores > 1:
                loadeds.append(loaded_run(bins, scene, work, f"{name}-reyesloaded-{k}", args.timeout))
                threaded.append(reyes_run(bins, scene, work, f"{name}-reyesthreads-{k}", args.timeout,
                                          threads=cores))
        except RunFailed as e:
            result["errors"].append(f"reyes: {e}")
            return result
        if k == 0:
            # Later runs overwrite the image; keep the reference apart.
            for i, img in enumerate(singles[0]["images"]):
                keep = os.path.join(work, f"{name}-reference-{i}{os.path.splitext(img)[1]}")
                shutil.copyfile(img, keep)
                reference.append(keep)
        for n in list(farms):
            try:
                farms[n].append(farm_run(bins, scene, n, work, f"{name}-farm{n}-{k}", args.timeout, reference))
            except RunFailed as e:
                result["errors"].append(f"farm with {n} servers: {e}")
                del farms[n]
        if pinned_size is not None:
            try:
                pinned_farms.append(farm_run(bins, scene, pinned_size, work, f"{name}-farm{pinned_size}1core-{k}",
                                             args.timeout, reference, one_core=True))
            except RunFailed as e:
                result["errors"].append(f"farm with {pinned_size} servers on one core: {e}")
                pinned_size = None
                pinned_farms = []
    single = median_of(singles)
    result["single"] = single
    result["single_one_core"] = one_core = median_of(one_cores)
    loaded = median_of(loadeds) if loadeds else None
    if loaded is not None:
        result["single_loaded"] = loaded
        loaded["machine_efficiency"] = machine_efficiency(one_core, loaded)
    if threaded:
        # One process, a render thread per core: the parallel efficiency this
        # machine gives reyes itself, beside which the farm's is read.
        result["single_threaded"] = t = median_of(threaded)
        t["threads"] = cores
        t.update(paired(one_cores, threaded, cores))
        t["parallel_efficiency"] = one_core["wall_seconds"] / (cores * t["wall_seconds"])
    result["megapixels"] = megapixels(scene)
    one_server_load_sort = None
    for n, runs in farms.items():
        farm = median_of(runs)
        farm.pop("stats_path")  # in the work directory, gone after the run
        if n == 1:
            one_server_load_sort = farm["load_sort_seconds"]
        farm["dispatcher_cpu_per_megapixel"] = farm["dispatcher_cpu_seconds"] / result["megapixels"]
        farm.update(paired(one_cores, runs, n))
        result["farm"].append(derive(single, one_core, loaded, farm, n, one_server_load_sort))
    if pinned_farms:
        p = median_of(pinned_farms)
        p.pop("stats_path")
        p["servers"] = pinned_size
        p.update(paired(one_cores, pinned_farms, pinned_size))
        p["work_efficiency"] = one_core["measured_cpu_seconds"] / p["measured_cpu_seconds"]
        result["farm_one_core"] = p
    if 1 in farms and os.access(args.model, os.X_OK):
        # The scale model, traced from the one-server run of median wall time.
        run = sorted(farms[1], key=lambda r: r["wall_seconds"])[len(farms[1]) // 2]
        try:
            result["model"] = farm_model.study(
                args.model, load_json(run["stats_path"], "dispatcher"), one_core["wall_seconds"],
                {f["servers"]: f["wall_seconds"] for f in result["farm"]}, os.cpu_count() or 1,
                farm_model.CLUSTER_SERVERS, farm_model.CLUSTER_LATENCY, farm_model.CLUSTER_BANDWIDTH,
                loaded_speed(one_core, loaded), run["measured_cpu_seconds"])
            rounds = [{"stats": load_json(farms[1][k]["stats_path"], "dispatcher"),
                       "measured_cpu": farms[1][k]["measured_cpu_seconds"],
                       "loaded_speed": loaded_speed(one_cores[k], loadeds[k] if k < len(loadeds) else None),
                       "measured": {n: runs[k]["wall_seconds"] for n, runs in farms.items() if k < len(runs)}}
                      for k in range(len(farms[1]))]
            result["model"]["check_rounds"] = farm_model.check_rounds(args.model, rounds, os.cpu_count() or 1)
        except (RuntimeError, ValueError, KeyError) as e:
            result["errors"].append(f"scale model: {e}")
    if farms:
        picture = os.path.join(args.out, f"farm_timeline_{name}.png")
        try:
            draw_timelines(farms, picture, result["scene"])
            result["timeline"] = os.path.relpath(picture, ROOT)
        except (OSError, ValueError) as e:
            result["errors"].append(f"timeline: {e}")
    return result


def draw_timelines(farms, picture, scene):
    """One panel per farm size: the run of median wall time, whose stats are still in the work directory."""
    panels = []
    for n, runs in farms.items():
        run = sorted(runs, key=lambda r: r["wall_seconds"])[len(runs) // 2]
        panels.append((f"{n} server{'s' if n > 1 else ''}", farm_timeline.load(run["stats_path"])))
    farm_timeline.draw(panels, picture, title=f"{scene}: the farm at each size")


def instruction_count(cmd, work, tag, timeout):
    """Instructions executed by cmd and every process it starts (callgrind,
    --trace-children): a count of work done that noise and shared cores do
    not change, so the farm's overhead can be told from contention."""
    prefix = os.path.join(work, f"{tag}.cg")
    vg = ["valgrind", "--tool=callgrind", "--trace-children=yes", f"--callgrind-out-file={prefix}.%p"]
    run_timed(vg + cmd, os.path.join(work, tag + ".cg.log"), timeout * 100)
    total = 0
    for name in os.listdir(work):
        if name.startswith(os.path.basename(prefix) + "."):
            with open(os.path.join(work, name)) as f:
                for line in f:
                    if line.startswith("summary:"):
                        total += int(line.split()[1])
            os.remove(os.path.join(work, name))
    if total == 0:
        raise RunFailed(f"callgrind counted nothing: {shlex.join(cmd)}")
    return total


def bench_instructions(bins, scene, args, work):
    """reyes --threads 1 and the farm at each size, once each under callgrind."""
    name = os.path.splitext(os.path.basename(scene))[0]
    print(f"farm_efficiency: {os.path.relpath(scene, ROOT)}: instructions (callgrind)", file=sys.stderr)
    out = os.path.join(work, name + "-cg")
    single = instruction_count(reyes_command(bins, scene, out + ".exr", out + ".json"), work, name + "-cg-reyes",
                               args.timeout)
    rows = []
    for n in args.servers:
        # Under callgrind a process runs one thread at a time, some 50 times
        # slower: a server's heartbeats can wait longer than the dispatcher's
        # 5 s, and a server given up on renders its buckets for nothing.
        # Counted here is the farm's work when no server is lost.
        stats = out + f"{n}.json"
        farm = instruction_count(farm_command(bins, scene, out + f"{n}.exr", stats, n, heartbeat_timeout=3600),
                                 work, f"{name}-cg-farm{n}", args.timeout)
        wasted, lost = wasted_renders(load_json(stats, "dispatcher"))
        if lost:
            raise RunFailed(f"a server was given up on under callgrind ({stats}): its count includes lost work")
        rows.append({"servers": n, "instructions": farm, "work_efficiency": single / farm,
                     "renders_wasted": wasted})
    return {"scene": os.path.relpath(scene, ROOT), "single_instructions": single, "farm": rows}


def goals(results):
    """Goal verdicts on the heavy frame (or every scene without it): met only where measured and met everywhere."""
    judged = [r for r in results if r.get("heavy")] or results

    def verdict(servers, key, goal, at_most=False):
        values = [f[key] for r in judged for f in r["farm"] if servers is None or f["servers"] == servers]
        complete = values and all(not r["errors"] for r in judged)
        return {"servers": servers, "goal": goal, "values": values,
                "met": bool(complete) and all(v <= goal if at_most else v >= goal for v in values)}
    # Efficiencies are judged on the median of each round's own ratio (see paired()).
    pinned = [r["farm_one_core"]["work_efficiency_paired"] for r in judged if r.get("farm_one_core")]
    return {"work_efficiency": verdict(WORK_GOAL_SERVERS, "work_efficiency_paired", WORK_GOAL),
            "work_efficiency_one_core": {"servers": WORK_GOAL_SERVERS, "goal": WORK_GOAL, "values": pinned,
                                         "met": bool(pinned) and all(v >= WORK_GOAL for v in pinned)},
            "parallel_efficiency": verdict(PARALLEL_GOAL_SERVERS, "parallel_efficiency_paired", PARALLEL_GOAL),
            "dispatcher_cpu_per_megapixel": verdict(None, "dispatcher_cpu_per_megapixel", DISPATCHER_CPU_GOAL,
                                                    at_most=True)}


def percent(x):
    return f"{100 * x:.1f}%"


def markdown(report):
    cores = report["cores"]
    lines = [f"# Farm efficiency: single-threaded local servers on a {cores}-core machine", ""]
    for r in report["scenes"]:
        lines += [f"## {r['scene']}", ""]
        if "single" in r:
            s = r["single"]
            c = r["single_one_core"]
            lines += ["| run | wall (s) | CPU (s) | speedup T1/TN | parallel eff. "
                      "| work eff. | load+sort Σ (s) | extra load+sort (s) | extra process start (s) "
                      "| extra grids diced | MiB moved | buckets rendered twice | forced switches | dispatcher CPU (s/MP) | image |",
                      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
                      f"| reyes --threads 1, on one core (T1) | {c['wall_seconds']:.2f} | "
                      f"{c['measured_cpu_seconds']:.2f} | 1.00 | | | | | | "
                      f"({s['grids_diced']:.0f} grids) | | | | | reference |",
                      f"| reyes --threads 1, unconfined | {s['wall_seconds']:.2f} | {s['measured_cpu_seconds']:.2f} "
                      "| | | | | | | | | | | | |"]
            if r.get("single_threaded"):
                t = r["single_threaded"]
                lines.append(f"| reyes --threads {t['threads']}, one process on the {t['threads']} cores "
                             f"| {t['wall_seconds']:.2f} | {t['measured_cpu_seconds']:.2f} "
                             f"| {c['wall_seconds'] / t['wall_seconds']:.2f} "
                             f"| {percent(t['parallel_efficiency'])} (rounds: "
                             f"{percent(t['parallel_efficiency_paired'])}) (the renderer's own) | | | | | | | | | | |")
            if r.get("single_loaded"):
                ld = r["single_loaded"]
                lines.append(f"| reyes --threads 1 on each of the {ld['copies']} cores at once (CPU: each copy) "
                             f"| {ld['wall_seconds']:.2f} | {ld['measured_cpu_seconds']:.2f} | | "
                             f"| {percent(ld['machine_efficiency'])} (the machine loaded) | | | | | | | | | |")
            for f in r["farm"]:
                par = (percent(f["parallel_efficiency"]) + f" (rounds: {percent(f['parallel_efficiency_paired'])})"
                       + ("" if f["parallel_efficiency_meaningful"] else " *"))
                extra_ls = f"{f['extra_load_sort_seconds']:.2f}" if "extra_load_sort_seconds" in f else ""
                lines.append(
                    f"| farm, {f['servers']} server{'s' if f['servers'] > 1 else ''} | {f['wall_seconds']:.2f} "
                    f"| {f['measured_cpu_seconds']:.2f} | {f['speedup']:.2f} | {par} "
                    f"| {percent(f['work_efficiency'])} (rounds: {percent(f['work_efficiency_paired'])})"
                    + (f"; {percent(f['work_efficiency_loaded'])} against the loaded machine"
                       if "work_efficiency_loaded" in f else "") + " "
                    f"| {f['load_sort_seconds']:.2f} | {extra_ls} | {f['extra_process_start_cpu_seconds']:.2f} "
                    f"| {f['extra_grids_diced']:.0f} "
                    f"| {f['bytes_moved'] / 2**20:.1f} | {f['renders_wasted']:.0f} | {f['involuntary_switches']:.0f} "
                    f"| {f['dispatcher_cpu_per_megapixel']:.2f} "
                    f"| {'identical' if f['identical'] else 'DIFFERS'} |")
            if r.get("farm_one_core"):
                p = r["farm_one_core"]
                lines.append(
                    f"| farm, {p['servers']} servers, all on one core | {p['wall_seconds']:.2f} "
                    f"| {p['measured_cpu_seconds']:.2f} | | "
                    f"| {percent(p['work_efficiency'])} (rounds: {percent(p['work_efficiency_paired'])}) "
                    f"| {p['load_sort_seconds']:.2f} | | | | {p['bytes_moved'] / 2**20:.1f} | {p['renders_wasted']:.0f} "
                    f"| {p['involuntary_switches']:.0f} | | {'identical' if p['identical'] else 'DIFFERS'} |")
        if r.get("timeline"):
            lines.append(f"\nTimeline of each farm size: {r['timeline']}")
        if r.get("model"):
            lines += ["", farm_model.markdown(r["scene"], r["model"])]
        for e in r["errors"]:
            lines.append(f"\nFAILED: {e}")
        lines.append("")
    g = report["goals"]
    lines += [
        "Notes:",
        "",
        f"- Median of {report['runs']} run(s) each, taken in rounds (reyes, then each farm size, then again). Wall time is measured around the whole command (process start,"
        " scene load, render, image write, server shutdown); CPU is what the kernel counted for the command and"
        " the processes it waited for (for the farm: the dispatcher and all its local servers), start-up included.",
        "- T1 is the wall time of the whole reyes process confined to one core (taskset):"
        " `reyes --threads 1` alone compresses its image on a second core while it renders, so its own wall time"
        " is not a one-processor time.",
        f"- Parallel efficiency T1/(N·TN) is meaningful only up to N = {cores} on this {cores}-core machine;"
        " the values marked * run more servers than cores, so they share cores and say nothing about scaling.",
        "- Work efficiency = one-core reyes's CPU / the farm's CPU (all servers + dispatcher, whole processes):"
        " meaningful for every N, since it counts work done, not time.",
        "- 'rounds': the median of each round's own ratio (its farm run against its own one-core reyes, a minute"
        " apart at most), beside the ratio of the medians: a drift of the machine's speed between rounds cancels in"
        " it. The goals are judged on it.",
        "- The machine loaded: reyes --threads 1 on every core at once, one copy pinned to each core; its CPU is"
        " each copy's. Its work efficiency (one-core reyes alone / each copy) is what sharing the machine costs"
        " any process (caches, memory, the host), farm or not. 'Against the loaded machine' divides the farm's CPU"
        " into that copy's instead: the farm's own overhead.",
        "- Redundant work: every server loads and sorts the whole scene (load+sort Σ, CPU seconds; 'extra' is Σ minus the one"
        " server's load+sort), a grid straddling buckets of different servers is diced by each"
        " ('extra grids diced' = Σ servers' grids − reyes's), a bucket copied to an idle server at the frame's end"
        " may be rendered by both ('buckets rendered twice' = Σ the servers' own count of renders − the frame's"
        " buckets), and bytes moved = scene out + tiles back.",
        f"- Extra process start: each process spends {report['process_start_cpu_seconds']:.3f} s of CPU before"
        " main (dynamic linking, static constructors; measured as `reyes-server --help`); the farm starts N"
        " servers and a dispatcher where the single process starts once. It is inside the servers' CPU.",
        "- Forced switches: the times the kernel took a core from a server to run another task (getrusage"
        " ru_nivcsw, summed over the servers). Servers run as batch work with a 100 ms time slice"
        " (server/batch_scheduling.h), so servers sharing a core take turns every 100 ms, not every millisecond or so.",
        "- Image: the farm's EXR compared with reyes's pixel for pixel (exact float equality).",
        f"- Goal: work efficiency ≥ {percent(WORK_GOAL)} at {WORK_GOAL_SERVERS} servers: "
        f"{'met' if g['work_efficiency']['met'] else 'NOT met'} "
        f"({', '.join(percent(v) for v in g['work_efficiency']['values']) or 'not measured'}).",
        f"- The same goal with the farm on one core ('all on one core': the dispatcher and its {WORK_GOAL_SERVERS}"
        " servers confined to the core the one-core reyes runs on, taking turns on it; no process runs beside"
        " another on a second core, so none pays for sharing caches and memory with one, as the one-core reyes"
        " does not): "
        f"{'met' if g['work_efficiency_one_core']['met'] else 'NOT met'} "
        f"({', '.join(percent(v) for v in g['work_efficiency_one_core']['values']) or 'not measured'}).",
        f"- Goal: parallel efficiency ≥ {percent(PARALLEL_GOAL)} at {PARALLEL_GOAL_SERVERS} servers: "
        f"{'met' if g['parallel_efficiency']['met'] else 'NOT met'} "
        f"({', '.join(percent(v) for v in g['parallel_efficiency']['values']) or 'not measured'}).",
        f"- Goal: the dispatcher's CPU ≤ {DISPATCHER_CPU_GOAL} s per output megapixel: "
        f"{'met' if g['dispatcher_cpu_per_megapixel']['met'] else 'NOT met'} "
        f"({', '.join(f'{v:.2f}' for v in g['dispatcher_cpu_per_megapixel']['values']) or 'not measured'}).",
        f"- Goals are judged on {'the heavy frame' if any(r.get('heavy') for r in report['scenes']) else 'every scene'}.",
        "- Work efficiency counts whole processes: the CPU the kernel accounted to the command and every process"
        " it waited for (getrusage RUSAGE_CHILDREN), start-up and exit included.",
        f"- For comparison: {PEERS}.",
    ]
    # With as many servers as cores, the frame cannot take less wall time than
    # all the CPU time spread over all the cores: T_N >= CPU_N / cores, hence
    # T1 / (N * T_N) <= T1 / CPU_N. A farm that uses more CPU than reyes's
    # wall time cannot reach 100%, however well it overlaps.
    for r in report["scenes"]:
        for f in r["farm"]:
            if f["servers"] == cores and "single" in r:
                ceiling = r["single_one_core"]["wall_seconds"] / f["measured_cpu_seconds"]
                lines.append(f"- {r['scene']}, {cores} servers: the farm used {f['measured_cpu_seconds']:.2f} s of CPU, so"
                             f" its wall time is at least {f['measured_cpu_seconds'] / cores:.2f} s and its parallel"
                             f" efficiency at most T1/CPU = {percent(ceiling)} (measured"
                             f" {percent(f['parallel_efficiency'])}).")
                if r.get("single_threaded"):
                    t = r["single_threaded"]
                    lines.append(f"- {r['scene']}: `reyes --threads {cores}`, one process on the {cores} cores,"
                                 f" reached {percent(t['parallel_efficiency_paired'])} parallel efficiency (rounds),"
                                 f" the farm at {cores} servers {percent(f['parallel_efficiency_paired'])}: what this"
                                 " machine gives the renderer itself, with no farm, is the measure of the farm's.")
    if report["load_average_before"] > 0.5:
        lines.append(f"- WARNING: the machine was busy (1-minute load average {report['load_average_before']:.1f}"
                     " before the benchmark): wall times, speedups and parallel efficiencies are not trustworthy;"
                     " rerun on an idle machine.")
    for r in report["scenes"]:
        for f in r["farm"]:
            if abs(f["measured_cpu_seconds"] - f["cpu_seconds"]) > 0.1 * f["cpu_seconds"] + 0.05:
                lines.append(f"- WARNING: {r['scene']}, {f['servers']} servers: the stats say {f['cpu_seconds']:.2f} s"
                             f" CPU, the kernel counted {f['measured_cpu_seconds']:.2f} s for the dispatcher and"
                             " the servers it waited for.")
            if f.get("servers_lost"):
                lines.append(f"- WARNING: {r['scene']}, {f['servers']} servers: a server missed its heartbeats in"
                             f" a median of {f['servers_lost']:.0f} time(s) a run; its buckets were rendered again.")
    if not report["all_identical"]:
        lines.append("- Some farm images DIFFER from the single-process image: the farm is broken.")
    if report.get("instructions"):
        lines += ["", "## Work efficiency in instructions", "",
                  "Instructions executed by every process (callgrind, `--trace-children`; one run each): the work"
                  " the farm adds, without the cost of processes sharing cores (cache refills, context switches)"
                  " that the CPU times above include.", "",
                  "| scene | reyes --threads 1 (G) | " + " | ".join(f"farm, {f['servers']} (G) | work eff."
                                                           for f in report["instructions"][0]["farm"]) + " |",
                  "|---|---|" + "---|---|" * len(report["instructions"][0]["farm"])]
        for r in report["instructions"]:
            lines.append(f"| {r['scene']} | {r['single_instructions'] / 1e9:.2f} | " + " | ".join(
                f"{f['instructions'] / 1e9:.2f} | {percent(f['work_efficiency'])}" for f in r["farm"]) + " |")
        lines += ["", "Buckets rendered twice in those runs (" + "; ".join(
            f"{r['scene']}: " + ", ".join(f"{f.get('renders_wasted', 0):.0f} at {f['servers']}" for f in r["farm"])
            for r in report["instructions"]) + "). Under callgrind the dispatcher waits an hour for a"
            " heartbeat instead of 5 s: a process there runs some 50 times slower, one thread at a time."]
    return "\n".join(lines) + "\n"


def find_binaries(bin_dir):
    bins = {name: os.path.join(bin_dir, name) for name in ("reyes", "reyes-dispatch", "reyes-server")}
    missing = [p for p in bins.values() if not os.access(p, os.X_OK)]
    return bins, missing


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=5, help="runs per configuration; the median is reported")
    parser.add_argument("--scenes", nargs="+", default=DEFAULT_SCENES, help="RIB scenes (relative to the source tree)")
    parser.add_argument("--servers", type=int, nargs="+", default=DEFAULT_SERVERS, help="farm sizes to measure")
    parser.add_argument("--build", "--build-dir", dest="build", default=os.path.join(ROOT, "build"),
                        help="CMake build directory (binaries in BUILD/bin)")
    parser.add_argument("--bin-dir", help="directory of reyes, reyes-dispatch, reyes-server (default BUILD/bin)")
    parser.add_argument("--model", help="the scale model's binary (default BIN_DIR/farm_model)")
    parser.add_argument("--out", default=os.path.join(ROOT, "out", "bench"))
    parser.add_argument("--timeout", type=float, default=900, help="seconds allowed for one render")
    parser.add_argument("--keep", action="store_true", help="keep the work directory (images, stats, logs)")
    parser.add_argument("--dry-run", action="store_true", help="check inputs and print the commands only")
    parser.add_argument("--instructions", action="store_true",
                        help="also count instructions under callgrind, once per configuration (slow: about a minute"
                             " per farm run of spheres4000)")
    args = parser.parse_args()
    if args.runs < 1 or any(n < 1 for n in args.servers):
        parser.error("--runs and --servers must be positive")

    bin_dir = os.path.abspath(args.bin_dir or os.path.join(args.build, "bin"))
    bins, missing = find_binaries(bin_dir)
    args.model = args.model or os.path.join(bin_dir, "farm_model")
    heavy = HEAVY in args.scenes
    scenes = [s if os.path.isabs(s) else os.path.join(ROOT, s) for s in args.scenes if s != HEAVY]
    if heavy:
        scenes.insert(args.scenes.index(HEAVY), os.path.join(ROOT, HEAVY_SOURCE))
    absent = [s for s in scenes if not os.path.isfile(s)]
    problems = [f"missing binary {p} (build it: cmake --build {args.build} --target reyes reyes-server reyes-dispatch)"
                for p in missing] + [f"missing scene {s}" for s in absent]
    if shutil.which("taskset") is None:
        problems.append("taskset not found (util-linux)")
    if shutil.which("idiff") is None:
        problems.append("idiff not found (openimageio-tools; bash deploy/install-deps.sh)")
    if args.instructions and shutil.which("valgrind") is None:
        problems.append("valgrind not found (needed by --instructions; bash deploy/install-deps.sh)")

    if args.dry_run:
        for s in scenes:
            print(shlex.join(reyes_command(bins, s, "WORK/reyes.exr", "WORK/reyes.json")))
            for n in args.servers:
                print(shlex.join(farm_command(bins, s, f"WORK/farm{n}.exr", f"WORK/farm{n}.json", n)))
            if WORK_GOAL_SERVERS in args.servers:
                n = WORK_GOAL_SERVERS
                print(shlex.join(process_timing.one_core() + farm_command(bins, s, f"WORK/farm{n}1core.exr",
                                                                          f"WORK/farm{n}1core.json", n)))
        print(f"farm_efficiency: {args.runs} run(s) each; report to {args.out}")
        for p in problems:
            print("farm_efficiency: " + p, file=sys.stderr)
        return 1 if problems else 0
    if problems:
        for p in problems:
            print("farm_efficiency: " + p, file=sys.stderr)
        return 2

    os.makedirs(args.out, exist_ok=True)
    # Other processes on the cores make every wall time (and so speedup) meaningless.
    load_before = os.getloadavg()[0]
    PROCESS_START_CPU[0] = process_start_cpu(bins["reyes-server"])
    work = tempfile.mkdtemp(prefix="farm_efficiency-")
    if heavy:
        scenes[args.scenes.index(HEAVY)] = write_heavy_scene(work)
    try:
        results = [bench_scene(bins, s, args, work) for s in scenes]
        for r, s in zip(results, scenes):
            r["heavy"] = os.path.basename(s) == "spheres4000_heavy.rib"
            if r["heavy"]:
                r["scene"] = f"{HEAVY_SOURCE} at {', '.join(HEAVY_SETTINGS.values())}"
        modelled = [(os.path.basename(r["scene"]), r["model"]) for r in results if r.get("model")]
        if modelled:
            picture = os.path.join(args.out, "farm_model.png")
            try:
                farm_model.draw(modelled, picture)
            except (OSError, ValueError, ImportError) as e:
                results[0]["errors"].append(f"scale model picture: {e}")
        instructions = []
        if args.instructions:
            try:
                instructions = [bench_instructions(bins, s, args, work) for s in scenes]
                for counted, r in zip(instructions, results):
                    counted["scene"] = r["scene"]  # the heavy frame by its name, not its work file
            except RunFailed as e:
                results[0]["errors"].append(f"instruction count: {e}")
    finally:
        if args.keep:
            print(f"farm_efficiency: work directory kept: {work}", file=sys.stderr)
        else:
            shutil.rmtree(work, ignore_errors=True)

    report = {
        "cores": os.cpu_count(),
        "load_average_before": load_before,
        "load_average_after": os.getloadavg()[0],
        "process_start_cpu_seconds": PROCESS_START_CPU[0],
        "runs": args.runs,
        "servers": args.servers,
        "server_threads": 1,
        "scenes": results,
        "all_identical": all(f["identical"] for r in results
                             for f in r["farm"] + ([r["farm_one_core"]] if "farm_one_core" in r else [])),
        "errors": [e for r in results for e in r["errors"]],
        "instructions": instructions,
    }
    report["goals"] = goals(results)
    text = markdown(report)
    with open(os.path.join(args.out, "farm_efficiency.json"), "w") as f:
        json.dump(report, f, indent=2)
    with open(os.path.join(args.out, "farm_efficiency.md"), "w") as f:
        f.write(text)
    print(text)
    # A failed run or a differing image is a failure; missed goals are reported, not fatal.
    return 1 if report["errors"] or not report["all_identical"] else 0


if __name__ == "__main__":
    sys.exit(main())
