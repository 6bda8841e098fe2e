#!/usr/bin/env bash
# Runs every built fuzz target for a bounded time: `fuzz/run.sh BUILD_DIR SECONDS JOBS`.
# Each target starts from the seed corpus committed in fuzz/corpus/<name> (read only) and keeps
# what it finds in BUILD_DIR/corpus/<name>; a crash is saved as BUILD_DIR/crashes/<name>-*
# and makes the run fail. Prints one summary line per target (runs, executions, new corpus).
set -uo pipefail
build=${1:-build-fuzz}
seconds=${2:-60}
jobs=${3:-2}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$build/crashes" "$build/logs"

targets=()
for src in "$here"/fuzz_*.cpp; do
  name=$(basename "$src" .cpp)
  if [ -x "$build/$name" ]; then targets+=("$name"); else echo "$name: not built (its reader is not in this tree)"; fi
done

run_one() {
  local name=$1 short=${1#fuzz_}
  mkdir -p "$build/corpus/$short"
  UBSAN_OPTIONS=print_stacktrace=1 "$build/$name" "$build/corpus/$short" "$here/corpus/$short" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix="$build/crashes/$short-" \
    >"$build/logs/$name.log" 2>&1
  local rc=$?
  local execs
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$build/logs/$name.log" | grep -o '[0-9]*$' | tail -1)
  local corpus
  corpus=$(ls "$build/corpus/$short" | wc -l)
  if [ $rc -eq 0 ]; then
    echo "$name: ${seconds} s, ${execs:-?} executions, corpus $corpus inputs, no crash"
  else
    echo "$name: FAILED (exit $rc) after ${execs:-?} executions; input in $build/crashes/, log $build/logs/$name.log"
    grep -m 5 -E 'ERROR|SUMMARY|runtime error|deadly signal' "$build/logs/$name.log"
  fi
  return $rc
}
export -f run_one
export build seconds here

printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}'
