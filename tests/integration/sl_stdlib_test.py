#!/usr/bin/env python3
"""The standard shaders written in the Shading Language (shaders/*.sl,
compiled to BUILD/shaders) render the images the built-in C++ shaders render:
the demo scene and the sphere benchmark, each rendered twice by `reyes`, once
with the built-in names and once with every shader named by the path of its
compiled .slb (a name that is not built in). Pixels may differ by at most
1e-5 (idiff -fail 1e-5). The scenes are rendered smaller and with fewer
samples than their benchmark settings, to keep the suite quick; shading is
per vertex and does not depend on either.

Usage: sl_stdlib_test.py BUILD_BIN_DIR SOURCE_DIR STANDARD_SHADER_DIR
"""
import os
import re
import subprocess
import sys
import tempfile
import unittest

BIN = SRC = SHADERS = ""
NAMES = ["constant", "matte", "metal", "shinymetal", "plastic", "paintedplastic",
         "ambientlight", "distantlight", "pointlight", "spotlight"]


def with_sl_shaders(rib):
    pattern = re.compile(r'\b(Surface|LightSource)\s+"(' + "|".join(NAMES) + r')"')
    return pattern.sub(lambda m: f'{m.group(1)} "{SHADERS}/{m.group(2)}"', rib)


class StandardShaders(unittest.TestCase):
    def render(self, rib, out):
        path = out + ".rib"
        with open(path, "w") as f:
            f.write(rib)
        r = subprocess.run([os.path.join(BIN, "reyes"), path, "-o", out, "--threads", "2"],
                           capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("error", r.stderr)
        return r.stderr

    def compare(self, rib, name):
        with tempfile.TemporaryDirectory() as tmp:
            sl_rib = with_sl_shaders(rib)
            self.assertNotEqual(sl_rib, rib)
            builtin = os.path.join(tmp, name + "-builtin.exr")
            sl = os.path.join(tmp, name + "-sl.exr")
            self.render(rib, builtin)
            self.render(sl_rib, sl)
            d = subprocess.run(["idiff", "-fail", "1e-5", "-warn", "1e-5", builtin, sl], capture_output=True, text=True)
            summary = [l.strip() for l in d.stdout.splitlines() if "error" in l.lower() or l.strip() in ("PASS", "FAILURE")]
            print(f"{name}: " + "; ".join(summary), file=sys.stderr)
            self.assertEqual(d.returncode, 0, f"{name}: the images differ by more than 1e-5:\n{d.stdout}")

    def test_demo(self):
        with open(os.path.join(SRC, "scenes", "demo.rib")) as f:
            rib = f.read()
        rib = re.sub(r"Format 1600 1200 1", "Format 400 300 1", rib)
        rib = re.sub(r"PixelSamples 8 8", "PixelSamples 2 2", rib)
        self.compare(rib, "demo")

    def test_sphere_benchmark(self):
        rib = subprocess.run([sys.executable, os.path.join(SRC, "tests", "bench", "make_spheres_scene.py"), "600"],
                             capture_output=True, text=True, check=True).stdout
        rib = rib.replace("Format 1280 720 1\nPixelSamples 4 4", "Format 320 180 1\nPixelSamples 2 2")
        self.compare(rib, "spheres")


if __name__ == "__main__":
    BIN, SRC, SHADERS = (os.path.abspath(a) for a in sys.argv[1:4])
    unittest.main(argv=[sys.argv[0]] + sys.argv[4:])
