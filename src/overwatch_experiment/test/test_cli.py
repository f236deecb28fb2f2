"""`overwatch experiment` end to end on in-process runs (the installed `overwatch` on PATH): a
two-run plan, a resume that runs nothing, Ctrl-C in the middle of a run (finished rows kept,
no row, directory or process left for the unfinished one), the resume that completes it; and
bad plans and options: exit 2, one line naming the key."""
import csv
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

ROOT = os.environ["OVERWATCH_SOURCE_ROOT"]
CMD = [sys.executable, "-m", "overwatch_experiment.cli"]
DEADLINE_S = 120


def run(args, timeout=DEADLINE_S):
    return subprocess.run(CMD + args, capture_output=True, text=True, timeout=timeout)


def rows(out):
    with open(os.path.join(out, "runs.csv"), newline="") as f:
        return list(csv.DictReader(f))


def plan_text(seeds):
    return ("transports: [inproc]\narenas: [lab]\n"
            f"seeds: {seeds}\nimpairment: {{delay_ms: [0, 200], loss: [0.1]}}\n")


def our_processes(marker):
    """PIDs whose command line mentions marker (this test's out dir)."""
    pids = []
    for pid in os.listdir("/proc"):
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                if marker.encode() in f.read():
                    pids.append(int(pid))
        except OSError:
            pass
    return pids


@unittest.skipIf(shutil.which("overwatch") is None, "overwatch not on PATH")
class EndToEnd(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="overwatch_experiment_cli_")
        self.out = os.path.join(self.tmp.name, "out")

    def tearDown(self):
        self.tmp.cleanup()

    def plan(self, name, text):
        path = os.path.join(self.tmp.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_two_runs_resume_interrupt_and_resume_again(self):
        two = self.plan("two.yaml", plan_text("[1]"))
        done = run(["--plan", two, "--out", self.out])
        self.assertEqual(done.returncode, 0, done.stderr)
        first = rows(self.out)
        self.assertEqual(len(first), 2)
        for r in first:
            self.assertEqual(r["success"], "True", r)
            self.assertGreater(float(r["sim_time_s"]), 60)
            self.assertGreater(float(r["delivery_ratio"]), 0.6)   # 19 % path loss
            self.assertLess(float(r["delivery_ratio"]), 0.95)
            self.assertEqual(r["both_moving_s"], "0.0")
        self.assertEqual({r["path_delay_ms"] for r in first}, {"0.0", "400.0"})
        for name in ("summary.csv", "summary.md", "plan.yaml", "success_vs_loss.png",
                     "mission_time_vs_delay.png", "latency_cdf.png", "inproc_vs_dds.png"):
            self.assertTrue(os.path.isfile(os.path.join(self.out, name)), name)
        self.assertIn("[2/2] 100%", done.stderr)
        self.assertIn("ETA", done.stderr)

        with open(os.path.join(self.out, "runs.csv"), "rb") as f:
            before = f.read()
        again = run(["--plan", two, "--out", self.out])
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn("2 already in runs.csv, 0 to run", again.stdout)
        with open(os.path.join(self.out, "runs.csv"), "rb") as f:
            self.assertEqual(f.read(), before)

        four = self.plan("four.yaml", plan_text("[1, 2]"))
        proc = subprocess.Popen(CMD + ["--plan", four, "--out", self.out],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        runs_dir = os.path.join(self.out, "runs")
        deadline = time.monotonic() + DEADLINE_S
        while len(os.listdir(runs_dir)) < 3 and time.monotonic() < deadline:
            time.sleep(0.01)   # polling for the third run directory: the run has started
        self.assertEqual(len(os.listdir(runs_dir)), 3, "the third run never started")
        proc.send_signal(signal.SIGINT)
        _, err = proc.communicate(timeout=DEADLINE_S)
        self.assertEqual(proc.returncode, 130, err)
        self.assertIn("interrupted", err)
        kept = rows(self.out)
        self.assertLess(len(kept), 4)
        self.assertEqual(kept[:2], first)
        ids = {r["run_id"] for r in kept}
        self.assertEqual(set(os.listdir(runs_dir)), ids)   # no directory of an unfinished run
        self.assertEqual(our_processes(self.out), [])

        rest = run(["--plan", four, "--out", self.out])
        self.assertEqual(rest.returncode, 0, rest.stderr)
        self.assertIn(f"{len(kept)} already in runs.csv, {4 - len(kept)} to run", rest.stdout)
        final = rows(self.out)
        self.assertEqual(len(final), 4)
        self.assertEqual(len({r["run_id"] for r in final}), 4)
        self.assertEqual({r["seed"] for r in final}, {"1", "2"})


class BadInput(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="overwatch_experiment_bad_")

    def tearDown(self):
        self.tmp.cleanup()

    def check(self, args, expect):
        done = run(args, timeout=60)
        self.assertEqual(done.returncode, 2, done.stderr)
        lines = done.stderr.strip().split("\n")
        self.assertEqual(len(lines), 1, done.stderr)
        self.assertIn(expect, lines[0])
        self.assertEqual(done.stdout, "")

    def test_bad_plans_and_options_exit_2_with_one_line(self):
        out = os.path.join(self.tmp.name, "out")
        cases = {
            "transports: [inproc]\narenas: [lab]\nseeds: [1]\nimpairment: {loss: [0.5, 2]}\n":
                "impairment.loss[1]: 2",
            "transports: [inproc, udp]\narenas: [lab]\nseeds: [1]\n": "transports[1]: 'udp'",
            "transports: [inproc]\narenas: [nowhere]\nseeds: [1]\n": "arenas[0]: 'nowhere'",
            "transports: [inproc]\narenas: [lab]\nseeds: [1]\nrtf: fast\n": "rtf: 'fast'",
            "transports: [inproc]\narenas: [lab]\nseeds: [1]\nseed: [1]\n": "seed: 'seed': unknown key",
            "transports: [inproc]\narenas: [lab\n": "not valid YAML",
        }
        for i, (text, expect) in enumerate(cases.items()):
            path = os.path.join(self.tmp.name, f"bad{i}.yaml")
            with open(path, "w") as f:
                f.write(text)
            with self.subTest(text=text):
                self.check(["--plan", path, "--out", out], expect)
        self.assertFalse(os.path.exists(out), "a bad plan made the out dir")
        good = os.path.join(self.tmp.name, "good.yaml")
        with open(good, "w") as f:
            f.write(plan_text("[1]"))
        self.check(["--plan", good, "--out", out, "--jobs", "0"], "--jobs: 0")
        self.check(["--plan", good], "--out")
        self.check(["--plan", os.path.join(self.tmp.name, "none.yaml"), "--out", out],
                   "none.yaml: cannot be read")

    @unittest.skipIf(os.geteuid() != 0 or shutil.which("overwatch_qos") is None
                     or shutil.which("overwatch_world") is None, "DDS plans need root and the install")
    def test_a_bad_inline_qos_variant_is_the_plans_error(self):
        path = os.path.join(self.tmp.name, "qos.yaml")
        with open(path, "w") as f:
            f.write("transports: [dds]\nvendors: [cyclonedds]\narenas: [lab]\nseeds: [1]\n"
                    "qos: {slow: {messages: {depth: 0}}}\n")
        self.check(["--plan", path, "--out", os.path.join(self.tmp.name, "o")],
                   "qos.slow: ")


if __name__ == "__main__":
    unittest.main()
