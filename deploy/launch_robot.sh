#!/usr/bin/env bash
# One robot of the DDS deployment: its bridge (its robot::Robot -> rt/<robot>/... topics) and its
# behavior node, on its own DDS vendor with the shipped loopback config (docs/deployment.md);
# with --netns LAB, inside the robot's namespace of network lab LAB (made by launch_sim.sh
# --netns or deploy/netns.sh up) with that lab's config (docs/network.md).
#
#   deploy/launch_robot.sh ROBOT --team NAME[,NAME...] [--vendor fastdds|cyclonedds] [--domain N]
#                          [--backend sim] [--world-socket PATH] [--out-dir DIR]
#                          [--max-sim-time S] [--robot-config FILE] [--secure KEYSTORE]
#                          [--netns LAB] [--beacon-facing-deg DEG] [--beacon-side-room-m CCW,CW]
#                          [--share-cover on|off]
#
# --team: the other robots of the team (1 to 4 names; the behavior checks them); --companion NAME
# is the same as --team NAME (a pair).
# --beacon-facing-deg: the compass direction the beacon faces (launch_sim takes it from the
# arena: `overwatch_world --arena FILE --print-beacon-facing`); a team of 3 or more anchors its
# END slots on it (docs/behavior.md, "END slots").
# --beacon-side-room-m: with the facing, the free wall either side of the beacon, metres or inf
# (launch_sim: `overwatch_world --arena FILE --print-beacon-side-room`); keeps the slots off a
# corner.
# --share-cover: passed to the behavior (shared cover sightings, issue 12 §2; default: the
# behavior's, off).
# --robot-config: the robot's calibration for its bridge and behavior (default: the installed
# ATRV-Jr).
# Runs until the behavior ends (its exit code is this script's), or until SIGINT/SIGTERM, which
# stops both processes by PID and removes the shared-memory files they left.
# --secure: DDS-Security, the bridge as enclave /ROBOT/bridge and the behavior as
# /ROBOT/behavior of KEYSTORE (docs/security.md); also on when started by launch_sim --secure.
# Exit codes: 0 mission done, 1 failed, 2 bad input, 130/143 interrupted.
set -euo pipefail
OW_SELF=launch_robot
source "$(dirname "${BASH_SOURCE[0]}")/lib_launch.sh"

usage() { sed -n '2,29p' "$0" | sed 's/^# \{0,1\}//'; }

robot="${1:-}"
if [ "$robot" = "-h" ] || [ "$robot" = "--help" ]; then usage; exit 0; fi
if [ -z "$robot" ] || [[ "$robot" == -* ]]; then
  echo "launch_robot: the first argument must be the ROBOT name (got '${robot}'; see --help)" >&2
  exit 2
fi
shift
team="" vendor="fastdds" domain="${ROS_DOMAIN_ID:-0}" backend="sim"
world_socket="" out_dir="" max_sim_time="" robot_config="" secure="" netns="" beacon_facing=""
share_cover="" side_room=""
while [ $# -gt 0 ]; do
  if [[ "$1" == --* && "$1" != --help && $# -lt 2 ]]; then
    echo "launch_robot: option '$1' needs a value" >&2; exit 2
  fi
  case "$1" in
    --team|--companion) team="$2"; shift 2 ;;
    --vendor) vendor="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --backend) backend="$2"; shift 2 ;;
    --world-socket) world_socket="$2"; shift 2 ;;
    --out-dir) out_dir="$2"; shift 2 ;;
    --max-sim-time) max_sim_time="$2"; shift 2 ;;
    --beacon-facing-deg) beacon_facing="$2"; shift 2 ;;
    --beacon-side-room-m) side_room="$2"; shift 2 ;;
    --share-cover) share_cover="$2"; shift 2 ;;
    --robot-config) robot_config="$2"; shift 2 ;;
    --secure) secure="$2"; shift 2 ;;
    --netns) netns="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "launch_robot: unknown option '$1'" >&2; exit 2 ;;
  esac
done
[[ "$robot" =~ ^[a-z][a-z0-9_]{0,15}$ ]] || {
  echo "launch_robot: robot name '$robot': not a robot name ([a-z][a-z0-9_]{0,15}, as arenas name them)" >&2
  exit 2; }
case "$share_cover" in
  ""|on|off) ;;
  *) echo "launch_robot: --share-cover '$share_cover': expected on or off" >&2; exit 2 ;;
esac
# --team, checked here as the behavior checks it, before anything starts.
IFS=, read -r -a team_names <<< "$team,"  # the trailing comma keeps an empty last item
[ -n "$team" ] && [ "${#team_names[@]}" -ge 1 ] && [ "${#team_names[@]}" -le 4 ] || {
  echo "launch_robot: --team '$team': 1 to 4 teammates (a team is 2 to 5 robots)" >&2; exit 2; }
