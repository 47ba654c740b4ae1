#!/usr/bin/env python3
"""Hostile RIB input stays cheap: the reyes command on generated garbage, with
the bytes it writes to stderr and its peak memory (ru_maxrss) asserted.

Usage: hostile_input_test.py BUILD_BIN_DIR
"""
import os
import subprocess
import sys
import tempfile
import time
import unittest

BIN = ""

HEAD = 'Format 32 32 1\nDisplay "unused.exr" "file" "rgba"\nWorldBegin\n'
MiB = 1024 * 1024


def run(*args):
    """Runs reyes; returns (exit status, stderr bytes, peak memory in bytes, wall seconds)."""
    with tempfile.TemporaryFile() as err:
        start = time.monotonic()
        proc = subprocess.Popen([os.path.join(BIN, "reyes"), *args], stdout=subprocess.DEVNULL, stderr=err)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.monotonic() - start
        proc.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
        err.seek(0)
        return proc.returncode, err.read(), usage.ru_maxrss * 1024, wall


class HostileInput(unittest.TestCase):
    floor = 0  # peak memory of reyes on a trivial scene: the floor under every bound below

    @classmethod
    def setUpClass(cls):
        with tempfile.TemporaryDirectory() as d:
            rib = os.path.join(d, "tiny.rib")
            with open(rib, "w") as f:
                f.write(HEAD + "Sphere 1 -1 1 360\nWorldEnd\n")
            code, err, cls.floor, _ = run(rib, "-o", os.path.join(d, "x.exr"))
            assert code == 0, err

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.out = os.path.join(self.dir.name, "x.exr")

    def tearDown(self):
        self.dir.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_a_50_mb_name_is_quoted_in_80_characters(self):
        rib = self.write("name.rib", HEAD + 'Surface "' + "a" * 50_000_000 + '"\nSphere 1 -1 1 360\nWorldEnd\n')
        code, err, peak, _ = run(rib, "-o", self.out)
        self.assertEqual(code, 0, err[:500])
        text = err.decode()
        self.assertIn('name.rib:4:9: error: Surface: unknown surface shader "' + "a" * 80 + '..." (50000000 bytes)',
                      text)
        self.assertLess(len(err), 400)
        # The file's buffer (50 MB), the token read from it (a buffer grown by
        # doubling: up to 100 MB) and the request's value (50 MB): under four
        # copies of the name, 179 MB over the floor measured (the floor no
        # longer includes OpenImageIO's libraries, which used to hide most of
        # this); a fifth copy would fail this.
        self.assertLess(peak - self.floor, 4 * 50 * MiB, peak)

    def test_200000_unclosed_blocks_give_a_dozen_lines(self):
        rib = self.write("blocks.rib", HEAD + "AttributeBegin\n" * 200_000 + "WorldEnd\n")
        code, err, peak, _ = run(rib, "-o", self.out)
        self.assertEqual(code, 0, err[:500])
        lines = err.decode().splitlines()
        self.assertEqual(len([l for l in lines if "AttributeBegin is not closed before WorldEnd" in l]), 10)
        self.assertIn("error: 199990 more errors not shown (at most 10 of one kind and 100 in all are shown)", lines)
        self.assertLess(len(err), 2000)
        # The open blocks themselves (35 MB over the floor); every diagnostic kept would add 40 MB.
        self.assertLess(peak - self.floor, 60 * MiB, peak)

    def test_30_million_numbers_of_no_area_cost_their_array(self):
        rib = self.write("polygon.rib", HEAD + 'Polygon "P" [' + "0 " * 30_000_000 + "]\nWorldEnd\n")
        code, err, peak, wall = run(rib, "-o", self.out)
        self.assertEqual(code, 0, err[:500])
        self.assertIn("polygon.rib:4:1: warning: Polygon: the primitive has no area; nothing to render", err.decode())
        self.assertLess(len(err), 300)
        # A 60 MB file and 30 million doubles (240 MB): 160 MB over the floor
        # (1.5 GB before); one copy of the array more would fail this.
        self.assertLess(peak - self.floor, 60 * MiB + 30_000_000 * 8 * 1.25, peak)
        self.assertLess(wall, 30)  # 2 s here (9 s before); slack for a loaded machine

    def test_the_array_limit_names_the_request(self):
        rib = self.write("limit.rib", HEAD + 'Polygon "P" [' + "0 1 2 " * 100_000 + "]\nWorldEnd\n")
        code, err, _, _ = run(rib, "-o", self.out, "--max-array-bytes", "1M")
        self.assertEqual(code, 0, err[:500])
        self.assertIn("limit.rib:4:1: error: Polygon: its values take more than 1048576 bytes of memory "
                      "(the limit for one request, --max-array-bytes); refused", err.decode())
        self.assertLess(len(err), 300)

    def test_bare_numbers_count_against_the_limit(self):
        # Outside an array every number is a value of its own (about 140
        # bytes): two million of them would take 280 MB.
        rib = self.write("bare.rib", HEAD + "Sphere " + "0 " * 2_000_000 + "\nWorldEnd\n")
        code, err, peak, _ = run(rib, "-o", self.out, "--max-array-bytes", "64M")
        self.assertEqual(code, 0, err[:500])
        self.assertIn("bare.rib:4:1: error: Sphere: its values take more than 67108864 bytes", err.decode())
        # The values up to the limit, in a vector grown by doubling (up to
        # twice the limit), and the 4 MB file: 114 MB over the floor measured.
        self.assertLess(peak - self.floor, 2 * 64 * MiB + 4 * MiB, peak)

    def test_many_kinds_of_mistake_are_capped_too(self):
        rib = self.write("kinds.rib", HEAD + "".join(f"Unknown{i}\n" for i in range(50_000)) + "WorldEnd\n")
        code, err, _, _ = run(rib, "-o", self.out)
        self.assertEqual(code, 0, err[:500])
        lines = err.decode().splitlines()
        self.assertEqual(len([l for l in lines if "unknown request" in l]), 100)
        self.assertIn("error: 49900 more errors not shown (at most 10 of one kind and 100 in all are shown)", lines)


if __name__ == "__main__":
    BIN = sys.argv[1]
    unittest.main(argv=[sys.argv[0]], verbosity=2)
