# Sourced by deploy/launch_sim.sh, deploy/launch_robot.sh and deploy/netns.sh: the network lab
# (docs/network.md). Needs root, iproute2, iptables and the overwatch_netlab tools on PATH.
#
# A lab is one base namespace (world, map server; holds the bridge ow0) and one namespace per
# robot (its bridge and behavior; its end of a veth pair, also named ow0, the other end a port
# of the bridge). Addresses 10.231.N.0/24 exist only inside them; no namespace has a route out.
# Every impairment lives inside the lab's namespaces, so deleting them removes it all.
#
# Contract:
#   ow_netns_up OWNER_PID LOG_DIR PLAN_ARGS...  builds a lab (PLAN_ARGS: overwatch_netlab_plan's
#       options without --index); sets OW_NETNS_TAG and OW_NETNS_DIR; on failure removes what it
#       made and returns 1 (2 for bad options), one line on stderr.
#   ow_netns_down TAG            removes lab TAG: its delayers and any process left in its
#                                namespaces (by PID), the namespaces (and with them the veths,
#                                bridge, firewall rules and queues), its state. Idempotent.
#   ow_netns_gc                  ow_netns_down for every lab whose owner process is gone.
#   ow_netns_counters TAG FILE   stops the delayers and writes the measured counters.
#   ow_netns_delayers_alive TAG  whether every delayer still runs (a dead one fails closed).
#   ow_netns_ns TAG NODE, ow_netns_config TAG NODE VENDOR: a node's namespace, its DDS config.
# State: $OW_NETNS_RUN/TAG/{owner,plan,ports,delayers,dds/NODE/VENDOR.xml}. Lab names carry the index
# N claimed (mkdir, atomic) in $OW_NETNS_RUN, so parallel runs never share a name or subnet.

OW_ROOT="${OW_ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
OW_NETNS_RUN="${OW_NETNS_RUN:-/run/overwatch_netlab}"
OW_NETNS_CONFIGS="${OW_NETNS_CONFIGS:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../config/dds" && pwd)}"
OW_NETNS_TAG="" OW_NETNS_DIR=""

ow_netns_say() { echo "${OW_SELF:-netns}: $*" >&2; }

# ow_netns_tools: the overwatch_netlab tools on PATH (else from the colcon install at
# $OW_INSTALL, default install/); one line and 2 when they are not built.
ow_netns_tools() {
  command -v overwatch_netlab_plan >/dev/null 2>&1 && return 0
  local bin="${OW_INSTALL:-$OW_ROOT/install}/overwatch_netlab/bin"
  if [ -x "$bin/overwatch_netlab_plan" ]; then export PATH="$PATH:$bin"; return 0; fi
  ow_netns_say "--netns needs the overwatch_netlab tools (colcon build --packages-up-to overwatch_netlab)"
  return 2
}

# ow_netns_check: root and the tools; one line and 2 when something is missing.
ow_netns_check() {
  if [ "$(id -u)" -ne 0 ]; then ow_netns_say "--netns needs root (network namespaces)"; return 2; fi
  ow_netns_tools || return 2
  local t
  for t in ip iptables iptables-save tc overwatch_netlab_plan overwatch_netlab_delayer; do
    command -v "$t" >/dev/null 2>&1 || {
      ow_netns_say "--netns needs '$t' (deploy/install_deps.sh; colcon build overwatch_netlab)"
      return 2; }
  done
}

# Start time of PID (field 22 of /proc/PID/stat), to tell a live owner from a reused PID.
ow_netns_starttime() { sed 's/.*) //' "/proc/$1/stat" 2>/dev/null | cut -d' ' -f20; }

ow_netns_owner_alive() {
  local pid start
  read -r pid start <"$1/owner" 2>/dev/null || return 1
  [ "$pid" = "none" ] && return 0  # a lab made by hand lives until `netns.sh down`
  [ -n "$pid" ] && [ "$(ow_netns_starttime "$pid")" = "$start" ]
}

