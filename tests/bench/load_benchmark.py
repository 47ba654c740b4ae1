#!/usr/bin/env python3
"""What loading a scene costs a render server, in CPU instructions.

Runs load_bench (parse + RI, FrameContext, PreparedScene; no rendering) under
callgrind and prints the inclusive instruction count of each phase. Instruction
counts, unlike wall time, do not depend on what else the machine is doing.

    python3 tests/bench/load_benchmark.py [--build build] [--top 20] [scene.rib]
"""
import argparse
import os
import re
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# Phase name, and the function whose inclusive cost it is.
PHASES = [
    ("parse + RI", r"reyes::parseRibString\("),
    ("FrameContext", r"reyes::FrameContext::FrameContext\("),
    ("PreparedScene", r"reyes::PreparedScene::PreparedScene\("),
]


def annotate(profile, inclusive):
    args = ["callgrind_annotate", "--threshold=100", profile]
    if inclusive:
        args.insert(1, "--inclusive=yes")
    return subprocess.run(args, check=True, capture_output=True, text=True).stdout


def cost(line):
    return int(line.split()[0].replace(",", ""))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scene", nargs="?", default=os.path.join(ROOT, "scenes/bench/spheres4000.rib"))
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--top", type=int, default=0, help="also list the N functions with the most self cost")
    args = parser.parse_args()

    binary = os.path.join(args.build, "bin", "load_bench")
    with tempfile.TemporaryDirectory() as tmp:
        profile = os.path.join(tmp, "load.cg")
        subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + profile, binary, args.scene],
                       check=True, capture_output=True)
        inclusive = annotate(profile, True).splitlines()
        total = 0
        for name, pattern in PHASES:
            found = [cost(l) for l in inclusive if re.search(pattern, l)]
            n = max(found) if found else 0
            total += n
            print(f"{name:14s} {n / 1e6:9.1f} M instructions")
        print(f"{'total':14s} {total / 1e6:9.1f} M instructions")
        if args.top:
            print(f"\nTop {args.top} functions by self cost (whole program):")
            lines = [l for l in annotate(profile, False).splitlines() if re.match(r"^\s*[\d,]+ \(", l)]
            for l in lines[1:args.top + 1]:
                print("  " + l[:160])


if __name__ == "__main__":
    main()
