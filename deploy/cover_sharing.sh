#!/usr/bin/env bash
# Issue 12 §2 measurement: the same missions with and without shared cover sightings.
#   deploy/cover_sharing.sh DIR [SEEDS] [ARENAS...]
# Runs `overwatch mission --share-cover on|off` on each arena (default trio lab corridor) for
# seeds 1..SEEDS (default 10), reports into DIR/<arena>_<on|off>_<seed>.json, then prints one
# Markdown table: missions succeeded, intermediate bounds ending in cover (pooled) and the mean
# and median mission time (sim seconds) per arena and setting.
# Needs a built workspace (install/local_setup.sh sourced, `overwatch` on PATH).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: cover_sharing.sh DIR [SEEDS] [ARENAS...]" >&2; exit 2; }
mkdir -p "$1"; dir="$(cd "$1" && pwd)"; shift
seeds="${1:-10}"; [ $# -ge 1 ] && shift
[[ "$seeds" =~ ^[1-9][0-9]*$ ]] || { echo "cover_sharing.sh: SEEDS: '$seeds' is not a positive integer" >&2; exit 2; }
arenas=("$@"); [ ${#arenas[@]} -gt 0 ] || arenas=(trio lab corridor)
cd "$ROOT"
for a in "${arenas[@]}"; do
  [ -f "config/arenas/$a.yaml" ] || { echo "cover_sharing.sh: arena '$a': no config/arenas/$a.yaml" >&2; exit 2; }
done
total=$(( ${#arenas[@]} * seeds * 2 )); done_runs=0; start=$(date +%s)
for a in "${arenas[@]}"; do
  for mode in on off; do
    for seed in $(seq 1 "$seeds"); do
      overwatch mission --arena "config/arenas/$a.yaml" --seed "$seed" --share-cover "$mode" \
        --quiet --report "$dir/${a}_${mode}_${seed}.json" >/dev/null || true  # failures count too
      done_runs=$((done_runs + 1)); el=$(( $(date +%s) - start ))
      printf '\r%d/%d runs, %ds elapsed, ETA %ds   ' "$done_runs" "$total" "$el" \
        $(( el * (total - done_runs) / done_runs )) >&2
    done
  done
done
echo >&2
python3 - "$dir" "$seeds" "${arenas[@]}" <<'PY'
import json, statistics, sys
d, seeds, arenas = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
print("| arena | sharing | success | bounds in cover | in-cover share | mission time mean / median (s) |")
print("|---|---|---:|---:|---:|---:|")
for a in arenas:
    for mode in ("on", "off"):
        rs = [json.load(open(f"{d}/{a}_{mode}_{s}.json")) for s in range(1, seeds + 1)]
        ok = sum(r["success"] for r in rs)
        cov = sum(r["bounds_in_cover"] for r in rs); tot = sum(r["bounds_total"] for r in rs)
        t = [r["sim_time_s"] for r in rs]
        share = f"{100.0 * cov / tot:.1f} %" if tot else "-"
        print(f"| {a} | {mode} | {ok}/{len(rs)} | {cov} of {tot} | {share} | "
              f"{statistics.mean(t):.1f} / {statistics.median(t):.1f} |")
PY
