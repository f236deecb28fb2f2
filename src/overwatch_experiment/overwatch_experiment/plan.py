"""The experiment plan: a YAML file, validated at load (PlanError names the file, the key and
the value), expanded into the list of runs. Format and meaning: docs/experiments.md.

Impairment values are per robot link, as `launch_sim.sh --netns --link-*` applies them. A
message from robot to robot crosses two links (the sender's up, the receiver's down), so the
in-process run of the same cell gets the path: delay 2D, jitter 2J, loss 1 - (1 - P)^2.
"""
import dataclasses
import itertools
import math
import os

import yaml

from .errors import PlanError

TRANSPORTS = ("inproc", "dds")
VENDORS = ("fastdds", "cyclonedds", "mixed")
KEYS = ("name", "transports", "vendors", "arenas", "seeds", "impairment", "qos", "rtf",
        "max_sim_time_s")
IMPAIRMENT_KEYS = ("delay_ms", "jitter_ms", "loss", "rate_kbit")
NO_QOS = "-"   # in-process runs: the channel has no QoS
NO_VENDOR = "-"


@dataclasses.dataclass(frozen=True)
class Run:
    """One mission of the grid. run_id is its key in runs.csv (resume)."""
    transport: str
    vendor: str
    arena: str            # arena name (file stem)
    arena_file: str
    seed: int
    delay_ms: float       # per link
    jitter_ms: float
    loss: float
    rate_kbit: float      # 0: unlimited
    qos: str              # variant name, NO_QOS for in-process
    rtf: float
    max_sim_time_s: float

    @property
    def run_id(self):
        grid = (f"{self.arena}-s{self.seed}-d{_num(self.delay_ms)}-j{_num(self.jitter_ms)}"
                f"-l{_num(self.loss)}")
        if self.transport == "inproc":   # no vendor, QoS or bandwidth
            return f"inproc-{grid}"
        return f"dds-{self.vendor}-{grid}-r{_num(self.rate_kbit)}-q{self.qos}"

    @property
    def cell(self):
        """The run's parameters without the seed: what the summary groups by."""
        return (self.transport, self.vendor, self.arena, self.delay_ms, self.jitter_ms, self.loss,
                self.rate_kbit, self.qos)

    def path_impairment(self):
        """(delay_ms, jitter_ms, loss) from robot to robot: two links."""
        return 2 * self.delay_ms, 2 * self.jitter_ms, 1 - (1 - self.loss) ** 2


@dataclasses.dataclass
class Plan:
    file: str
    name: str
    runs: list
    qos_files: dict       # variant name -> QoS file path (absolute) or inline {"profiles": ...}
    text: str             # the plan as given, for the copy in the out dir


def _num(x):
    return f"{x:g}"


class _Reader:
    """Typed access to the plan's YAML with the key path in every error."""

    def __init__(self, file, prefix=""):
        self.file = file
        self.prefix = prefix   # "grids[1]." inside a plan's grid

    def fail(self, key, value, problem):
        raise PlanError(self.file, (self.prefix + key).rstrip("."), value, problem)

    def number_list(self, parent, key, lo, hi, default=None, integer=False, hi_open=False,
                    prefix=""):
        value = parent.get(key, default)
        key = prefix + key
        if value is None:
            self.fail(key, value, "missing key")
        if not isinstance(value, list):
            value = [value]
        if not value:
            self.fail(key, value, "must list at least one value")
        out = []
        for i, v in enumerate(value):
            ok = isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
            if ok and integer:
                ok = float(v).is_integer()
            if ok:
                ok = lo <= v < hi if hi_open else lo <= v <= hi
            if not ok:
                kind = "an integer" if integer else "a number"
                right = ")" if hi_open else "]"
                self.fail(f"{key}[{i}]", v, f"must be {kind} in [{lo:g}, {hi:g}{right}")
            out.append(int(v) if integer else float(v))
        if len(set(out)) != len(out):
            self.fail(key, value, "lists a value twice")
        return out

    def choice_list(self, parent, key, allowed, default=None):
        value = parent.get(key, default)
        if value is None:
            self.fail(key, value, "missing key")
        if not isinstance(value, list) or not value:
            self.fail(key, value, f"must be a non-empty list of: {', '.join(allowed)}")
        for i, v in enumerate(value):
            if v not in allowed:
                self.fail(f"{key}[{i}]", v, f"must be one of: {', '.join(allowed)}")
        if len(set(value)) != len(value):
            self.fail(key, value, "lists a value twice")
        return list(value)

    def number(self, parent, key, lo, hi, default):
        v = parent.get(key, default)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (lo < v <= hi):
            self.fail(key, v, f"must be a number in ({lo:g}, {hi:g}]")
        return float(v)


def _arena_files(r, raw, root, plan_dir):
    names = raw.get("arenas")
    if not isinstance(names, list) or not names:
        r.fail("arenas", names, "must be a non-empty list of arena names or files")
    out = []
    for i, name in enumerate(names):
        if not isinstance(name, str) or not name:
            r.fail(f"arenas[{i}]", name, "must be an arena name (config/arenas/) or a .yaml file")
        path = (os.path.join(plan_dir, name) if name.endswith(".yaml")
                else os.path.join(root, "config", "arenas", name + ".yaml"))
        if not os.path.isfile(path):
            r.fail(f"arenas[{i}]", name, f"no such arena ({path})")
        out.append((os.path.splitext(os.path.basename(path))[0], os.path.abspath(path)))
    if len({n for n, _ in out}) != len(out):
        r.fail("arenas", names, "two arenas have the same name")
    return out


