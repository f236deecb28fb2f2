#!/usr/bin/env bash
# The main job on its embedded default: installs the Debian packages, builds, and runs the
# two-robot bounding-overwatch mission on the `lab` arena as a DDS deployment on this machine
# (deploy/launch_sim.sh: the simulated world, each robot's bridge and behavior, the map server,
# as separate processes; DDS confined to loopback).
# Extra arguments are passed to launch_sim.sh (e.g. --seed 7 --vendor r4=fastdds,r5=cyclonedds
# --rtf 2). Output: out/lab/report.json, out/lab/arena.png (tracks), out/lab/map.png (map).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
bash "$OW_ROOT/deploy/install_deps.sh"
overwatch_build --packages-up-to overwatch_nodes overwatch_report overwatch_netlab
exec bash "$OW_ROOT/deploy/launch_sim.sh" "$@"
