#!/usr/bin/env bash
# Fuzzes every parser of outside input (fuzz/entry_points.hpp) with libFuzzer + ASan + UBSan (preset fuzz,
# clang 14), each for a bounded number of inputs, and prints per fuzzer: inputs run, crashes, hangs, leaks.
#   scripts/fuzz.sh [--runs N] [--max-time S] [--jobs J] [TARGET...]
# Defaults: 100000 inputs per fuzzer (FUZZ_RUNS), at most 60 s each (FUZZ_MAX_TIME), 2 fuzzers at once
# (FUZZ_JOBS). An input that runs longer than 1 s is a hang; more than 2 GB of memory is a crash. Seeds:
# the shipped configs (configs/) and fuzz/seeds/<target>/; the kept crash inputs fuzz/regressions/<target>/
# are replayed first. Exit 1 when any fuzzer finds a crash, hang or leak (its log is printed and the input
# kept in fuzz/regressions/<target>/); a fuzzer stopped by the time bound before FUZZ_RUNS inputs is
# reported as time-bounded, and fails too only with FUZZ_STRICT_RUNS=1.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${FUZZ_RUNS:-100000}
max_time=${FUZZ_MAX_TIME:-60}
jobs=${FUZZ_JOBS:-2}
strict_runs=${FUZZ_STRICT_RUNS:-0}
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --max-time) max_time=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) targets+=("$1"); shift ;;
  esac
done
[ ${#targets[@]} -gt 0 ] || targets=(json_text problem_spec optimizer_spec option_values case_config bridge_config
                                     vehicle_config campaign study_config points_csv point_objective ert_csv
                                     coco_folder ioh_folder manifest load_spec)

scripts/install-deps.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j2
# llvm-symbolizer (package llvm-14) names functions and lines in the sanitizers' reports.
export PATH="/usr/lib/llvm-14/bin:$PATH"

# The folder readers' and the manifest's scratch files (fuzz/data_entry_points.cpp: under $TMPDIR) go to
# memory when the machine has /dev/shm: thousands of small writes, renames and fsyncs a second.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Seed corpus of a target: its own seeds, plus the shipped configs of its kind.
seed_corpus() {
  local t=$1 dir=$work/corpus/$1
  mkdir -p "$dir"
  [ -d "fuzz/seeds/$t" ] && cp fuzz/seeds/"$t"/* "$dir"/ 2>/dev/null || true
  [ -d "fuzz/regressions/$t" ] && cp fuzz/regressions/"$t"/* "$dir"/ 2>/dev/null || true
  case $t in
    json_text) for f in configs/*/*.json; do cp "$f" "$dir/$(basename "$(dirname "$f")")-$(basename "$f")"; done ;;
    case_config) cp configs/cases/*.json "$dir"/ ;;
    bridge_config) cp configs/bridges/*.json "$dir"/ ;;
    vehicle_config) cp configs/vehicles/*.json "$dir"/ ;;
    campaign) cp configs/campaigns/*.json "$dir"/ ;;
    study_config) cp configs/studies/*.json "$dir"/ ;;
  esac
  echo "$dir"
}

# Runs one fuzzer; writes its verdict line to $work/verdict/<t>.
fuzz_one() {
  local t=$1 bin=build-fuzz/bin/fuzz_$1 log=$work/log/$1.txt corpus
  corpus=$(seed_corpus "$t")
  mkdir -p "$work/artifacts/$t"
  local rc=0
  if [ -d "fuzz/regressions/$t" ] && ls fuzz/regressions/"$t"/* >/dev/null 2>&1; then
    "$bin" fuzz/regressions/"$t"/* >"$log.replay" 2>&1 || rc=$?
    if [ $rc -ne 0 ]; then
      echo "fuzz_$t: FAILED replaying fuzz/regressions/$t (exit $rc)" >"$work/verdict/$t"
      cat "$log.replay" >>"$work/verdict/$t"
      return
    fi
  fi
  local t0
  t0=$(date +%s)
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$bin" -runs="$runs" -max_total_time="$max_time" -timeout=1 -rss_limit_mb=2048 -max_len=4096 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/$t/" "$corpus" >"$log" 2>&1 || rc=$?
  local done crashes=0 hangs=0 leaks=0 seconds=$(( $(date +%s) - t0 ))
  done=$(grep -a 'stat::number_of_executed_units' "$log" | awk '{print $2}' | tail -1)
  done=${done:-0}
  grep -aq 'ERROR: libFuzzer: timeout' "$log" && hangs=1
  grep -aq 'ERROR: LeakSanitizer' "$log" && leaks=1
  if [ $rc -ne 0 ] && [ $hangs -eq 0 ] && [ $leaks -eq 0 ]; then crashes=1; fi
  local verdict="fuzz_$t: $done inputs in $seconds s, $crashes crashes, $hangs hangs > 1 s, $leaks leaks"
  if [ $rc -eq 0 ] && [ "$done" -lt "$runs" ]; then
    # The time bound ended it first: reported, and a failure only with FUZZ_STRICT_RUNS=1.
    verdict="$verdict (time-bounded: $max_time s before $runs inputs)"
    [ "$strict_runs" = 1 ] && verdict="$verdict: FAILED"
  fi
  if [ $rc -ne 0 ]; then
    {
      echo "$verdict: FAILED"
      tail -40 "$log"
      for a in "$work/artifacts/$t"/*; do
        [ -f "$a" ] || continue
        mkdir -p "fuzz/regressions/$t"
        cp "$a" "fuzz/regressions/$t/"
        echo "kept the input as fuzz/regressions/$t/$(basename "$a")"
      done
    } >"$work/verdict/$t"
  else
    echo "$verdict" >"$work/verdict/$t"
  fi
}

mkdir -p "$work/log" "$work/verdict"
start=$(date +%s)
running=0
for t in "${targets[@]}"; do
  [ -x "build-fuzz/bin/fuzz_$t" ] || { echo "scripts/fuzz.sh: no fuzzer '$t' (build-fuzz/bin/fuzz_$t)"; exit 1; }
  fuzz_one "$t" &
  running=$((running + 1))
  if [ $running -ge "$jobs" ]; then wait -n || true; running=$((running - 1)); fi
done
wait
failed=0
for t in "${targets[@]}"; do
  cat "$work/verdict/$t"
  grep -q FAILED "$work/verdict/$t" && failed=1
done
echo "scripts/fuzz.sh: ${#targets[@]} fuzzers, $(( $(date +%s) - start )) s"
exit $failed
