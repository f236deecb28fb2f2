#!/usr/bin/env bash
# The deployment benchmark (issue 5, section 7): one deploy/launch_sim.sh run, then CPU seconds
# and peak RSS per process (each node prints them at exit) and the run's sim_time_s /
# wall_time_s, CPU per wall second (cores in use) and CPU per sim second (cores per sim second:
# what one second of simulated mission costs, whatever the real-time factor).
# Arguments are passed to launch_sim.sh (default out dir: out/bench).
# Writes <out-dir>/bench.json and prints a table. Exit code: launch_sim's.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
OW_ROOT="$(cd "$HERE/.." && pwd)"

out_dir="$OW_ROOT/out/bench"
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  [ "${args[$i]}" = "--out-dir" ] && out_dir="${args[$((i + 1))]}"
done
mkdir -p "$out_dir"
rc=0
bash "$HERE/launch_sim.sh" --out-dir "$out_dir" "$@" || rc=$?

python3 - "$out_dir" "$rc" <<'PY'
import json, os, re, sys
out, rc = sys.argv[1], int(sys.argv[2])
rows = {}
for log in sorted(os.listdir(out)):
    if not log.endswith(".log") or log.endswith("_launch.log"):
        continue
    text = open(os.path.join(out, log), errors="replace").read()
    m = re.findall(r"cpu_s=([0-9.e+-]+) peak_rss_mib=([0-9.e+-]+)", text)
    if m:
        rows[log[:-4]] = {"cpu_s": float(m[-1][0]), "peak_rss_mib": float(m[-1][1])}
report = json.load(open(os.path.join(out, "report.json")))
sim, wall = report["sim_time_s"], report["wall_time_s"]
bench = {"success": report["success"], "sim_time_s": sim, "wall_time_s": wall,
         "sim_per_wall": sim / wall if wall else None,
         "rtf_target": report["deployment"]["world"].get("rtf_target"),
         "lost_s": report["deployment"]["world"].get("lost_s"),
         "vendors": report["deployment"]["vendors"], "processes": rows,
         "cpu_total_s": sum(r["cpu_s"] for r in rows.values())}
for r in rows.values():
    r["cpu_per_wall"] = r["cpu_s"] / wall if wall else None
    r["cpu_per_sim_s"] = r["cpu_s"] / sim if sim else None
bench["cpu_per_wall"] = bench["cpu_total_s"] / wall if wall else None
bench["cpu_per_sim_s"] = bench["cpu_total_s"] / sim if sim else None
try:
    bench["load_avg"] = list(os.getloadavg())  # the machine's load at the end of the run
except OSError:
    bench["load_avg"] = None
json.dump(bench, open(os.path.join(out, "bench.json"), "w"), indent=2)
print(f"bench: success {bench['success']}, sim {sim:.1f} s, wall {wall:.1f} s, "
      f"sim/wall {bench['sim_per_wall']:.2f} (target {bench['rtf_target']}), lost {bench['lost_s']} s")
def ratio(x):
    return f"{x:.3f}" if x is not None else "-"
print(f"{'process':24} {'cpu_s':>8} {'cpu/wall':>9} {'cpu/sim_s':>10} {'peak_rss_MiB':>13}")
for name, r in rows.items():
    print(f"{name:24} {r['cpu_s']:8.1f} {ratio(r['cpu_per_wall']):>9} "
          f"{ratio(r['cpu_per_sim_s']):>10} {r['peak_rss_mib']:13.1f}")
print(f"{'total':24} {bench['cpu_total_s']:8.1f} {ratio(bench['cpu_per_wall']):>9} "
      f"{ratio(bench['cpu_per_sim_s']):>10}")
if bench["load_avg"]:
    print("load average at the end: " + " ".join(f"{x:.2f}" for x in bench["load_avg"]))
PY
exit "$rc"
