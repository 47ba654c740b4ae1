#!/usr/bin/env python3
"""reyes-slc end to end: one compiled file per shader, named after it; -o;
-I and -D; a file with an error writes nothing and says file:line:col;
--info prints the type, parameters and defaults.

Usage: slc_test.py BUILD_BIN_DIR
"""
import os
import subprocess
import sys
import tempfile
import unittest

BIN = ""


def slc(*args, cwd):
    return subprocess.run([os.path.join(BIN, "reyes-slc"), *args], capture_output=True, text=True, cwd=cwd,
                          timeout=60)


class Slc(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_one_file_per_shader_named_after_it(self):
        self.write("inc/k.h", "#define GAIN(x) ((x) * 2)\n")
        self.write("two.sl", '#include "k.h"\nsurface first(float Kd = GAIN(KD);) { Ci = Kd; }\n'
                             'light second(float intensity = 1; string __category = "key";) { Cl = intensity; }\n')
        r = slc("-I", "inc", "-D", "KD=0.25", "two.sl", cwd=self.dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.exists(os.path.join(self.dir, "first.slb")))
        self.assertTrue(os.path.exists(os.path.join(self.dir, "second.slb")))
        info = slc("--info", "first.slb", "second.slb", cwd=self.dir)
        self.assertEqual(info.returncode, 0, info.stderr)
        self.assertEqual(info.stdout,
                         'surface "first"\n    "Kd" "uniform float"\n\t\tDefault value: 0.5\n'
                         'light "second"\n    "intensity" "uniform float"\n\t\tDefault value: 1\n'
                         '    "__category" "uniform string"\n\t\tDefault value: "key"\n')

    def test_o_names_the_output(self):
        self.write("a.sl", "surface a() { Ci = 1; }\n")
        r = slc("-o", "out/x.slb", "a.sl", cwd=self.dir)
        self.assertNotEqual(r.returncode, 0)  # out/ does not exist: nothing half-written
        os.makedirs(os.path.join(self.dir, "out"))
        r = slc("-o", "out/x.slb", "a.sl", cwd=self.dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(os.listdir(os.path.join(self.dir, "out")), ["x.slb"])

    def test_a_file_with_an_error_writes_nothing(self):
        self.write("bad.sl", "surface good() { Ci = 1; }\nsurface bad() {\n  Ci = nothing;\n}\n")
        r = slc("bad.sl", cwd=self.dir)
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stderr, "bad.sl:3:8: error: undefined variable 'nothing'\n")
        self.assertEqual([f for f in os.listdir(self.dir) if f.endswith(".slb")], [])

    def test_info_refuses_what_is_not_a_compiled_shader(self):
        path = self.write("a.sl", "surface a() { Ci = 1; }\n")
        r = slc("--info", path, cwd=self.dir)
        self.assertEqual(r.returncode, 1)
        self.assertIn("not a compiled shader", r.stderr)


if __name__ == "__main__":
    BIN = os.path.abspath(sys.argv[1])
    unittest.main(argv=[sys.argv[0]] + sys.argv[2:])