# Claims the first free lab index: its state dir (mkdir is atomic) and no namespace by its name.
ow_netns_claim() {
  local owner="$1" i
  mkdir -p "$OW_NETNS_RUN"
  for i in $(seq 0 255); do
    ip netns list 2>/dev/null | grep -q "^owlab$i-" && continue
    if mkdir "$OW_NETNS_RUN/owlab$i" 2>/dev/null; then
      if [ "$owner" = "none" ]; then echo "none" >"$OW_NETNS_RUN/owlab$i/owner"
      else echo "$owner $(ow_netns_starttime "$owner")" >"$OW_NETNS_RUN/owlab$i/owner"; fi
      echo "$i"
      return 0
    fi
  done
  ow_netns_say "no free lab index (256 labs live?)"
  return 1
}

ow_netns_ns() { awk -v n="$2" '$1 == "node" && $2 == n { print $3 }' "$OW_NETNS_RUN/$1/plan" 2>/dev/null; }
ow_netns_config() {
  local file="$OW_NETNS_RUN/$1/dds/$2/$3.xml"
  [ -f "$file" ] && echo "$file"
}

# ow_netns_render TEMPLATE SELF "PEER..." OUT: @SELF@ -> SELF; a line with @PEER@ once per peer.
ow_netns_render() {
  awk -v self="$2" -v peers="$3" '
    index($0, "@PEER@") { n = split(peers, p, " ")
                          for (i = 1; i <= n; i++) { l = $0; gsub(/@PEER@/, p[i], l); print l }
                          next }
    { gsub(/@SELF@/, self); print }' "$1" >"$4"
}

ow_netns_run() {  # a setup command (stdin passed on); on failure one line naming it
  local err
  err=$("$@" 2>&1 >/dev/null) || {
    ow_netns_say "lab setup failed: $*: $(echo "$err" | head -n 1)"
    return 1; }
}

# The base namespace's bridge and every robot's veth and address; no route out, no IPv6. One
# `ip -batch` per namespace (a busy host makes every command cost tens of milliseconds).
ow_netns_wire() {
  local dir="$1" base_ns base_addr kind name ns addr i=0 ports="" nss=()
  read -r _ _ base_ns base_addr < <(grep '^node base ' "$dir/plan")
  while read -r kind name ns addr; do [ "$kind" = node ] && nss+=("$ns"); done <"$dir/plan"
  printf 'netns add %s\n' "${nss[@]}" | ow_netns_run ip -batch - || return 1
  for ns in "${nss[@]}"; do
    ow_netns_run ip netns exec "$ns" sysctl -qw net.ipv6.conf.all.disable_ipv6=1 \
      net.ipv6.conf.default.disable_ipv6=1 net.bridge.bridge-nf-call-iptables=0 || return 1
  done
  # Bridged frames skip the base's iptables (bridge-nf-call-iptables=0 above): the impairment
  # is in the robots' namespaces.
  printf '%s\n' "link set lo up" "link add ow0 type bridge mcast_snooping 0 stp_state 0" \
    "addr add $base_addr/24 dev ow0" "link set ow0 up" | ow_netns_run ip -n "$base_ns" -batch - ||
    return 1
  while read -r kind name ns addr; do
    [ "$kind" = node ] && [ "$name" != base ] || continue
    printf '%s\n' "link set lo up" "link add ow0 type veth peer name vr$i netns $base_ns" \
      "addr add $addr/24 dev ow0" "link set ow0 up" | ow_netns_run ip -n "$ns" -batch - || return 1
    echo "$name vr$i" >>"$dir/ports"
    ports+="link set vr$i master ow0 up"$'\n'
    i=$((i + 1))
  done <"$dir/plan"
  printf '%s' "$ports" | ow_netns_run ip -n "$base_ns" -batch -
}

# Each node's DDS configs: the vendor templates with its own address and every lab address.
ow_netns_configs() {
  local dir="$1" peers kind name ns addr v
  peers=$(awk '$1 == "node" { printf "%s ", $4 }' "$dir/plan")
  while read -r kind name ns addr; do
    [ "$kind" = node ] || continue
    mkdir -p "$dir/dds/$name"
    for v in fastdds cyclonedds; do
      ow_netns_render "$OW_NETNS_CONFIGS/${v}_netns.xml" "$addr" "$peers" "$dir/dds/$name/$v.xml"
    done
  done <"$dir/plan"
}

