# Sourced by deploy/launch_*.sh: process supervision for the DDS deployment (docs/deployment.md).
#
# Contract: every process is started with ow_start, which records its PID; ow_stop_all stops
# them by PID only (SIGTERM, a deadline, then SIGKILL), newest first, and waits for each;
# ow_shm_cleanup removes the Fast DDS shared-memory files that appeared after ow_shm_snapshot
# and that no process still has open. Nothing is ever stopped by name.

OW_ROOT="${OW_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
OW_NAMES=()
OW_PIDS=()

# Puts the overwatch executables on PATH (the colcon install at $OW_INSTALL, default install/).
ow_use_install() {
  if command -v overwatch_world >/dev/null 2>&1; then return 0; fi
  local install="${OW_INSTALL:-$OW_ROOT/install}"
  if [ ! -f "$install/setup.bash" ]; then
    echo "${OW_SELF:-launch}: no build at $install (run colcon build, or set OW_INSTALL)" >&2
    return 2
  fi
  set +u
  # shellcheck disable=SC1091
  source "$install/setup.bash"
  set -u
  command -v overwatch_world >/dev/null 2>&1 || {
    echo "${OW_SELF:-launch}: overwatch_nodes is not built in $install" >&2; return 2; }
}

# ow_vendor_env VENDOR: selects the DDS vendor (OVERWATCH_DDS) for the processes started
# afterwards. Their vendor config is overwatch_dds's shipped loopback-only file unless
# OVERWATCH_DDS_CONFIG names another. Exit code 2 for an unknown vendor.
ow_vendor_env() {
  case "$1" in
    fastdds|cyclonedds) ;;
    *) echo "${OW_SELF:-launch}: vendor '$1' is unknown; allowed: fastdds, cyclonedds" >&2
       return 2 ;;
  esac
  export OVERWATCH_DDS="$1"
}

# ow_start NAME LOGFILE CMD...: runs CMD in the background, output to LOGFILE.
ow_start() {
  local name="$1" log="$2"
  shift 2
  "$@" >"$log" 2>&1 &
  OW_NAMES+=("$name")
  OW_PIDS+=("$!")
}

# ow_pid NAME: the PID recorded for NAME (empty if none).
ow_pid() {
  local i
  for i in "${!OW_NAMES[@]}"; do
    if [ "${OW_NAMES[$i]}" = "$1" ]; then echo "${OW_PIDS[$i]}"; return 0; fi
  done
}

ow_alive() { kill -0 "$1" 2>/dev/null; }

# ow_stop_pids DEADLINE_S PID...: SIGTERM to all at once, one shared deadline for all of them
# to exit, then SIGKILL to the rest; reaps them. Parallel, so that stopping N processes takes
# about as long as stopping the slowest one (DDS participants can take a second to leave).
ow_stop_pids() {
  local deadline="$1" waited=0 pid any
  shift
  for pid in "$@"; do kill -TERM "$pid" 2>/dev/null || true; done
  while [ "$waited" -lt $((deadline * 10)) ]; do
    any=0
    for pid in "$@"; do ow_alive "$pid" && any=1; done
    [ "$any" -eq 0 ] && break
    sleep 0.1  # polling PIDs against a deadline
    waited=$((waited + 1))
  done
  for pid in "$@"; do
    if ow_alive "$pid"; then
      echo "${OW_SELF:-launch}: pid $pid did not stop within ${deadline} s; killed" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
    wait "$pid" 2>/dev/null || true
  done
}

