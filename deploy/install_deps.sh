#!/usr/bin/env bash
# Installs every Debian package overwatch needs to build, test and run.
# Idempotent: packages already present are skipped by apt-get; the package
# index is refreshed only when something is missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake git pkg-config
  colcon python3-colcon-cmake python3-colcon-test-result python3-colcon-defaults
  python3-colcon-metadata python3-colcon-package-selection python3-colcon-parallel-executor
  python3-colcon-output python3-colcon-library-path
  python3-colcon-recursive-crawl python3-colcon-pkg-config python3-colcon-ros python3-colcon-bash
  python3-colcon-package-information
  libopencv-dev
  libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev libspdlog-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  fastddsgen libfastrtps-dev libfastcdr-dev fastdds-tools
  cyclonedds-dev cyclonedds-tools
  iproute2 procps psmisc
  zlib1g-dev libzstd-dev liblz4-dev
  openssl libssl-dev
  iptables libnetfilter-queue-dev
  clang-14 libclang-rt-14-dev
  python3 python3-yaml python3-matplotlib
)
# node and npm run the MCAP interop test (npm's @mcap/core, pinned). Some images ship a
# nodejs that bundles npm; Debian's npm package would conflict with it, so npm (and Debian's
# nodejs with it) is installed only when no npm is on PATH.
if ! command -v npm >/dev/null 2>&1; then PACKAGES+=(nodejs npm); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install_deps: done"
