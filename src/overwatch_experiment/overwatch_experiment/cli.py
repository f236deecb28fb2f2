"""`overwatch experiment --plan FILE.yaml --out DIR [--jobs N] [--list]` (docs/experiments.md).

Resumable: runs whose run_id is already in DIR/runs.csv are skipped. Ctrl-C (SIGINT) or
SIGTERM: every running child's process group gets SIGINT (launch_sim removes its lab, nodes
and shared memory), unfinished runs leave no row and no run directory, the finished rows stay;
exit 130 (143). Bad plan or options: one line on stderr, exit 2. Otherwise exit 0, whatever
the missions did (failures are results), after summary.csv, summary.md and the plots.
"""
import argparse
import csv
import os
import shutil
import signal
import subprocess
import sys
import threading

import yaml

from . import plan as plan_mod
from . import progress, runs, summary
from .errors import BAD_INPUT_EXIT, PlanError
from .scheduler import Scheduler

PROG = "overwatch experiment"


def source_root():
    """The overwatch tree with deploy/ and config/: OVERWATCH_SOURCE_ROOT, else the build's."""
    root = os.environ.get("OVERWATCH_SOURCE_ROOT")
    if not root:
        from . import _build  # written at build time
        root = _build.SOURCE_ROOT
    return root


def parse_args(argv):
    p = argparse.ArgumentParser(prog=PROG, description=__doc__.split("\n")[0])
    p.add_argument("--plan", required=True, help="the plan (YAML)")
    p.add_argument("--out", required=True, help="output directory (created; resumed if present)")
    p.add_argument("--jobs", type=int, default=1, help="runs side by side (default 1)")
    p.add_argument("--list", action="store_true", help="print the runs of the plan and exit")

    def one_line(msg):   # argparse would print usage and exit 2 on several lines
        raise PlanError(PROG, None, None, msg)
    p.error = one_line
    a = p.parse_args(argv)
    if not 1 <= a.jobs <= 16:
        raise PlanError(PROG, "--jobs", a.jobs, "must be an integer in [1, 16]")
    return a


def check_tools(plan):
    need = ["overwatch"] + (["overwatch_qos", "overwatch_world"] if plan.qos_files else [])
    for tool in need:
        if shutil.which(tool) is None:
            raise PlanError(PROG, None, None,
                            f"{tool} is not on PATH (source install/local_setup.sh)")
    if plan.qos_files and os.geteuid() != 0:
        raise PlanError(plan.file, "transports", "dds",
                        "needs root: DDS runs use network namespaces (docs/network.md)")


def resolve_qos(plan, out_dir):
    """Writes inline variants to DIR/qos/<name>.yaml, checks every variant with overwatch_qos
    (its one-line error becomes the plan's) and keeps its effective profiles in <name>.json."""
    qos_dir = os.path.join(out_dir, "qos")
    os.makedirs(qos_dir, exist_ok=True)
    files = {}
    for name, spec in plan.qos_files.items():
        path = spec
        if isinstance(spec, dict):
            path = os.path.join(qos_dir, f"{name}.yaml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(f"# qos variant {name} of {plan.file}\n")
                f.write(yaml.safe_dump(spec, sort_keys=False))
        done = subprocess.run(["overwatch_qos", path], capture_output=True, text=True)
        if done.returncode != 0:
            line = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else "rejected"
            raise PlanError(plan.file, f"qos.{name}", path,
                            line.removeprefix("overwatch_qos: "))
        with open(os.path.join(qos_dir, f"{name}.json"), "w", encoding="utf-8") as f:
            f.write(done.stdout)
        files[name] = os.path.abspath(path)
    return files


def read_rows(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="", encoding="utf-8") as f:
        reader = csv.DictReader(f)
        if reader.fieldnames != runs.COLUMNS:
            raise PlanError(path, None, None,
                            "has other columns than this version writes: use a new --out")
        return list(reader)


def arena_robots(arena_file):
    with open(arena_file, encoding="utf-8") as f:
        return list((yaml.safe_load(f) or {}).get("robots", {}).keys())


def prepare(a):
    root = source_root()
    plan = plan_mod.load(a.plan, root)
    if a.list:
        try:
            for r in plan.runs:
                print(r.run_id)
            sys.stdout.flush()
        except BrokenPipeError:   # `--list | head`
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return None
    check_tools(plan)
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "plan.yaml"), "w", encoding="utf-8") as f:
        f.write(plan.text)
    qos_files = resolve_qos(plan, a.out)
    rows = read_rows(os.path.join(a.out, "runs.csv"))
    return root, plan, qos_files, rows


def finish(out_dir, plan, interrupted):
    rows = read_rows(os.path.join(out_dir, "runs.csv"))
    order = {r.run_id: i for i, r in enumerate(plan.runs)}
    rows = sorted((r for r in rows if r["run_id"] in order), key=lambda r: order[r["run_id"]])
    cells = summary.cells(rows, out_dir)
    summary.write(cells, out_dir, plan.name)
    if not interrupted and rows:
        from . import plots   # matplotlib takes seconds to import: only when plotting
        pictures = plots.write_all(cells, rows, out_dir)
        print(f"plots: {', '.join(pictures)}")
    print(f"table: {out_dir}/summary.md, {out_dir}/summary.csv; rows: {out_dir}/runs.csv "
          f"({len(rows)} of {len(plan.runs)} runs of the plan)")


def main(argv=None):
    try:
        return _main(argv)
    except KeyboardInterrupt:   # Ctrl-C before any run started: nothing to clean up
        print(f"{PROG}: interrupted before the first run", file=sys.stderr)
        return 130


def _main(argv):
    try:
        a = parse_args(sys.argv[1:] if argv is None else argv)
        prepared = prepare(a)
    except PlanError as e:
        print(f"{PROG}: {e}", file=sys.stderr)
        return BAD_INPUT_EXIT
    except OSError as e:
        print(f"{PROG}: {e.filename}: {e.strerror}", file=sys.stderr)
        return BAD_INPUT_EXIT
    if prepared is None:
        return 0
    root, plan, qos_files, rows = prepared
    done = {r["run_id"] for r in rows}
    todo = [r for r in plan.runs if r.run_id not in done]
    todo.sort(key=lambda r: r.transport != "inproc")   # the fast ones first
    print(f"experiment {plan.name}: {len(plan.runs)} runs, {len(plan.runs) - len(todo)} already "
          f"in runs.csv, {len(todo)} to run, {a.jobs} at a time; out {a.out}", flush=True)
    robots = {r.arena_file: arena_robots(r.arena_file) for r in plan.runs}
    sched = Scheduler(todo, a.out, root, qos_files, robots, a.jobs,
                      progress.Progress(len(todo), a.jobs, sys.stderr))
    signum = {"n": 0}

    def on_signal(num, _frame):
        signum["n"] = num
        threading.Thread(target=sched.stop, daemon=True).start()
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    sched.run()
    interrupted = signum["n"] != 0
    finish(a.out, plan, interrupted)
    if interrupted:
        print(f"{PROG}: interrupted: finished rows kept, {sched.unfinished()} runs left for a "
              f"resume", file=sys.stderr)
        return 128 + signum["n"]
    return 0


if __name__ == "__main__":
    sys.exit(main())
