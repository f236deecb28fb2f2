# Sourced by the deploy scripts: paths and the build step they share.
# Contract: after `overwatch_build`, the workspace at $OW_ROOT has build/ and install/ and the
# install's setup is sourced into the calling shell.
OW_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export MAKEFLAGS="${MAKEFLAGS:--j$(nproc)}"

overwatch_build() {
  cd "$OW_ROOT"
  echo "== colcon build (log: log/latest_build)"
  colcon build --base-paths src tests \
    "$@" >/tmp/overwatch_build.log 2>&1 || { tail -n 60 /tmp/overwatch_build.log; return 1; }
  tail -n 3 /tmp/overwatch_build.log
  # local_setup.sh is POSIX sh and always generated (setup.bash needs colcon-bash).
  # shellcheck disable=SC1091
  set +u; . "$OW_ROOT/install/local_setup.sh"; set -u
}