# tbf for RATE_KBIT (wall) on DEV in NS: bursts of 10 ms (at least 2 full frames), a queue of
# 200 ms at the rate (at least 64 KiB); beyond it, tail drop.
ow_netns_rate() {
  local ns="$1" dev="$2" kbit="$3" burst limit
  burst=$((kbit * 1000 / 8 / 100)); [ "$burst" -lt 3028 ] && burst=3028
  limit=$((kbit * 1000 / 8 / 5)); [ "$limit" -lt 65536 ] && limit=65536
  ow_netns_run tc -n "$ns" qdisc add dev "$dev" root tbf rate "${kbit}kbit" burst "$burst" \
    limit "$limit"
}

# Starts the delayer of one link direction (queue 1 up, 2 down) in ROBOT's namespace.
ow_netns_start_delayer() {
  local dir="$1" log_dir="$2" robot="$3" way="$4" delay_us="$5" jitter_us="$6" order="$7"
  local seed="$8" queue=1 log="$log_dir/delayer_${robot}_${way}.log"
  [ "$way" = down ] && queue=2
  ip netns exec "$(ow_netns_ns "$OW_NETNS_TAG" "$robot")" overwatch_netlab_delayer \
    --queue "$queue" --delay-us "$delay_us" --jitter-us "$jitter_us" --order "$order" \
    --seed "$seed" >"$log" 2>&1 &
  echo "$! $robot $way $log" >>"$dir/delayers"
}

# Until every delayer printed "ready" (5 s); 1 and one line when one did not.
ow_netns_await_delayers() {
  local dir="$1" pid robot way log waited=0 pending
  [ -f "$dir/delayers" ] || return 0
  while :; do
    pending=0
    while read -r pid robot way log; do
      grep -q ready "$log" 2>/dev/null && continue
      if ! kill -0 "$pid" 2>/dev/null || [ "$waited" -ge 50 ]; then
        ow_netns_say "delayer for $robot $way did not start: $(head -n 1 "$log")"; return 1
      fi
      pending=1
    done <"$dir/delayers"
    [ "$pending" -eq 0 ] && return 0
    sleep 0.1; waited=$((waited + 1))  # polling the delayers' logs against a deadline
  done
}

# The rules of one link direction, for iptables-restore. Queue in mangle (no --queue-bypass:
# without its delayer the link drops everything, it fails closed), then in filter a counting
# rule and the loss: after the queue, so a lost packet is dropped when the delayer lets it go,
# never inside the sender's send() (docs/network.md, "Loss after the queue").
ow_netns_rules() {
  local table="$1" way="$2" loss="$3" delayer="$4" chain=INPUT iface=-i queue=2
  [ "$way" = up ] && chain=OUTPUT iface=-o queue=1
  if [ "$table" = mangle ]; then
    [ "$delayer" = 1 ] && echo "-A $chain $iface ow0 -j NFQUEUE --queue-num $queue"
    return 0
  fi
  echo "-A $chain $iface ow0"
  [ "$loss" != 0 ] && echo "-A $chain $iface ow0 -m statistic --mode random --probability $loss -j DROP"
  return 0
}

# Every link: delayers first (all at once), then per robot one iptables-restore, then rates.
ow_netns_impair_all() {
  local dir="$1" log_dir="$2" kind robot way delay_us jitter_us loss kbit order seed delayer
  local ns t rules base_ns port
  while read -r kind robot way delay_us jitter_us loss kbit order seed delayer; do
    [ "$kind" = link ] && [ "$delayer" = 1 ] || continue
    ow_netns_start_delayer "$dir" "$log_dir" "$robot" "$way" "$delay_us" "$jitter_us" "$order" "$seed"
  done <"$dir/plan"
  ow_netns_await_delayers "$dir" || return 1
  for robot in $(awk '$1 == "node" && $2 != "base" { print $2 }' "$dir/plan"); do
    rules=""
    for t in mangle filter; do
      rules+="*$t"$'\n'
      while read -r kind r way delay_us jitter_us loss kbit order seed delayer; do
        [ "$kind" = link ] && [ "$r" = "$robot" ] || continue
        rules+="$(ow_netns_rules "$t" "$way" "$loss" "$delayer")"$'\n'
      done <"$dir/plan"
      rules+="COMMIT"$'\n'
    done
    ns=$(ow_netns_ns "$OW_NETNS_TAG" "$robot")
    printf '%s' "$rules" | grep -v '^$' | ow_netns_run ip netns exec "$ns" iptables-restore -w || return 1
  done
  base_ns=$(ow_netns_ns "$OW_NETNS_TAG" base)
  while read -r kind robot way delay_us jitter_us loss kbit order seed delayer; do
    [ "$kind" = link ] && [ "$kbit" != 0 ] || continue
    if [ "$way" = up ]; then
      ow_netns_rate "$(ow_netns_ns "$OW_NETNS_TAG" "$robot")" ow0 "$kbit" || return 1
    else
      port=$(awk -v r="$robot" '$1 == r { print $2 }' "$dir/ports")
      ow_netns_rate "$base_ns" "$port" "$kbit" || return 1
    fi
  done <"$dir/plan"
}