def _qos_variants(r, raw, root, plan_dir):
    """variant name -> a file path or an inline `profiles` map (checked later by overwatch_qos)."""
    value = raw.get("qos", {"default": "default"})
    if not isinstance(value, dict) or not value:
        r.fail("qos", value, "must map variant names to a QoS file or inline profiles")
    out = {}
    for name, spec in value.items():
        if not isinstance(name, str) or not name.replace("_", "").isalnum():
            r.fail("qos", name, "variant names are letters, digits and _")
        if isinstance(spec, str):
            path = (os.path.join(plan_dir, spec) if spec.endswith(".yaml")
                    else os.path.join(root, "config", "qos", spec + ".yaml"))
            if not os.path.isfile(path):
                r.fail(f"qos.{name}", spec, f"no such QoS file ({path})")
            out[name] = os.path.abspath(path)
        elif isinstance(spec, dict) and spec:
            out[name] = {"profiles": spec}
        else:
            r.fail(f"qos.{name}", spec, "must be a QoS file (name or .yaml) or a map of profiles")
    return out


def _read(path):
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        return text, yaml.safe_load(text)
    except OSError as e:
        raise PlanError(path, None, None, f"cannot be read ({e.strerror})") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f"line {mark.line + 1}: " if mark else ""
        raise PlanError(path, None, None, f"{line}not valid YAML") from None


def _grid(r, raw, root, plan_dir):
    """The runs of one grid (raw: its keys, the plan's top level merged under them) and its
    QoS variants."""
    transports = r.choice_list(raw, "transports", TRANSPORTS)
    vendors = (r.choice_list(raw, "vendors", VENDORS) if "dds" in transports
               else [NO_VENDOR])
    arenas = _arena_files(r, raw, root, plan_dir)
    seeds = r.number_list(raw, "seeds", 0, 2**31 - 1, integer=True)
    imp = raw.get("impairment", {})
    if not isinstance(imp, dict):
        r.fail("impairment", imp, f"must be a map with keys {', '.join(IMPAIRMENT_KEYS)}")
    for key in imp:
        if key not in IMPAIRMENT_KEYS:
            r.fail(f"impairment.{key}", key, f"unknown key (allowed: {', '.join(IMPAIRMENT_KEYS)})")
    delays = r.number_list(imp, "delay_ms", prefix="impairment.", lo=0, hi=10000, default=[0])
    jitters = r.number_list(imp, "jitter_ms", prefix="impairment.", lo=0, hi=10000, default=[0])
    losses = r.number_list(imp, "loss", prefix="impairment.", lo=0, hi=1, default=[0], hi_open=True)
    rates = r.number_list(imp, "rate_kbit", prefix="impairment.", lo=0, hi=10**7, default=[0])
    rtf = r.number(raw, "rtf", 0, 100, 2)
    max_sim = r.number(raw, "max_sim_time_s", 0, 3600, 600)
    qos = _qos_variants(r, raw, root, plan_dir) if "dds" in transports else {}
    runs = []
    for transport in transports:
        for vendor in (vendors if transport == "dds" else [NO_VENDOR]):
            for variant in (qos if transport == "dds" else [NO_QOS]):
                for arena, arena_file in arenas:
                    for d, j, loss in itertools.product(delays, jitters, losses):
                        # The in-process channel has no bandwidth: one rate for it.
                        for rate in (rates if transport == "dds" else [0.0]):
                            for seed in seeds:
                                runs.append(Run(transport, vendor, arena, arena_file, seed, d,
                                                j, loss, rate, variant, rtf, max_sim))
    return runs, qos


def load(path, root):
    """Reads and validates the plan; raises PlanError. root: the overwatch source tree.

    A plan is one grid, or several: `grids:` lists maps of grid keys, each merged over the
    plan's top-level keys (errors then name grids[i].<key>). Runs in two grids run once."""
    text, raw = _read(path)
    r = _Reader(path)
    if not isinstance(raw, dict):
        r.fail("(top level)", raw, "must be a map of plan keys")
    for key in raw:
        if key not in KEYS + ("grids",):
            r.fail(key, key, f"unknown key (allowed: {', '.join(KEYS + ('grids',))})")
    plan_dir = os.path.dirname(os.path.abspath(path))
    name = raw.get("name", os.path.splitext(os.path.basename(path))[0])
    if not isinstance(name, str) or not name:
        r.fail("name", name, "must be a non-empty string")
    grids = raw.get("grids", [{}])
    if not isinstance(grids, list) or not grids:
        r.fail("grids", grids, "must be a non-empty list of maps of plan keys")
    base = {k: v for k, v in raw.items() if k not in ("grids", "name")}
    runs, qos, seen = [], {}, set()
    for i, grid in enumerate(grids):
        gr = _Reader(path, f"grids[{i}]." if "grids" in raw else "")
        if not isinstance(grid, dict):
            gr.fail("", grid, "must be a map of plan keys")
        for key in grid:
            if key not in KEYS or key == "name":
                gr.fail(key, key, "unknown grid key (allowed: all plan keys but name)")
        grid_runs, grid_qos = _grid(gr, dict(base, **grid), root, plan_dir)
        for variant, spec in grid_qos.items():
            if qos.setdefault(variant, spec) != spec:
                gr.fail(f"qos.{variant}", variant, "names another QoS than an earlier grid's")
        for run in grid_runs:
            if run.run_id not in seen:
                seen.add(run.run_id)
                runs.append(run)
    return Plan(path, name, runs, qos, text)
