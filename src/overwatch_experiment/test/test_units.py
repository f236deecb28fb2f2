"""Unit tests of overwatch_experiment: the plan, the metrics, the summary, the plots."""
import csv
import json
import os
import tempfile
import unittest

from overwatch_experiment import metrics, plan, plots, runs, summary
from overwatch_experiment.errors import PlanError

ROOT = os.environ["OVERWATCH_SOURCE_ROOT"]


class TempDir(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="overwatch_experiment_test_")
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path


GOOD = """
transports: [inproc, dds]
vendors: [fastdds, mixed]
arenas: [lab]
seeds: [1, 2]
impairment: {delay_ms: [0, 200], loss: [0, 0.2], rate_kbit: [0, 500]}
qos: {default: default, lease3: {messages: {liveliness_lease: 3s}}}
rtf: 2
"""


class PlanTest(TempDir):
    def test_expands_the_grid_and_dedups_in_process_runs(self):
        p = plan.load(self.write("p.yaml", GOOD), ROOT)
        inproc = [r for r in p.runs if r.transport == "inproc"]
        dds = [r for r in p.runs if r.transport == "dds"]
        self.assertEqual(len(inproc), 2 * 2 * 2)          # delay x loss x seed; no vendor/qos/rate
        self.assertEqual(len(dds), 2 * 2 * 2 * 2 * 2 * 2)  # vendor x qos x delay x loss x rate x seed
        self.assertEqual(len({r.run_id for r in p.runs}), len(p.runs))
        self.assertTrue(all(r.qos == "-" and r.vendor == "-" for r in inproc))
        self.assertEqual(p.qos_files["lease3"], {"profiles": {"messages": {"liveliness_lease": "3s"}}})
        self.assertTrue(p.qos_files["default"].endswith("config/qos/default.yaml"))

    def test_path_impairment_is_two_links(self):
        p = plan.load(self.write("p.yaml", GOOD), ROOT)
        r = next(r for r in p.runs if r.delay_ms == 200 and r.loss == 0.2)
        d, j, loss = r.path_impairment()
        self.assertEqual((d, j), (400, 0))
        self.assertAlmostEqual(loss, 0.36)

    def test_grids_merge_over_the_top_level_and_run_shared_runs_once(self):
        text = ("arenas: [lab]\nseeds: [1]\nrtf: 4\ngrids:\n"
                "  - {transports: [inproc], impairment: {loss: [0, 0.1]}}\n"
                "  - {transports: [inproc], impairment: {loss: [0.1, 0.2]}, seeds: [1, 2]}\n"
                "  - {transports: [dds], vendors: [cyclonedds], qos: {lease3s: lease_3s}}\n")
        p = plan.load(self.write("g.yaml", text), ROOT)
        inproc = sorted((r.loss, r.seed) for r in p.runs if r.transport == "inproc")
        self.assertEqual(inproc, [(0, 1), (0.1, 1), (0.1, 2), (0.2, 1), (0.2, 2)])
        dds = [r for r in p.runs if r.transport == "dds"]
        self.assertEqual([(r.qos, r.rtf) for r in dds], [("lease3s", 4.0)])
        bad = self.write("gb.yaml", "arenas: [lab]\nseeds: [1]\ngrids:\n"
                         "  - {transports: [inproc]}\n"
                         "  - {transports: [inproc], impairment: {loss: [-1]}}\n")
        with self.assertRaises(PlanError) as cm:
            plan.load(bad, ROOT)
        self.assertIn("grids[1].impairment.loss[0]: -1", str(cm.exception))

    def test_bad_plans_name_the_key_and_value(self):
        cases = {
            "transports: [tcp]\narenas: [lab]\nseeds: [1]\n": "transports[0]: 'tcp'",
            "transports: [inproc]\narenas: [lab]\nseeds: [1]\nimpairment: {loss: [0, 1.5]}\n":
                "impairment.loss[1]: 1.5",
            "transports: [inproc]\narenas: [lab]\nseeds: [1]\nimpairment: {delay: [0]}\n":
                "impairment.delay: 'delay': unknown key",
            "transports: [inproc]\narenas: [labx]\nseeds: [1]\n": "arenas[0]: 'labx': no such arena",
            "transports: [inproc]\narenas: [lab]\nseeds: [a]\n": "seeds[0]: 'a'",
            "transports: [inproc]\narenas: [lab]\nseeds: [1, 1]\n": "seeds: [1, 1]: lists a value twice",
            "transports: [inproc]\narenas: [lab]\n": "seeds: None: missing key",
            "transports: [inproc]\narenas: [lab]\nseeds: [1]\nrtf: 0\n": "rtf: 0",
            "transports: [inproc]\narenas: [lab]\nseeds: [1]\nspeed: 3\n": "speed: 'speed': unknown key",
            "transports: [dds]\nvendors: [opendds]\narenas: [lab]\nseeds: [1]\n": "vendors[0]: 'opendds'",
            "transports: [dds]\nvendors: [fastdds]\narenas: [lab]\nseeds: [1]\nqos: {a: nofile}\n":
                "qos.a: 'nofile': no such QoS file",
            "transports: [dds]\nvendors: [fastdds]\narenas: [lab]\nseeds: [1]\nqos: {a: 3}\n":
                "qos.a: 3: must be",
            "transports: [inproc\n": "not valid YAML",
            "- 1\n": "(top level)",
        }
        for text, expect in cases.items():
            path = self.write("bad.yaml", text)
            with self.assertRaises(PlanError, msg=text) as cm:
                plan.load(path, ROOT)
            msg = str(cm.exception)
            self.assertTrue(msg.startswith(path + ": "), msg)
            self.assertIn(expect, msg)
            self.assertNotIn("\n", msg)