ow_netns_up() {
  local owner="$1" log_dir="$2" index dir rc=0
  shift 2
  OW_NETNS_TAG="" OW_NETNS_DIR=""
  ow_netns_check || return $?
  ow_netns_gc
  index=$(ow_netns_claim "$owner") || return 1
  OW_NETNS_TAG="owlab$index" OW_NETNS_DIR="$OW_NETNS_RUN/owlab$index"
  dir="$OW_NETNS_DIR"
  log_dir="${log_dir:-$dir}"
  mkdir -p "$log_dir"
  overwatch_netlab_plan --index "$index" "$@" >"$dir/plan" 2>"$dir/plan.err" || rc=$?
  if [ "$rc" -ne 0 ]; then
    ow_netns_say "$(sed 's/^overwatch_netlab_plan: //' "$dir/plan.err" | head -n 1)"
    ow_netns_down "$OW_NETNS_TAG"
    return 2
  fi
  if ! ow_netns_wire "$dir" || ! ow_netns_configs "$dir" || ! ow_netns_impair_all "$dir" "$log_dir"
  then
    ow_netns_down "$OW_NETNS_TAG"
    return 1
  fi
}

# Whether PID is (still) a delayer: never signal a PID that was reused since.
ow_netns_is_delayer() {
  [ "$(cat "/proc/$1/comm" 2>/dev/null)" = "overwatch_netla" ] &&
    [ "$(sed 's/.*) //' "/proc/$1/stat" 2>/dev/null | cut -d' ' -f1)" != Z ]
}

# Stops the lab's delayers (SIGTERM, they print their counters; 3 s, then SIGKILL) and moves
# their list to delayers.stopped (logs are found there), so that no PID is signalled twice.
ow_netns_stop_delayers() {
  local dir="$OW_NETNS_RUN/$1" pid rest waited=0 any
  [ -f "$dir/delayers" ] || return 0
  while read -r pid rest; do
    if ow_netns_is_delayer "$pid"; then kill -TERM "$pid" 2>/dev/null || true; fi
  done <"$dir/delayers"
  while [ "$waited" -lt 30 ]; do
    any=0
    while read -r pid rest; do ow_netns_is_delayer "$pid" && any=1; done <"$dir/delayers"
    [ "$any" -eq 0 ] && break
    sleep 0.1; waited=$((waited + 1))  # polling PIDs against a deadline
  done
  while read -r pid rest; do
    if ow_netns_is_delayer "$pid"; then kill -KILL "$pid" 2>/dev/null || true; fi
    wait "$pid" 2>/dev/null || true  # reaps it when it is this shell's child
  done <"$dir/delayers"
  mv "$dir/delayers" "$dir/delayers.stopped"
}

# ow_netns_delayers_alive TAG: 0 when every delayer of the lab runs; else 1, printing
# "ROBOT DIRECTION (log: FILE)" of the first dead one.
ow_netns_delayers_alive() {
  local pid robot way log
  [ -f "$OW_NETNS_RUN/$1/delayers" ] || return 0
  while read -r pid robot way log; do
    ow_netns_is_delayer "$pid" || { echo "$robot $way (log: $log)"; return 1; }
  done <"$OW_NETNS_RUN/$1/delayers"
}