# ow_stop_all [DEADLINE_S]: stops every process started with ow_start (ow_stop_pids, default
# deadline 5 s) and forgets them. Idempotent.
ow_stop_all() {
  if [ ${#OW_PIDS[@]} -gt 0 ]; then ow_stop_pids "${1:-5}" "${OW_PIDS[@]}"; fi
  OW_NAMES=()
  OW_PIDS=()
}

# ow_wait_any PID...: waits until one of the PIDs has exited; prints that PID.
ow_wait_any() {
  local pid
  while :; do
    for pid in "$@"; do
      if ! ow_alive "$pid"; then echo "$pid"; return 0; fi
    done
    sleep 0.2  # polling PIDs: bash has no portable wait-for-any-of-these
  done
}

# ow_wait_for_file PATH DEADLINE_S PID: waits until PATH exists, PID still alive; 1 on failure.
ow_wait_for_file() {
  local path="$1" deadline="$2" pid="$3" waited=0
  while [ ! -e "$path" ]; do
    ow_alive "$pid" || return 1
    [ "$waited" -ge $((deadline * 10)) ] && return 1
    sleep 0.1
    waited=$((waited + 1))
  done
}

OW_SHM_BEFORE=""
ow_shm_snapshot() { OW_SHM_BEFORE="$(ls /dev/shm 2>/dev/null | sort)"; }

# Removes Fast DDS shared-memory files (fastrtps_*, fast_datasharing_*, sem.fastrtps_*) that
# did not exist at ow_shm_snapshot and that no process has open any more.
ow_shm_cleanup() {
  local f
  comm -13 <(printf '%s\n' "$OW_SHM_BEFORE") <(ls /dev/shm 2>/dev/null | sort) |
    grep -E '^(fastrtps_|fast_datasharing_|sem\.fastrtps_)' |
    while read -r f; do
      if ! fuser -s "/dev/shm/$f" 2>/dev/null; then rm -f "/dev/shm/$f"; fi
    done || true  # nothing to remove is fine
}

# DDS-Security (docs/security.md). ow_secure KEYSTORE turns it on for the processes started
# afterwards, with ROS 2's variables (ROS_SECURITY_KEYSTORE, ROS_SECURITY_ENABLE=true,
# ROS_SECURITY_STRATEGY=Enforce); ow_enclave NAME then sets each process's enclave
# (ROS_SECURITY_ENCLAVE) before its ow_start, and is a no-op while security is off.
# Both return 2, with one line, for a directory that is not a keystore or lacks the enclave.
ow_secure() {
  if [ ! -f "$1/enclaves/governance.p7s" ]; then
    echo "${OW_SELF:-launch}: --secure '$1': not a keystore (make one: deploy/keystore.sh create DIR)" >&2
    return 2
  fi
  ROS_SECURITY_KEYSTORE="$(cd "$1" && pwd)"
  export ROS_SECURITY_KEYSTORE ROS_SECURITY_ENABLE=true ROS_SECURITY_STRATEGY=Enforce
}
ow_enclave() {
  [ "${ROS_SECURITY_ENABLE:-}" = true ] || return 0
  if [ ! -f "$ROS_SECURITY_KEYSTORE/enclaves$1/permissions.p7s" ]; then
    echo "${OW_SELF:-launch}: keystore $ROS_SECURITY_KEYSTORE has no enclave $1" \
      "($(cat "$ROS_SECURITY_KEYSTORE/keystore.conf" 2>/dev/null || echo 'unknown team'))" >&2
    return 2
  fi
  export ROS_SECURITY_ENCLAVE="$1"
}

# --record FILE.mcap (launch_sim.sh): ow_record_check FILE says in one line why FILE cannot be
# recorded into (exists, no directory); ow_record_start FILE LOG DOMAIN [PREFIX...] starts
# `overwatch bag record --all` (under PREFIX, e.g. `ip netns exec NS`) as process "recorder"
# and waits until its participant is up (10 s), so that it sees every node from its start.
# OW_RECORD_EXCLUDE (if set): a regex of ROS topic names left out (`bag record --exclude`).
ow_record_check() {
  if [ -e "$1" ]; then echo "${OW_SELF:-launch}: --record '$1': exists (not overwritten)" >&2; return 2; fi
  if [ ! -d "$(dirname "$1")" ]; then
    echo "${OW_SELF:-launch}: --record '$1': no directory $(dirname "$1")" >&2; return 2; fi
  if [ -n "${ROS_SECURITY_KEYSTORE:-}" ]; then
    echo "${OW_SELF:-launch}: --record with --secure: the recorder has no enclave in the keystore" >&2; return 2; fi
}
ow_record_start() {
  local file="$1" log="$2" domain="$3" waited=0
  shift 3
  local exclude=()
  [ -n "${OW_RECORD_EXCLUDE:-}" ] && exclude=(--exclude "$OW_RECORD_EXCLUDE")
  ow_start recorder "$log" "$@" env ROS_DOMAIN_ID="$domain" overwatch bag record --all -o "$file" \
    "${exclude[@]+"${exclude[@]}"}"
  while ! grep -q 'recording into' "$log" 2>/dev/null; do
    if ! ow_alive "$(ow_pid recorder)" || [ "$waited" -ge 100 ]; then
      echo "${OW_SELF:-launch}: the recorder did not start (see $log):" >&2; tail -n 3 "$log" >&2
      return 1
    fi
    sleep 0.1  # polling the recorder's log for its start line, 10 s at most
    waited=$((waited + 1))
  done
  echo "${OW_SELF:-launch}: recording every topic${OW_RECORD_EXCLUDE:+ but /$OW_RECORD_EXCLUDE/} into $file"
}
