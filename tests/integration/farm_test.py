#!/usr/bin/env python3
"""End-to-end tests of the render farm: reyes-dispatch and reyes-server as
real processes on loopback (ephemeral ports, so tests can run in parallel).

Usage: farm_test.py BUILD_BIN_DIR SOURCE_DIR [unittest args, e.g. -k Faults]

Every image is compared with the one the single-process `reyes` writes, to
the bit (idiff -fail 0 on the float EXR pixels).
"""
import hashlib
import json
import math
import os
import random
import re
import signal
import socket
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import zmq

BIN = ""
SRC = ""

# Wide filter (catmull-rom 4x4 reaches 2 pixels into neighbouring buckets),
# small buckets and transparency: what tile assembly can get wrong.
WIDE = """Format 96 72 1
PixelSamples 3 3
PixelFilter "catmull-rom" 4 4
Option "limits" "bucketsize" [8 8]
Projection "perspective" "fov" [40]
Display "wide.exr" "openexr" "rgbaz"
Translate 0 0 6
WorldBegin
LightSource "ambientlight" 1 "intensity" [0.2]
LightSource "distantlight" 2 "from" [-1 1 -1] "to" [0 0 0]
AttributeBegin
  Color [0.9 0.3 0.2] Surface "plastic"
  Translate -0.6 0 0.5 Sphere 1 -1 1 360
AttributeEnd
AttributeBegin
  Color [0.2 0.5 0.9] Opacity [0.4 0.4 0.4] Surface "matte"
  Translate 0.7 0.2 -0.3 Sphere 0.9 -0.9 0.9 360
AttributeEnd
AttributeBegin
  Color [0.8 0.8 0.3] Opacity [0.6 0.6 0.6] Surface "matte"
  Polygon "P" [-2 -1.2 1  2 -1.2 1  2 -1.2 -2  -2 -1.2 -2]
AttributeEnd
WorldEnd
"""

# Motion blur (a moving transformation, a deformation and a moving camera)
# and depth of field, with small buckets: the time and lens of every sample
# come from its pixel, whichever server renders it.
BLURRED = """Format 96 72 1
PixelSamples 3 3
Option "limits" "bucketsize" [8 8]
Shutter 0 1
DepthOfField 2 1 6
Projection "perspective" "fov" [40]
Display "blurred.exr" "openexr" "rgba"
MotionBegin [0 1]
  Translate 0 0 6
  Translate 0.3 0 6
MotionEnd
WorldBegin
LightSource "ambientlight" 1 "intensity" [0.2]
LightSource "distantlight" 2 "from" [-1 1 -1] "to" [0 0 0]
AttributeBegin
  Color [0.9 0.3 0.2] Surface "plastic"
  MotionBegin [0 0.5 1]
    Translate -1 0 0.5
    Translate 0 0.4 0.5
    Translate 1 0 0.5
  MotionEnd
  Sphere 0.8 -0.8 0.8 360
AttributeEnd
AttributeBegin
  Color [0.2 0.5 0.9] Opacity [0.5 0.5 0.5] Surface "matte"
  MotionBegin [0 1]
    Polygon "P" [-2 -1.2 1  2 -1.2 1  2 -1.2 -2  -2 -1.2 -2]
    Polygon "P" [-2 -1.0 1  2 -1.4 1  2 -1.4 -2  -2 -1.0 -2]
  MotionEnd
AttributeEnd
WorldEnd
"""

# Three frames; the geometry comes from an archive (shipped with the scene).
ARCHIVE = """AttributeBegin
  Color [0.3 0.8 0.4] Surface "plastic"
  Sphere 1 -1 1 360
AttributeEnd
"""
MULTI = """Format 64 48 1
PixelSamples 2 2
PixelFilter "gaussian" 2 2
Option "limits" "bucketsize" [16 16]
Projection "perspective" "fov" [40]
Display "{out}/multi.%04d.exr" "openexr" "rgba"
""" + "".join(f"""FrameBegin {n}
Translate {0.3 * n - 0.3} 0 5
WorldBegin
LightSource "distantlight" 1 "from" [-1 1 -1] "to" [0 0 0]
ReadArchive "parts/ball.rib"
Translate 0 0 {n} Sphere 0.5 -0.5 0.5 360
WorldEnd
FrameEnd
""" for n in (1, 2, 3))


def blob_matrix(scale, x, y, z):
    """A Blobby ellipsoid's 16 numbers: a sphere of `scale` (radius scale/2 at the threshold) at (x, y, z)."""
    return f"{scale} 0 0 0 0 {scale} 0 0 0 0 {scale} 0 {x} {y} {z} 1 "


def spheres_scene(count, resolution, samples, seed=7):
    """A scene slow enough to kill things in the middle of its frame."""
    rng = random.Random(seed)
    w, h = resolution
    lines = [f"Format {w} {h} 1", f"PixelSamples {samples} {samples}", "ShadingRate 0.5",
             'PixelFilter "catmull-rom" 3 3', 'Option "limits" "bucketsize" [16 16]',
             'Projection "perspective" "fov" [40]', 'Display "slow.exr" "openexr" "rgba"',
             "Translate 0 0 30", "WorldBegin", 'LightSource "ambientlight" 1 "intensity" [0.15]',
             'LightSource "distantlight" 2 "from" [-1 1 -1] "to" [0 0 0]']
    for _ in range(count):
        x, y, z = rng.uniform(-20, 20), rng.uniform(-11, 11), rng.uniform(-10, 20)
        r = rng.uniform(0.3, 1.4)
        lines += ["AttributeBegin", f"Color [{rng.random():.3f} {rng.random():.3f} {rng.random():.3f}]",
                  'Surface "plastic"', f"Opacity [{rng.choice([1, 1, 0.5]):.2f} 1 1]",
                  f"Translate {x:.3f} {y:.3f} {z:.3f}", f"Sphere {r:.3f} {-r:.3f} {r:.3f} 360", "AttributeEnd"]
    lines.append("WorldEnd")
    return "\n".join(lines) + "\n"

# Shaders of the scene's own, found on the shader search path relative to the
# RIB and compiled on the fly: the dispatcher ships the compiled bytes.
STRIPES_SL = """surface stripes(float freq = 4; color other = color(0.1, 0.2, 0.9);) {
  normal Nf = faceforward(normalize(N), I);
  float k = mod(floor(s * freq) + floor(t * freq), 2);
  Oi = Os;
  Ci = Os * mix(Cs, other, k) * (0.2 + diffuse(Nf));
}
"""
WARM_SL = """light warm(float intensity = 1; point from = point "shader" (0, 0, 0);) {
  illuminate(from) Cl = intensity * color(1, 0.8, 0.6) / (L . L);
}
"""
CUSTOM = """Format 64 48 1
PixelSamples 2 2
Option "limits" "bucketsize" [8 8]
Option "searchpath" "shader" ["myshaders:&"]
Projection "perspective" "fov" [40]
Display "custom.exr" "openexr" "rgba"
Translate 0 0 5
WorldBegin
LightSource "warm" 1 "intensity" [20] "from" [-2 2 -3]
Color [0.9 0.5 0.2] Surface "stripes" "float freq" [6]
Sphere 1.5 -1.5 1.5 360
WorldEnd
"""

# Displacement (with split seams: small grids), an atmosphere and an imager.
DENTS_SL = """displacement dents(float amp = 0.1, freq = 5;) {
  point Q = transform("shader", P);
  float n = noise(Q * freq);
  P += amp * (2 * n - 1) * normalize(N);
  N = calculatenormal(P);
}
"""
DISPLACED = """Format 64 48 1
PixelSamples 2 2
Option "limits" "bucketsize" [8 8]
Option "limits" "gridsize" [32]
Option "searchpath" "shader" ["myshaders:&"]
Projection "perspective" "fov" [40]
Imager "background" "background" [0.1 0.1 0.3]
Display "displaced.exr" "openexr" "rgba"
Translate 0 0 5
WorldBegin
LightSource "distantlight" 1 "from" [-1 1 -1] "to" [0 0 0]
Atmosphere "fog" "distance" [8] "background" [0.4 0.4 0.5]
Attribute "displacementbound" "sphere" [0.15]
Displacement "dents" "float amp" [0.15]
Surface "plastic"
Sphere 1.5 -1.5 1.5 360
WorldEnd
"""

# Message passing: the displacement reads the surface, the surface reads the
# displacement's output and its light's output inside illuminance, the light
# reads the surface, the atmosphere reads the surface's output.
MSG_DISPLACEMENT_SL = """displacement msgdents(float amp = 0.1; output varying float bump = 0;) {
  float kd = 1;
  surface("Kd", kd);  // the surface has not run yet: the scene's value
  bump = noise(transform("shader", P) * 4);
  P += amp * kd * (2 * bump - 1) * normalize(N);
  N = calculatenormal(P);
}
"""
MSG_SURFACE_SL = """surface msgsurf(float Kd = 0.8; output varying float glow = 0;) {
  float bump = 0.5;
  displacement("bump", bump);
  normal Nf = faceforward(normalize(N), I);
  color c = 0;
  illuminance(P, Nf, PI / 2) {
    float tint = 1;
    lightsource("tint", tint);
    c += Cl * tint * (normalize(L) . Nf);
  }
  glow = bump;
  Oi = Os;
  Ci = Os * Cs * Kd * c * mix(0.5, 1, bump);
}
"""
MSG_LIGHT_SL = """light msglight(float intensity = 1; point from = point "shader" (0, 0, 0);
                  output varying float tint = 1;) {
  float kd = 1;
  surface("Kd", kd);
  illuminate(from) { tint = 0.5 + 0.5 * kd * (xcomp(Ps) > 0 ? 1 : 0.2); Cl = intensity / (L . L); }
}
"""
MSG_FOG_SL = """volume msgfog(float amount = 0.3) {
  float glow = 0;
  surface("glow", glow);
  Ci = mix(Ci, color(glow, glow, 1), amount);
}
"""
MESSAGES = """Format 64 48 1
PixelSamples 2 2
Option "limits" "bucketsize" [8 8]
Option "limits" "gridsize" [32]
Option "searchpath" "shader" ["myshaders:&"]
Projection "perspective" "fov" [40]
Display "messages.exr" "openexr" "rgba"
Translate 0 0 5
WorldBegin
LightSource "msglight" 1 "intensity" [20] "from" [-2 2 -3]
Atmosphere "msgfog"
Attribute "displacementbound" "sphere" [0.15]
Displacement "msgdents" "float amp" [0.12]
Color [0.9 0.6 0.3]
Surface "msgsurf" "float Kd" [0.6]
Sphere 1.5 -1.5 1.5 360
WorldEnd
"""
# What a shader asks of the primitive it shades: its "object" space and
# attributes, the options, and derivatives under Attribute "derivatives".
QUERIES_SL = """surface queries() {
  point Po = transform("object", P);
  normal No = normalize(ntransform("object", N));
  float bands = 4, width = 0.5;
  color tint = 1;
  string name = "";
  attribute("user:bands", bands);
  attribute("user:tint", tint);
  attribute("identifier:name", name);
  float gain = 1, clip[2] = {0, 1};
  option("user:gain", gain);
  option("Clipping", clip);
  if (name == "narrow") width = 0.25;
  float band = mod(zcomp(Po) * bands + 8, 1) < width ? 1 : 0;
  Oi = Os;
  float facing = 0.4 + 0.4 * abs(zcomp(normalize(calculatenormal(P)))) + 0.2 * clamp(abs(Du(zcomp(Po))), 0, 1);
  Ci = Oi * gain * facing * (clip[0] == 0.1 ? 1 : 0.5) * tint * color(0.3 + 0.7 * band, 0.5 + 0.5 * xcomp(No), 0.5 + 0.5 * ycomp(vtransform("object", dPdu)));
}
"""
QUERIES = """Format 64 48 1
PixelSamples 2 2
Option "limits" "bucketsize" [8 8]
Option "limits" "gridsize" [32]
Option "searchpath" "shader" ["myshaders:&"]
Projection "perspective" "fov" [40]
Display "queries.exr" "openexr" "rgba"
Clipping 0.1 100
Option "user" "float gain" [0.9]
Translate 0 0 5
WorldBegin
Surface "queries"
AttributeBegin
Attribute "user" "float bands" [6] "color tint" [1 0.8 0.6]
Attribute "identifier" "name" ["narrow"]
Translate -1 0 0
Rotate 40 1 1 0
Scale 1 0.7 1.3
Sphere 1 -1 1 360
AttributeEnd
AttributeBegin
Attribute "derivatives" "centered" [0] "extrapolate" [1]
Translate 1.2 0.2 0.5
Rotate -30 0 1 1
Sphere 0.8 -0.8 0.8 360
AttributeEnd
WorldEnd
"""


