"""Per cell (every parameter but the seed): the success rate with its Wilson 95 % score
interval, the median mission time of the successful runs, the mean delivery ratio, the latency
p50/p95 over all of the cell's messages, the worst both_moving_s and the hand-off stalls."""
import csv
import json
import math
import os
import statistics

from . import metrics

Z95 = 1.959963984540054

KEYS = ["transport", "vendor", "arena", "link_delay_ms", "link_jitter_ms", "link_loss",
        "link_rate_kbit", "qos"]
COLUMNS = KEYS + ["runs", "successes", "success_rate", "wilson_lo", "wilson_hi",
                  "median_sim_time_s", "delivery_ratio", "latency_p50_ms", "latency_p95_ms",
                  "both_moving_max_s", "handoff_stalls", "handoff_wait_max_s", "failures"]


def wilson(successes, n, z=Z95):
    """(low, high) of the Wilson score interval; (0, 1) for n == 0."""
    if n == 0:
        return 0.0, 1.0
    p = successes / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    # The interval contains p; rounding can put an end a few ulps past it (0/6 gave a low end of
    # 1e-17), which made the plots' error bars negative.
    return min(p, max(0.0, centre - half)), max(p, min(1.0, centre + half))


def _float(x):
    try:
        v = float(x)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def read_latencies(out_dir, run_id):
    path = os.path.join(out_dir, "runs", run_id, "latencies.json")
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, json.JSONDecodeError):
        return []


def cells(rows, out_dir):
    """Summary rows, one per cell, in first-seen order of runs.csv."""
    groups = {}
    for row in rows:
        groups.setdefault(tuple(row[k] for k in KEYS), []).append(row)
    out = []
    for key, group in groups.items():
        n = len(group)
        ok = [r for r in group if r["success"] in ("True", "true", "1", True)]
        lo, hi = wilson(len(ok), n)
        times = [t for t in (_float(r["sim_time_s"]) for r in ok) if t is not None]
        ratios = [x for x in (_float(r["delivery_ratio"]) for r in group) if x is not None]
        lat = [v for r in group for v in read_latencies(out_dir, r["run_id"])]
        moving = [x for x in (_float(r["both_moving_s"]) for r in group) if x is not None]
        stalls = [x for x in (_float(r["handoff_stalls"]) for r in group) if x is not None]
        waits = [x for x in (_float(r["handoff_wait_max_s"]) for r in group) if x is not None]
        fails = sorted({r["behavior_end"] or r["failures"] or r["error"]
                        for r in group if r not in ok})
        cell = dict(zip(KEYS, key))
        cell.update(runs=n, successes=len(ok), success_rate=len(ok) / n, wilson_lo=lo,
                    wilson_hi=hi,
                    median_sim_time_s=statistics.median(times) if times else None,
                    delivery_ratio=statistics.fmean(ratios) if ratios else None,
                    latency_p50_ms=metrics.percentile(lat, 50),
                    latency_p95_ms=metrics.percentile(lat, 95),
                    both_moving_max_s=max(moving) if moving else None,
                    handoff_stalls=sum(stalls) if stalls else None,
                    handoff_wait_max_s=max(waits) if waits else None,
                    failures=" ".join(f for f in fails if f))
        out.append(cell)
    return out


def _fmt(v, digits=3):
    if v is None or v == "":
        return ""
    if isinstance(v, float):
        return f"{v:.{digits}g}" if abs(v) < 1000 else f"{v:.0f}"
    return str(v)


def write(cells_, out_dir, plan_name):
    with open(os.path.join(out_dir, "summary.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for c in cells_:
            w.writerow({k: ("" if c[k] is None else c[k]) for k in COLUMNS})
    lines = [f"# Experiment {plan_name}: summary", "",
             "Per cell: success rate with its Wilson 95 % interval, median mission time of the "
             "successful runs (sim s), mean delivery ratio, message latency p50/p95 (sim ms, "
             "DDS only), worst both_moving_s, hand-off stalls (a watcher waiting > 20 s) and the "
             "longest hand-off wait. Impairment per "
             "robot link (the in-process run gets the two-link path).", "",
             "| transport | vendor | arena | delay ms | jitter ms | loss | rate kbit | qos | runs "
             "| success | 95 % CI | time s | delivery | p50 ms | p95 ms | both moving s | stalls "
             "| longest wait s | failures |",
             "|" + "---|" * 19]
    for c in cells_:
        lines.append("| " + " | ".join([
            c["transport"], c["vendor"], c["arena"], _fmt(_float(c["link_delay_ms"])),
            _fmt(_float(c["link_jitter_ms"])), _fmt(_float(c["link_loss"])),
            _fmt(_float(c["link_rate_kbit"])), c["qos"], str(c["runs"]),
            f"{c['successes']}/{c['runs']} ({100 * c['success_rate']:.0f} %)",
            f"{100 * c['wilson_lo']:.0f}-{100 * c['wilson_hi']:.0f} %",
            _fmt(c["median_sim_time_s"], 4), _fmt(c["delivery_ratio"]),
            _fmt(c["latency_p50_ms"]), _fmt(c["latency_p95_ms"]),
            _fmt(c["both_moving_max_s"]), _fmt(c["handoff_stalls"]),
            _fmt(c["handoff_wait_max_s"]),
            c["failures"].replace("|", "/")]) + " |")
    with open(os.path.join(out_dir, "summary.md"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
