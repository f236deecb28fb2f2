"""The progress line with ETA, on stderr: on a terminal one line rewritten every second;
otherwise (CI, pipes, logs) one line per finished run.

  [ 7/40]  18%  elapsed 3m05s  ETA 14m10s  | dds-cyclonedds-lab-s2-d200-j0-l0.2-r0-qdefault: success 108.4 s

The ETA sums, over the runs left, the mean wall time of the finished runs of the same
transport (before the first one: a guess from the plan's rtf), divided by the jobs."""
import sys
import threading
import time

GUESS_S = {"inproc": 3.0}
DDS_OVERHEAD_S = 15.0      # lab up and down, node start and stop
DDS_SIM_GUESS_S = 110.0    # a lab mission's sim time


def _fmt(s):
    s = int(round(s))
    if s >= 3600:
        return f"{s // 3600}h{s % 3600 // 60:02d}m"
    return f"{s // 60}m{s % 60:02d}s"


class Progress:
    def __init__(self, total, jobs, stream=sys.stderr):
        self.total, self.jobs, self.stream = total, jobs, stream
        self.tty = hasattr(stream, "isatty") and stream.isatty()
        self.lock = threading.Lock()
        self.walls = {}          # transport -> [wall s]
        self.left = []           # runs not finished
        self.count = 0
        self.last = ""
        self.t0 = time.monotonic()
        self.ticker = None
        self.stop_tick = threading.Event()

    def _guess(self, run):
        w = self.walls.get(run.transport)
        if w:
            return sum(w) / len(w)
        if run.transport == "dds":
            return DDS_SIM_GUESS_S / run.rtf + DDS_OVERHEAD_S
        return GUESS_S["inproc"]

    def line(self):
        with self.lock:
            eta = sum(self._guess(r) for r in self.left) / self.jobs
            pct = 100 * self.count / self.total if self.total else 100
            width = len(str(self.total))
            return (f"[{self.count:{width}d}/{self.total}] {pct:3.0f}%  elapsed "
                    f"{_fmt(time.monotonic() - self.t0)}  ETA {_fmt(eta)}"
                    + (f"  | {self.last}" if self.last else ""))

    def _print(self, final=False):
        text = self.line()
        if self.tty:
            self.stream.write("\r\033[K" + text + ("\n" if final else ""))
        else:
            self.stream.write(text + "\n")
        self.stream.flush()

    def begin(self, runs):
        self.left = list(runs)
        if self.tty:
            self.ticker = threading.Thread(target=self._tick, daemon=True)
            self.ticker.start()

    def _tick(self):
        while not self.stop_tick.wait(1.0):
            self._print()

    def started(self, run):
        pass

    def done(self, run, row, wall):
        with self.lock:
            self.walls.setdefault(run.transport, []).append(wall)
            self.left = [r for r in self.left if r.run_id != run.run_id]
            self.count += 1
            outcome = "success" if row.get("success") else "FAILED"
            sim = row.get("sim_time_s")
            detail = f" {sim:.1f} s" if isinstance(sim, (int, float)) else ""
            why = row.get("behavior_end") or row.get("failures") or row.get("error") or ""
            self.last = f"{run.run_id}: {outcome}{detail}" + ("" if row.get("success") else f" {why}")
        if not self.tty:
            self._print()

    def end(self):
        self.stop_tick.set()
        if self.total and self.tty:
            self._print(final=True)