class MetricsTest(TempDir):
    def log(self, name, records, tail=""):
        return self.write(name, "\n".join(json.dumps(r) for r in records) + "\n" + tail)

    def test_the_reports_measures_are_flattened_for_runs_csv(self):
        report = {"success": True, "sim_time_s": 120.5, "both_moving_s": 0,
                  "robots": {"r4": {"collisions": 1}, "r5": {"collisions": 0}},
                  "failures": [{"kind": "COLLISION", "robot": "r4"}],
                  "messages": {"sent": 10, "received": 8, "delivery_ratio": 0.8,
                               "duplicates": 2,
                               "latency_ms": {"count": 8, "p50": 210, "p95": 400, "max": 650},
                               "latency_wall_ms": {"count": 8, "p50": 105, "p95": 201,
                                                   "max": 330},
                               "latency_samples_ms": [200, 210, 650]},
                  "handoff_stalls": 1, "handoff_wait_max_s": 25.0}
        m = metrics.report_metrics(report)
        self.assertEqual((m["delivery_ratio"], m["duplicates"]), (0.8, 2))
        self.assertEqual((m["latency_p50_ms"], m["latency_p95_ms"], m["latency_max_ms"]),
                         (210, 400, 650))
        self.assertEqual((m["latency_wall_p50_ms"], m["latency_wall_p95_ms"]), (105, 201))
        self.assertEqual((m["handoff_stalls"], m["handoff_wait_max_s"]), (1, 25.0))
        self.assertEqual(m["collisions"], 1)
        self.assertEqual(m["failures"], "COLLISION:r4")
        self.assertEqual(metrics.latency_samples(report), [200, 210, 650])
        # In process there is no wall time, and a run without receipts has no latency.
        bare = metrics.report_metrics({"messages": {"latency_ms": None}})
        self.assertIsNone(bare["latency_p50_ms"])
        self.assertIsNone(bare["latency_wall_p50_ms"])
        self.assertEqual(metrics.latency_samples({}), [])

    def test_percentile(self):
        self.assertIsNone(metrics.percentile([], 50))
        self.assertEqual(metrics.percentile([3, 1, 2], 50), 2)
        self.assertAlmostEqual(metrics.percentile(list(range(101)), 95), 95)


class SummaryTest(TempDir):
    def test_wilson_interval_contains_the_rate(self):
        for n in range(1, 301):
            for k in range(n + 1):
                lo, hi = summary.wilson(k, n)
                self.assertLessEqual(lo, k / n, (k, n))
                self.assertGreaterEqual(hi, k / n, (k, n))
                self.assertGreaterEqual(lo, 0.0)
                self.assertLessEqual(hi, 1.0)

    def test_wilson_interval(self):
        lo, hi = summary.wilson(19, 20)
        self.assertAlmostEqual(lo, 0.7639, places=3)
        self.assertAlmostEqual(hi, 0.9911, places=3)
        self.assertEqual(summary.wilson(0, 0), (0.0, 1.0))
        lo, hi = summary.wilson(0, 5)
        self.assertEqual(lo, 0.0)
        self.assertAlmostEqual(hi, 0.4345, places=3)

    def rows(self):
        out = []
        for transport, vendor in (("inproc", "-"), ("dds", "cyclonedds")):
            for delay in (0, 200):
                for seed in (1, 2):
                    ok = not (transport == "dds" and delay == 200 and seed == 2)
                    row = {k: "" for k in runs.COLUMNS}
                    row.update(run_id=f"{transport}-{delay}-{seed}", transport=transport,
                               vendor=vendor, arena="lab", seed=seed, link_delay_ms=delay,
                               link_jitter_ms=0, link_loss=0.2, link_rate_kbit=0,
                               qos="-" if transport == "inproc" else "default",
                               success=str(ok), sim_time_s=100 + delay / 10 + seed,
                               both_moving_s=0, delivery_ratio=0.8, handoff_stalls=0,
                               behavior_end="" if ok else "r4:COMPANION_LOST")
                    out.append(row)
                    if transport == "dds":
                        os.makedirs(os.path.join(self.dir, "runs", row["run_id"]))
                        with open(os.path.join(self.dir, "runs", row["run_id"],
                                               "latencies.json"), "w") as f:
                            json.dump([delay + 10 * i for i in range(20)], f)
        return [{k: str(v) for k, v in r.items()} for r in out]

    def test_cells_tables_and_plots(self):
        rows = self.rows()
        cells = summary.cells(rows, self.dir)
        self.assertEqual(len(cells), 4)
        bad = next(c for c in cells if c["transport"] == "dds" and c["link_delay_ms"] == "200")
        self.assertEqual((bad["runs"], bad["successes"]), (2, 1))
        self.assertEqual(bad["median_sim_time_s"], 121.0)
        self.assertAlmostEqual(bad["latency_p50_ms"], 295)
        self.assertIn("COMPANION_LOST", bad["failures"])
        summary.write(cells, self.dir, "t")
        with open(os.path.join(self.dir, "summary.csv")) as f:
            self.assertEqual(len(list(csv.DictReader(f))), 4)
        with open(os.path.join(self.dir, "summary.md")) as f:
            self.assertIn("| dds | cyclonedds | lab | 200 |", f.read())
        for path in plots.write_all(cells, rows, self.dir):
            with open(path, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n", path)
            self.assertGreater(os.path.getsize(path), 5000)


if __name__ == "__main__":
    unittest.main()
