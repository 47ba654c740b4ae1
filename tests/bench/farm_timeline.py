#!/usr/bin/env python3
"""The farm's timeline: where the time of a farm render went, drawn from
`reyes-dispatch --stats` files.

    python3 tests/bench/farm_timeline.py STATS.json [STATS.json ...] -o timeline.png [--title T]

One panel per stats file (one farm run), all on one time axis. Each server
is a row with a lane per render thread, and each bucket a bar from its start
to its end in the server's colour, a shade lighter on every other bucket row
of the image, so that the rows it works down through can be told apart;
buckets rendered twice (the second copy dropped) are hatched. The
dispatcher's own work is the last row, a lane for each kind. Dashed lines
mark each written frame. On the right, the frame's buckets coloured by the
server that rendered them: the strips the scheduler cut. Prints a line per
run. The keys read are the --stats contract (docs/farm.md).
"""
import argparse
import os
import sys


def _use_debian_python():
    # matplotlib comes from Debian's packages (deploy/install-deps.sh); a
    # python3 earlier on PATH (pyenv, venv) may lack it.
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        debian = "/usr/bin/python3"
        if os.path.exists(debian) and os.path.realpath(sys.executable) != os.path.realpath(debian) \
                and not os.environ.get("NETREYES_TIMELINE_REEXEC"):
            os.environ["NETREYES_TIMELINE_REEXEC"] = "1"
            os.execv(debian, [debian] + sys.argv)
        raise


_use_debian_python()

import json  # noqa: E402

TIMELINE_KEYS = ("frames", "buckets", "dispatcher", "dispatcher_busy_seconds")
FRAME_KEYS = ("frame", "columns", "rows", "start", "end")
BUCKET_KEYS = ("frame", "bucket", "server", "thread", "start", "end", "duplicate")
SPAN_KEYS = ("what", "start", "end")
# The dispatcher's kinds of work, in the order of its lanes.
DISPATCHER_WORK = ("parse", "receive", "check", "journal", "assemble", "wait for writer", "write", "send")
SERVER_COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf")
WORK_COLOURS = {"parse": "#7f7f7f", "receive": "#393b79", "check": "#637939", "journal": "#8c6d31",
                "assemble": "#843c39", "wait for writer": "#d6616b",
                "write": "#7b4173", "send": "#3182bd"}


def load(path):
    """The stats, with every timeline key checked: a missing one raises ValueError naming it."""
    with open(path) as f:
        stats = json.load(f)
    for key in ("wall_seconds", "dispatcher_cpu_seconds", "servers", "timeline"):
        if key not in stats:
            raise ValueError(f"{path} lacks {key}")
    t = stats["timeline"]
    checks = [(TIMELINE_KEYS, [t], "section"), (FRAME_KEYS, t.get("frames", []), "frame"),
              (BUCKET_KEYS, t.get("buckets", []), "bucket"), (SPAN_KEYS, t.get("dispatcher", []), "dispatcher span")]
    for keys, items, what in checks:
        for item in items:
            missing = [k for k in keys if k not in item]
            if missing:
                raise ValueError(f"{path}: a timeline {what} lacks {', '.join(missing)}")
    return stats


def summary(stats):
    """The figures of one run: wall, CPU, and per server its buckets and how
    busy its threads were over the frames (bar time / (threads x frame time))."""
    t = stats["timeline"]
    frame_time = sum(f["end"] - f["start"] for f in t["frames"]) or stats["wall_seconds"]
    servers = []
    for s in stats["servers"]:
        bars = [b for b in t["buckets"] if b["server"] == s["name"]]
        busy = sum(b["end"] - b["start"] for b in bars)
        servers.append({"name": s["name"], "threads": s["threads"], "buckets": s["buckets"],
                        "cpu_seconds": s["cpu_seconds"], "duplicates": sum(b["duplicate"] for b in bars),
                        "busy": busy / (max(1, s["threads"]) * frame_time)})
    return {"wall_seconds": stats["wall_seconds"], "frame_seconds": frame_time,
            "server_cpu_seconds": sum(s["cpu_seconds"] for s in stats["servers"]),
            "dispatcher_cpu_seconds": stats["dispatcher_cpu_seconds"],
            "dispatcher_busy_seconds": t["dispatcher_busy_seconds"], "servers": servers}


def describe(label, stats):
    s = summary(stats)
    per_server = ", ".join(f"{v['buckets']} buckets ({100 * v['busy']:.0f}% busy)" for v in s["servers"])
    return (f"{label}: wall {s['wall_seconds']:.2f} s, CPU {s['server_cpu_seconds']:.2f} s servers + "
            f"{s['dispatcher_cpu_seconds']:.2f} s dispatcher; {per_server}")


def _lighter(colour, amount):
    from matplotlib.colors import to_rgb
    return tuple(c + (1 - c) * amount for c in to_rgb(colour))


