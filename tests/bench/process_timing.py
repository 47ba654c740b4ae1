"""Whole-process timing on one pinned core: the time a user waits for.

The benchmarks under tests/bench that quote a speed or compare
configurations time the whole command (process start, loading libraries,
parse, render, image write, exit) confined to one core with taskset, and
report its wall time with its CPU time (user + system of the process and of
every child it waited for) beside it. A time taken inside the process, or
CPU time minus an empty render's, would hide what start-up costs.
"""
import os
import resource
import shutil
import subprocess
import time


def one_core():
    """taskset confining a command to one of the CPUs this process may use."""
    if shutil.which("taskset") is None:
        raise RuntimeError("taskset not found (util-linux)")
    return ["taskset", "-c", str(min(os.sched_getaffinity(0)))]


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


class Timing:
    def __init__(self, wall, cpu, completed):
        self.wall, self.cpu, self.completed = wall, cpu, completed


def run(cmd, pinned=True, check=True, **kwargs):
    """Runs cmd (on one core unless pinned=False) to completion, with
    subprocess.run's keyword arguments; returns a Timing: wall and CPU
    seconds, and the CompletedProcess. Only one command may run at a time:
    the CPU time is what this process's children used meanwhile."""
    cpu_before = children_cpu()
    start = time.monotonic()
    completed = subprocess.run(one_core() + cmd if pinned else cmd, check=check, **kwargs)
    wall = time.monotonic() - start
    return Timing(wall, children_cpu() - cpu_before, completed)
