#!/usr/bin/env bash
# DDS-Security across vendors (docs/security.md, "Mixed vendors"): N trials of a secure
# publisher (enclave /r4/behavior, rt/r4/message) and a secure subscriber (/r5/behavior) in two
# processes of overwatch_dds_peer, for each vendor pair; prints per pair how many trials
# delivered all messages and the vendors' handshake complaints. Not a test: a measurement.
#
#   src/overwatch_dds/bench/secure_interop.sh [--trials N] [--domain D] [--timeout S]
#
# Needs the build (install/) and openssl. Loopback only (the shipped configs). Makes its
# keystore in a temp dir, removes it, stops its peers by PID.
set -euo pipefail
ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
trials=10 domain=217 timeout=20
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || { echo "secure_interop: option '$1' needs a value" >&2; exit 2; }
  case "$1" in
    --trials) trials="$2" ;;
    --domain) domain="$2" ;;
    --timeout) timeout="$2" ;;
    *) echo "secure_interop: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift 2
done
[[ "$trials" =~ ^[1-9][0-9]*$ ]] || { echo "secure_interop: --trials '$trials'" >&2; exit 2; }
[[ "$domain" =~ ^[0-9]+$ ]] && [ "$domain" -le 232 ] || {
  echo "secure_interop: --domain '$domain' must be in [0, 232]" >&2; exit 2; }
peer="$ROOT/install/overwatch_dds/lib/overwatch_dds/overwatch_dds_peer"
[ -x "$peer" ] || { echo "secure_interop: no $peer (build first)" >&2; exit 2; }

work=$(mktemp -d /tmp/overwatch_interop.XXXXXX)
pids=()
cleanup() { for p in "${pids[@]+"${pids[@]}"}"; do kill "$p" 2>/dev/null || true; done; rm -rf "$work"; }
trap cleanup EXIT
"$ROOT/deploy/keystore.sh" create "$work/ks" --team r4,r5 --days 2 >/dev/null

run_peer() {  # VENDOR ENCLAVE LOG ARGS...
  local vendor="$1" enclave="$2" log="$3"
  shift 3
  OVERWATCH_DDS="$vendor" ROS_SECURITY_ENABLE=true ROS_SECURITY_STRATEGY=Enforce \
    ROS_SECURITY_KEYSTORE="$work/ks" ROS_SECURITY_ENCLAVE="$enclave" \
    "$peer" "$@" --domain "$domain" --topic rt/r4/message --timeout "$timeout" >"$log" 2>&1 &
  pids+=("$!")
}

echo "| publisher -> subscriber | trials | delivered | first complaint in the logs |"
echo "|---|---|---|---|"
for pair in fastdds:fastdds cyclonedds:cyclonedds fastdds:cyclonedds cyclonedds:fastdds; do
  pub="${pair%%:*}" sub="${pair#*:}" ok=0 complaint=""
  for ((i = 1; i <= trials; i++)); do
    pids=()
    run_peer "$sub" /r5/behavior "$work/sub.log" subscribe --count 5
    run_peer "$pub" /r4/behavior "$work/pub.log" publish --count 5
    rc=0
    wait "${pids[0]}" || rc=$?
    kill "${pids[1]}" 2>/dev/null || true
    wait "${pids[1]}" 2>/dev/null || true
    if [ "$rc" -eq 0 ]; then ok=$((ok + 1)); fi
    if [ -z "$complaint" ]; then
      complaint=$(grep -ahiE 'handshake|fail|error' "$work/sub.log" "$work/pub.log" |
        grep -v '^ready' | head -n 1 | cut -c1-160 || true)
    fi
    printf '\r%s -> %s: trial %d/%d, %d delivered' "$pub" "$sub" "$i" "$trials" "$ok" >&2
  done
  printf '\r\033[K' >&2
  echo "| $pub -> $sub | $trials | $ok | ${complaint:-none} |"
done