# ow_netns_counters TAG FILE: "ROBOT up|down packets=N dropped=N [delayed=N max_held=N
# queue_dropped=N]" per link direction (docs/network.md). Stops the delayers first.
ow_netns_counters() {
  local tag="$1" out="$2" dir="$OW_NETNS_RUN/$1" kind robot way rest ns chain rules pkts drop
  ow_netns_stop_delayers "$tag"
  : >"$out"
  while read -r kind robot way rest; do
    [ "$kind" = link ] || continue
    ns=$(ow_netns_ns "$tag" "$robot")
    if [ "$way" = up ]; then chain="-A OUTPUT -o ow0"; else chain="-A INPUT -i ow0"; fi
    rules=$(ip netns exec "$ns" iptables-save -c -t filter 2>/dev/null)
    pkts=$(echo "$rules" | awk -v c="$chain" 'index($0, c) && $0 !~ / -j / { gsub(/[\[\]]/, ""); split($1, n, ":"); print n[1] }')
    drop=$(echo "$rules" | awk -v c="$chain" 'index($0, c) && / -j DROP/ { gsub(/[\[\]]/, ""); split($1, n, ":"); print n[1] }')
    local line="$robot $way packets=${pkts:-0} dropped=${drop:-0}" log
    # No delayers.stopped when no link has a delay or jitter: no delayer ran (and awk on a
    # missing file fails, which set -e callers would take for a failed run).
    log=""
    if [ -f "$dir/delayers.stopped" ]; then
      log=$(awk -v r="$robot" -v w="$way" '$2 == r && $3 == w { print $4 }' "$dir/delayers.stopped")
    fi
    if [ -n "$log" ] && grep -q stopped "$log" 2>/dev/null; then
      local stats q u
      stats=$(grep stopped "$log" | tail -n 1)
      q=$(echo "$stats" | grep -o 'queue_dropped=-\?[0-9]*' | cut -d= -f2)
      u=$(echo "$stats" | grep -o 'user_dropped=-\?[0-9]*' | cut -d= -f2)
      line+=" $(echo "$stats" | grep -o 'delayed=[0-9]* max_held=[0-9]*')"
      [ "${q:--1}" -ge 0 ] && [ "${u:--1}" -ge 0 ] && line+=" queue_dropped=$((q + u))"
    fi
    echo "$line" >>"$out"
  done <"$dir/plan"
}

ow_netns_down() {
  local tag="$1" dir="$OW_NETNS_RUN/$1" ns pids
  [ -n "$tag" ] || return 0
  ow_netns_stop_delayers "$tag"
  for ns in $(ip netns list 2>/dev/null | awk -v p="$tag-" 'index($1, p) == 1 { print $1 }'); do
    # Anything still inside was started into the lab by this run: stop it by PID.
    pids=$(ip netns pids "$ns" 2>/dev/null | tr '\n' ' ')
    if [ -n "$pids" ]; then
      ow_netns_say "lab $tag: stopping processes left in $ns: $pids"
      # shellcheck disable=SC2086
      kill -TERM $pids 2>/dev/null || true
      sleep 1  # their grace period before SIGKILL
      # shellcheck disable=SC2086
      kill -KILL $pids 2>/dev/null || true
    fi
    ip netns del "$ns" 2>/dev/null || true
  done
  rm -rf "$dir"
}

ow_netns_gc() {
  local d
  for d in "$OW_NETNS_RUN"/owlab*; do
    [ -d "$d" ] || continue
    if [ -f "$d/owner" ]; then
      ow_netns_owner_alive "$d" && continue
    elif [ -z "$(find "$d" -maxdepth 0 -mmin +1 2>/dev/null)" ]; then
      continue  # being claimed right now
    fi
    ow_netns_say "removing lab $(basename "$d") (its owner is gone)"
    ow_netns_down "$(basename "$d")"
  done
  # Namespaces of a lab whose state is gone (state is made before, removed after them).
  local tag
  for tag in $(ip netns list 2>/dev/null | grep -oE '^owlab[0-9]+-' | sort -u | tr -d -); do
    [ -d "$OW_NETNS_RUN/$tag" ] && continue
    ow_netns_say "removing the namespaces of lab $tag (no state left)"
    ow_netns_down "$tag"
  done
}
