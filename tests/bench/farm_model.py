#!/usr/bin/env python3
"""The farm's scale model: predicted wall time and parallel efficiency for
any number of servers, from one measured run.

A measured run's --stats file gives the trace (tests/bench/farm_model.cpp
says what it models): every bucket's render seconds (the timeline's bars),
a server's set-up (from the frame's start to its first bucket: the scene
shipped, loaded and sorted), the dispatcher's parse, its main thread's
seconds per tile (receive, check, journal, assemble, send) and its image
writer's seconds per tile, and the bytes of a tile and of the scene. The
model (build/bin/farm_model) runs the real bucket scheduler on a simulated
clock with those costs.

It is checked against this machine first (the same local servers, sharing
its cores), then predicts a cluster (every server on a machine of its own,
--latency and --bandwidth of the network) at 8 to 512 servers, and the same
frame at twice the resolution each way (4K: every bucket of the trace becomes
four of the same cost).

    python3 tests/bench/farm_model.py STATS.json --t1 SECONDS [--measured N=WALL ...]
        [--servers 8 32 128 512] [--latency 0.0002] [--bandwidth 1.25e9] [--build build]

--t1 is the whole `reyes --threads 1` process on one core (the efficiency's
numerator); --measured N=WALL the farm's measured wall time at N local
servers, to compare with the model's.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLUSTER_SERVERS = [8, 32, 128, 512]
# A cluster's network: 0.2 ms each way, 10 Gb/s.
CLUSTER_LATENCY, CLUSTER_BANDWIDTH = 0.0002, 1.25e9
# NetRenderMan's reported parallel efficiency on production frames.
NETRENDERMAN_BAND = (0.70, 0.80)
# The dispatcher's main-thread work, per tile (docs/farm.md names each).
MAIN_THREAD = ("receive", "check", "journal", "assemble", "send")


def trace_from_stats(stats, measured_cpu=None):
    """The model's trace from one run's --stats (a one-frame run; a local server).
    `measured_cpu`: the CPU seconds the kernel counted for that run's
    processes; what of it no timer of the farm accounts for (bucket bars, the
    dispatcher's busy time, scene loads) becomes the messaging cost per tile."""
    timeline = stats["timeline"]
    frame = timeline["frames"][0]
    bars = [b for b in timeline["buckets"] if b["frame"] == frame["frame"] and not b["duplicate"]]
    if not bars:
        raise ValueError("the stats have no bucket timeline")
    tiles = len(bars)
    busy = timeline["dispatcher_busy_seconds"]
    first_bucket = min(b["start"] for b in bars)
    servers = stats["servers"]
    message_per_tile = 0.0
    if measured_cpu is not None:
        seen = (sum(b["end"] - b["start"] for b in timeline["buckets"]) + sum(busy.values()) +
                len(servers) * max(0.0, first_bucket - frame["start"]))
        message_per_tile = max(0.0, measured_cpu - seen) / tiles
    return {
        "columns": frame["columns"],
        "rows": frame["rows"],
        "parse": frame["start"],
        "load_sort": max(0.0, first_bucket - frame["start"]),
        "scene_bytes": max(s["bytes_sent"] for s in servers),
        "tile_bytes": sum(s["bytes_received"] for s in servers) / tiles,
        "per_tile": sum(busy.get(k, 0.0) for k in MAIN_THREAD) / tiles,
        "writer_per_tile": busy.get("write", 0.0) / tiles,
        "message_per_tile": message_per_tile,
        # Closing the image and the process after the last tile.
        "finish": max(0.0, stats["wall_seconds"] - frame["end"]),
        "costs": {b["bucket"]: b["end"] - b["start"] for b in bars},
        "render_seconds": sum(b["end"] - b["start"] for b in bars),
    }


def scaled(trace, factor):
    """The same frame at `factor` times the resolution each way: a bucket of the
    trace becomes factor^2 buckets, each costing what it cost (the same pixels,
    and micropolygons of the same size in pixels)."""
    columns, rows = trace["columns"], trace["rows"]
    costs = {}
    for r in range(rows * factor):
        for c in range(columns * factor):
            costs[r * columns * factor + c] = trace["costs"].get((r // factor) * columns + c // factor, 0.0)
    out = dict(trace, columns=columns * factor, rows=rows * factor, costs=costs)
    out["render_seconds"] = sum(costs.values())
    return out


def write_trace(trace, path):
    with open(path, "w") as f:
        f.write(f"grid {trace['columns']} {trace['rows']}\n")
        for key in ("parse", "load_sort", "scene_bytes", "tile_bytes", "per_tile", "writer_per_tile",
                    "message_per_tile", "finish"):
            f.write(f"{key} {trace[key]!r}\n")
        for b, seconds in sorted(trace["costs"].items()):
            f.write(f"cost {b} {seconds!r}\n")


def predict(model, trace, servers, cores=0, latency=0.0001, bandwidth=1e9, threads=1, loaded_speed=1.0):
    """The model's prediction (a dict: wall_seconds, ...) for `servers` servers.
    `loaded_speed`: a core's speed with all `cores` busy, against one alone."""
    with tempfile.NamedTemporaryFile("w", suffix=".trace", delete=False) as f:
        path = f.name
    try:
        write_trace(trace, path)
        r = subprocess.run([model, path, "--servers", str(servers), "--threads", str(threads), "--cores", str(cores),
                            "--loaded-speed", str(loaded_speed), "--latency", str(latency), "--bandwidth", str(bandwidth)],
                           capture_output=True, text=True, timeout=600)
        if r.returncode != 0:
            raise RuntimeError(f"farm_model failed: {r.stderr.strip()}")
        return json.loads(r.stdout)
    finally:
        os.unlink(path)


def serial_parts(trace, servers):
    """What does not shrink with more servers, in seconds of the frame's wall time."""
    tiles = len(trace["costs"])
    return {
        "dispatcher parse": trace["parse"],
        "scene load and sort (on every server)": trace["load_sort"],
        "dispatcher main thread (all tiles)": trace["per_tile"] * tiles,
        "image writer (all tiles)": trace["writer_per_tile"] * tiles,
        "render, ideal share": trace["render_seconds"] / servers,
    }


def ceiling(trace, servers):
    """The part that sets the ceiling at `servers`: the largest serial part."""
    parts = serial_parts(trace, servers)
    parts.pop("render, ideal share")
    return max(parts.items(), key=lambda kv: kv[1])


def study(model, stats, t1, measured, cores, cluster_servers, latency, bandwidth, loaded_speed=1.0,
          measured_cpu=None):
    """The model checked against measured local runs, and its cluster predictions.
    `loaded_speed`: on this machine, a core's speed with every core busy
    against one busy alone (farm_efficiency.py measures it: reyes on every
    core at once); a cluster's servers each have a machine of their own.
    `measured_cpu`: the kernel's CPU seconds for the traced run (see
    trace_from_stats)."""
    trace = trace_from_stats(stats, measured_cpu)
    check = []
    for n, wall in sorted(measured.items()):
        p = predict(model, trace, n, cores=cores, loaded_speed=loaded_speed)
        check.append({"servers": n, "measured_wall_seconds": wall, "model_wall_seconds": p["wall_seconds"],
                      "error": p["wall_seconds"] / wall - 1})
    resolutions = []
    for label, factor in (("as measured", 1), ("4K (2x each way)", 2)):
        t = scaled(trace, factor) if factor > 1 else trace
        # The one-core time grows with the render work; parse and load stay.
        t1_here = t1 + (t["render_seconds"] - trace["render_seconds"])
        rows = []
        for n in cluster_servers:
            p = predict(model, t, n, cores=0, latency=latency, bandwidth=bandwidth)
            part, seconds = ceiling(t, n)
            rows.append({"servers": n, "wall_seconds": p["wall_seconds"],
                         "parallel_efficiency": t1_here / (n * p["wall_seconds"]),
                         "duplicate_seconds": p["duplicate_seconds"], "ceiling": part,
                         "ceiling_seconds": seconds})
        resolutions.append({"resolution": label, "columns": t["columns"], "rows": t["rows"], "t1_seconds": t1_here,
                            "predictions": rows})
    return {"trace": {k: v for k, v in trace.items() if k != "costs"}, "check": check, "cluster": resolutions,
            "cores": cores, "loaded_speed": loaded_speed, "latency_seconds": latency,
            "bandwidth_bytes_per_second": bandwidth}


def check_rounds(model, rounds, cores):
    """The model checked round by round: each round's one-server run traced,
    and the same round's farm sizes predicted from it, with that round's
    loaded speed. `rounds`: dicts of stats, measured_cpu, loaded_speed and
    measured ({servers: wall}). On a host whose speed drifts between minutes
    (this VM's does, by 30%), a round compares runs a minute apart at most,
    where the median run's trace may come from another minute than the
    median wall time of another farm size. Per farm size: every round's
    error and their median."""
    errors = {}
    for r in rounds:
        trace = trace_from_stats(r["stats"], r.get("measured_cpu"))
        for n, wall in sorted(r["measured"].items()):
            p = predict(model, trace, n, cores=cores, loaded_speed=r.get("loaded_speed", 1.0))
            errors.setdefault(n, []).append(p["wall_seconds"] / wall - 1)
    return [{"servers": n, "errors": e, "median_error": statistics.median(e)} for n, e in sorted(errors.items())]


def markdown(name, result):
    lines = [f"### Scale model: {name}", ""]
    tr = result["trace"]
    lines.append(f"Trace: {tr['columns']}x{tr['rows']} buckets, render {tr['render_seconds']:.2f} s in all, "
                 f"parse {tr['parse']:.3f} s, server set-up {tr['load_sort']:.3f} s, dispatcher "
                 f"{tr['per_tile'] * 1e6:.0f} us + writer {tr['writer_per_tile'] * 1e6:.0f} us per tile, "
                 f"messaging {tr.get('message_per_tile', 0.0) * 1e6:.0f} us per tile (CPU no timer sees).")
    lines.append("")
    if result["check"]:
        lines += [f"Checked against this machine ({result['cores']} cores shared by the local servers and the "
                  f"dispatcher; a core runs at {result.get('loaded_speed', 1.0) * 100:.0f}% of its speed alone while "
                  "all are busy, as measured, and at most 100%):", "", "| servers | measured wall | model wall | error |", "|---|---|---|---|"]
        for c in result["check"]:
            lines.append(f"| {c['servers']} | {c['measured_wall_seconds']:.2f} s | {c['model_wall_seconds']:.2f} s "
                         f"| {c['error'] * 100:+.0f}% |")
        lines.append("")
    if result.get("check_rounds"):
        lines += ["Checked round by round (each round's one-server run traced, the same round's farm sizes "
                  "predicted from it):", "", "| servers | median error | each round |", "|---|---|---|"]
        for c in result["check_rounds"]:
            lines.append(f"| {c['servers']} | {c['median_error'] * 100:+.0f}% | "
                         + ", ".join(f"{e * 100:+.0f}%" for e in c["errors"]) + " |")
        lines.append("")
    lines.append(f"Predicted on a cluster (a machine per server, latency {result['latency_seconds'] * 1e3:.1f} ms, "
                 f"{result['bandwidth_bytes_per_second'] / 1e9:.2f} GB/s):")
    lines.append("")
    lines += ["| frame | servers | wall | parallel efficiency | ceiling set by |", "|---|---|---|---|---|"]
    for res in result["cluster"]:
        for p in res["predictions"]:
            lines.append(f"| {res['resolution']} | {p['servers']} | {p['wall_seconds']:.2f} s | "
                         f"{p['parallel_efficiency'] * 100:.0f}% | {p['ceiling']} ({p['ceiling_seconds']:.2f} s) |")
    lines.append("")
    return "\n".join(lines)


def draw(results, picture):
    """Efficiency against servers for every scene and resolution, against NetRenderMan's band."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.axhspan(*NETRENDERMAN_BAND, color="0.88", label="NetRenderMan, 70-80%")
    for name, result in results:
        for res in result["cluster"]:
            xs = [p["servers"] for p in res["predictions"]]
            ys = [p["parallel_efficiency"] for p in res["predictions"]]
            ax.plot(xs, ys, marker="o", label=f"{name}, {res['resolution']}")
    ax.set_xscale("log", base=2)
    ax.set_ylim(0, 1.05)
    ax.set_xlabel("servers (one machine each)")
    ax.set_ylabel("parallel efficiency (model)")
    ax.set_title("The farm's scale model")
    ax.legend(fontsize=7)
    fig.tight_layout()
    os.makedirs(os.path.dirname(picture) or ".", exist_ok=True)
    fig.savefig(picture, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("stats")
    ap.add_argument("--t1", type=float, required=True)
    ap.add_argument("--measured", nargs="*", default=[], help="N=WALL")
    ap.add_argument("--servers", type=int, nargs="+", default=CLUSTER_SERVERS)
    ap.add_argument("--cores", type=float, default=os.cpu_count() or 1)
    ap.add_argument("--loaded-speed", type=float, default=1.0,
                    help="a core's speed with every core busy, against one busy alone (measured)")
    ap.add_argument("--latency", type=float, default=CLUSTER_LATENCY)
    ap.add_argument("--bandwidth", type=float, default=CLUSTER_BANDWIDTH)
    ap.add_argument("--measured-cpu", type=float,
                    help="CPU seconds the kernel counted for the traced run (its unseen part is spread per tile)")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--plot")
    args = ap.parse_args()
    with open(args.stats) as f:
        stats = json.load(f)
    measured = {int(n): float(w) for n, w in (m.split("=") for m in args.measured)}
    model = os.path.join(args.build, "bin", "farm_model")
    result = study(model, stats, args.t1, measured, args.cores, args.servers, args.latency, args.bandwidth,
                   args.loaded_speed, args.measured_cpu)
    print(markdown(os.path.basename(args.stats), result))
    if args.plot:
        draw([(os.path.basename(args.stats), result)], args.plot)


if __name__ == "__main__":
    sys.exit(main())