def varint(n):
    out = bytearray()
    while True:
        out.append((n & 0x7F) | (0x80 if n > 0x7F else 0))
        n >>= 7
        if not n:
            return bytes(out)


def field(number, payload):
    """A length-delimited protobuf field (wire type 2)."""
    return varint(number << 3 | 2) + varint(len(payload)) + payload


def fields(data):
    """(number, value) of each field of a protobuf message: ints for varints, bytes for the rest."""
    at = 0

    def read_varint():
        nonlocal at
        n = shift = 0
        while True:
            b = data[at]
            at += 1
            n |= (b & 0x7F) << shift
            shift += 7
            if b < 0x80:
                return n
    while at < len(data):
        key = read_varint()
        kind = key & 7
        if kind == 0:
            yield key >> 3, read_varint()
        elif kind == 2:
            n = read_varint()
            yield key >> 3, data[at:at + n]
            at += n
        elif kind == 1:
            at += 8
        elif kind == 5:
            at += 4
        else:
            raise ValueError(f"wire type {kind}")


def credit_message(free_slots, requests_received=0):
    """A Credit: what a server has received on its connection and can take more."""
    received = varint(1 << 3) + varint(requests_received) if requests_received else b""
    return received + varint(2 << 3) + varint(free_slots)


def hello_claiming(name, threads, free_slots, version=2, requests_received=0):
    """An Envelope with a Hello (protocol version 2's field numbers) claiming `free_slots`."""
    hello = field(1, name.encode()) + varint(2 << 3) + varint(threads) + field(
        3, credit_message(free_slots, requests_received))
    return varint(1 << 3) + varint(version) + field(2, hello)


def heartbeat_claiming(free_slots, requests_received, version=2):
    """An Envelope with a Heartbeat whose Credit reports `requests_received`."""
    return varint(1 << 3) + varint(version) + field(9, field(1, credit_message(free_slots, requests_received)))


def varints(data):
    """The values of a packed repeated varint field."""
    n = shift = 0
    for b in data:
        n |= (b & 0x7F) << shift
        shift += 7
        if b < 0x80:
            yield n
            n = shift = 0


def bucket_request_list(envelope, field_number):
    """A repeated bucket field of a BucketRequest envelope (field 7); empty for other messages."""
    buckets = []
    for number, value in fields(envelope):
        if number == 7:
            for n, v in fields(value):
                if n == field_number:
                    buckets += list(varints(v)) if isinstance(v, bytes) else [v]
    return buckets


def requested_buckets(envelope):
    """The buckets a BucketRequest asks for."""
    return bucket_request_list(envelope, 4)


def finished_buckets(envelope):
    """The buckets finished elsewhere that a BucketRequest lists."""
    return bucket_request_list(envelope, 5)


def raw_peer(ctx, endpoint):
    """A DEALER connected to `endpoint` that drops what it has not sent when closed."""
    peer = ctx.socket(zmq.DEALER)
    peer.setsockopt(zmq.LINGER, 0)
    peer.connect(endpoint)
    return peer


def buckets_requested_within(peer, seconds):
    """The buckets the dispatcher asks `peer` for in the next `seconds`."""
    got = []
    deadline = time.time() + seconds
    while time.time() < deadline:
        if peer.poll(50):
            got += requested_buckets(peer.recv())
    return got


def tool(name):
    return os.path.join(BIN, name)


def one_node_keys(bin_dir, keys):
    """CURVE keys for a dispatcher and servers sharing one key directory: both
    key pairs, and the server's public key listed as servers/node.key."""
    for name in ("dispatcher", "server"):
        r = subprocess.run([os.path.join(bin_dir, "reyes-keygen"), keys, name], capture_output=True, text=True)
        if r.returncode != 0:
            raise AssertionError(r.stderr)
    os.makedirs(os.path.join(keys, "servers"))
    shutil.copy(os.path.join(keys, "server.key"), os.path.join(keys, "servers", "node.key"))
    return keys


def same_pixels(test, a, b):
    d = subprocess.run(["idiff", "-fail", "0", "-warn", "0", a, b], capture_output=True, text=True)
    test.assertEqual(d.returncode, 0, f"{a} and {b} differ:\n{d.stdout}")


class Process:
    """A farm process whose stderr is collected line by line as it runs."""

    def __init__(self, args, cwd=None):
        self.args = args
        self.proc = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, cwd=cwd)
        self.lines = []
        self.lock = threading.Lock()
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.proc.stderr:
            with self.lock:
                self.lines.append(line)

    def text(self):
        with self.lock:
            return "".join(self.lines)

    def wait_for(self, pattern, timeout=30):
        deadline = time.time() + timeout
        while time.time() < deadline:
            m = re.search(pattern, self.text())
            if m:
                return m
            if self.proc.poll() is not None:
                self.reader.join(2)
                m = re.search(pattern, self.text())
                if m:
                    return m
                raise AssertionError(f"{self.args[0]} exited ({self.proc.returncode}) before '{pattern}':\n"
                                     + self.text())
            time.sleep(0.02)
        raise AssertionError(f"no '{pattern}' within {timeout} s:\n" + self.text())

    def wait(self, timeout=90):
        code = self.proc.wait(timeout)
        self.reader.join(5)
        return code

    def stop(self):
        if self.proc.poll() is None:
            try:
                os.kill(self.proc.pid, signal.SIGCONT)
                self.proc.kill()
            except ProcessLookupError:
                pass
        self.proc.wait(10)
        self.reader.join(5)
        self.proc.stderr.close()


