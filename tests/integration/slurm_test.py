#!/usr/bin/env python3
"""The farm on a real Slurm: deploy/slurm/local-cluster.sh brings up a
one-node cluster (munged, slurmctld, slurmd from Debian's packages), the test
submits deploy/slurm/render.sbatch to it with CURVE keys, waits for the job
and checks that the image is bit-identical to the one `reyes` writes.

Usage: slurm_test.py BUILD_BIN_DIR SOURCE_DIR

Where a cluster cannot be started here (not root, the packages missing, the
daemons refused), the test is skipped and says why by name.
"""
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import farm_test  # noqa: E402  (the scene with transparency and a wide filter, the keys)

BIN = ""
SRC = ""



def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Slurm(unittest.TestCase):
    def setUp(self):
        if os.geteuid() != 0:
            self.skipTest("SLURM NOT TESTED: a local Slurm cluster needs root (munged, slurmd)")
        missing = [t for t in ("munged", "slurmctld", "slurmd", "sbatch", "sinfo") if not shutil.which(t)]
        if missing:
            self.skipTest(f"SLURM NOT TESTED: {', '.join(missing)} not installed (bash deploy/install-deps.sh)")
        self.dir = tempfile.TemporaryDirectory()
        self.tmp = self.dir.name
        os.chmod(self.tmp, 0o755)  # the munge user reaches its socket through it
        self.cluster = os.path.join(self.tmp, "cluster")
        self.script = os.path.join(SRC, "deploy", "slurm", "local-cluster.sh")
        r = subprocess.run(["bash", self.script, "start", self.cluster], capture_output=True, text=True, timeout=120)
        if r.returncode != 0:
            self.dir.cleanup()
            self.skipTest("SLURM NOT TESTED: a local cluster cannot start here:\n" + r.stderr[-2000:])
        self.env = dict(os.environ, SLURM_CONF=os.path.join(self.cluster, "slurm.conf"))

    def tearDown(self):
        subprocess.run(["bash", self.script, "stop", self.cluster], capture_output=True, timeout=60)
        self.dir.cleanup()

    def test_render_sbatch_gives_the_reyes_image(self):
        rib = os.path.join(self.tmp, "scene.rib")
        with open(rib, "w") as f:
            f.write(farm_test.WIDE)
        ref = os.path.join(self.tmp, "ref.exr")
        r = subprocess.run([os.path.join(BIN, "reyes"), rib, "-o", ref, "-q"], capture_output=True, text=True,
                           timeout=120)
        self.assertEqual(r.returncode, 0, r.stderr)
        keys = farm_test.one_node_keys(BIN, os.path.join(self.tmp, "keys"))  # both sides on one node
        out = os.path.join(self.tmp, "out.exr")
        log = os.path.join(self.tmp, "job.log")
        env = dict(self.env, REYES_BIN=BIN, REYES_KEYS=keys, REYES_DISPATCH_HOST="127.0.0.1",
                   REYES_PORT=str(free_port()))
        r = subprocess.run(["sbatch", "--wait", "--nodes=1", "--ntasks=2", "--ntasks-per-node=2", "--cpus-per-task=1",
                            "--time=5", f"--chdir={self.tmp}", f"--output={log}",
                            os.path.join(SRC, "deploy", "slurm", "render.sbatch"), rib, out],
                           capture_output=True, text=True, timeout=300, env=env)
        with open(log) if os.path.exists(log) else open(os.devnull) as f:
            job = f.read()
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr + job)
        self.assertIn("on 2 servers", job)
        self.assertIn("dispatcher exited with status 0", job)
        d = subprocess.run(["idiff", "-fail", "0", "-warn", "0", ref, out], capture_output=True, text=True)
        self.assertEqual(d.returncode, 0, d.stdout)


def main():
    global BIN, SRC
    BIN, SRC = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    result = unittest.main(argv=[sys.argv[0], *sys.argv[3:]], verbosity=2, exit=False).result
    if not result.wasSuccessful():
        sys.exit(1)
    # Skipped is not passed: CTest shows it as "Skipped" (SKIP_RETURN_CODE 77).
    if result.skipped and len(result.skipped) == result.testsRun:
        for _, why in result.skipped:
            print(why, file=sys.stderr)
        sys.exit(77)


if __name__ == "__main__":
    main()
