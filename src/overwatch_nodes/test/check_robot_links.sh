#!/usr/bin/env bash
# check_robot_links.sh [--expect-sim] EXE LINK_TXT
# Issue 9 section 3: a robot's executable links neither overwatch_sim nor overwatch_mission.
# Looks at what was really linked, three ways: the link command CMake generated (LINK_TXT, its
# CMakeFiles/<target>.dir/link.txt), the executable's own defined symbols (code of namespaces
# overwatch::sim or overwatch::mission compiled in, e.g. from a static library or an inline
# header), and its shared libraries (ldd).
# Exit 0 when none is found, 1 (listing what was found) otherwise, 2 on bad arguments.
# --expect-sim inverts it (exit 0 only when something is found): proves the check can fail.
set -euo pipefail
expect=0
if [ "${1:-}" = --expect-sim ]; then expect=1; shift; fi
exe="${1:-}" link="${2:-}"
[ -x "$exe" ] || { echo "check_robot_links: '$exe': no such executable" >&2; exit 2; }
[ -f "$link" ] || { echo "check_robot_links: '$link': no such link command file" >&2; exit 2; }

found=$(
  grep -Eo '[^ ]*overwatch_(sim|mission)[^ /]*\.(a|so)[^ ]*' "$link" | sed 's/^/link line: /' || true
  nm -C --defined-only "$exe" | grep -E ' overwatch::(sim|mission)::' | head -n 5 |
    sed 's/^/symbol: /' || true
  ldd "$exe" | grep -E 'overwatch_(sim|mission)' | sed 's/^/shared library: /' || true
)
name=$(basename "$exe")
if [ "$expect" -eq 1 ]; then
  [ -n "$found" ] || { echo "check_robot_links: expected $name to link the simulator, found nothing" >&2; exit 1; }
  echo "check_robot_links: $name links the simulator, as expected:"; echo "$found"; exit 0
fi
if [ -n "$found" ]; then
  echo "check_robot_links: $name links overwatch_sim or overwatch_mission:" >&2
  echo "$found" >&2
  exit 1
fi
echo "check_robot_links: $name links neither overwatch_sim nor overwatch_mission"