declare -A seen_mate=()
for mate in "${team_names[@]}"; do
  why=""
  [[ "$mate" =~ ^[a-z][a-z0-9_]{0,15}$ ]] || why="not a robot name ([a-z][a-z0-9_]{0,15})"
  [ -z "$why" ] && [ "$mate" = "$robot" ] && why="is the robot itself"
  [ -z "$why" ] && [ -n "${seen_mate[$mate]:-}" ] && why="named twice"
  [ -z "$why" ] || { echo "launch_robot: --team '$team': '$mate' $why" >&2; exit 2; }
  seen_mate[$mate]=1
done
[[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 232 ] || {
  echo "launch_robot: --domain '$domain' must be an integer in [0, 232]" >&2; exit 2; }
[ -z "$robot_config" ] || [ -f "$robot_config" ] || {
  echo "launch_robot: --robot-config '$robot_config': no such file" >&2; exit 2; }
robot_args=()  # the executables' own default when not given
[ -n "$robot_config" ] && robot_args=(--robot-config "$robot_config")
ow_vendor_env "$vendor" || exit 2
ow_use_install || exit 2
if [ -n "$secure" ]; then ow_secure "$secure" || exit 2; fi
ow_enclave "/$robot/bridge" && ow_enclave "/$robot/behavior" || exit 2
# --netns LAB: both nodes in this robot's namespace of the lab, on the lab's config.
in_ns=()
if [ -n "$netns" ]; then
  source "$(dirname "${BASH_SOURCE[0]}")/lib_netns.sh"
  ow_netns_check || exit 2
  ns=""
  [[ "$netns" =~ ^owlab[0-9]+$ ]] && ns=$(ow_netns_ns "$netns" "$robot")
  [ -n "$ns" ] || {
    echo "launch_robot: --netns '$netns': no such lab, or it has no namespace for $robot" >&2; exit 2; }
  OVERWATCH_DDS_CONFIG=$(ow_netns_config "$netns" "$robot" "$vendor"); export OVERWATCH_DDS_CONFIG
  in_ns=(ip netns exec "$ns")
fi
world_socket="${world_socket:-/tmp/overwatch_world/$robot.sock}"
out_dir="${out_dir:-$OW_ROOT/out/$robot}"
mkdir -p "$out_dir"

ow_shm_snapshot
on_signal() {
  trap - INT TERM
  ow_stop_all
  ow_shm_cleanup
  exit "$1"
}
trap 'on_signal 130' INT
trap 'on_signal 143' TERM
trap 'ow_stop_all; ow_shm_cleanup' EXIT  # any unexpected exit stops what was started

ow_enclave "/$robot/bridge"
ow_start bridge "$out_dir/${robot}_bridge.log" "${in_ns[@]+"${in_ns[@]}"}" \
  overwatch_bridge --robot "$robot" --backend "$backend" --world-socket "$world_socket" \
  --domain "$domain" "${robot_args[@]}"
behavior_args=(--robot "$robot" --domain "$domain" --log "$out_dir/${robot}_behavior.jsonl"
               "${robot_args[@]}")
[ -n "$team" ] && behavior_args+=(--team "$team")
[ -n "$max_sim_time" ] && behavior_args+=(--max-sim-time "$max_sim_time")
[ -n "$beacon_facing" ] && behavior_args+=(--beacon-facing-deg "$beacon_facing")
[ -n "$side_room" ] && behavior_args+=(--beacon-side-room-m "$side_room")
[ -n "$share_cover" ] && behavior_args+=(--share-cover "$share_cover")
ow_enclave "/$robot/behavior"
ow_start behavior "$out_dir/${robot}_behavior.log" "${in_ns[@]+"${in_ns[@]}"}" overwatch_behavior \
  "${behavior_args[@]}"
echo "launch_robot: $robot on $vendor (domain $domain${netns:+, lab $netns namespace $ns}): bridge pid $(ow_pid bridge)," \
  "behavior pid $(ow_pid behavior); logs in $out_dir"

# The behavior decides when this robot is done; a bridge that dies first ends the robot too.
first=$(ow_wait_any "$(ow_pid behavior)" "$(ow_pid bridge)")
rc=0
if [ "$first" = "$(ow_pid behavior)" ]; then
  wait "$first" || rc=$?
else
  echo "launch_robot: $robot: the bridge exited first; stopping the behavior" >&2
  rc=1
fi
trap - INT TERM
ow_stop_all
ow_shm_cleanup
echo "launch_robot: $robot done (exit $rc)"
exit "$rc"
