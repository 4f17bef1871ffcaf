#!/usr/bin/env bash
# Runs every libFuzzer harness of a fuzz build (cmake -DASCAT_FUZZ=ON, see
# `make fuzz`) for SECONDS each, one after the other on one core, each on a
# fresh copy of its seed corpus (the committed corpus never grows), and
# prints per harness: executions, time, corpus size (files, bytes) and
# findings.  Findings (crash-*, leak-*, timeout-*, oom-* inputs) are kept in
# BUILD/fuzz-run/<harness>/findings/; reproduce one with
#   BUILD/tests/fuzz/fuzz_<harness> BUILD/fuzz-run/<harness>/findings/crash-...
# Exit status 1 when any harness has a finding, 2 for bad usage.
#
#   tests/fuzz/run-fuzzers.sh BUILD SECONDS [HARNESS...]
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 BUILD SECONDS [HARNESS...]" >&2
  exit 2
fi
build=$1
seconds=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
harnesses=("$@")
if [ ${#harnesses[@]} -eq 0 ]; then harnesses=(rational certificate start_file config); fi
case "$seconds" in ''|*[!0-9]*) echo "$0: SECONDS must be a whole number, not '$seconds'" >&2; exit 2 ;; esac

# Per harness: the longest input worth trying (the harnesses reject longer
# ones themselves, these only stop libFuzzer from generating them).
max_len() {
  case "$1" in
    rational) echo 4096 ;;
    certificate) echo 65536 ;;
    *) echo 16384 ;;
  esac
}

status=0
summary=()
for h in "${harnesses[@]}"; do
  bin=$build/tests/fuzz/fuzz_$h
  seeds=$here/corpus/$h
  if [ ! -x "$bin" ]; then echo "$0: no harness $bin (build target fuzz_harnesses)" >&2; exit 2; fi
  if [ ! -d "$seeds" ]; then echo "$0: no seed corpus $seeds" >&2; exit 2; fi
  run=$build/fuzz-run/$h
  rm -rf "$run"
  mkdir -p "$run/corpus" "$run/findings"
  cp "$seeds"/* "$run/corpus/"
  dict=()
  if [ -f "$here/$h.dict" ]; then dict=(-dict="$here/$h.dict"); fi
  echo "== fuzz_$h: ${seconds}s on a copy of $(ls "$seeds" | wc -l) seed inputs (log: $run/log)"
  set +e
  "$bin" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -max_len="$(max_len "$h")" \
    -print_final_stats=1 -artifact_prefix="$run/findings/" "${dict[@]}" "$run/corpus" >"$run/log" 2>&1
  rc=$?
  set -e
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$run/log" | tail -1)
  took=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$run/log" | tail -1)
  files=$(find "$run/corpus" -type f | wc -l)
  bytes=$(du -sb "$run/corpus" | cut -f1)
  found=$(find "$run/findings" -type f | wc -l)
  line="fuzz_$h: ${execs:-?} executions in ${took:-?} s, corpus $files files / $bytes bytes, findings $found"
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    status=1
    line="$line (exit $rc; see $run/log)"
    grep -m1 -E '^==[0-9]+==ERROR|runtime error|deadly signal|uncaught exception|property failed|Test unit written|SUMMARY' \
      "$run/log" | sed 's/^/    /' || true
    find "$run/findings" -type f | sed 's/^/    finding: /'
  fi
  echo "$line"
  summary+=("$line")
done
echo "== fuzz summary (${seconds}s per harness)"
printf '%s\n' "${summary[@]}"
exit $status
