#!/usr/bin/env bash
# The simulated deployment on this machine (docs/deployment.md): the world process, the map
# server and every robot of the arena (deploy/launch_robot.sh: bridge + behavior), as separate
# processes over DDS confined to loopback, or with --netns each robot in its own network
# namespace behind an impaired link (docs/network.md).
#
#   deploy/launch_sim.sh [--arena FILE] [--seed N] [--vendor r4=fastdds,r5=cyclonedds]
#                        [--report FILE.json] [--out-dir DIR] [--rtf X] [--domain N]
#                        [--max-sim-time S] [--robot-config FILE] [--secure KEYSTORE]
#                        [--record FILE.mcap [--record-exclude REGEX]] [--share-cover on|off]
#                        [--netns [--link-delay-ms D] [--link-jitter-ms J] [--link-loss P]
#                         [--link-rate-kbit R] [--link ROBOT[.up|.down]:KEY=VALUE,...]...]
#
# --robot-config: every robot's calibration (default: the installed ATRV-Jr), given to the world,
# the map server and each robot's bridge and behavior.
# Shows progress, ends when the mission ends, writes the JSON report of `overwatch mission`
# (default <out-dir>/report.json) and leaves the pictures in the out dir (arena.png: tracks by
# state; map.png: the map server's grid). Ctrl-C stops everything by PID and cleans up.
# --secure: DDS-Security on every process, each with its enclave of KEYSTORE
# (deploy/keystore.sh; docs/security.md).
# --share-cover: every robot shares its cover sightings on rt/map/cover (issue 12 §2; default
# off, as `overwatch mission`); the report records it (deployment.share_cover).
# --record: `overwatch bag record --all` into FILE.mcap (must not exist) from before the first
# node starts until the mission is over (docs/bags.md); --record-exclude leaves out the topics
# whose ROS name REGEX matches (`bag record --exclude`, e.g. 'image' for the camera frames).
# Exit codes: 0 mission succeeded, 1 failed, 2 bad input, 130/143 interrupted.
set -euo pipefail
OW_SELF=launch_sim
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
source "$HERE/lib_launch.sh"

usage() { sed -n '2,26p' "$0" | sed 's/^# \{0,1\}//'; }

arena="$OW_ROOT/config/arenas/lab.yaml" seed=1 vendors="" report="" out_dir="" rtf=1
domain="${ROS_DOMAIN_ID:-0}" max_sim_time=900 robot_config="" secure="" netns=0 link_args=() record=""
record_exclude="" share_cover=off
while [ $# -gt 0 ]; do
  if [ "$1" = --netns ]; then netns=1; shift; continue; fi
  if [[ "$1" == --* && "$1" != --help && $# -lt 2 ]]; then
    echo "launch_sim: option '$1' needs a value" >&2; exit 2
  fi
  case "$1" in
    --arena) arena="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --vendor) vendors="$2"; shift 2 ;;
    --report) report="$2"; shift 2 ;;
    --out-dir) out_dir="$2"; shift 2 ;;
    --rtf) rtf="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --max-sim-time) max_sim_time="$2"; shift 2 ;;
    --robot-config) robot_config="$2"; shift 2 ;;
    --secure) secure="$2"; shift 2 ;;
    --record) record="$2"; shift 2 ;;
    --record-exclude) record_exclude="$2"; shift 2 ;;
    --share-cover) share_cover="$2"; shift 2 ;;
    --link-delay-ms|--link-jitter-ms|--link-loss|--link-rate-kbit|--link)
      link_args+=("$1=$2"); shift 2 ;;  # one word: a value may start with '-'

    -h|--help) usage; exit 0 ;;
    *) echo "launch_sim: unknown option '$1'" >&2; exit 2 ;;
  esac
done
case "$share_cover" in
  on|off) ;;
  *) echo "launch_sim: --share-cover '$share_cover': expected on or off" >&2; exit 2 ;;
esac
[ -f "$arena" ] || { echo "launch_sim: --arena '$arena': no such file" >&2; exit 2; }
[ -z "$robot_config" ] || [ -f "$robot_config" ] || {
  echo "launch_sim: --robot-config '$robot_config': no such file" >&2; exit 2; }
