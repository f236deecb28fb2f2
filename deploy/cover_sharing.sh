#!/usr/bin/env bash
# Issue 12 §2 measurement: the same missions with and without shared cover sightings.
#   deploy/cover_sharing.sh DIR [SEEDS] [ARENAS...]
# Runs `overwatch mission --share-cover on|off` on each arena (default trio lab corridor) for
# seeds 1..SEEDS (default 10), reports into DIR/<arena>_<on|off>_<seed>.json, then prints one
# Markdown table: missions succeeded, intermediate bounds ending in cover (pooled), the mean
# and median mission time (sim seconds), the most robots moving at once (max over the runs) and
# the collisions (sum) per arena and setting. An ARENA is a name under config/arenas/ or a path
# to an arena YAML file (e.g. a generated one).
# Needs a built workspace (install/local_setup.sh sourced, `overwatch` on PATH).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: cover_sharing.sh DIR [SEEDS] [ARENAS...]" >&2; exit 2; }
mkdir -p "$1"; dir="$(cd "$1" && pwd)"; shift
seeds="${1:-10}"; [ $# -ge 1 ] && shift
[[ "$seeds" =~ ^[1-9][0-9]*$ ]] || { echo "cover_sharing.sh: SEEDS: '$seeds' is not a positive integer" >&2; exit 2; }
arenas=("$@"); [ ${#arenas[@]} -gt 0 ] || arenas=(trio lab corridor)
cd "$ROOT"
file_of() { if [ -f "$1" ]; then echo "$1"; else echo "config/arenas/$1.yaml"; fi; }
name_of() { basename "$1" .yaml; }
for a in "${arenas[@]}"; do
  [ -f "$(file_of "$a")" ] || { echo "cover_sharing.sh: arena '$a': no such file, nor config/arenas/$a.yaml" >&2; exit 2; }
done
total=$(( ${#arenas[@]} * seeds * 2 )); done_runs=0; start=$(date +%s)
for a in "${arenas[@]}"; do
  for mode in on off; do
    for seed in $(seq 1 "$seeds"); do
      overwatch mission --arena "$(file_of "$a")" --seed "$seed" --share-cover "$mode" --no-frames \
        --quiet --out-dir "$dir/$(name_of "$a")_${mode}_${seed}" \
        --report "$dir/$(name_of "$a")_${mode}_${seed}.json" >/dev/null || true  # failures count too
      done_runs=$((done_runs + 1)); el=$(( $(date +%s) - start ))
      printf '\r%d/%d runs, %ds elapsed, ETA %ds   ' "$done_runs" "$total" "$el" \
        $(( el * (total - done_runs) / done_runs )) >&2
    done
  done
done
echo >&2
names=(); for a in "${arenas[@]}"; do names+=("$(name_of "$a")"); done
python3 - "$dir" "$seeds" "${names[@]}" <<'PY'
import json, statistics, sys
d, seeds, arenas = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
print("| arena | sharing | success | bounds in cover | in-cover share | mission time mean / median (s) | max movers | collisions |")
print("|---|---|---:|---:|---:|---:|---:|---:|")
for a in arenas:
    for mode in ("on", "off"):
        rs = [json.load(open(f"{d}/{a}_{mode}_{s}.json")) for s in range(1, seeds + 1)]
        ok = sum(r["success"] for r in rs)
        cov = sum(r["bounds_in_cover"] for r in rs); tot = sum(r["bounds_total"] for r in rs)
        t = [r["sim_time_s"] for r in rs]
        share = f"{100.0 * cov / tot:.1f} %" if tot else "-"
        movers = max(r["max_movers"] for r in rs)
        hits = sum(len(r["collision_events"]) for r in rs)
        print(f"| {a} | {mode} | {ok}/{len(rs)} | {cov} of {tot} | {share} | "
              f"{statistics.mean(t):.1f} / {statistics.median(t):.1f} | {movers} | {hits} |")
PY
