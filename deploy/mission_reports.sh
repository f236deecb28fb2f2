#!/usr/bin/env bash
# Regression check for changes that must not change any mission outcome:
#   deploy/mission_reports.sh run DIR [SEEDS]   in-process reports of every shipped arena, seeds
#                                               1..SEEDS (default 10), into DIR/<arena>_<seed>.json
#   deploy/mission_reports.sh compare A B       exit 0 when every report in A equals its twin in
#                                               B apart from wall time; else lists what differs
# Needs a built workspace (install/local_setup.sh sourced, `overwatch` on PATH).
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
usage() { echo "usage: mission_reports.sh run DIR [SEEDS] | compare DIR_A DIR_B" >&2; exit 2; }
[ $# -ge 2 ] || usage
case "$1" in
  run)
    mkdir -p "$2"; dir="$(cd "$2" && pwd)"; seeds="${3:-10}"
    [[ "$seeds" =~ ^[1-9][0-9]*$ ]] || { echo "mission_reports.sh: SEEDS: '$seeds' is not a positive integer" >&2; exit 2; }
    cd "$ROOT"   # arena paths relative to the checkout: reports from two checkouts compare equal
    for arena in config/arenas/*.yaml; do
      name="$(basename "$arena" .yaml)"
      for seed in $(seq 1 "$seeds"); do
        overwatch mission --arena "$arena" --seed "$seed" --quiet --report "$dir/${name}_${seed}.json" \
          >/dev/null || true   # a failed mission still writes its report; that is what we compare
        printf '.'
      done
    done
    echo " $(ls "$dir"/*.json | wc -l) reports in $dir"
    ;;
  compare)
    [ $# -eq 3 ] || usage
    python3 - "$2" "$3" <<'PY'
import json, os, sys
a, b = sys.argv[1], sys.argv[2]
WALL = {"wall_time_s"}          # the only keys allowed to differ
def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if k not in WALL}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x
names = sorted(f for f in os.listdir(a) if f.endswith(".json"))
if not names:
    sys.exit(f"mission_reports.sh: {a}: no reports")
bad = 0
for n in names:
    pb = os.path.join(b, n)
    if not os.path.exists(pb):
        print(f"{n}: missing in {b}"); bad += 1; continue
    ra, rb = strip(json.load(open(os.path.join(a, n)))), strip(json.load(open(pb)))
    if ra != rb:
        keys = sorted(k for k in set(ra) | set(rb) if ra.get(k) != rb.get(k))
        print(f"{n}: differs in {', '.join(keys)}"); bad += 1
print(f"{len(names) - bad} identical, {bad} different")
sys.exit(1 if bad else 0)
PY
    ;;
  *) usage ;;
esac
