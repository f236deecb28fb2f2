#!/usr/bin/env bash
# The network lab by hand and for tests (docs/network.md); launch_sim.sh --netns does the same
# for a run. As root, with the overwatch_netlab tools on PATH (source install/local_setup.sh).
#
#   deploy/netns.sh up --robots r4,r5 [--owner PID] [--log-dir DIR] [--rtf X] [--seed N]
#                      [--link-delay-ms D] [--link-jitter-ms J] [--link-loss P]
#                      [--link-rate-kbit R] [--link SELECTOR:KEY=VALUE,...]...
#       builds a lab, prints its plan (lab TAG SUBNET / node ... / link ...); the lab lives until
#       `down`, or until process PID (--owner) is gone and some later `up` or `gc` runs
#   deploy/netns.sh down TAG            removes lab TAG and everything in it
#   deploy/netns.sh exec TAG NODE [--vendor V] CMD...
#       runs CMD in NODE's namespace (NODE: base or a robot), OVERWATCH_DDS_CONFIG set to the
#       lab's config of vendor V (default: $OVERWATCH_DDS or fastdds)
#   deploy/netns.sh counters TAG FILE   stops the delayers, writes the measured counters
#   deploy/netns.sh list | gc           the labs on this host | remove those whose owner is gone
# Exit codes: 0, 1 failure, 2 bad input.
set -euo pipefail
OW_SELF=netns.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib_netns.sh"

usage() { sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; }

need_lab() {
  [ -n "${1:-}" ] && [ -f "$OW_NETNS_RUN/$1/plan" ] || {
    echo "netns.sh: no lab '${1:-}' (see: deploy/netns.sh list)" >&2; exit 2; }
}

cmd="${1:-}"
[ $# -gt 0 ] && shift
case "$cmd" in
  up)
    owner=none log_dir="" plan_args=()
    while [ $# -gt 0 ]; do
      [ $# -ge 2 ] || { echo "netns.sh: option '$1' needs a value" >&2; exit 2; }
      case "$1" in
        --owner) owner="$2" ;;
        --log-dir) log_dir="$2" ;;
        --robots|--rtf|--seed|--link-delay-ms|--link-jitter-ms|--link-loss|--link-rate-kbit|--link)
          plan_args+=("$1=$2") ;;  # one word: a value may start with '-'

        *) echo "netns.sh: unknown option '$1'" >&2; exit 2 ;;
      esac
      shift 2
    done
    if [ "$owner" != none ] && ! kill -0 "$owner" 2>/dev/null; then
      echo "netns.sh: --owner '$owner' is not a live process" >&2; exit 2
    fi
    rc=0
    ow_netns_up "$owner" "$log_dir" "${plan_args[@]}" || rc=$?
    [ "$rc" -eq 0 ] || exit "$rc"
    cat "$OW_NETNS_DIR/plan"
    ;;
  down) need_lab "${1:-}"; ow_netns_down "$1" ;;
  exec)
    need_lab "${1:-}"
    tag="$1" node="${2:-}"
    shift 2 || true
    vendor="${OVERWATCH_DDS:-fastdds}"
    if [ "${1:-}" = --vendor ]; then vendor="${2:-}"; shift 2 || true; fi
    ns=$(ow_netns_ns "$tag" "$node")
    [ -n "$ns" ] || { echo "netns.sh: lab $tag has no node '$node'" >&2; exit 2; }
    config=$(ow_netns_config "$tag" "$node" "$vendor") || {
      echo "netns.sh: vendor '$vendor' is unknown; allowed: fastdds, cyclonedds" >&2; exit 2; }
    [ $# -gt 0 ] || { echo "netns.sh: exec needs a command" >&2; exit 2; }
    OVERWATCH_DDS="$vendor" OVERWATCH_DDS_CONFIG="$config" exec ip netns exec "$ns" "$@"
    ;;
  counters) need_lab "${1:-}"; ow_netns_counters "$1" "${2:?netns.sh: counters TAG FILE}" ;;
  list)
    for d in "$OW_NETNS_RUN"/owlab*; do
      [ -f "$d/plan" ] || continue
      echo "$(basename "$d") $(awk '$1 == "lab" { print $3 }' "$d/plan") owner $(cut -d' ' -f1 "$d/owner")"
    done
    ;;
  gc) ow_netns_gc ;;
  -h|--help|"") usage ;;
  *) echo "netns.sh: unknown command '$cmd' (up, down, exec, counters, list, gc)" >&2; exit 2 ;;
esac