class FarmCase(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.tmp = self.dir.name
        self.processes = []

    def tearDown(self):
        for p in self.processes:
            p.stop()
        self.dir.cleanup()

    def write(self, name, text):
        path = os.path.join(self.tmp, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
        return path

    def reyes(self, rib, out):
        r = subprocess.run([tool("reyes"), rib, "-o", out, "-q", "--threads", "2"], capture_output=True, text=True,
                           timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)

    def start(self, *args):
        p = Process([*args])
        self.processes.append(p)
        return p

    def dispatcher(self, rib, *args):
        """A dispatcher listening on a free loopback port; returns (process, endpoint)."""
        p = self.start(tool("reyes-dispatch"), rib, "--listen", "tcp://127.0.0.1:*", *args)
        endpoint = p.wait_for(r"listening on (tcp://\S+)").group(1)
        return p, endpoint

    def server(self, endpoint, *args):
        return self.start(tool("reyes-server"), "--connect", endpoint, "--threads", "1", *args)

    def stats(self, path):
        with open(path) as f:
            return json.load(f)

    def farm_gives_the_reyes_image(self, rib, name):
        """reyes renders `rib` with no diagnostic; 1 and 3 local servers give
        its image bit for bit."""
        ref = os.path.join(self.tmp, f"{name}_ref.exr")
        r = subprocess.run([tool("reyes"), rib, "-o", ref, "--threads", "2"], capture_output=True, text=True,
                           timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("warning", r.stderr)
        self.assertNotIn("error", r.stderr)
        for n in (1, 3):
            out = os.path.join(self.tmp, f"{name}{n}.exr")
            r = subprocess.run([tool("reyes-dispatch"), rib, "-o", out, "--local", str(n), "-q"],
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            same_pixels(self, ref, out)

    def two_servers_give_the_reyes_image(self, rib):
        """reyes renders `rib` with no diagnostic; two separately started
        servers (not --local) give its image bit for bit."""
        ref = os.path.join(self.tmp, "ref.exr")
        r = subprocess.run([tool("reyes"), rib, "-o", ref], capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("error", r.stderr)
        self.assertNotIn("warning", r.stderr)
        out = os.path.join(self.tmp, "farm.exr")
        d, endpoint = self.dispatcher(rib, "-o", out, "--min-servers", "2")
        for _ in range(2):
            self.server(endpoint)
        self.assertEqual(d.wait(), 0, d.text())
        same_pixels(self, ref, out)

    def wait_for_journal(self, path, records=3, timeout=60):
        """Until the journal holds a few tiles: the frame is under way."""
        deadline = time.time() + timeout
        while time.time() < deadline:
            if os.path.exists(path):
                with open(path, "rb") as f:
                    if f.read().count(b"RTJ1") >= records:
                        return
            time.sleep(0.02)
        self.fail(f"no tiles in {path} within {timeout} s")


class Images(FarmCase):
    def test_1_2_5_local_servers_give_the_reyes_image(self):
        rib = self.write("wide.rib", WIDE)
        ref = os.path.join(self.tmp, "ref.exr")
        self.reyes(rib, ref)
        for n in (1, 2, 5):
            out = os.path.join(self.tmp, f"farm{n}.exr")
            stats = os.path.join(self.tmp, f"stats{n}.json")
            r = subprocess.run([tool("reyes-dispatch"), rib, "-o", out, "--local", str(n), "--stats", stats, "-q"],
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            same_pixels(self, ref, out)
            s = self.stats(stats)
            self.assertEqual(len(s["servers"]), n)
            self.assertEqual(s["totals"]["buckets"], s["frames"][0]["buckets"])
            self.assertFalse(os.path.exists(out + ".journal"), "journal removed once the image is written")

    def test_a_persistent_server_serves_each_new_dispatcher_at_once(self):
        """A server outlives the dispatchers started one after another on its
        endpoint (a farm of short frames). Its next heartbeat is 30 s away, so
        only its greeting of each new connection lets each of them, which wait
        5 s for a server, render at all."""
        rib = self.write("small.rib", 'Format 32 32 1\nWorldBegin\nSurface "matte"\nTranslate 0 0 5\n'
                                      'Sphere 1 -1 1 360\nWorldEnd\n')
        ref = os.path.join(self.tmp, "ref.exr")
        self.reyes(rib, ref)
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            endpoint = f"tcp://127.0.0.1:{probe.getsockname()[1]}"
        self.server(endpoint, "--heartbeat", "30")
        for n in range(3):
            out = os.path.join(self.tmp, f"frame{n}.exr")
            r = subprocess.run([tool("reyes-dispatch"), rib, "-o", out, "--listen", endpoint, "--server-timeout", "5",
                                "-q"], capture_output=True, text=True, timeout=60)
            self.assertEqual(r.returncode, 0, r.stderr)
            same_pixels(self, ref, out)

    def test_motion_blur_and_depth_of_field_give_the_reyes_image(self):
        rib = self.write("blurred.rib", BLURRED)
        ref = os.path.join(self.tmp, "ref.exr")
        self.reyes(rib, ref)
        for n in (1, 3):
            out = os.path.join(self.tmp, f"farm{n}.exr")
            r = subprocess.run([tool("reyes-dispatch"), rib, "-o", out, "--local", str(n), "-q"],
                               capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            same_pixels(self, ref, out)

    def test_stats_have_the_agreed_keys(self):
        rib = self.write("wide.rib", WIDE)
        stats = os.path.join(self.tmp, "s.json")
        r = subprocess.run([tool("reyes-dispatch"), rib, "-o", os.path.join(self.tmp, "o.exr"), "--local", "2",
                            "--min-servers", "2", "--stats", stats, "--progress"], capture_output=True, text=True,
                           timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("buckets", r.stderr)  # the progress bar
        s = self.stats(stats)
        self.assertEqual(set(s), {"input", "wall_seconds", "dispatcher_cpu_seconds", "dispatcher_overhead_seconds",
                                  "frames", "servers", "totals", "timeline"})
        self.assertEqual(set(s["frames"][0]), {"frame", "wall_seconds", "buckets", "images"})
        self.assertEqual(set(s["servers"][0]), {"name", "threads", "buckets", "cpu_seconds", "wall_seconds",
                                                "load_sort_seconds", "bytes_sent", "bytes_received", "grids_diced",
                                                "micropolygons", "involuntary_switches", "duplicate_tiles",
                                                "buckets_rendered", "times_lost"})
        self.assertEqual(set(s["totals"]), {"server_cpu_seconds", "bytes_moved", "grids_diced", "buckets"})
        self.assertEqual(len(s["servers"]), 2)
        self.assertEqual(sum(v["buckets"] for v in s["servers"]), s["totals"]["buckets"])
        for v in s["servers"]:  # nothing is lost here: every render is a tile accepted or a duplicate
            self.assertEqual(v["times_lost"], 0)
            self.assertEqual(v["buckets_rendered"], v["buckets"] + v["duplicate_tiles"])
        t = s["timeline"]
        self.assertEqual(set(t), {"frames", "buckets", "dispatcher", "dispatcher_busy_seconds"})
        self.assertEqual(set(t["frames"][0]), {"frame", "columns", "rows", "start", "end"})
        self.assertEqual(set(t["buckets"][0]), {"frame", "bucket", "server", "thread", "start", "end", "duplicate"})
        self.assertEqual(set(t["dispatcher"][0]), {"what", "start", "end"})
        # A frame this small can be done by one server before the other's
        # first tiles are back (under load, or now that a server joins the
        # moment it connects): only a server that rendered has work to count.
        for server in s["servers"]:
            if server["buckets"] > 0:
                self.assertGreater(server["cpu_seconds"], 0)
                self.assertGreater(server["bytes_received"], server["bytes_sent"])  # tiles outweigh requests
        self.assertEqual(s["totals"]["grids_diced"], sum(v["grids_diced"] for v in s["servers"]))

    def test_timeline_has_a_bar_per_bucket_on_the_server_that_rendered_it(self):
        rib = self.write("wide.rib", WIDE)
        stats = os.path.join(self.tmp, "s.json")
        r = subprocess.run([tool("reyes-dispatch"), rib, "-o", os.path.join(self.tmp, "o.exr"), "--local", "2",
                            "--server-threads", "2", "--stats", stats, "-q"], capture_output=True, text=True,
                           timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        s = self.stats(stats)
        t = s["timeline"]
        frame = s["frames"][0]
        self.assertEqual([f["frame"] for f in t["frames"]], [frame["frame"]])
        self.assertEqual(t["frames"][0]["columns"] * t["frames"][0]["rows"], frame["buckets"])
        self.assertLessEqual(0, t["frames"][0]["start"])
        self.assertLessEqual(t["frames"][0]["start"], t["frames"][0]["end"])
        self.assertLessEqual(t["frames"][0]["end"], s["wall_seconds"])
        kept = [b for b in t["buckets"] if not b["duplicate"]]
        self.assertEqual(sorted(b["bucket"] for b in kept), list(range(frame["buckets"])), "one bar per bucket")
        servers = {v["name"]: v for v in s["servers"]}
        for name, server in servers.items():
            self.assertEqual(sum(b["server"] == name for b in kept), server["buckets"], name)
        lanes = {}
        for b in t["buckets"]:
            self.assertIn(b["server"], servers)
            self.assertEqual(b["frame"], frame["frame"])
            self.assertLess(b["thread"], servers[b["server"]]["threads"])
            # On the dispatcher's clock: rendered after it started, before the frame was written.
            self.assertLessEqual(0, b["start"])
            self.assertLessEqual(b["start"], b["end"])
            self.assertLessEqual(b["end"], t["frames"][0]["end"])
            lanes.setdefault((b["server"], b["thread"]), []).append((b["start"], b["end"]))
        for lane in lanes.values():  # a thread renders one bucket at a time
            lane.sort()
            for (_, end), (start, _) in zip(lane, lane[1:]):
                self.assertLessEqual(end, start + 1e-6)
        kinds = {d["what"] for d in t["dispatcher"]}
        every_kind = {"parse", "receive", "check", "journal", "assemble", "wait for writer", "write", "send"}
        self.assertTrue(every_kind >= kinds, kinds)
        self.assertTrue({"receive", "assemble", "write", "wait for writer"} <= kinds, kinds)
        for d in t["dispatcher"]:
            self.assertLessEqual(0, d["start"])
            self.assertLessEqual(d["start"], d["end"])
            self.assertLessEqual(d["end"], s["wall_seconds"])
        self.assertEqual(set(t["dispatcher_busy_seconds"]), kinds)

    def test_a_server_renders_its_buckets_in_the_order_it_was_asked(self):
        # One server is asked for the image row by row; it must render it so
        # (the order a task arena picks its tasks in is not), or neighbours
        # stop sharing its caches and the dispatcher's copies of the buckets
        # it would reach last are of the wrong ones.
        rib = self.write("wide.rib", WIDE)
        stats = os.path.join(self.tmp, "s.json")
        r = subprocess.run([tool("reyes-dispatch"), rib, "-o", os.path.join(self.tmp, "o.exr"), "--local", "1",
                            "--stats", stats, "-q"], capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        s = self.stats(stats)
        rendered = sorted(s["timeline"]["buckets"], key=lambda b: b["start"])
        self.assertEqual([b["bucket"] for b in rendered], list(range(s["frames"][0]["buckets"])))

    def test_multi_frame_rib_with_an_archive(self):
        ref_dir = os.path.join(self.tmp, "ref")
        farm_dir = os.path.join(self.tmp, "farm")
        os.makedirs(ref_dir)
        os.makedirs(farm_dir)
        self.write("parts/ball.rib", ARCHIVE)
        ref_rib = self.write("ref.rib", MULTI.format(out=ref_dir))
        farm_rib = self.write("farm.rib", MULTI.format(out=farm_dir))
        r = subprocess.run([tool("reyes"), ref_rib, "-q"], capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        stats = os.path.join(self.tmp, "s.json")
        d, endpoint = self.dispatcher(farm_rib, "--stats", stats, "--min-servers", "2")
        servers = [self.server(endpoint) for _ in range(2)]
        self.assertEqual(d.wait(), 0, d.text())
        for n in (1, 2, 3):
            same_pixels(self, os.path.join(ref_dir, f"multi.{n:04d}.exr"), os.path.join(farm_dir, f"multi.{n:04d}.exr"))
        s = self.stats(stats)
        self.assertEqual([f["frame"] for f in s["frames"]], [1, 2, 3])
        # The scene (RIB + archive) went to each server once, not once per frame.
        for srv in servers:
            self.assertEqual(srv.text().count("received scene"), 1, srv.text())
            self.assertIn("(2 files)", srv.text())

        # A server keeps scenes by content hash: the same scene again is not reloaded.
        d2, endpoint2 = self.dispatcher(farm_rib)
        again = self.server(endpoint2)
        self.assertEqual(d2.wait(), 0, d2.text())
        self.assertEqual(again.text().count("received scene"), 1)


    def test_procedurals_gzip_binary_points_and_curves_give_the_reyes_image(self):
        # A DelayedReadArchive (expanded on each server from the shipped
        # file, which is gzip-compressed and nests another), binary RIB in
        # the main file, Points and Curves: the image is reyes's, bit for bit.
        import gzip
        inner = 'Points "P" [-0.5 0.8 0  0 0.9 0  0.5 0.8 0] "constantwidth" [0.2] "Cs" [1 0 0  0 1 0  0 0 1]\n'
        with open(os.path.join(self.tmp, "inner.rib"), "w") as f:
            f.write(inner)
        outer = ('Sphere 0.6 -0.6 0.6 360\n'
                 'Procedural "DelayedReadArchive" ["inner.rib"] [-1 1 0.5 1.2 -0.3 0.3]\n')
        with open(os.path.join(self.tmp, "outer.rib.gz"), "wb") as f:
            f.write(gzip.compress(outer.encode(), mtime=0))
        # "Translate 0 0 5" as binary RIB: request 0314 defined, 0246 used, 1-byte integers.
        binary = bytes([0o314, 1, 0o220 + 9]) + b"Translate" + bytes([0o246, 1, 0o200, 0, 0o200, 0, 0o200, 5])
        head = ('Format 96 72 1\nPixelSamples 3 3\nPixelFilter "catmull-rom" 2 2\nOption "limits" "bucketsize" [8 8]\n'
                'Projection "perspective" "fov" [40]\n').encode() + binary + (
                '\nWorldBegin\nLightSource "distantlight" 1 "from" [-1 1 -1] "to" [0 0 0]\nSurface "plastic"\n'
                'Procedural "DelayedReadArchive" ["outer.rib.gz"] [-1.2 1.2 -1.2 1.2 -1 1]\n'
                'Curves "cubic" [4 4] "nonperiodic" "P" [-1.5 -1 0  -0.5 0 0.5  0.5 -2 0  1.5 -1 0'
                '  -1.5 -1.3 0  -0.5 -0.3 0  0.5 -2.3 0  1.5 -1.3 0] "width" [0.08 0.02 0.05 0.01]\n'
                'Curves "linear" [3] "periodic" "P" [1.3 1 0  1.8 1 0  1.5 1.4 0] "constantwidth" [0.03]\n'
                'WorldEnd\n').encode()
        rib = os.path.join(self.tmp, "proc.rib")
        with open(rib, "wb") as f:
            f.write(head)
        self.farm_gives_the_reyes_image(rib, "proc")

    def test_csg_solids_give_the_reyes_image(self):
        # SolidBegin/SolidEnd resolved by every server's hider: a nested
        # difference (Sides 1), an intersection and a half-transparent union
        # across 8x8 buckets: the image is reyes's, bit for bit.
        def ball(x, y, z, r, colour):
            return (f'SolidBegin "primitive"\nAttributeBegin\nColor {colour}\nTranslate {x} {y} {z}\n'
                    f'Sphere {r} {-r} {r} 360\nAttributeEnd\nSolidEnd\n')
        rib = self.write("csg.rib", (
            'Format 96 72 1\nPixelSamples 3 3\nOption "limits" "bucketsize" [8 8]\n'
            'Projection "perspective" "fov" [45]\nTranslate 0 0 6\nWorldBegin\n'
            'LightSource "distantlight" 1 "from" [-1 1 -1] "to" [0 0 0]\nSurface "plastic"\n'
            'AttributeBegin\nSides 1\nTranslate -1.2 0 0\nSolidBegin "difference"\n' + ball(0, 0, 0, 1, "1 0 0") +
            'SolidBegin "union"\n' + ball(0.3, 0.3, -0.6, 0.6, "0 1 0") + 'SolidBegin "difference"\n' +
            ball(-0.4, -0.4, -0.5, 0.5, "0 0 1") + ball(-0.5, -0.5, -0.9, 0.3, "1 1 0") +
            'SolidEnd\nSolidEnd\nSolidEnd\nAttributeEnd\n'
            'AttributeBegin\nTranslate 1.2 0.5 0\nSolidBegin "intersection"\n' + ball(-0.3, 0, 0, 0.8, "1 0 1") +
            ball(0.3, 0, 0, 0.8, "0 1 1") + 'SolidEnd\nAttributeEnd\n'
            'AttributeBegin\nOpacity 0.5 0.5 0.5\nTranslate 1.2 -0.9 -0.5\nSolidBegin "union"\n' +
            ball(-0.3, 0, 0, 0.5, "1 1 1") + ball(0.3, 0, 0, 0.5, "1 0.5 0") + 'SolidEnd\nAttributeEnd\n'
            'WorldEnd\n'))
        self.farm_gives_the_reyes_image(rib, "csg")

    def test_subdivision_meshes_nupatches_and_the_teapot_give_the_reyes_image(self):
        # Limit surfaces evaluated on every server (creases, a hole, smooth
        # face-varying colour, n-gon sub-faces), a rational NuPatch with a
        # round hole trimmed in it, a square keeping what lies outside its
        # circle (Attribute "trimcurve" "sense" "outside") and Geometry
        # "teapot": the image is reyes's, bit for bit.
        rib = self.write("subdiv.rib", (
            'Format 96 72 1\nPixelSamples 3 3\nOption "limits" "bucketsize" [8 8]\n'
            'Projection "perspective" "fov" [45]\nTranslate 0 0 6\nWorldBegin\n'
            'LightSource "distantlight" 1 "from" [-1 1 -1] "to" [0 0 0]\nSurface "plastic"\n'
            'AttributeBegin\nTranslate -1.2 0.6 0\nRotate 30 1 1 0\nScale 0.7 0.7 0.7\n'
            'SubdivisionMesh "catmull-clark" [4 4 4 4 4 4] [0 3 2 1 4 5 6 7 0 1 5 4 2 3 7 6 0 4 7 3 1 2 6 5]\n'
            '  ["crease" "hole" "facevaryinginterpolateboundary"] [5 1 1 0 1 0] [4 5 6 7 4 3 2]\n'
            '  [2.5] "P" [-1 -1 -1  1 -1 -1  1 1 -1  -1 1 -1  -1 -1 1  1 -1 1  1 1 1  -1 1 1]\n'
            '  "facevarying color Cs" [' + ' '.join(['1 0 0'] * 8 + ['0 1 0'] * 8 + ['0 0 1'] * 8) + ']\n'
            'AttributeEnd\n'
            'AttributeBegin\nTranslate 1.2 0.6 0\nRotate 50 1 0 0\n'
            'SubdivisionMesh "catmull-clark" [5 4 4 4 4 4 5] [0 1 2 3 4  0 5 6 1  1 6 7 2  2 7 8 3  3 8 9 4  4 9 5 0'
            '  9 8 7 6 5]\n'
            '  "P" [1 0 -0.5  0.31 0.95 -0.5  -0.81 0.59 -0.5  -0.81 -0.59 -0.5  0.31 -0.95 -0.5'
            '  1 0 0.5  0.31 0.95 0.5  -0.81 0.59 0.5  -0.81 -0.59 0.5  0.31 -0.95 0.5]\n'
            'AttributeEnd\n'
            'AttributeBegin\nTranslate -1.2 -1.2 0\nRotate -90 1 0 0\nScale 0.35 0.35 0.35\nGeometry "teapot"\nAttributeEnd\n'
            'AttributeBegin\nTranslate 1.2 -1 0\nRotate -60 1 0 0\n'
            'TrimCurve [1 1] [2 3] [0 0 1 2 3 4 4  0 0 0 .25 .25 .5 .5 .75 .75 1 1 1] [0 0] [4 1] [5 9]\n'
            '  [-1 2 2 -1 -1  0.8 0.565685 0.5 0.141421 0.2 0.141421 0.5 0.565685 0.8]\n'
            '  [-1 -1 2 2 -1  0.5 0.565685 0.8 0.565685 0.5 0.141421 0.2 0.141421 0.5]\n'
            '  [1 1 1 1 1  1 0.707107 1 0.707107 1 0.707107 1 0.707107 1]\n'
            'NuPatch 9 3 [0 0 0 0.25 0.25 0.5 0.5 0.75 0.75 1 1 1] 0 1 2 2 [0 0 1 1] 0 1 "Pw" ['
            '  0.8 0 0 1  0.5657 0.5657 0 0.7071  0 0.8 0 1  -0.5657 0.5657 0 0.7071  -0.8 0 0 1'
            '  -0.5657 -0.5657 0 0.7071  0 -0.8 0 1  0.5657 -0.5657 0 0.7071  0.8 0 0 1'
            '  0.3 0 0.4 1  0.2121 0.2121 0.2828 0.7071  0 0.3 0.4 1  -0.2121 0.2121 0.2828 0.7071  -0.3 0 0.4 1'
            '  -0.2121 -0.2121 0.2828 0.7071  0 -0.3 0.4 1  0.2121 -0.2121 0.2828 0.7071  0.3 0 0.4 1]\n'
            'AttributeEnd\n'
            'AttributeBegin\nTranslate -0.4 -0.1 0\nRotate 20 0 1 0\nScale 0.8 0.8 0.8\n'
            'Attribute "trimcurve" "sense" "outside"\n'
            'TrimCurve [1] [3] [0 0 0 .25 .25 .5 .5 .75 .75 1 1 1] [0] [1] [9]\n'
            '  [0.8 0.565685 0.5 0.141421 0.2 0.141421 0.5 0.565685 0.8]\n'
            '  [0.5 0.565685 0.8 0.565685 0.5 0.141421 0.2 0.141421 0.5]\n'
            '  [1 0.707107 1 0.707107 1 0.707107 1 0.707107 1]\n'
            'NuPatch 2 2 [0 0 1 1] 0 1 2 2 [0 0 1 1] 0 1 "P" [0 0 0  1 0 0  0 1 0  1 1 0]\n'
            'AttributeEnd\nWorldEnd\n'))
        self.farm_gives_the_reyes_image(rib, "subdiv")

    def test_blobby_gives_the_reyes_image(self):
        # A Blobby polygonized box by box wherever a bucket first reaches it
        # (each server its own boxes, 8x8 buckets): blended ellipsoids, a
        # segment blob, a subtracted dent and blended vertex colours, moving
        # (its transformation turns it during the shutter), with the image
        # reyes's, bit for bit.
        blob = blob_matrix
        rib = self.write("blobby.rib", (
            'Format 96 72 1\nPixelSamples 3 3\nOption "limits" "bucketsize" [8 8]\nShutter 0 1\n'
            'Projection "perspective" "fov" [45]\nTranslate 0 0 6\nWorldBegin\n'
            'LightSource "distantlight" 1 "from" [-1 1 -1] "to" [0 0 0]\nSurface "plastic"\n'
            'MotionBegin [0 1]\nRotate 0 0 0 1\nRotate 12 0 0 1\nMotionEnd\n'
            'Blobby 4 [1001 0 1001 16 1002 32 1001 55 0 3 0 1 2 4 4 3]\n'
            '  [' + blob(2.4, -1, 0.3, 0) + blob(2, 0.2, 0.5, 0.2) +
            '-0.5 -1 0  1.5 -1.2 0.3  0.6  1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1 ' + blob(1.2, 0.9, 0.9, -0.6) + ']\n'
            '  [""] "vertex color Cs" [1 0 0  0 1 0  0 0 1  1 1 1]\nWorldEnd\n'))
        self.farm_gives_the_reyes_image(rib, "blobby")

    def test_blobby_repelling_plane_ships_its_depth_map(self):
        # Two blended blobs pushed up by a repelling plane whose ground is a
        # depth map beside the RIB (a zfile reyes rendered from above): the
        # dispatcher ships the map with the scene, each server reads its own
        # copy (named by its content hash), and the image is reyes's, bit for bit.
        ground = self.write("ground.rib", (
            'Format 64 64 1\nPixelSamples 1 1\nPixelFilter "box" 1 1\nProjection "orthographic"\n'
            'ScreenWindow -4 4 -4 4\nDisplay "ground.z" "zfile" "z"\nRotate -90 1 0 0\nTranslate 0 -10 0\n'
            'WorldBegin\nPolygon "P" [-9 -1 -9  -9 -1 9  9 -1 9  9 -1 -9]\nWorldEnd\n'))
        r = subprocess.run([tool("reyes"), ground, "-q"], capture_output=True, text=True, timeout=120, cwd=self.tmp)
        self.assertEqual(r.returncode, 0, r.stderr)
        blob = blob_matrix
        rib = self.write("repelled.rib", (
            'Format 96 72 1\nPixelSamples 3 3\nOption "limits" "bucketsize" [8 8]\n'
            'Projection "perspective" "fov" [40]\nTranslate 0 0 4\nRotate 15 1 0 0\nWorldBegin\n'
            'LightSource "distantlight" 1 "from" [-1 1 -1] "to" [0 0 0]\nSurface "plastic"\n'
            'Blobby 3 [1001 0 1001 16 1003 0 32 0 3 0 1 2]\n'
            '  [' + blob(2.4, -0.35, -0.3, 0) + blob(2, 0.4, -0.35, 0.1) + '0.5 0.02 0.2 0.05]\n'
            '  ["ground.z"] "vertex color Cs" [1 0.3 0.2  0.2 0.5 1  1 1 1]\n'
            'Polygon "P" [-3 -1 -3  -3 -1 3  3 -1 3  3 -1 -3]\nWorldEnd\n'))
        self.farm_gives_the_reyes_image(rib, "repelled")
        cache = os.path.join(tempfile.gettempdir(), f"netreyes-textures-{os.getuid()}")
        with open(os.path.join(self.tmp, "ground.z"), "rb") as f:
            digest = hashlib.blake2b(f.read(), digest_size=32).hexdigest()
        self.assertTrue(os.path.exists(os.path.join(cache, digest + ".z")))

    def test_small_primitives_give_the_reyes_image(self):
        # Disks, spheres and points under a few pixels, diced finely enough
        # to keep their area (core/render/area_loss.h), many across the 8x8
        # buckets' edges: each server's image is reyes's, bit for bit.
        rng = random.Random(12)
        lines = ['Format 96 72 1\nPixelSamples 4 4\nOption "limits" "bucketsize" [8 8]\n'
                 'Projection "orthographic"\nScreenWindow 0 96 0 72\nWorldBegin\nSurface "constant"\n']
        for k in range(300):
            x, y, d = rng.uniform(0, 96), rng.uniform(0, 72), rng.uniform(0.1, 4)
            turn = f"Rotate {rng.uniform(0, 360):.2f} {rng.uniform(-1, 1):.3f} {rng.uniform(-1, 1):.3f} 1\n"
            shape = (f"Disk 0 {d / 2:.4f} 360\n" if k % 2 else f"Sphere {d / 2:.4f} {-d / 2:.4f} {d / 2:.4f} 360\n")
            lines.append(f"TransformBegin\nTranslate {x:.3f} {y:.3f} 10\n{turn}{shape}TransformEnd\n")
        points = " ".join(f"{rng.uniform(0, 96):.3f} {rng.uniform(0, 72):.3f} 10" for _ in range(300))
        lines.append(f'Points "P" [{points}] "constantwidth" [0.7]\nWorldEnd\n')
        rib = self.write("small.rib", "".join(lines))
        self.farm_gives_the_reyes_image(rib, "small")

    def test_run_program_is_refused_by_the_dispatcher(self):
        rib = self.write("prog.rib", 'WorldBegin\nProcedural "RunProgram" ["gen.sh" ""] [0 1 0 1 0 1]\nWorldEnd\n')
        r = subprocess.run([tool("reyes-dispatch"), rib, "-o", os.path.join(self.tmp, "p.exr"), "--local", "1", "-q"],
                           capture_output=True, text=True, timeout=60)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn('prog.rib:2:1: error: Procedural: RunProgram "gen.sh" cannot run on the render farm', r.stderr)

    def test_dynamic_load_is_refused_by_the_dispatcher(self):
        # Its servers would have to load a plug-in from the dispatcher's disk.
        rib = self.write("plug.rib", 'WorldBegin\nProcedural "DynamicLoad" ["spheres_plugin" "grid 3 0.25"] '
                         '[-1 1 -1 1 -1 1]\nWorldEnd\n')
        r = subprocess.run([tool("reyes-dispatch"), rib, "-o", os.path.join(self.tmp, "p.exr"), "--local", "1", "-q"],
                           capture_output=True, text=True, timeout=60)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn('plug.rib:2:1: error: Procedural: DynamicLoad "spheres_plugin" cannot run on the render farm',
                      r.stderr)
        self.assertFalse(os.path.exists(os.path.join(self.tmp, "p.exr")))

    def test_custom_shaders_travel_with_the_scene(self):
        self.write("scene/myshaders/stripes.sl", STRIPES_SL)
        self.write("scene/myshaders/warm.sl", WARM_SL)
        rib = self.write("scene/custom.rib", CUSTOM)
        ref = os.path.join(self.tmp, "ref.exr")
        r = subprocess.run([tool("reyes"), rib, "-o", ref], capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("error", r.stderr)
        out = os.path.join(self.tmp, "farm.exr")
        d, endpoint = self.dispatcher(rib, "-o", out, "--min-servers", "2")
        servers = [self.start(tool("reyes-server"), "--connect", endpoint, "--threads", "1") for _ in range(2)]
        self.assertEqual(d.wait(), 0, d.text())
        same_pixels(self, ref, out)
        for srv in servers:
            self.assertIn("(3 files)", srv.text())  # the RIB and the two compiled shaders
        # The stripes are there: the image is not one flat colour.
        stats = subprocess.run(["oiiotool", "--stats", out], capture_output=True, text=True).stdout
        self.assertNotIn("Constant: Yes", stats)

    def test_displacement_atmosphere_and_imager_give_the_reyes_image(self):
        self.write("scene/myshaders/dents.sl", DENTS_SL)
        rib = self.write("scene/displaced.rib", DISPLACED)
        self.two_servers_give_the_reyes_image(rib)

    def test_message_passing_gives_the_reyes_image(self):
        for name, text in (("msgdents", MSG_DISPLACEMENT_SL), ("msgsurf", MSG_SURFACE_SL),
                           ("msglight", MSG_LIGHT_SL), ("msgfog", MSG_FOG_SL)):
            self.write(f"scene/myshaders/{name}.sl", text)
        rib = self.write("scene/messages.rib", MESSAGES)
        self.farm_gives_the_reyes_image(rib, "messages")

    def test_shader_queries_of_the_primitive_give_the_reyes_image(self):
        self.write("scene/myshaders/queries.sl", QUERIES_SL)
        rib = self.write("scene/queries.rib", QUERIES)
        self.two_servers_give_the_reyes_image(rib)

    def test_only_a_jpeg_needs_openimageio(self):
        # Installed without OpenImageIO's module: EXR, TIFF and PNG are
        # written by their own modules; a JPEG is refused before any bucket.
        prefix = os.path.join(self.tmp, "prefix")
        lib = os.path.join(prefix, "lib", "netreyes")
        os.makedirs(os.path.join(prefix, "bin"))
        os.makedirs(lib)
        for program in ("reyes-dispatch", "reyes-server"):
            shutil.copy(tool(program), os.path.join(prefix, "bin"))
        for module in ("libreyes_exr.so", "libreyes_tiff.so", "libreyes_png.so"):
            shutil.copy(tool(module), lib)
        rib = self.write("wide.rib", WIDE.replace('"rgbaz"', '"rgb"'))  # a mode every format stores
        for ext in ("exr", "tif", "png", "jpg"):
            out = os.path.join(self.tmp, "m." + ext)
            r = subprocess.run([os.path.join(prefix, "bin", "reyes-dispatch"), rib, "-o", out, "--local", "1", "-q"],
                               capture_output=True, text=True, timeout=120)
            if ext != "jpg":
                self.assertEqual(r.returncode, 0, ext + ": " + r.stderr)
                self.assertTrue(os.path.getsize(out) > 0)
            else:
                self.assertNotEqual(r.returncode, 0)
                self.assertIn("cannot load the image output module libreyes_oiio.so", r.stderr)
                self.assertFalse(os.path.exists(out))


# Textures and shadow maps across passes: frame 1 renders a spot light's
# depth map, MakeShadow and MakeTexture run between the frames, frame 2
# reads both and a texture named directly. The dispatcher makes the maps
# and ships them; the servers never read its disk (they run elsewhere).
TEXTURED = """MakeTexture "checker.tif" "checker.tx" "periodic" "periodic" "gaussian" 2 2
FrameBegin 1
  Format 128 128 1
  PixelSamples 1 1
  PixelFilter "box" 1 1
  Option "limits" "bucketsize" [16 16]
  Display "light.z" "zfile" "z"
  Projection "perspective" "fov" [60]
  Translate 0 0 6
  WorldBegin
    Translate 0 0 -1 Sphere 0.6 -0.6 0.6 360
    Translate 0 0 3 Polygon "P" [-3 -3 0  3 -3 0  3 3 0  -3 3 0]
  WorldEnd
FrameEnd
MakeShadow "light.z" "light.shd"
FrameBegin 2
  Format 96 72 1
  PixelSamples 3 3
  Option "limits" "bucketsize" [8 8]
  Display "beauty.exr" "openexr" "rgba"
  Projection "perspective" "fov" [50]
  Rotate -20 0 1 0
  Translate 0 0 6
  WorldBegin
    LightSource "ambientlight" 1 "intensity" [0.2]
    LightSource "shadowspot" 2 "from" [0 0 -6] "to" [0 0 0] "coneangle" [0.5] "intensity" [40]
      "shadowname" ["light.shd"] "uniform float blur" [0.01]
    AttributeBegin
      Surface "paintedplastic" "texturename" ["named.tif"]
      Translate 0 0 -1 Sphere 0.6 -0.6 0.6 360
    AttributeEnd
    Surface "paintedplastic" "texturename" ["checker.tx"]
    Translate 0 0 2 Polygon "P" [-3 -3 0  3 -3 0  3 3 0  -3 3 0] "st" [0 0 4 0 4 4 0 4]
  WorldEnd
FrameEnd
"""


class Textures(FarmCase):
    def make_scene(self, where):
        os.makedirs(where)
        for cmd in (["oiiotool", "--pattern", "checker:width=8:height=8", "64x64", "3", "-o",
                     os.path.join(where, "checker.tif")],
                    ["oiiotool", "--pattern", "fill:top=1,0.5,0:bottom=0,0.3,1", "32x32", "3", "-o",
                     os.path.join(where, "named.tif")]):
            subprocess.run(cmd, check=True, capture_output=True)
        rib = os.path.join(where, "textured.rib")
        with open(rib, "w") as f:
            f.write(TEXTURED)
        return rib

    def test_textures_and_shadow_passes_give_the_reyes_image(self):
        ref_dir, farm_dir = os.path.join(self.tmp, "ref"), os.path.join(self.tmp, "farm")
        rib = self.make_scene(ref_dir)
        r = subprocess.run([tool("reyes"), rib, "--threads", "2"], capture_output=True, text=True, timeout=120,
                           cwd=ref_dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("error", r.stderr)
        farm_rib = self.make_scene(farm_dir)
        p = Process([tool("reyes-dispatch"), farm_rib, "--listen", "tcp://127.0.0.1:*", "--min-servers", "2"],
                    cwd=farm_dir)
        self.processes.append(p)
        endpoint = p.wait_for(r"listening on (tcp://\S+)").group(1)
        servers = [self.server(endpoint) for _ in range(2)]
        self.assertEqual(p.wait(), 0, p.text())
        self.assertNotIn("error", p.text())
        for name in ("light.z", "light.shd", "checker.tx", "beauty.exr"):
            self.assertTrue(os.path.exists(os.path.join(farm_dir, name)), name)
        same_pixels(self, os.path.join(ref_dir, "beauty.exr"), os.path.join(farm_dir, "beauty.exr"))
        for srv in servers:
            self.assertNotIn("error", srv.text())
        # The servers read the files they were shipped: each one's local
        # copy, named by its content hash.
        cache = os.path.join(tempfile.gettempdir(), f"netreyes-textures-{os.getuid()}")
        for name in ("named.tif", "checker.tx", "light.shd"):
            with open(os.path.join(farm_dir, name), "rb") as f:
                digest = hashlib.blake2b(f.read(), digest_size=32).hexdigest()
            self.assertTrue(os.path.exists(os.path.join(cache, digest + os.path.splitext(name)[1])), name)
        # The shadow and the textures are there: the picture is not flat.
        stats = subprocess.run(["oiiotool", "--stats", os.path.join(farm_dir, "beauty.exr")], capture_output=True,
                               text=True).stdout
        self.assertNotIn("Constant: Yes", stats)

    def test_the_environment_demo_reflects_its_map_and_renders_on_the_farm(self):
        # scenes/environment.rib paints a lat-long sky (frame 1), makes it an
        # environment map (MakeLatLongEnvironment) and renders chrome balls
        # reflecting it (frame 2).
        import OpenImageIO as oiio
        rib = os.path.join(SRC, "scenes", "environment.rib")
        ref_dir, farm_dir = os.path.join(self.tmp, "ref"), os.path.join(self.tmp, "farm")
        for where in (ref_dir, farm_dir):
            os.makedirs(where)
        r = subprocess.run([tool("reyes"), rib, "--threads", "2"], capture_output=True, text=True, timeout=240,
                           cwd=ref_dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("error", r.stderr)
        self.assertNotIn("warning", r.stderr)
        r = subprocess.run([tool("reyes-dispatch"), rib, "--local", "2", "-q"], capture_output=True, text=True,
                           timeout=240, cwd=farm_dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        image = os.path.join(ref_dir, "out", "environment.png")
        same_pixels(self, image, os.path.join(farm_dir, "out", "environment.png"))
        pixels = oiio.ImageBuf(image).get_pixels(oiio.FLOAT)  # rows of 640 RGBA
        # The chrome ball (radius 1, 6 away, fov 30 over 480 rows) seen at its
        # centre reflects the horizon (the band's colour, whatever the
        # longitude); the pixel of the centre column whose ray it reflects
        # nearest straight up (traced here) reflects the zenith (the sky's
        # top colour). Within 0.03: the specular highlight adds under 0.01
        # there, 8-bit rounding 0.002.
        def reflected_up(row):
            d = (0.0, (240 - (row + 0.5)) / 240 * math.tan(math.radians(15)), 1.0)
            n = math.sqrt(sum(v * v for v in d))
            d = [v / n for v in d]
            b, c = d[2] * 6, 36 - 1
            if b * b < c:
                return -2.0
            t = b - math.sqrt(b * b - c)
            normal = (t * d[0], t * d[1], t * d[2] - 6)
            k = sum(a * b for a, b in zip(d, normal))
            return d[1] - 2 * k * normal[1]
        zenith_row = max(range(240), key=reflected_up)
        self.assertGreater(reflected_up(zenith_row), math.cos(math.radians(1)))
        for (x, y), colour in (((320, 240), (1, 0.55, 0.2)), ((320, zenith_row), (0.05, 0.15, 0.45))):
            for c in range(3):
                self.assertAlmostEqual(float(pixels[y][x][c]), colour[c], delta=0.03, msg=f"{x},{y}")

    def test_the_vase_renders_its_shadow_passes_and_beauty_frame_as_reyes_does(self):
        vase = os.path.join(SRC, "..", "shared", "scenes", "aqsis", "testing", "regression", "RIBs", "Scenes",
                            "vase.rib")
        if not os.path.exists(vase):
            self.skipTest(vase + " is not there")
        ref_dir, farm_dir = os.path.join(self.tmp, "ref"), os.path.join(self.tmp, "farm")
        os.makedirs(ref_dir)
        os.makedirs(farm_dir)
        r = subprocess.run([tool("reyes"), vase, "--threads", "2", "-q"], capture_output=True, text=True,
                           timeout=120, cwd=ref_dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        r = subprocess.run([tool("reyes-dispatch"), vase, "--local", "2", "-q"], capture_output=True, text=True,
                           timeout=120, cwd=farm_dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        for name in ("shad1.map", "shad2.map"):
            self.assertTrue(os.path.exists(os.path.join(farm_dir, name)), name)
        same_pixels(self, os.path.join(ref_dir, "vase.tif"), os.path.join(farm_dir, "vase.tif"))


# Names a shader computes at run time: the dispatcher cannot know them when
# it packs the scene, so the servers ask for the files when their texture
# system first looks for them.
COMPUTED_SL = """surface computed(string base = "tex";) {
  Oi = Os;
  Ci = Os * color texture(concat(base, "ture.tx"), s * 2, t * 2);
}
"""
SHADOWED_SL = """surface shadowed() {
  float dark = shadow(concat("ma", "p.shd"), P, "samples", 4, "bias", 0.05);
  Oi = Os;
  Ci = Os * Cs * (1 - 0.8 * dark);
}
"""
COMPUTED = """Format 64 48 1
PixelSamples 2 2
Option "limits" "bucketsize" [8 8]
Option "searchpath" "shader" ["myshaders:&"]
Projection "perspective" "fov" [40]
Display "computed.exr" "openexr" "rgba"
Translate 0 0 5
WorldBegin
Surface "computed"
Polygon "P" [-2 -1.5 0  2 -1.5 0  2 1.5 0  -2 1.5 0] "st" [0 0 1 0 1 1 0 1]
WorldEnd
"""
# Frame 1 renders a depth pass straight into a shadow map; frame 2's
# shader reads it by a computed name: the map is on the dispatcher's disk
# only once frame 1 is written.
DEPTH_THEN_COMPUTED = """Option "searchpath" "shader" ["myshaders:&"]
FrameBegin 1
  Format 128 128 1
  PixelSamples 1 1
  PixelFilter "box" 1 1
  Option "limits" "bucketsize" [16 16]
  Display "map.shd" "shadow" "z"
  Projection "perspective" "fov" [60]
  Translate 0 0 6
  WorldBegin
    Translate 0 0 -1 Sphere 0.6 -0.6 0.6 360
  WorldEnd
FrameEnd
FrameBegin 2
  Format 96 72 1
  PixelSamples 2 2
  Option "limits" "bucketsize" [8 8]
  Display "lit.exr" "openexr" "rgba"
  Projection "perspective" "fov" [60]
  Translate 0 0 6
  WorldBegin
    Color [0.9 0.8 0.6] Surface "shadowed"
    Translate 0 0 2 Polygon "P" [-3 -3 0  3 -3 0  3 3 0  -3 3 0]
  WorldEnd
FrameEnd
"""


def file_wanted(scene_hash, frame, path):
    """An Envelope (version 2) with a FileWanted (field 13)."""
    body = field(1, scene_hash) + varint(2 << 3) + varint(frame) + field(3, path)
    return varint(1 << 3) + varint(2) + field(13, body)


def file_answer(envelope):
    """(status, path, contents) of a FileAnswer envelope (field 14), or None."""
    for number, value in fields(envelope):
        if number == 14:
            status, path, contents = 0, b"", b""
            for n, v in fields(value):
                if n == 4:
                    status = v
                elif n == 3:
                    path = v
                elif n == 5:
                    contents = dict(fields(v)).get(2, b"")
            return status, path, contents
    return None


FOUND, NOT_FOUND, REFUSED = 1, 2, 3


SHADOWED_BY_SL = """surface shadowedby(string map = "map.shd") {
  float dark = shadow(map, P, "samples", 4, "bias", 0.05);
  Oi = Os;
  Ci = Os * Cs * (1 - 0.8 * dark);
}
"""


class ComputedNames(FarmCase):
    def scene(self, where, rib_text, name):
        for shader, text in (("computed", COMPUTED_SL), ("shadowed", SHADOWED_SL), ("shadowedby", SHADOWED_BY_SL)):
            self.write(os.path.join(where, "myshaders", shader + ".sl"), text)
        subprocess.run(["oiiotool", "--pattern", "checker:width=4:height=4:color1=1,0.2,0.1:color2=0.1,0.3,1",
                        "32x32", "3", "-otex", os.path.join(self.tmp, where, "texture.tx")],
                       check=True, capture_output=True)
        return self.write(os.path.join(where, name), rib_text)

    def test_a_texture_name_a_shader_computes_gives_the_reyes_image(self):
        rib = self.scene("scene", COMPUTED, "computed.rib")
        self.farm_gives_the_reyes_image(rib, "computed")
        # The texture is there (not a flat colour), and each server read its
        # copy from the host's cache, named by its content hash.
        stats = subprocess.run(["oiiotool", "--stats", os.path.join(self.tmp, "computed1.exr")],
                               capture_output=True, text=True).stdout
        self.assertNotIn("Constant: Yes", stats)
        cache = os.path.join(tempfile.gettempdir(), f"netreyes-textures-{os.getuid()}")
        with open(os.path.join(self.tmp, "scene", "texture.tx"), "rb") as f:
            digest = hashlib.blake2b(f.read(), digest_size=32).hexdigest()
        self.assertTrue(os.path.exists(os.path.join(cache, digest + ".tx")))

    def test_a_map_an_earlier_frame_renders_read_by_a_computed_name(self):
        ref_dir, farm_dir = os.path.join(self.tmp, "ref"), os.path.join(self.tmp, "farm")
        for where in ("ref", "farm"):
            self.scene(where, DEPTH_THEN_COMPUTED, "passes.rib")
        r = subprocess.run([tool("reyes"), "passes.rib", "--threads", "2"], capture_output=True, text=True,
                           timeout=120, cwd=ref_dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("error", r.stderr)
        r = subprocess.run([tool("reyes-dispatch"), "passes.rib", "--local", "3"], capture_output=True, text=True,
                           timeout=120, cwd=farm_dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertNotIn("error", r.stderr)
        same_pixels(self, os.path.join(ref_dir, "lit.exr"), os.path.join(farm_dir, "lit.exr"))
        # The shadow is there: the lit plane is not one flat colour.
        stats = subprocess.run(["oiiotool", "--stats", os.path.join(farm_dir, "lit.exr")], capture_output=True,
                               text=True).stdout
        self.assertNotIn("Constant: Yes", stats)

    def test_a_map_an_earlier_frame_renders_over_an_old_copy_is_read_as_rendered(self):
        # A parameter names the map frame 1 renders, and a copy an earlier
        # run left is there when the dispatcher packs the scene: frame 2
        # reads frame 1's map, as in reyes, not that copy.
        ref_dir, farm_dir = os.path.join(self.tmp, "ref"), os.path.join(self.tmp, "farm")
        rib_text = DEPTH_THEN_COMPUTED.replace('Surface "shadowed"', 'Surface "shadowedby"')
        old_pass = DEPTH_THEN_COMPUTED.split("FrameBegin 2")[0].replace("Translate 0 0 -1 Sphere", "Translate 1 0 -1 Sphere")
        for where in ("ref", "farm"):
            self.write(os.path.join(where, "old.rib"), old_pass)
            r = subprocess.run([tool("reyes"), "old.rib"], capture_output=True, text=True, timeout=120,
                               cwd=os.path.join(self.tmp, where))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.scene(where, rib_text, "passes.rib")
        with open(os.path.join(farm_dir, "map.shd"), "rb") as f:
            old_map = f.read()
        r = subprocess.run([tool("reyes"), "passes.rib", "--threads", "2"], capture_output=True, text=True,
                           timeout=120, cwd=ref_dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        r = subprocess.run([tool("reyes-dispatch"), "passes.rib", "--local", "2"], capture_output=True, text=True,
                           timeout=120, cwd=farm_dir)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(farm_dir, "map.shd"), "rb") as f:
            self.assertNotEqual(f.read(), old_map)  # frame 1 rendered another map
        same_pixels(self, os.path.join(ref_dir, "lit.exr"), os.path.join(farm_dir, "lit.exr"))

    def test_files_outside_the_scenes_texture_directories_are_refused(self):
        rib = self.scene("scene", COMPUTED, "computed.rib")
        secret = self.write("elsewhere/secret.tx", "not for servers")
        ref = os.path.join(self.tmp, "ref.exr")
        self.reyes(rib, ref)
        out = os.path.join(self.tmp, "o.exr")
        d, endpoint = self.dispatcher(rib, "-o", out, "--heartbeat-timeout", "2")
        # A rogue server: says hello, learns the scene's hash from its bucket
        # request, then asks for files no render of the scene reads, and junk.
        ctx = zmq.Context()
        rogue = raw_peer(ctx, endpoint)
        rogue.send(hello_claiming("rogue:1", threads=1, free_slots=1))
        scene_hash, frame = None, 0
        deadline = time.time() + 10
        while scene_hash is None and time.time() < deadline:
            if rogue.poll(50):
                for number, value in fields(rogue.recv()):
                    if number == 7:
                        request = dict(fields(value))
                        scene_hash, frame = request[1], request.get(2, 0)
        self.assertIsNotNone(scene_hash, d.text())
        scene_dir = os.path.join(self.tmp, "scene")
        hostile = [secret, os.path.join(scene_dir, "..", "elsewhere", "secret.tx"), "/etc/passwd",
                   os.path.join(scene_dir, "texture.tx\0/../../x"),
                   "", "x" * 100000, scene_dir]
        for path in hostile:
            rogue.send(file_wanted(scene_hash, frame, path.encode()))
        rogue.send(file_wanted(scene_hash, frame, os.path.join(scene_dir, "texture.tx").encode()))
        rogue.send(file_wanted(scene_hash, frame, os.path.join(scene_dir, "none.tx").encode()))
        rogue.send(varint(1 << 3) + varint(2) + field(13, b"\xff\xff\xff"))  # a FileWanted that does not parse
        answers = {}
        deadline = time.time() + 10
        while len(answers) < len(hostile) + 2 and time.time() < deadline:
            if rogue.poll(50):
                a = file_answer(rogue.recv())
                if a:
                    answers[a[1]] = a
        ctx.destroy(linger=0)
        for path in hostile:
            status, _, contents = answers[path.encode()]
            self.assertEqual(status, REFUSED, path[:80])
            self.assertEqual(contents, b"")
        with open(os.path.join(scene_dir, "texture.tx"), "rb") as f:
            self.assertEqual(answers[os.path.join(scene_dir, "texture.tx").encode()], (
                FOUND, os.path.join(scene_dir, "texture.tx").encode(), f.read()))
        self.assertEqual(answers[os.path.join(scene_dir, "none.tx").encode()][0], NOT_FOUND)
        # The dispatcher serves on: a real server renders reyes's image.
        self.server(endpoint)
        self.assertEqual(d.wait(), 0, d.text())
        same_pixels(self, ref, out)
        self.assertIn("refused to ship", d.text())


class Faults(FarmCase):
    @classmethod
    def setUpClass(cls):
        cls.cache = tempfile.TemporaryDirectory()
        cls.slow_rib = os.path.join(cls.cache.name, "slow.rib")
        with open(cls.slow_rib, "w") as f:
            f.write(spheres_scene(800, (560, 420), 7))
        cls.slow_ref = os.path.join(cls.cache.name, "slow-ref.exr")
        r = subprocess.run([tool("reyes"), cls.slow_rib, "-o", cls.slow_ref, "-q", "--threads", "2"],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        cls.cache.cleanup()

    def test_each_request_tells_a_server_the_buckets_finished_elsewhere(self):
        # A server frees what it keeps for buckets that other servers render:
        # the dispatcher's next request to it lists the buckets finished since
        # its last one.
        out = os.path.join(self.tmp, "o.exr")
        d, endpoint = self.dispatcher(self.slow_rib, "-o", out, "--min-servers", "2", "--heartbeat-timeout", "2")
        ctx = zmq.Context()
        peer = raw_peer(ctx, endpoint)
        peer.send(hello_claiming("quiet:1", threads=1, free_slots=1))
        self.server(endpoint)
        asked = []
        deadline = time.time() + 20
        while not asked and time.time() < deadline:
            if peer.poll(50):
                message = peer.recv()
                asked += requested_buckets(message)
                self.assertEqual(finished_buckets(message), [], "nothing is finished before the frame starts")
        self.assertEqual(len(asked), 1, d.text())
        time.sleep(1.0)  # the real server renders meanwhile
        peer.send(heartbeat_claiming(free_slots=2, requests_received=1))
        finished = []
        deadline = time.time() + 2
        while not finished and time.time() < deadline:
            if peer.poll(50):
                finished = finished_buckets(peer.recv())
        ctx.destroy(linger=0)
        self.assertGreater(len(finished), 0, d.text())
        self.assertEqual(len(set(finished)), len(finished), "each finished bucket once")
        self.assertNotIn(asked[0], finished, "the quiet server's own bucket is not finished")
        self.assertEqual(d.wait(), 0, d.text())  # the real server takes over the quiet one's bucket
        same_pixels(self, self.slow_ref, out)

    def test_killed_and_stopped_servers(self):
        # Slower than slow_rib: the frame must outlast the victims' heartbeat timeout after they stop
        # (an idle server's last buckets may otherwise be finished by the others first, unnoticed).
        slower = os.path.join(self.tmp, "slower.rib")
        with open(slower, "w") as f:
            f.write(spheres_scene(800, (560, 420), 14))
        ref = os.path.join(self.tmp, "slower-ref.exr")
        r = subprocess.run([tool("reyes"), slower, "-o", ref, "-q", "--threads", "2"], capture_output=True, text=True,
                           timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(self.tmp, "o.exr")
        stats = os.path.join(self.tmp, "s.json")
        d, endpoint = self.dispatcher(slower, "-o", out, "--heartbeat-timeout", "1.5", "--min-servers", "3",
                                      "--stats", stats)
        victims = [self.server(endpoint) for _ in range(3)]
        self.wait_for_journal(out + ".journal")
        os.kill(victims[0].proc.pid, signal.SIGKILL)
        os.kill(victims[1].proc.pid, signal.SIGSTOP)
        self.assertEqual(d.wait(), 0, d.text())
        lost = {v["name"].rsplit(":", 1)[1]: v["times_lost"] for v in self.stats(stats)["servers"]}
        for victim in victims[:2]:  # (a live server slowed by a loaded machine may be dropped too, and rejoin)
            self.assertRegex(d.text(), rf":{victim.proc.pid} missed its heartbeats")
            self.assertGreaterEqual(lost[str(victim.proc.pid)], 1, "the stats count the loss")
        same_pixels(self, ref, out)
        os.kill(victims[1].proc.pid, signal.SIGCONT)

    def test_killed_dispatcher_resumes_from_its_journal(self):
        out = os.path.join(self.tmp, "o.exr")
        journal = out + ".journal"
        first = self.start(tool("reyes-dispatch"), self.slow_rib, "-o", out, "--local", "2")
        self.wait_for_journal(journal, records=20)
        os.kill(first.proc.pid, signal.SIGKILL)
        first.wait()
        with open(journal, "ab") as f:
            f.write(b"RTJ1\x40\x00\x00\x00torn")  # a record cut short by the kill
        stats = os.path.join(self.tmp, "s.json")
        r = subprocess.run([tool("reyes-dispatch"), self.slow_rib, "-o", out, "--local", "2", "--resume",
                            "--stats", stats], capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stderr, r"resumed \d+ of \d+ buckets")
        same_pixels(self, self.slow_ref, out)
        s = self.stats(stats)
        self.assertLess(s["totals"]["buckets"], s["frames"][0]["buckets"])
        self.assertFalse(os.path.exists(journal))

    def killed_in_frame_two(self, name):
        """A two-frame sequence (frame 1 quick, frame 2 slow) whose dispatcher
        is killed in frame 2. Returns the RIB text, frame 1's image and the
        finished --resume run with its stats."""
        frames = ""
        for n, count in ((1, 30), (2, 800)):
            frames += f"FrameBegin {n}\n" + spheres_scene(count, (560, 420), 7).replace(
                'Display "slow.exr"', f'Display "{self.tmp}/{name}.%04d.exr"') + "FrameEnd\n"
        rib = self.write(name + ".rib", frames)
        journal = rib + ".journal"
        first = self.start(tool("reyes-dispatch"), rib, "--local", "2")
        first.wait_for(r"frame 1 rendered")
        self.wait_for_journal(journal, records=20)
        os.kill(first.proc.pid, signal.SIGKILL)
        first.wait()
        return frames, os.path.join(self.tmp, f"{name}.0001.exr"), journal, rib

    def resume(self, rib):
        stats = os.path.join(self.tmp, "s.json")
        r = subprocess.run([tool("reyes-dispatch"), rib, "--local", "2", "--resume", "--stats", stats],
                           capture_output=True, text=True, timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        return r, [f["frame"] for f in self.stats(stats)["frames"]]

    def same_as_reyes(self, frames, n, image):
        ref = os.path.join(self.tmp, f"ref{n}.exr")
        self.reyes(self.write(f"frame{n}.rib", frames.split("FrameEnd\n")[n - 1] + "FrameEnd\n"), ref)
        same_pixels(self, ref, image)

    def test_resumed_sequence_skips_the_frames_already_written(self):
        frames, frame1, journal, rib = self.killed_in_frame_two("seq")
        written = os.stat(frame1).st_mtime_ns
        r, rendered = self.resume(rib)
        self.assertIn("frame 1 was written by the killed run; not rendered again", r.stderr)
        self.assertRegex(r.stderr, r"resumed \d+ of \d+ buckets")
        self.assertEqual(os.stat(frame1).st_mtime_ns, written, "frame 1 is not written again")
        self.assertEqual(rendered, [2])
        self.assertFalse(os.path.exists(journal))
        for n in (1, 2):
            self.same_as_reyes(frames, n, os.path.join(self.tmp, f"seq.{n:04d}.exr"))

    def test_resume_renders_again_a_frame_whose_image_is_short(self):
        # As if a power cut had left frame 1's unflushed image short.
        frames, frame1, journal, rib = self.killed_in_frame_two("short")
        os.truncate(frame1, os.path.getsize(frame1) // 2)
        r, rendered = self.resume(rib)
        self.assertNotIn("not rendered again", r.stderr)
        self.assertEqual(rendered, [1, 2])
        self.same_as_reyes(frames, 1, frame1)

    def test_a_bucket_a_server_cannot_render_goes_to_another(self):
        rib = self.write("wide.rib", WIDE)
        ref = os.path.join(self.tmp, "ref.exr")
        self.reyes(rib, ref)
        out = os.path.join(self.tmp, "o.exr")
        d, endpoint = self.dispatcher(rib, "-o", out, "--min-servers", "2")
        every_bucket = ",".join(str(b) for b in range(12 * 9))
        self.server(endpoint, "--fail-buckets", every_bucket)
        self.server(endpoint)
        self.assertEqual(d.wait(), 0, d.text())
        self.assertIn("it goes to another server", d.text())
        self.assertIn("fails as --fail-buckets asks", d.text())
        same_pixels(self, ref, out)

    def test_a_bucket_that_fails_on_every_server_fails_its_frame_with_their_messages(self):
        rib = self.write("wide.rib", WIDE)
        out = os.path.join(self.tmp, "o.exr")
        d, endpoint = self.dispatcher(rib, "-o", out, "--min-servers", "2")
        servers = [self.server(endpoint, "--fail-buckets", "7") for _ in range(2)]
        self.assertEqual(d.wait(), 1, d.text())
        self.assertIn("bucket 7 failed on 2 server(s)", d.text())
        for server in servers:
            self.assertRegex(d.text(), rf"server \S+:{server.proc.pid}: bucket 7 fails as --fail-buckets asks")
        self.assertFalse(os.path.exists(out))

    def test_sync_puts_images_and_journal_on_disk_before_they_replace_their_files(self):
        if not shutil.which("strace"):
            self.skipTest("strace is not installed (deploy/install-deps.sh installs it)")
        probe = subprocess.run(["strace", "-qq", "-e", "trace=none", "true"], capture_output=True, text=True)
        if probe.returncode != 0:
            self.skipTest("strace cannot trace here (ptrace not permitted): " + probe.stderr.strip())
        # Two frames: the first is recorded in the journal as written.
        rib = self.write("two.rib", "FrameBegin 1\n" + WIDE + "FrameEnd\nFrameBegin 2\n" + WIDE + "FrameEnd\n")
        out = os.path.join(self.tmp, "o.%04d.exr")
        journal = os.path.join(self.tmp, "j.journal")
        for sync in (True, False):
            trace = os.path.join(self.tmp, "trace")
            r = subprocess.run(["strace", "-f", "-qq", "-y", "-o", trace, "-e", "trace=fsync,rename",
                                tool("reyes-dispatch"), rib, "-o", out, "--journal", journal, "--local", "1", "-q"]
                               + (["--sync"] if sync else []), capture_output=True, text=True, timeout=120)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(trace) as f:
                calls = f.read()
            if not sync:
                self.assertNotIn("fsync(", calls, "nothing is flushed without --sync")
                continue
            for tmp, target in ((r"j\.journal\.tmp", "j.journal"), (r"\.o\.0001\.exr\.tmp[^>\"]*", "o.0001.exr")):
                synced = re.search(r"fsync\(\d+<[^>]*" + tmp + r">\) = 0", calls)
                self.assertIsNotNone(synced, calls)
                renamed = re.search(r"rename\(\"[^\"]*" + tmp + r"\", \"[^\"]*" + re.escape(target) + r"\"", calls)
                self.assertIsNotNone(renamed, calls)
                self.assertGreater(renamed.start(), synced.start(), "synced before it replaces its file:\n" + calls)

    def test_all_servers_gone_fails_and_keeps_the_journal(self):
        out = os.path.join(self.tmp, "o.exr")
        d, endpoint = self.dispatcher(self.slow_rib, "-o", out, "--heartbeat-timeout", "1", "--server-timeout", "1.5")
        s = self.server(endpoint)
        self.wait_for_journal(out + ".journal")
        os.kill(s.proc.pid, signal.SIGKILL)
        self.assertNotEqual(d.wait(), 0)
        self.assertIn("waiting up to", d.text())
        self.assertIn("--resume", d.text())
        self.assertTrue(os.path.getsize(out + ".journal") > 0)
        self.assertFalse(os.path.exists(out))


class BadInput(FarmCase):
    def test_garbage_to_both_sockets(self):
        rib = self.write("wide.rib", WIDE)
        ref = os.path.join(self.tmp, "ref.exr")
        self.reyes(rib, ref)
        out = os.path.join(self.tmp, "o.exr")
        d, endpoint = self.dispatcher(rib, "-o", out, "--min-servers", "1")
        ctx = zmq.Context()
        # Junk to the dispatcher from a raw DEALER.
        junk = raw_peer(ctx, endpoint)
        rng = random.Random(3)
        for n in (0, 1, 7, 100, 5000):
            junk.send(bytes(rng.randrange(256) for _ in range(n)))
        junk.send_multipart([b"two", b"parts"])
        junk.send(b"\x08\x02\x62\x05" + b"\xff" * 5)  # version 2, a tiles field with a bad length
        # Junk to a server: it talks to the dispatcher through this relay,
        # which slips garbage in among the dispatcher's messages.
        relay = ctx.socket(zmq.ROUTER)
        relay.setsockopt(zmq.LINGER, 0)
        port = relay.bind_to_random_port("tcp://127.0.0.1")
        upstream = raw_peer(ctx, endpoint)
        server = self.server(f"tcp://127.0.0.1:{port}")
        poller = zmq.Poller()
        poller.register(relay, zmq.POLLIN)
        poller.register(upstream, zmq.POLLIN)
        server_id = None
        injected = 0
        tile_messages = 0  # from the server, big enough to hold a tile (12x12 pixels, 5 floats each)
        deadline = time.time() + 60
        while d.proc.poll() is None and time.time() < deadline:
            for sock, _ in poller.poll(50):
                if sock is relay:
                    server_id, payload = relay.recv_multipart()
                    tile_messages += len(payload) > 12 * 12 * 5 * 4
                    upstream.send(payload)
                else:
                    payload = upstream.recv()
                    if server_id is not None:
                        if injected < 20:
                            relay.send_multipart([server_id, bytes(rng.randrange(256) for _ in range(50))])
                            relay.send_multipart([server_id, b"a", b"b"])
                            injected += 1
                        relay.send_multipart([server_id, payload])
        ctx.destroy(linger=0)
        self.assertEqual(d.wait(), 0, d.text())
        self.assertGreater(injected, 5)
        # Tiles travel in batches: far fewer messages than the 12x9 buckets.
        self.assertGreater(tile_messages, 0)
        self.assertLess(tile_messages, 12 * 9 // 2)
        same_pixels(self, ref, out)
        self.assertIn("dropped a message", d.text())
        self.assertIn("dropped", server.text())

    def test_a_network_endpoint_needs_keys_or_insecure_by_name(self):
        rib = self.write("wide.rib", WIDE)
        for args in ([], ["--listen", "tcp://*:7700"], ["--listen", "tcp://0.0.0.0:7700"]):
            r = subprocess.run([tool("reyes-dispatch"), rib, *args], capture_output=True, text=True, timeout=30)
            self.assertEqual(r.returncode, 2, args)
            self.assertIn("without --curve-keys", r.stderr)
            self.assertIn("--insecure", r.stderr)
        r = subprocess.run([tool("reyes-server"), "--connect", "tcp://render-head.example:7700"], capture_output=True,
                           text=True, timeout=30)
        self.assertEqual(r.returncode, 2)
        self.assertIn("reyes-server: refusing --connect tcp://render-head.example:7700 without --curve-keys",
                      r.stderr)
        # By name, it listens.
        d = self.start(tool("reyes-dispatch"), rib, "-o", os.path.join(self.tmp, "o.exr"), "--listen", "tcp://*:*",
                       "--insecure", "--server-timeout", "1")
        d.wait_for(r"listening on tcp://")

    def test_a_server_gets_no_more_buckets_than_its_threads_can_use(self):
        rib = self.write("wide.rib", WIDE)
        ref = os.path.join(self.tmp, "ref.exr")
        self.reyes(rib, ref)
        out = os.path.join(self.tmp, "o.exr")
        d, endpoint = self.dispatcher(rib, "-o", out, "--heartbeat-timeout", "1")
        ctx = zmq.Context()
        greedy = raw_peer(ctx, endpoint)
        greedy.send(hello_claiming("greedy:1", threads=1, free_slots=1000000))
        asked = buckets_requested_within(greedy, 0.8)
        ctx.destroy(linger=0)
        self.assertGreater(len(asked), 0, d.text())
        self.assertLessEqual(len(asked), 32, "32 bucket slots per thread, whatever the server claims")
        self.server(endpoint)  # takes over when the greedy one misses its heartbeats
        self.assertEqual(d.wait(), 0, d.text())
        same_pixels(self, ref, out)

    def test_a_second_hello_on_a_connection_restarts_its_credit_from_what_it_received(self):
        # A server that says hello again on the same connection (it lost
        # what it held) reports the requests it has received there; the
        # dispatcher grants its free slots from that count, and takes the
        # credit its heartbeats report afterwards.
        rib = self.write("wide.rib", WIDE)
        ref = os.path.join(self.tmp, "ref.exr")
        self.reyes(rib, ref)
        out = os.path.join(self.tmp, "o.exr")
        d, endpoint = self.dispatcher(rib, "-o", out, "--heartbeat-timeout", "2")
        ctx = zmq.Context()
        peer = raw_peer(ctx, endpoint)

        peer.send(hello_claiming("again:1", threads=1, free_slots=2))
        first = buckets_requested_within(peer, 0.6)
        self.assertEqual(len(first), 2, d.text())
        peer.send(hello_claiming("again:1", threads=1, free_slots=2, requests_received=2))
        second = buckets_requested_within(peer, 0.6)
        self.assertEqual(len(second), 2, "two free slots after the second hello, not more: " + d.text())
        peer.send(heartbeat_claiming(free_slots=2, requests_received=4))
        third = buckets_requested_within(peer, 0.6)
        self.assertEqual(len(third), 2, "the heartbeat's credit is taken: " + d.text())
        ctx.destroy(linger=0)
        self.server(endpoint)  # takes over when the fake one misses its heartbeats
        self.assertEqual(d.wait(), 0, d.text())
        same_pixels(self, ref, out)

    def test_an_oversized_message_is_dropped_and_the_dispatcher_serves_on(self):
        rib = self.write("wide.rib", WIDE)
        ref = os.path.join(self.tmp, "ref.exr")
        self.reyes(rib, ref)
        out = os.path.join(self.tmp, "o.exr")
        d, endpoint = self.dispatcher(rib, "-o", out)
        ctx = zmq.Context()
        big = raw_peer(ctx, endpoint)
        big.send(b"\0" * ((64 << 20) + 1))  # one byte over the dispatcher's limit
        time.sleep(0.5)
        ctx.destroy(linger=0)
        self.server(endpoint)
        self.assertEqual(d.wait(), 0, d.text())
        same_pixels(self, ref, out)

    def test_version_mismatch_is_refused_on_both_sides(self):
        rib = self.write("wide.rib", WIDE)
        d, endpoint = self.dispatcher(rib, "-o", os.path.join(self.tmp, "o.exr"), "--server-timeout", "2")
        s = self.server(endpoint, "--protocol-version", "99")
        self.assertEqual(s.wait(30), 3, s.text())
        self.assertIn("protocol version 99 refused", s.text())
        self.assertNotEqual(d.wait(), 0)
        self.assertIn("speaks protocol version 99", d.text())

    def test_scene_a_server_cannot_load(self):
        rib = self.write("wide.rib", WIDE)
        d, endpoint = self.dispatcher(rib, "-o", os.path.join(self.tmp, "o.exr"))
        self.server(endpoint, "--max-scene-bytes", "100")
        self.assertEqual(d.wait(30), 1, d.text())
        self.assertIn("cannot render the scene", d.text())
        self.assertIn("over this server's limit", d.text())

    def test_a_server_names_a_request_over_its_array_limit(self):
        # The dispatcher (default limit) takes the polygon; this server's
        # --max-array-bytes refuses it, and its log says which request.
        rib = self.write("wide.rib", WIDE.replace("WorldEnd", 'Polygon "P" [' + "0 0 0 " * 400 + "]\nWorldEnd"))
        d, endpoint = self.dispatcher(rib, "-o", os.path.join(self.tmp, "o.exr"))
        s = self.server(endpoint, "--max-array-bytes", "4K")
        self.assertEqual(d.wait(), 0, d.text())
        s.wait_for(r"wide\.rib:\d+:1: error: Polygon: its values take more than 4096 bytes of memory")

    def test_curve_refuses_an_unlisted_key(self):
        keys = os.path.join(self.tmp, "keys")
        rogue = os.path.join(self.tmp, "rogue")
        for directory, name in ((keys, "dispatcher"), (keys, "server"), (rogue, "server")):
            r = subprocess.run([tool("reyes-keygen"), directory, name], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
        os.makedirs(os.path.join(keys, "servers"))
        os.link(os.path.join(keys, "server.key"), os.path.join(keys, "servers", "render1.key"))
        os.link(os.path.join(keys, "dispatcher.key"), os.path.join(rogue, "dispatcher.key"))
        self.assertEqual(os.stat(os.path.join(keys, "server.key_secret")).st_mode & 0o077, 0)
        rib = self.write("wide.rib", WIDE)
        ref = os.path.join(self.tmp, "ref.exr")
        self.reyes(rib, ref)
        out = os.path.join(self.tmp, "o.exr")
        stats = os.path.join(self.tmp, "s.json")
        d, endpoint = self.dispatcher(rib, "-o", out, "--curve-keys", keys, "--stats", stats)
        intruder = self.server(endpoint, "--curve-keys", rogue)
        d.wait_for("not listed")
        # A plain (unencrypted) server does not get in either (its handshake
        # fails before authentication: the stats below show it never joined).
        plain = self.server(endpoint)
        good = self.server(endpoint, "--curve-keys", keys)
        self.assertEqual(d.wait(), 0, d.text())
        same_pixels(self, ref, out)
        names = [v["name"] for v in self.stats(stats)["servers"]]
        self.assertEqual(names, [n for n in names if n.endswith(f":{good.proc.pid}")])
        self.assertEqual(len(names), 1)
        # Neither got the scene (or any bucket: a bucket request comes only after it).
        self.assertIn("received scene", good.text())
        for outsider in (intruder, plain):
            self.assertNotIn("received scene", outsider.text())
            self.assertNotIn("connected to ", outsider.text())


def main():
    global BIN, SRC
    BIN, SRC = sys.argv[1], sys.argv[2]
    unittest.main(argv=[sys.argv[0], *sys.argv[3:]], verbosity=2)


if __name__ == "__main__":
    main()
