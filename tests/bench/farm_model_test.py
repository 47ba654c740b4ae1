#!/usr/bin/env python3
"""The scale model against cases whose wall time is known by arithmetic.

Usage: farm_model_test.py BUILD_BIN_DIR
"""
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import farm_model  # noqa: E402

MODEL = ""


def trace(columns=4, rows=4, cost=0.01, parse=0.1, load_sort=0.2, per_tile=0.0, writer_per_tile=0.0, finish=0.0,
          message_per_tile=0.0):
    return {"columns": columns, "rows": rows, "parse": parse, "load_sort": load_sort, "scene_bytes": 0,
            "tile_bytes": 0, "per_tile": per_tile, "writer_per_tile": writer_per_tile, "finish": finish,
            "message_per_tile": message_per_tile,
            "costs": {b: cost for b in range(columns * rows)}, "render_seconds": cost * columns * rows}


class Arithmetic(unittest.TestCase):
    def wall(self, t, servers, **kw):
        return farm_model.predict(MODEL, t, servers, latency=0, **kw)["wall_seconds"]

    def test_one_server_renders_every_bucket_after_parse_and_load(self):
        self.assertAlmostEqual(self.wall(trace(), 1), 0.1 + 0.2 + 16 * 0.01, delta=0.002)

    def assertTail(self, wall, ideal, cost):
        """At least the ideal; at most a few buckets more: at the end idle servers copy the
        others' queued buckets one at a time, and the copy that loses was work for nothing."""
        self.assertGreaterEqual(wall, ideal - 0.001)
        self.assertLessEqual(wall, ideal + 4 * cost)

    def test_four_servers_share_the_buckets(self):
        self.assertTail(self.wall(trace(16, 16), 4), 0.1 + 0.2 + 64 * 0.01, 0.01)

    def test_servers_sharing_one_core_take_turns_loading_and_rendering(self):
        self.assertTail(self.wall(trace(16, 16), 4, cores=1), 0.1 + 4 * 0.2 + 256 * 0.01, 0.01)

    def test_busy_cores_go_at_the_loaded_speed(self):
        # Two servers on two cores, both rendering: each core at 80% of its speed alone.
        # Loading (0.2 s each, at once) and rendering (128 buckets each) both slow by 1/0.8.
        self.assertTail(self.wall(trace(16, 16), 2, cores=2, loaded_speed=0.8),
                        0.1 + (0.2 + 128 * 0.01) / 0.8, 0.02)
        # One server keeps one core busy: it goes at its own speed.
        self.assertAlmostEqual(self.wall(trace(), 1, cores=2, loaded_speed=0.8), 0.1 + 0.2 + 16 * 0.01,
                               delta=0.002)

    def test_messaging_takes_its_share_of_the_cores(self):
        # 16 buckets of 0.1 s: the model's 1 ms steps cost at most a step a tile.
        plain, busy = trace(cost=0.1), trace(cost=0.1, message_per_tile=0.05)
        # One core: the tiles' unseen messaging (50 ms each) is work on that core too,
        # all but the last tile's before the frame ends.
        self.assertAlmostEqual(self.wall(busy, 1, cores=1) - self.wall(plain, 1, cores=1), 15 * 0.05, delta=0.016)
        # A core each: it overlaps the rendering and costs the frame nothing.
        self.assertAlmostEqual(self.wall(busy, 1, cores=2), self.wall(plain, 1, cores=2), delta=0.002)

    def test_unseen_cpu_of_the_traced_run_becomes_messaging(self):
        stats = {"wall_seconds": 1.2, "servers": [{"bytes_sent": 10, "bytes_received": 4000}],
                 "timeline": {"frames": [{"frame": 1, "columns": 2, "rows": 2, "start": 0.1, "end": 1.1}],
                              "buckets": [{"frame": 1, "bucket": b, "start": 0.3 + 0.2 * b, "end": 0.5 + 0.2 * b,
                                           "duplicate": False} for b in range(4)],
                              "dispatcher_busy_seconds": {"receive": 0.01, "write": 0.03}}}
        # Seen: 0.8 s of bars, 0.04 s busy, 0.2 s of set-up (frame start to the first bar): 1.04 of 1.24 s.
        t = farm_model.trace_from_stats(stats, measured_cpu=1.24)
        self.assertAlmostEqual(t["message_per_tile"], 0.2 / 4)
        self.assertEqual(farm_model.trace_from_stats(stats)["message_per_tile"], 0.0)

    def test_each_round_is_checked_against_its_own_trace(self):
        def stats(speed):  # one server, four buckets of 0.2 s / speed after 0.2 s of set-up
            d = 0.2 / speed
            return {"wall_seconds": 0.1 + 0.2 + 4 * d, "servers": [{"bytes_sent": 0, "bytes_received": 0}],
                    "timeline": {"frames": [{"frame": 0, "columns": 2, "rows": 2, "start": 0.1,
                                             "end": 0.3 + 4 * d}],
                                 "buckets": [{"frame": 0, "bucket": b, "start": 0.3 + d * b, "end": 0.3 + d * (b + 1),
                                              "duplicate": False} for b in range(4)],
                                 "dispatcher_busy_seconds": {}}}
        # A second round on a machine at half speed: its buckets took twice as long, its farm 1.9 times.
        # Each round's prediction comes from its own trace.
        rounds = [{"stats": stats(1.0), "measured": {1: 1.1}},
                  {"stats": stats(0.5), "measured": {1: 1.9 * 1.1}}]
        [one] = farm_model.check_rounds(MODEL, rounds, cores=2)
        self.assertEqual(one["servers"], 1)
        self.assertAlmostEqual(one["errors"][0], 0.0, delta=0.01)
        self.assertAlmostEqual(one["errors"][1], (0.1 + 0.2 + 1.6) / (1.9 * 1.1) - 1, delta=0.01)
        self.assertAlmostEqual(one["median_error"], sum(one["errors"]) / 2)

    def test_a_slow_dispatcher_sets_the_pace(self):
        # Tiles queue at the dispatcher: the last is handled 16 handlings after the first tile.
        self.assertAlmostEqual(self.wall(trace(per_tile=0.02), 4), 0.1 + 0.2 + 0.01 + 16 * 0.02, delta=0.011)

    def test_the_writer_finishes_after_the_last_tile(self):
        self.assertAlmostEqual(self.wall(trace(writer_per_tile=0.05, finish=0.3), 4),
                               0.1 + 0.2 + 0.01 + 16 * 0.05 + 0.3, delta=0.011)

    def test_a_bucket_slower_than_the_rest_is_duplicated_at_the_end(self):
        t = trace(columns=8, rows=1)
        t["costs"][3] = 0.5
        p = farm_model.predict(MODEL, t, 2, latency=0)
        # Its owner is on it: an idle server gets a copy, which cannot finish first (same cost),
        # and the frame ends when the first copy does.
        self.assertAlmostEqual(p["wall_seconds"], 0.1 + 0.2 + 3 * 0.01 + 0.5, delta=0.011)

    def test_scaling_a_trace_keeps_each_buckets_cost(self):
        t = trace(columns=2, rows=1)
        t["costs"] = {0: 1.0, 1: 2.0}
        s = farm_model.scaled(t, 2)
        self.assertEqual((s["columns"], s["rows"]), (4, 2))
        self.assertEqual([s["costs"][b] for b in range(8)], [1, 1, 2, 2, 1, 1, 2, 2])
        self.assertEqual(s["render_seconds"], 12)


if __name__ == "__main__":
    MODEL = os.path.join(sys.argv.pop(1), "farm_model")
    unittest.main(verbosity=2)
