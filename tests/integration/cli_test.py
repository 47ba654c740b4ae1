#!/usr/bin/env python3
"""End-to-end tests of the reyes command: arguments, outputs, errors, stats.

Usage: cli_test.py BUILD_BIN_DIR SOURCE_DIR
"""
import json
import os
import subprocess
import shutil
import sys
import tempfile
import unittest

BIN = ""
SRC = ""


def reyes(*args, stdin=None, cwd=None):
    return subprocess.run([os.path.join(BIN, "reyes"), *args], input=stdin, capture_output=True, text=True,
                          cwd=cwd, timeout=300)


SMALL = """Format 64 48 1
PixelSamples 2 2
Projection "perspective" "fov" [40]
Display "{name}" "file" "{mode}"
Translate 0 0 5
WorldBegin
LightSource "distantlight" 1
Surface "plastic"
Sphere 1 -1 1 360
WorldEnd
"""


class Cli(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.tmp = self.dir.name

    def tearDown(self):
        self.dir.cleanup()

    def write(self, name, text):
        path = os.path.join(self.tmp, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_renders_the_display_file(self):
        out = os.path.join(self.tmp, "sphere.tif")
        rib = self.write("s.rib", SMALL.format(name=out, mode="rgba"))
        r = reyes(rib)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.getsize(out) > 0)
        self.assertEqual([f for f in os.listdir(self.tmp) if "tmp" in f], [], "no temporary file left")

    def test_output_override_and_formats(self):
        rib = self.write("s.rib", SMALL.format(name=os.path.join(self.tmp, "unused.tif"), mode="rgba"))
        for ext in ("exr", "png", "tif"):
            out = os.path.join(self.tmp, "o." + ext)
            r = reyes(rib, "-o", out)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(os.path.exists(out), ext)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "unused.tif")))

    def test_reads_standard_input(self):
        out = os.path.join(self.tmp, "stdin.exr")
        r = reyes("-", "-o", out, stdin=SMALL.format(name="x.tif", mode="rgb"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.exists(out))

    def test_thread_counts_write_identical_files(self):
        rib = self.write("s.rib", SMALL.format(name="x.exr", mode="rgbaz"))
        outputs = []
        for threads in ("1", "2", "3"):
            out = os.path.join(self.tmp, f"t{threads}.exr")
            r = reyes(rib, "-o", out, "--threads", threads)
            self.assertEqual(r.returncode, 0, r.stderr)
            outputs.append(out)
        # Pixels identical to the bit (the headers differ only in their time stamp).
        for other in outputs[1:]:
            d = subprocess.run(["idiff", "-fail", "0", "-warn", "0", outputs[0], other], capture_output=True, text=True)
            self.assertEqual(d.returncode, 0, d.stdout)

    def test_confined_to_one_core_it_says_nothing_and_renders_the_same(self):
        # taskset (or a batch scheduler) leaves the process one core: by
        # default it renders with one thread, and asked for three it still
        # starts them, with no word from oneTBB about workers it refuses.
        if shutil.which("taskset") is None:
            self.skipTest("no taskset (util-linux)")
        rib = self.write("s.rib", SMALL.format(name="x.exr", mode="rgba"))
        outputs = []
        for threads in ([], ["--threads", "3"]):
            out = os.path.join(self.tmp, f"one{len(threads)}.exr")
            r = subprocess.run(["taskset", "-c", str(min(os.sched_getaffinity(0))), os.path.join(BIN, "reyes"), rib,
                                "-o", out, "-q", *threads], capture_output=True, text=True, timeout=300)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stderr, "", "nothing on stderr with -q")
            outputs.append(out)
        d = subprocess.run(["idiff", "-fail", "0", "-warn", "0", *outputs], capture_output=True, text=True)
        self.assertEqual(d.returncode, 0, d.stdout)

    def test_dynamic_load_plugin_renders_like_the_same_rib(self):
        # tests/plugins/spheres_plugin.c, loaded by reyes itself (which exports
        # the Ri calls), expanded on 3 render threads; the same spheres in RIB.
        plugins = os.path.join(os.path.dirname(BIN), "tests", "plugins")
        head = ('Format 64 48 1\nPixelSamples 2 2\nProjection "perspective" "fov" [40]\nTranslate 0 0 4\n'
                'Option "limits" "bucketsize" [8 8]\nWorldBegin\nLightSource "distantlight" 1\nSurface "plastic"\n')
        plugin = self.write("plugin.rib", f'Option "searchpath" "procedural" ["{plugins}"]\n' + head +
                            'Procedural "DynamicLoad" ["spheres_plugin" "split 2 0 0 2"] [-1 1 -1 1 -1 1]\nWorldEnd\n')
        spheres = "".join(f"TransformBegin\nTranslate {x} {y} 0\nSphere 0.125 -0.125 0.125 360\nTransformEnd\n"
                          for y in ("-0.75", "-0.25", "0.25", "0.75") for x in ("-0.75", "-0.25", "0.25", "0.75"))
        plain = self.write("plain.rib", head + spheres + "WorldEnd\n")
        outputs = []
        for rib in (plugin, plain):
            out = rib + ".exr"
            r = reyes(rib, "-o", out, "--threads", "3")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertNotIn("error", r.stderr)
            self.assertNotIn("warning:", r.stderr)
            outputs.append(out)
        d = subprocess.run(["idiff", "-fail", "0", "-warn", "0", *outputs], capture_output=True, text=True)
        self.assertEqual(d.returncode, 0, d.stdout)
        # A plug-in that is not there: an error at the request, the rest rendered.
        missing = self.write("missing.rib", head + 'Procedural "DynamicLoad" ["nowhere" ""] [-1 1 -1 1 -1 1]\n'
                             'WorldEnd\n')
        r = reyes(missing, "-o", os.path.join(self.tmp, "m.exr"))
        self.assertIn('missing.rib:9:1: error: Procedural "DynamicLoad": cannot find plug-in "nowhere"', r.stderr)

    def test_stats_json(self):
        rib = self.write("s.rib", SMALL.format(name=os.path.join(self.tmp, "a.tif"), mode="rgba"))
        stats = os.path.join(self.tmp, "stats.json")
        r = reyes(rib, "--stats", stats, "--progress")
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(stats) as f:
            s = json.load(f)
        for key in ("wall_seconds", "cpu_seconds", "peak_memory_bytes", "totals", "frames"):
            self.assertIn(key, s)
        t = s["totals"]
        for key in ("primitives", "culled", "split", "diced", "grids", "micropolygons", "samples", "phase_seconds"):
            self.assertIn(key, t)
        self.assertEqual(t["primitives"], 1)
        self.assertGreater(t["micropolygons"], 100)
        self.assertEqual(t["samples"], 64 * 48 * 4)
        self.assertIn("buckets", r.stderr, "progress bar drawn")

    def test_frames_expand_their_numbers(self):
        frame = SMALL.format(name=os.path.join(self.tmp, "f.%03d.tif"), mode="rgb")
        rib = self.write("frames.rib", "FrameBegin 1\n" + frame + "FrameEnd\nFrameBegin 2\n" + frame + "FrameEnd\n")
        r = reyes(rib)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.exists(os.path.join(self.tmp, "f.001.tif")))
        self.assertTrue(os.path.exists(os.path.join(self.tmp, "f.002.tif")))

    def test_shader_printf_writes_to_stderr(self):
        # A uniform string once per grid, a varying one once per vertex that runs it
        # (the sphere's one corner vertex with s = t = 1, where a grid meets the seam).
        self.write("pr.sl", 'surface pr(string tag = "") {\n  printf("tag %s\\n", tag);\n'
                            '  if (s > 0.99 && t > 0.99) printf("corner %f %f\\n", s, t);\n  Ci = Cs;\n}\n')
        rib = self.write("pr.rib", 'Format 16 16 1\nProjection "perspective" "fov" [40]\n'
                                   'Display "pr.exr" "file" "rgba"\nWorldBegin\nTranslate 0 0 5\n'
                                   'Surface "pr" "string tag" "ball"\nSphere 1 -1 1 360\nWorldEnd\n')
        for threads in ("1", "2"):
            r = reyes("--threads", threads, rib, cwd=self.tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            lines = r.stderr.splitlines()
            self.assertGreaterEqual(lines.count("tag ball"), 1, r.stderr)
            self.assertEqual(lines.count("corner 1 1"), 1, r.stderr)
            self.assertEqual([l for l in lines if l.startswith(("tag", "corner")) and l not in ("tag ball", "corner 1 1")],
                             [], r.stderr)

    def test_shader_option_and_rendererinfo_see_the_frame(self):
        self.write("q.sl", 'surface q() {\n  float f[3], a, c[4]; string r;\n'
                           '  float ok = option("Format", f) + option("FrameAspectRatio", a) + option("CropWindow", c)'
                           ' + rendererinfo("renderer", r);\n'
                           '  printf("%f %f %f %s\\n", ok, color(f[0], f[1], f[2]), a, r);\n'
                           '  printf("crop %f %f %f %f\\n", c[0], c[1], c[2], c[3]);\n'
                           '  Ci = Cs;\n}\n')
        rib = self.write("q.rib", 'Format 16 12 2\nCropWindow 0 0.5 0.25 1\nProjection "perspective" "fov" [40]\n'
                                  'Display "q.exr" "file" "rgba"\nWorldBegin\nTranslate 0 0 5\n'
                                  'Surface "q"\nSphere 1 -1 1 360\nWorldEnd\n')
        r = reyes(rib, cwd=self.tmp)
        self.assertEqual(r.returncode, 0, r.stderr)
        # The frame aspect ratio is 16 * 2 / 12 when not set.
        self.assertIn("4 16 12 2 2.66667 NetReyes", r.stderr.splitlines(), r.stderr)
        self.assertIn("crop 0 0.5 0.25 1", r.stderr.splitlines(), r.stderr)

    def test_errors_name_file_line_and_column(self):
        rib = self.write("bad.rib", SMALL.format(name=os.path.join(self.tmp, "b.tif"), mode="rgb")
                         .replace("Sphere 1 -1 1 360", "Sphere 1 -1 1"))
        r = reyes(rib)
        self.assertEqual(r.returncode, 0, "a bad request is skipped, the frame still renders")
        self.assertRegex(r.stderr, r"bad\.rib:9:1: error: Sphere")
        self.assertTrue(os.path.exists(os.path.join(self.tmp, "b.tif")))

    def test_error_handler_ignore_and_abort(self):
        out = os.path.join(self.tmp, "h.tif")
        bad = SMALL.format(name=out, mode="rgb").replace("Sphere 1 -1 1 360", "Sphere 1 -1 1")
        r = reyes(self.write("ignore.rib", 'ErrorHandler "ignore"\n' + bad))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stderr.count("error"), 0, r.stderr)
        self.assertTrue(os.path.exists(out))
        os.remove(out)
        r = reyes(self.write("abort.rib", 'ErrorHandler "abort"\n' + bad))
        self.assertNotEqual(r.returncode, 0)
        self.assertRegex(r.stderr, r"abort\.rib:10:1: error: Sphere")
        self.assertFalse(os.path.exists(out), "nothing is rendered after the error")

    def test_syntax_errors_stop_with_non_zero_status(self):
        rib = self.write("broken.rib", 'WorldBegin\nSurface "matte\n')
        r = reyes(rib)
        self.assertNotEqual(r.returncode, 0)
        self.assertRegex(r.stderr, r"broken\.rib:2:9: error")

    def test_missing_file(self):
        r = reyes(os.path.join(self.tmp, "nope.rib"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("nope.rib", r.stderr)

    def test_unwritable_output_fails_cleanly(self):
        rib = self.write("s.rib", SMALL.format(name="/proc/forbidden/x.tif", mode="rgb"))
        r = reyes(rib)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("forbidden", r.stderr)

    def test_image_output_modules_beside_or_under_lib(self):
        # reyes writes each format through a module loaded when needed
        # (libreyes_exr.so, ...; OpenImageIO's libreyes_oiio.so for JPEG):
        # beside the program, or in ../lib/netreyes/ (an install under a prefix).
        prefix = os.path.join(self.tmp, "prefix")
        os.makedirs(os.path.join(prefix, "bin"))
        lib = os.path.join(prefix, "lib", "netreyes")
        os.makedirs(lib)
        program = os.path.join(prefix, "bin", "reyes")
        shutil.copy(os.path.join(BIN, "reyes"), program)

        def render(ext):
            out = os.path.join(self.tmp, "m." + ext)
            rib = self.write("s.rib", SMALL.format(name=out, mode="rgb" if ext == "jpg" else "rgba"))
            return subprocess.run([program, rib], capture_output=True, text=True, timeout=300), out

        def refused(ext, module):
            r, out = render(ext)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("cannot load the image output module " + module, r.stderr)
            self.assertIn("failed after", r.stderr)
            self.assertIn("(0 micropolygons)", r.stderr)  # found out before rendering, not after
            self.assertFalse(os.path.exists(out))
            self.assertEqual([f for f in os.listdir(self.tmp) if "tmp" in f], [], "no temporary file left")

        refused("exr", "libreyes_exr.so")
        for module in ("libreyes_exr.so", "libreyes_tiff.so", "libreyes_png.so"):
            shutil.copy(os.path.join(BIN, module), lib)
        # Without OpenImageIO's module: only a JPEG needs it.
        for ext in ("exr", "tif", "png"):
            r, out = render(ext)
            self.assertEqual(r.returncode, 0, ext + ": " + r.stderr)
            self.assertTrue(os.path.getsize(out) > 0)
        refused("jpg", "libreyes_oiio.so")
        shutil.copy(os.path.join(BIN, "libreyes_oiio.so"), lib)
        r, out = render("jpg")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(os.path.getsize(out) > 0)

    def test_demo_scene_renders_both_displays(self):
        r = reyes(os.path.join(SRC, "scenes", "demo.rib"), cwd=self.tmp)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("error", r.stderr)
        self.assertTrue(os.path.exists(os.path.join(self.tmp, "out", "demo.png")))
        self.assertTrue(os.path.exists(os.path.join(self.tmp, "out", "demo.exr")))


if __name__ == "__main__":
    BIN, SRC = sys.argv[1], sys.argv[2]
    unittest.main(argv=[sys.argv[0]], verbosity=2)
