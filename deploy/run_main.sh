#!/usr/bin/env bash
# The main job on its embedded default: installs the Debian packages, builds, and runs the
# two-robot bounding-overwatch mission on the `lab` arena, everything on this machine.
# Extra arguments are passed to `overwatch mission` (e.g. --seed 7 --realtime).
# Output: out/lab/report.json and the pictures in out/lab/.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
bash "$OW_ROOT/deploy/install_deps.sh"
overwatch_build --packages-up-to overwatch_mission
out="$OW_ROOT/out/lab"
mkdir -p "$out"
exec overwatch mission --arena "$OW_ROOT/config/arenas/lab.yaml" --seed 1 \
  --report "$out/report.json" --out-dir "$out" "$@"
