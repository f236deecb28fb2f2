#!/usr/bin/env python3
# Usage: out_of_cover.py ARENA_DIR SEEDS(1,2,3) OUT_DIR  (needs `overwatch` on PATH)
# For every run of the reference set, run with the debug log; for every intermediate bound that
# ended out of cover (cover_distance > 0.8), print its phase sequence, time per phase, and the
# last cover choice verdict inside the bound.
import json, re, subprocess, sys, collections, os, glob
from concurrent.futures import ThreadPoolExecutor
arenas = sorted(glob.glob(sys.argv[1] + "/medium_*.yaml"))
seeds = sys.argv[2].split(",")
out_root = sys.argv[3]
pat = re.compile(r"\] (\w+): t=([0-9.]+) s bound phase (\w+) -> (\w+)")
cpat = re.compile(r"\] (\w+): t=([0-9.]+) s cover_choice (.*)$")
def one(job):
    arena, seed = job
    od = f"{out_root}/{os.path.basename(arena)[:-5]}_{seed}"
    p = subprocess.run(["overwatch", "mission", "--arena", arena, "--seed", seed, "--out-dir", od,
                        "--quiet", "--no-frames", "--log-level", "debug"], capture_output=True, text=True)
    rep = json.load(open(od + "/report.json"))
    ev = collections.defaultdict(list); ch = collections.defaultdict(list)
    for line in (p.stdout + p.stderr).splitlines():
        m = pat.search(line)
        if m: ev[m.group(1)].append((float(m.group(2)), m.group(3), m.group(4))); continue
        m = cpat.search(line)
        if m:
            try: ch[m.group(1)].append((float(m.group(2)), json.loads(m.group(3))))
            except Exception: ch[m.group(1)].append((float(m.group(2)), {"raw": m.group(3)[:200]}))
    rows = []
    for i, b in enumerate(rep["bounds"]):
        if not b["intermediate"]: continue
        inc = b["cover_distance_m"] <= 0.8
        evs = [e for e in ev[b["robot"]] if b["start_s"] - 0.01 <= e[0] <= b["end_s"] + 0.01]
        seq = [c for (_, _, c) in evs]
        chs = [c for (t, c) in ch[b["robot"]] if b["start_s"] - 0.01 <= t <= b["end_s"] + 0.01]
        rows.append(dict(arena=os.path.basename(arena)[:-5], seed=seed, robot=b["robot"], idx=i,
                         inc=inc, cd=b["cover_distance_m"], dur=b["end_s"] - b["start_s"],
                         seq=seq, choices=chs, success=rep["success"]))
    return rows
jobs = [(a, s) for a in arenas for s in seeds]
with ThreadPoolExecutor(2) as ex, open(out_root + "/bounds.jsonl", "w") as f:
    for n, rows in enumerate(ex.map(one, jobs)):
        for r in rows: f.write(json.dumps(r) + "\n")
        if n % 50 == 0: print(n, "of", len(jobs), flush=True)
