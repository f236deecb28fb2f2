"""What a run measures, from the files the run leaves (no node or mission change needed):
the JSON report (both transports) and, over DDS, each behavior's log (JSON lines:
`{"t", "sent": {"n", "text", "stamp_ns"}}`, `{"t", "received": {"from", "n", "text"}}`).

- delivery_ratio: distinct (sender, number) pairs received by the companion over the messages
  it could have received (those sent while it was still logging); in-process: the report's
  received / (sent x (robots - 1)).
- latency (sim ms): receipt time at the receiver (its behavior tick) minus the sender's
  publication time, each on its own view of rt/clock; first receipt of each message. Over DDS
  only: the in-process report does not list its deliveries. Negative when the receiver's clock
  lags the sender's (rt/clock samples lost at start-up): kept, not hidden.
- duplicates: receipts of a (sender, number) already received.
- handoff_stalls: hand-offs for which a watcher waited more than HANDOFF_STALL_S of sim time:
  from its companion's arrival (the companion enters WATCH or END while it watches) to its own
  leaving WATCH, from the report's state transitions; a wait still open at the end of the run
  counts when it is already longer. handoff_wait_max_s: the longest wait.
"""
import json
import math

HANDOFF_STALL_S = 20.0


def percentile(values, q):
    """Linear-interpolated percentile (q in [0, 100]) of a non-empty list; None when empty."""
    if not values:
        return None
    v = sorted(values)
    pos = (len(v) - 1) * q / 100.0
    lo, hi = math.floor(pos), math.ceil(pos)
    return v[lo] + (v[hi] - v[lo]) * (pos - lo)


def read_behavior_log(path):
    """(sent {n: t}, received [(from, n, t)], last t); a truncated last line is ignored."""
    sent, received, last_t = {}, [], 0.0
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    for i, line in enumerate(lines):
        if not line.strip():
            continue
        try:
            rec = json.loads(line)
        except json.JSONDecodeError:
            if i >= len(lines) - 2:   # a node killed mid-write
                break
            raise ValueError(f"{path}: line {i + 1}: not JSON") from None
        t = float(rec.get("t", 0.0))
        last_t = max(last_t, t)
        if "sent" in rec:
            sent.setdefault(int(rec["sent"]["n"]), t)
        elif "received" in rec:
            r = rec["received"]
            received.append((str(r["from"]), int(r["n"]), t))
    return sent, received, last_t


def message_metrics(logs):
    """logs: {robot: behavior log path}. Delivery, latencies (sim ms) and duplicates."""
    parsed = {robot: read_behavior_log(path) for robot, path in logs.items()}
    latencies, duplicates, expected, delivered = [], 0, 0, 0
    for receiver, (_, received, last_t) in parsed.items():
        seen = set()
        for sender, n, t in received:
            if (sender, n) in seen:
                duplicates += 1
                continue
            seen.add((sender, n))
            sent_t = parsed.get(sender, ({}, [], 0))[0].get(n)
            if sent_t is not None:   # 1 us: below the logs' resolution, no float noise
                latencies.append(round((t - sent_t) * 1000.0, 3))
        for sender, (sent, _, _) in parsed.items():
            if sender == receiver:
                continue
            could = {n for n, t in sent.items() if t <= last_t}
            expected += len(could)
            delivered += len({n for s, n in seen if s == sender and n in could})
    return {
        "delivery_ratio": delivered / expected if expected else None,
        "latencies_ms": latencies,
        "duplicates": duplicates,
    }


def handoff_waits(report):
    """Every hand-off wait (sim s), from report["transitions"]: a wait starts when a robot
    arrives (enters WATCH or END) while every other robot is in WATCH, and ends for each of
    those when it leaves WATCH; one still open at the end of the run lasts until then."""
    end = float(report.get("sim_time_s") or 0.0)
    state, since, waits = {}, {}, []
    for tr in sorted(report.get("transitions", []), key=lambda x: x["t_s"]):
        robot, t = tr["robot"], float(tr["t_s"])
        if robot in since and tr["to"] != "WATCH":
            waits.append(t - since.pop(robot))
        state[robot] = tr["to"]
        others = [r for r in state if r != robot]
        if tr["to"] in ("WATCH", "END") and others and all(state[r] == "WATCH" for r in others):
            for r in others:
                since.setdefault(r, t)
    return waits + [end - t for t in since.values()]


def handoff_stalls(report):
    """(hand-off waits over HANDOFF_STALL_S, the longest wait or None)."""
    waits = handoff_waits(report)
    return sum(1 for w in waits if w > HANDOFF_STALL_S), (max(waits) if waits else None)


def report_metrics(report):
    """The outcome keys of a mission report (either transport), flattened for runs.csv."""
    robots = report.get("robots", {})
    msgs = report.get("messages", {})
    sent, received = msgs.get("sent"), msgs.get("received")
    peers = max(len(robots) - 1, 1)
    stalls, longest = handoff_stalls(report)
    return {
        "success": bool(report.get("success")),
        "sim_time_s": report.get("sim_time_s"),
        "both_moving_s": report.get("both_moving_s"),
        "bounds_in_cover": report.get("bounds_in_cover"),
        "bounds_total": report.get("bounds_total"),
        "collisions": sum(int(r.get("collisions") or 0) for r in robots.values()),
        "danger_events": report.get("danger_events"),
        "failures": ";".join(f"{f.get('kind')}:{f.get('robot')}" for f in report.get("failures", [])),
        "msgs_sent": sent,
        "msgs_received": received,
        "delivery_ratio": (received / (sent * peers)) if sent else None,
        "handoff_stalls": stalls,
        "handoff_wait_max_s": None if longest is None else round(longest, 3),
    }


def summarize_latencies(latencies):
    def r(x):
        return None if x is None else round(x, 3)
    return {
        "latency_p50_ms": r(percentile(latencies, 50)),
        "latency_p95_ms": r(percentile(latencies, 95)),
        "latency_max_ms": r(max(latencies)) if latencies else None,
    }