def _draw_run(ax, grid_ax, stats, title):
    """One run: returns nothing; draws its rows into ax and its bucket map into grid_ax."""
    import numpy as np
    t = stats["timeline"]
    names = [s["name"] for s in stats["servers"]]
    threads = {s["name"]: max(1, s["threads"]) for s in stats["servers"]}
    buckets = {s["name"]: s["buckets"] for s in stats["servers"]}
    columns = {f["frame"]: f["columns"] for f in t["frames"]}
    y, ticks, labels = 0.0, [], []
    lane_of = {}
    for i, name in enumerate(names):  # top to bottom: servers, then the dispatcher
        for k in range(threads[name]):
            lane_of[(name, k)] = y
            y += 1
        ticks.append(y - threads[name] / 2)
        more = f", {threads[name]} threads" if threads[name] > 1 else ""
        labels.append(f"server {i + 1}\n{buckets[name]} buckets{more}")
        y += 0.5
    kinds = [w for w in DISPATCHER_WORK if any(d["what"] == w for d in t["dispatcher"])]
    kinds += sorted({d["what"] for d in t["dispatcher"]} - set(kinds))
    work_lane = {}
    for w in kinds:
        work_lane[w] = y
        y += 0.6
    if kinds:
        ticks.append(work_lane[kinds[0]] + 0.3 * len(kinds))
        labels.append("dispatcher")

    for i, name in enumerate(names):
        colour = SERVER_COLOURS[i % len(SERVER_COLOURS)]
        for k in range(threads[name]):
            for dup in (False, True):
                bars = [b for b in t["buckets"] if b["server"] == name and b["thread"] == k and b["duplicate"] == dup]
                if not bars:
                    continue
                spans = [(b["start"], b["end"] - b["start"]) for b in bars]
                shades = [colour if (b["bucket"] // max(1, columns.get(b["frame"], 1))) % 2 == 0
                          else _lighter(colour, 0.45) for b in bars]
                ax.broken_barh(spans, (lane_of[(name, k)] + 0.1, 0.8), facecolors=shades, linewidth=0,
                               hatch="////" if dup else None, edgecolor="black" if dup else None)
    for w in kinds:
        spans = [(d["start"], max(d["end"] - d["start"], 1e-4)) for d in t["dispatcher"] if d["what"] == w]
        ax.broken_barh(spans, (work_lane[w] + 0.05, 0.5), facecolors=WORK_COLOURS.get(w, "#555555"), linewidth=0)
        ax.text(-0.005, work_lane[w] + 0.3, w, transform=ax.get_yaxis_transform(), ha="right", va="center",
                fontsize=6, color=WORK_COLOURS.get(w, "#555555"))
    for f in t["frames"]:
        ax.axvline(f["end"], color="black", linestyle="--", linewidth=0.8)
    ax.axvline(stats["wall_seconds"], color="black", linewidth=0.8)
    ax.set_ylim(y, -0.2)
    ax.set_yticks(ticks, labels, fontsize=8)
    ax.tick_params(axis="y", length=0, pad=48 if kinds else 4)
    ax.set_title(title, fontsize=9, loc="left")

    # The last frame's buckets, coloured by the server whose tile was kept.
    grid_ax.set_axis_off()
    if not t["frames"]:
        return
    f = t["frames"][-1]
    grid = np.full((f["rows"], f["columns"]), -1.0)
    for b in t["buckets"]:
        if b["frame"] == f["frame"] and not b["duplicate"] and b["server"] in names:
            grid[b["bucket"] // f["columns"], b["bucket"] % f["columns"]] = names.index(b["server"])
    from matplotlib.colors import ListedColormap
    cmap = ListedColormap(["#ffffff"] + [SERVER_COLOURS[i % len(SERVER_COLOURS)] for i in range(len(names))])
    grid_ax.imshow(grid + 1, cmap=cmap, vmin=0, vmax=len(names), interpolation="nearest")
    grid_ax.set_title("buckets by server", fontsize=8)


def draw(runs, path, title=None):
    """runs: (label, stats) pairs, drawn one above the other on one time axis, into the PNG `path`."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    heights = []
    for _, stats in runs:
        lanes = sum(max(1, s["threads"]) + 0.5 for s in stats["servers"])
        kinds = {d["what"] for d in stats["timeline"]["dispatcher"]}
        heights.append(max(2.5, lanes + 0.6 * len(kinds)))
    fig, axes = plt.subplots(len(runs), 2, figsize=(11, 0.9 + 0.32 * sum(heights) + 0.4 * len(runs)),
                             gridspec_kw={"width_ratios": [5, 1], "height_ratios": heights}, squeeze=False)
    end = max(stats["wall_seconds"] for _, stats in runs) * 1.02
    for (label, stats), (ax, grid_ax) in zip(runs, axes):
        _draw_run(ax, grid_ax, stats, f"{label}: {stats['wall_seconds']:.2f} s")
        ax.set_xlim(0, end)
        ax.grid(axis="x", linewidth=0.3, alpha=0.5)
    axes[-1][0].set_xlabel("seconds since reyes-dispatch started (dashed: frame written; solid: exit)")
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("stats", nargs="+", help="reyes-dispatch --stats files, one panel each")
    parser.add_argument("-o", "--output", required=True, help="the PNG to write")
    parser.add_argument("--title")
    args = parser.parse_args()
    try:
        runs = [(os.path.basename(p), load(p)) for p in args.stats]
    except (OSError, ValueError) as e:
        print(f"farm_timeline: {e}", file=sys.stderr)
        return 1
    draw(runs, args.output, args.title)
    for label, stats in runs:
        print(describe(label, stats))
    print(f"farm_timeline: wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
