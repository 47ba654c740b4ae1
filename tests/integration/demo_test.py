#!/usr/bin/env python3
"""`make demo` end to end (tests/bench/farm_demo.py): both farm renders, the
report, the two images (bit-identical) and the timeline picture. No timing
is checked: the speedup depends on what else the machine is doing.

Usage: demo_test.py BUILD_BIN_DIR SOURCE_DIR
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

BIN = ""
SRC = ""


class Demo(unittest.TestCase):
    def test_demo_reports_and_draws_both_runs(self):
        with tempfile.TemporaryDirectory() as tmp:
            r = subprocess.run([sys.executable, os.path.join(SRC, "tests", "bench", "farm_demo.py"), "--bin-dir", BIN,
                                "--dir", tmp], capture_output=True, text=True, timeout=280)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            out = os.path.join(tmp, "out")
            for line in ("1 server ", "2 servers", "speedup", "parallel efficiency",
                         "out/demo-1server.png, .exr and out/demo.png, .exr are bit-identical",
                         "timeline: out/demo-timeline.png"):
                self.assertIn(line, r.stdout)
            with open(os.path.join(out, "demo-report.txt")) as f:
                self.assertEqual(f.read(), r.stdout)
            for name in ("demo.png", "demo.exr", "demo-1server.png", "demo-1server.exr", "demo-timeline.png"):
                self.assertGreater(os.path.getsize(os.path.join(out, name)), 1000, name)
            with open(os.path.join(out, "demo-timeline.png"), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            for stats, servers in (("demo-stats-1server.json", 1), ("demo-stats.json", 2)):
                with open(os.path.join(out, stats)) as f:
                    s = json.load(f)
                self.assertEqual(len(s["servers"]), servers)
                kept = [b for b in s["timeline"]["buckets"] if not b["duplicate"]]
                self.assertEqual(len(kept), s["frames"][0]["buckets"], stats)


def main():
    global BIN, SRC
    BIN, SRC = sys.argv[1], sys.argv[2]
    unittest.main(argv=[sys.argv[0], *sys.argv[3:]], verbosity=2)


if __name__ == "__main__":
    main()
