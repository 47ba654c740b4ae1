#!/usr/bin/env python3
"""The farm across hosts on a network: network namespaces joined by veth
pairs on a bridge (only the interfaces and addresses this test creates), the
dispatcher in one namespace and a server in each of two others, with CURVE
keys as a real farm has them. Latency and loss are added with tc netem (20 ms,
1%) where the kernel has it; one server's link is cut mid-frame and restored.
The frame completes, bit-identical to `reyes`'s image.

Usage: network_test.py BUILD_BIN_DIR SOURCE_DIR

Where namespaces cannot be made (not root, no `ip`, a container without the
privilege), the test is skipped and says why by name; so is the netem part
where the kernel lacks it.
"""
import os
import random
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import farm_test  # noqa: E402  (the scenes, Process, same_pixels)

BIN = ""


def ip(*args, check=True):
    r = subprocess.run(["ip", *args], capture_output=True, text=True, timeout=30)
    if check and r.returncode != 0:
        raise RuntimeError(f"ip {' '.join(args)}: {r.stderr.strip()}")
    return r


class Network(unittest.TestCase):
    def setUp(self):
        if os.geteuid() != 0:
            self.skipTest("NETWORK NOT TESTED: network namespaces need root")
        if not shutil.which("ip") or not shutil.which("tc"):
            self.skipTest("NETWORK NOT TESTED: ip or tc not installed (iproute2)")
        tag = f"{os.getpid() % 10000}{random.randrange(100)}"
        self.bridge = f"nrbr{tag}"
        self.namespaces = {role: f"nr{role}{tag}" for role in ("d", "s1", "s2")}
        subnet = random.randrange(1, 250)
        self.address = {"d": f"10.213.{subnet}.1", "s1": f"10.213.{subnet}.2", "s2": f"10.213.{subnet}.3"}
        self.created = []
        self.processes = []
        self.dir = tempfile.TemporaryDirectory()
        self.tmp = self.dir.name
        try:
            ip("link", "add", self.bridge, "type", "bridge")
            self.created.append(("link", self.bridge))
            ip("link", "set", self.bridge, "up")
            for role, ns in self.namespaces.items():
                ip("netns", "add", ns)
                self.created.append(("netns", ns))
                outside, inside = f"{ns}o", f"{ns}i"
                ip("link", "add", outside, "type", "veth", "peer", "name", inside)
                ip("link", "set", inside, "netns", ns)
                ip("link", "set", outside, "master", self.bridge, "up")
                ip("-n", ns, "addr", "add", self.address[role] + "/24", "dev", inside)
                ip("-n", ns, "link", "set", inside, "up")
                ip("-n", ns, "link", "set", "lo", "up")
        except RuntimeError as e:
            self.cleanup()
            self.skipTest(f"NETWORK NOT TESTED: cannot make namespaces here: {e}")

    def cleanup(self):
        for p in self.processes:
            p.stop()
        for kind, name in reversed(self.created):
            ip(kind, "del", name, check=False)
        self.created = []

    def tearDown(self):
        self.cleanup()
        self.dir.cleanup()

    def run_in(self, role, *args):
        p = farm_test.Process(["ip", "netns", "exec", self.namespaces[role], *args])
        self.processes.append(p)
        return p

    def netem(self, delay="20ms", loss="1%"):
        """Latency and loss on every namespace's link; False where the kernel has no netem."""
        for ns in self.namespaces.values():
            r = subprocess.run(["ip", "netns", "exec", ns, "tc", "qdisc", "add", "dev", f"{ns}i", "root", "netem",
                                "delay", delay, "loss", loss], capture_output=True, text=True, timeout=30)
            if r.returncode != 0:
                return False
        return True

    def render(self, netem):
        if netem and not self.netem():
            self.skipTest("NETEM NOT TESTED: this kernel has no netem qdisc (sch_netem): latency and loss not added")
        rib = os.path.join(self.tmp, "slow.rib")
        with open(rib, "w") as f:
            # Long enough (about 5 s on two idle cores, with 2 servers) for the cut to fall inside the frame.
            f.write(farm_test.spheres_scene(500, (960, 720), 8))
        ref = os.path.join(self.tmp, "ref.exr")
        r = subprocess.run([os.path.join(BIN, "reyes"), rib, "-o", ref, "-q", "--threads", "2"], capture_output=True,
                           text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        keys = farm_test.one_node_keys(BIN, os.path.join(self.tmp, "keys"))
        out = os.path.join(self.tmp, "o.exr")
        endpoint = f"tcp://{self.address['d']}:7700"
        d = self.run_in("d", os.path.join(BIN, "reyes-dispatch"), rib, "-o", out, "--listen", endpoint,
                        "--curve-keys", keys, "--min-servers", "2", "--heartbeat-timeout", "1.5")
        d.wait_for("listening on")
        servers = [self.run_in(role, os.path.join(BIN, "reyes-server"), "--connect", endpoint, "--curve-keys", keys,
                               "--threads", "1") for role in ("s1", "s2")]
        farm_test.FarmCase.wait_for_journal(self, out + ".journal", records=3, timeout=120)
        # One server's link goes down mid-frame, long enough to be taken for dead, then comes back.
        link = f"{self.namespaces['s1']}i"
        ip("-n", self.namespaces["s1"], "link", "set", link, "down")
        time.sleep(3)
        ip("-n", self.namespaces["s1"], "link", "set", link, "up")
        self.assertEqual(d.wait(300), 0, d.text())
        self.assertIn("missed its heartbeats", d.text())
        farm_test.same_pixels(self, ref, out)
        return d, servers

    def test_a_cut_link_mid_frame(self):
        self.render(netem=False)

    def test_a_cut_link_mid_frame_with_latency_and_loss(self):
        self.render(netem=True)


def main():
    global BIN
    BIN = os.path.abspath(sys.argv[1])
    farm_test.BIN = BIN
    result = unittest.main(argv=[sys.argv[0], *sys.argv[3:]], verbosity=2, exit=False).result
    for _, why in result.skipped:
        print(why, file=sys.stderr)
    if not result.wasSuccessful():
        sys.exit(1)
    # Skipped is not passed: CTest shows it as "Skipped" (SKIP_RETURN_CODE 77).
    if result.skipped and len(result.skipped) == result.testsRun:
        sys.exit(77)


if __name__ == "__main__":
    main()