robot_args=()  # the executables' own default when not given
[ -n "$robot_config" ] && robot_args=(--robot-config "$robot_config")
[[ "$seed" =~ ^[0-9]+$ ]] || {
  echo "launch_sim: --seed '$seed' must be a non-negative integer" >&2; exit 2; }
[[ "$rtf" =~ ^([0-9]+\.?[0-9]*|\.[0-9]+)$ ]] && awk -v x="$rtf" 'BEGIN { exit !(x > 0 && x <= 1000) }' || {
  echo "launch_sim: --rtf '$rtf' must be a number in (0, 1000]" >&2; exit 2; }
[[ "$max_sim_time" =~ ^([0-9]+\.?[0-9]*|\.[0-9]+)$ ]] || {
  echo "launch_sim: --max-sim-time '$max_sim_time' must be a non-negative number" >&2; exit 2; }
[[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 232 ] || {
  echo "launch_sim: --domain '$domain' must be an integer in [0, 232]" >&2; exit 2; }
if [ "$netns" -eq 0 ] && [ ${#link_args[@]} -gt 0 ]; then
  echo "launch_sim: ${link_args[0]%%=*} needs --netns (links exist only between namespaces)" >&2; exit 2
fi
ow_use_install || exit 2
if [ -n "$secure" ]; then ow_secure "$secure" || exit 2; fi
if [ -n "$record" ]; then ow_record_check "$record" || exit 2; fi
if [ -n "$record_exclude" ] && [ -z "$record" ]; then
  echo "launch_sim: --record-exclude needs --record" >&2; exit 2; fi

# The arena's robots, in file order (the world prints them and exits; it validates the arena
# and the robot config).
robots=$(overwatch_world --arena "$arena" "${robot_args[@]}" --list-robots) || exit 2
extent=$(overwatch_world --arena "$arena" --print-extent) || exit 2
facing=$(overwatch_world --arena "$arena" --print-beacon-facing) || exit 2  # the behaviors' briefing
side_room=$(overwatch_world --arena "$arena" "${robot_args[@]}" --print-beacon-side-room) || exit 2
# --vendor r4=fastdds,r5=cyclonedds: per-robot vendor; robots not named use fastdds.
declare -A vendor_of=()
for r in $robots; do vendor_of[$r]=fastdds; done
IFS=',' read -r -a pairs <<<"$vendors"
for pair in "${pairs[@]}"; do
  [ -z "$pair" ] && continue
  r="${pair%%=*}" v="${pair#*=}"
  if [ -z "${vendor_of[$r]+x}" ] || [ "$r" = "$pair" ]; then
    echo "launch_sim: --vendor '$pair': expected ROBOT=VENDOR with ROBOT one of: $robots" >&2
    exit 2
  fi
  ( ow_vendor_env "$v" ) || exit 2
  vendor_of[$r]="$v"
done
for enclave in /world /map_server $(for r in $robots; do echo "/$r/bridge /$r/behavior"; done); do
  ow_enclave "$enclave" || exit 2  # every enclave is in the keystore, before anything starts
done

robots_csv=$(echo $robots | tr ' ' ',')
plan_args=(--robots "$robots_csv" --rtf "$rtf" --seed "$seed" "${link_args[@]+"${link_args[@]}"}")
if [ "$netns" -eq 1 ]; then
  source "$HERE/lib_netns.sh"
  # The link options first (bad input: one line, exit 2, whoever runs it), then root and tools.
  ow_netns_tools || exit 2
  if ! err=$(overwatch_netlab_plan "${plan_args[@]}" 2>&1 >/dev/null); then
    echo "launch_sim: ${err#overwatch_netlab_plan: }" >&2; exit 2
  fi
  ow_netns_check || exit 2
fi

arena_name=$(basename "$arena" .yaml)
out_dir="${out_dir:-$OW_ROOT/out/$arena_name}"
report="${report:-$out_dir/report.json}"
mkdir -p "$out_dir" "$(dirname "$report")"
out_dir="$(cd "$out_dir" && pwd)"
run_dir=$(mktemp -d /tmp/overwatch_sim.XXXXXX)  # sockets: short path (sun_path limit)

ow_shm_snapshot
# Stops everything still running (idempotent); also on any unexpected exit of this script.
# Robots first (each launcher stops its behavior and bridge, 5 s deadline), so that bridges
# still reach the world to stop their bases; then the map server and the world.
# Then the lab, if any: its delayers, namespaces, veths, bridge, rules and queues.
robot_pids=()
finish() {
  trap - INT TERM
  if [ ${#robot_pids[@]} -gt 0 ]; then ow_stop_pids 8 "${robot_pids[@]}"; fi
  robot_pids=()  # reaped: never signal these PIDs again (finish runs again on EXIT)
  ow_stop_all 5
  ow_shm_cleanup
  if [ -n "${OW_NETNS_TAG:-}" ]; then ow_netns_down "$OW_NETNS_TAG"; OW_NETNS_TAG=""; fi
  rm -rf "$run_dir"
}
trap 'finish; exit 130' INT
trap 'finish; exit 143' TERM
trap 'finish' EXIT

# --netns: the lab (docs/network.md); the world and the map server run in its base namespace.
in_base=()
if [ "$netns" -eq 1 ]; then
  ow_netns_up "$$" "$out_dir/netlab" "${plan_args[@]}" || { finish; exit 1; }
  echo "launch_sim: lab $OW_NETNS_TAG ($(awk '$1 == "lab" { print $3 }' "$OW_NETNS_DIR/plan")):" \
    "${link_args[*]:-no impairment}; namespaces $(awk '$1 == "node" { printf "%s ", $3 }' "$OW_NETNS_DIR/plan")"
  in_base=(ip netns exec "$(ow_netns_ns "$OW_NETNS_TAG" base)")
fi

ow_vendor_env "${vendor_of[${robots%% *}]}"  # world and map server: the first robot's vendor
if [ "$netns" -eq 1 ]; then
  OVERWATCH_DDS_CONFIG=$(ow_netns_config "$OW_NETNS_TAG" base "$OVERWATCH_DDS"); export OVERWATCH_DDS_CONFIG
fi
if [ -n "$record" ]; then
  OW_RECORD_EXCLUDE="$record_exclude" ow_record_start "$record" "$out_dir/recorder.log" "$domain" "${in_base[@]+"${in_base[@]}"}" || {
    finish; exit 1; }
fi
# Sim time starts once every bridge is connected and every bridge and behavior reads rt/clock.
n_robots=$(echo $robots | wc -w)
ow_enclave /world
ow_start world "$out_dir/world.log" "${in_base[@]+"${in_base[@]}"}" overwatch_world --arena "$arena" --seed "$seed" \
  --rtf "$rtf" --domain "$domain" --socket-dir "$run_dir" --truth-log "$out_dir/truth.csv" \
  --summary "$out_dir/world_summary.json" --wait-readers $((2 * n_robots)) --start-timeout 120 "${robot_args[@]}"
for r in $robots; do
  ow_wait_for_file "$run_dir/$r.sock" 20 "$(ow_pid world)" || {
    echo "launch_sim: the world did not start (see $out_dir/world.log):" >&2
    tail -n 5 "$out_dir/world.log" >&2; finish; exit 2; }
done
ow_enclave /map_server
ow_start map_server "$out_dir/map_server.log" "${in_base[@]+"${in_base[@]}"}" overwatch_map_server \
  --domain "$domain" --robots "$robots_csv" --extent "$extent" --png "$out_dir/map.png" \
  "${robot_args[@]}"

# Every robot of the arena, each told the rest of the team (--team: the others, in file order).
for r in $robots; do
  team=""
  for o in $robots; do
    [ "$o" != "$r" ] && team+="${team:+,}$o"
  done
  ow_vendor_env "${vendor_of[$r]}"
  robot_netns=()
  [ "$netns" -eq 1 ] && robot_netns=(--netns "$OW_NETNS_TAG")
  ow_start "robot_$r" "$out_dir/${r}_launch.log" "$HERE/launch_robot.sh" "$r" \
    --team "$team" --vendor "${vendor_of[$r]}" --domain "$domain" \
    --world-socket "$run_dir/$r.sock" --out-dir "$out_dir" --max-sim-time "$max_sim_time" \
    --beacon-facing-deg "$facing" --beacon-side-room-m "$side_room" --share-cover "$share_cover" \
    "${robot_netns[@]+"${robot_netns[@]}"}" "${robot_args[@]}"
  robot_pids+=("$(ow_pid "robot_$r")")
  echo "launch_sim: $r on ${vendor_of[$r]}"
done
echo "launch_sim: arena $arena_name, seed $seed, rtf $rtf, domain $domain; logs in $out_dir"
if [ -n "$secure" ]; then echo "launch_sim: DDS-Security on, keystore $ROS_SECURITY_KEYSTORE"; fi

# Progress every few seconds until every robot's launcher has ended.
progress() {
  local line states="" r
  line=$(grep -ao 'world: sim .*' "$out_dir/world.log" 2>/dev/null | tail -n 1 || true)
  for r in $robots; do
    states+=" | $r $(grep -ao 'state [A-Z_]*' "$out_dir/${r}_behavior.log" 2>/dev/null |
      tail -n 1 | cut -d' ' -f2 || true)"
  done
  echo "${line:-world: starting}${states}"
}
remaining=("${robot_pids[@]}")
ticks=0 lab_failed=0
while [ ${#remaining[@]} -gt 0 ]; do
  still=()
  for pid in "${remaining[@]}"; do ow_alive "$pid" && still+=("$pid"); done
  remaining=("${still[@]+"${still[@]}"}")
  if ! ow_alive "$(ow_pid world)"; then echo "launch_sim: the world exited early" >&2; break; fi
  if [ "$netns" -eq 1 ] && ! dead=$(ow_netns_delayers_alive "$OW_NETNS_TAG"); then
    echo "launch_sim: the delayer of $dead died (its link now drops everything); stopping" >&2
    lab_failed=1
    break
  fi
  if [ $((ticks % 25)) -eq 0 ]; then progress; fi
  ticks=$((ticks + 1))
  if [ ${#remaining[@]} -gt 0 ]; then sleep 0.2; fi  # polling PIDs for the progress loop
done
progress

# Stop the map server and the world (they write map.png, truth.csv, world_summary.json), the
# lab's counters and network block, then the report from the logs.
trap - INT TERM
network_json="$out_dir/network.json"
if [ "$netns" -eq 1 ]; then
  if [ ${#robot_pids[@]} -gt 0 ]; then ow_stop_pids 8 "${robot_pids[@]}"; fi
  robot_pids=()
  ow_stop_all 5
  ow_netns_counters "$OW_NETNS_TAG" "$out_dir/netlab/counters.txt"
  overwatch_netlab_plan "${plan_args[@]}" --index "${OW_NETNS_TAG#owlab}" --json "$network_json" \
    --counters "$out_dir/netlab/counters.txt" >/dev/null
else
  awk -v x="$rtf" 'BEGIN { printf "{\"mode\": \"loopback\", \"rtf\": %.17g}\n", x }' >"$network_json"
fi
finish  # the recorder (if any) too: it closes the bag on SIGTERM
if [ -n "$record" ]; then echo "launch_sim: bag $record ($(du -h "$record" | cut -f1); see $out_dir/recorder.log)"; fi
behavior_logs=() vendor_list=""
for r in $robots; do
  behavior_logs+=(--behavior-log "$r=$out_dir/${r}_behavior.jsonl")
  vendor_list+="${vendor_list:+,}$r=${vendor_of[$r]}"
done
rc=0
overwatch_deploy_report --arena "$arena" --seed "$seed" --truth-log "$out_dir/truth.csv" \
  --world-summary "$out_dir/world_summary.json" "${behavior_logs[@]}" --vendors "$vendor_list" \
  --network "$network_json" --share-cover "$share_cover" --report "$report" \
  --out-dir "$out_dir" || rc=$?
echo "launch_sim: report $report; pictures $out_dir/arena.png, $out_dir/map.png"
[ "$lab_failed" -eq 1 ] && rc=1
exit "$rc"
