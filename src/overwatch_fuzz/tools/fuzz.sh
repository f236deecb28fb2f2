#!/bin/sh
# Fuzzes one target for a while and merges what it found into the committed corpus
# (docs/fuzzing.md). Usage: fuzz.sh TARGET SECONDS [BUILD_DIR]
#   BUILD_DIR: where <TARGET>_fuzz and <TARGET>_fuzz.args are (default build-fuzz/overwatch_fuzz).
# Works in BUILD_DIR/runs/TARGET/: corpus/ (the committed corpus plus the seeds of
# make_seeds.py, then what the run adds), artifacts/ (crash-*, leak-*, timeout-*, oom-*), log.
# At the end the committed corpus src/overwatch_fuzz/corpus/TARGET is replaced by the minimal
# subset (-merge=1) of the run's corpus that keeps its coverage. Runs at nice 10, one job.
set -eu
target=$1
seconds=$2
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../../.." && pwd)
build=${3:-$root/build-fuzz/overwatch_fuzz}
exe=$build/${target}_fuzz
args=$(cat "$build/${target}_fuzz.args")
run=$build/runs/$target
committed=$root/src/overwatch_fuzz/corpus/$target
# Artifacts of an earlier run are kept beside, not mixed with this run's.
[ -d "$run/artifacts" ] && [ -n "$(ls "$run/artifacts")" ] && mv "$run/artifacts" "$run/artifacts.$(date +%s)"
mkdir -p "$run/corpus" "$run/artifacts" "$committed"
python3 "$here/make_seeds.py" "$run/seeds"
[ -d "$run/seeds/$target" ] && cp -n "$run/seeds/$target"/* "$run/corpus/" 2>/dev/null || true
[ "$target" = mcap_reader ] && "$build/mcap_seeds" "$run/corpus" >/dev/null
[ "$target" = dds_wire ] && "$build/dds_seeds" "$run/corpus" >/dev/null
cp -n "$committed"/* "$run/corpus/" 2>/dev/null || true
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# shellcheck disable=SC2086
nice -n 10 "$exe" $args -max_total_time="$seconds" -print_final_stats=1 \
  -artifact_prefix="$run/artifacts/" "$run/corpus" >"$run/log" 2>&1 || status=$?
echo "$target: fuzzing exit ${status:-0}; log $run/log; artifacts:" $(ls "$run/artifacts")
rm -rf "$run/merged" && mkdir -p "$run/merged"
# shellcheck disable=SC2086
nice -n 10 "$exe" $args -merge=1 "$run/merged" "$run/corpus" >"$run/merge.log" 2>&1
rm -rf "$committed" && mkdir -p "$committed" && cp "$run/merged"/* "$committed/" 2>/dev/null || true
echo "$target: corpus $(ls "$committed" | wc -l) files, $(cat "$committed"/* 2>/dev/null | wc -c) bytes"
grep -E "^(stat::|#[0-9]+ +DONE)" "$run/log" | tr '\n' ' '; echo
