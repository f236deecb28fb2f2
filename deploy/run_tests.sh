#!/usr/bin/env bash
# Installs the Debian packages, builds every package, runs every test (the Release build; then
# the ASan+UBSan build of overwatch_core and the replay of the fuzz corpora in the clang
# libFuzzer+ASan+UBSan build of overwatch_fuzz, both built while the Release tests run), and
# ends with "N passed, N failed".
# Exit code: 0 only when every test passed.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
bash "$OW_ROOT/deploy/install_deps.sh"
overwatch_build

status=0

# build_variant NAME SELECTOR PACKAGE CMAKE_ARGS...: builds PACKAGE (SELECTOR is --packages-up-to
# or --packages-select) into build-NAME/install-NAME, over the Release install sourced above.
# Returns non-zero on failure, after printing the build's last lines.
# test_variant NAME PACKAGE: runs PACKAGE's tests in that build; returns non-zero on a failure.
# Logs: /tmp/overwatch_NAME_build.log and /tmp/overwatch_NAME_test.log; colcon's own under
# log-variants/ (not log/: the Release tests write there at the same time).
build_variant() {
  local name=$1 selector=$2 package=$3; shift 3
  colcon --log-base log-variants build --base-paths src --build-base "build-$name" --install-base "install-$name" \
    "$selector" "$package" --cmake-args "$@" \
    >"/tmp/overwatch_${name}_build.log" 2>&1 || { tail -n 40 "/tmp/overwatch_${name}_build.log"; return 1; }
}
test_variant() {
  local name=$1 package=$2
  colcon --log-base log-variants test --base-paths src --build-base "build-$name" --install-base "install-$name" \
    --packages-select "$package" --return-code-on-test-failure --ctest-args -j2 \
    >"/tmp/overwatch_${name}_test.log" 2>&1
}
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1  # only the sanitized builds read them

# The sanitizer and fuzz builds take about 6 minutes of CPU. They run in the background at the
# lowest CPU priority while the Release tests run: those spend most of their wall time in DDS
# missions paced at a real-time factor, which leave a core mostly idle, and a nice-19 build
# only takes what the tests leave (CFS weight 15 against 1024).
echo "== sanitizer (ASan+UBSan, overwatch_core) and fuzz (clang, overwatch_fuzz) builds, in the background at nice 19"
(
  renice -n 19 -p "$BASHPID" >/dev/null
  rc=0
  # overwatch_core alone, over the Release util, log and robot libraries (as the fuzz build
  # is): only its tests run here, and instrumented code checks every access it makes.
  build_variant asan --packages-select overwatch_core \
    -DOVERWATCH_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug -DOVERWATCH_BUILD_BENCHMARKS=OFF || rc=1
  build_variant fuzz --packages-select overwatch_fuzz \
    -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 || rc=1
  exit "$rc"
) &
variants_pid=$!

# Two lanes at once, each running up to two tests (ctest -j2), as one colcon test with its two
# workers did, but without its package order: tests need every package built, not their
# dependencies tested first, and in that order overwatch_nodes' DDS missions (the longest
# package, ~8 min) could only start after overwatch_core's and overwatch_dds' tests.
# Lane 1: overwatch_nodes, then overwatch_cli (its recorded launch_sim mission counts messages
# per sim second, so it runs after the nodes' missions, not beside them, as before). Lane 2:
# every other package, one after another (about 5 min).
echo "== colcon test (Release): overwatch_nodes, overwatch_cli || every other package"
(
  rc=0
  for package in overwatch_nodes overwatch_cli; do
    colcon --log-base "log/test-$package" test --base-paths src tests --packages-select "$package" \
      --return-code-on-test-failure --ctest-args -j2 >"/tmp/overwatch_test_$package.log" 2>&1 || rc=1
  done
  exit "$rc"
) &
lane1_pid=$!
colcon test --base-paths src tests --packages-skip overwatch_nodes overwatch_cli --executor sequential \
  --return-code-on-test-failure --ctest-args -j2 >/tmp/overwatch_test.log 2>&1 || status=1
wait "$lane1_pid" || status=1

echo "== waiting for the sanitizer and fuzz builds"
wait "$variants_pid" || status=1
echo "== sanitizer tests (overwatch_core)"
test_variant asan overwatch_core || status=1
echo "== fuzz corpus replay (overwatch_fuzz)"
test_variant fuzz overwatch_fuzz || status=1

summarize() {
  colcon test-result --test-result-base "$1" --all 2>/dev/null | grep -E '^Summary:' || true
}
total=0; failed=0
for base in build build-asan build-fuzz; do
  line=$(summarize "$base")
  echo "$base: ${line:-no results}"
  # --verbose names each failed test and the end of its output, so a CI log says what failed.
  colcon test-result --test-result-base "$base" --verbose 2>/dev/null | grep -vE '^Summary:' \
    | head -n 120 || true
  if [[ $line =~ Summary:\ ([0-9]+)\ tests,\ ([0-9]+)\ errors?,\ ([0-9]+)\ failures?,\ ([0-9]+)\ skipped ]]; then
    total=$((total + BASH_REMATCH[1] - BASH_REMATCH[4]))
    failed=$((failed + BASH_REMATCH[2] + BASH_REMATCH[3]))
  else
    status=1
  fi
done
if [ "$status" -ne 0 ] && [ "$failed" -eq 0 ]; then
  echo "a build or test step failed outside the counted tests; see /tmp/overwatch_*.log"
  failed=1
fi
echo "$((total - failed)) passed, ${failed} failed"
[ "$status" -eq 0 ] && [ "$failed" -eq 0 ]
