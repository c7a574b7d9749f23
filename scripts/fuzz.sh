#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz/ (clang-14, ASan + UBSan, in build/fuzz) and runs each
# for a bounded time or a fixed number of executions (tests/fuzz/README.md). Exits non-zero when any
# target crashes, leaks, times out or runs out of memory.
#   scripts/fuzz.sh [SECONDS] [TARGET…]        # SECONDS per target, default 60
#   scripts/fuzz.sh --runs N [SECONDS] [TARGET…] # N executions per target (the long local run), at most
#                                               # SECONDS each if given
# TARGETs are names such as fuzz_scene (default: all). The seed corpora in tests/fuzz/corpus/ are
# copied to a temporary working corpus, so the tracked files are never rewritten; crashing inputs
# are kept in build/fuzz/artifacts/<target>/, the logs in build/fuzz/logs/. Prints the build's and
# the runs' times at the end (stderr).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
source "$root/scripts/phases.sh"
dir="${CRPLAN_FUZZ_BUILD_DIR:-$root/build/fuzz}"

limit=(-max_total_time=60)
if [ "${1:-}" = "--runs" ]; then
  limit=(-runs="${2:?--runs needs a number}")
  shift 2
  if [[ "${1:-}" =~ ^[0-9]+$ ]]; then
    limit+=(-max_total_time="$1")
    shift
  fi
elif [[ "${1:-}" =~ ^[0-9]+$ ]]; then
  limit=(-max_total_time="$1")
  shift
fi

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for source in "$root"/tests/fuzz/fuzz_*.cpp; do
    targets+=("$(basename "$source" .cpp)")
  done
fi

phase "build the fuzzers"
CC=clang-14 CXX=clang++-14 cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCRPLAN_BUILD_FUZZERS=ON \
  -DCRPLAN_BUILD_TESTS=OFF -DCRPLAN_BUILD_BENCHMARKS=OFF -DCRPLAN_BUILD_PYTHON=OFF >/dev/null
cmake --build "$dir" -j"$(nproc)" --target "${targets[@]}" >/dev/null

# Libraries' process-lifetime allocations are suppressed as in the sanitizer test run.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export LSAN_OPTIONS="suppressions=$root/tests/lsan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

phase "run the fuzzers"
work="$(mktemp -d)"
trap 'status=$?; rm -rf "$work"; (exit "$status"); phase_report' EXIT
mkdir -p "$dir/logs"
failed=0
printf '%-26s %12s %9s %9s %8s\n' target executions seconds exec/s crashes
for target in "${targets[@]}"; do
  name="${target#fuzz_}"
  corpus="$work/$name"
  mkdir -p "$corpus" "$dir/artifacts/$target"
  cp -r "$root/tests/fuzz/corpus/$name/." "$corpus/"
  options=()
  case "$name" in
    scene | robot | benchmark_config | teleop_mapping) options=(-dict="$root/tests/fuzz/yaml.dict") ;;
    path_file | run_journal) options=(-dict="$root/tests/fuzz/json.dict") ;;
    # Assimp leaks on almost every malformed STL (tests/lsan.supp); a leak check after each such
    # input would cut the target to a few dozen inputs a second.
    mesh) options=(-detect_leaks=0) ;;
  esac
  log="$dir/logs/$target.log"
  start="$(date +%s.%N)"
  status=0
  "$dir/tests/fuzz/$target" "${limit[@]}" "${options[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$dir/artifacts/$target/" "$corpus" >"$log" 2>&1 || status=$?
  seconds="$(awk -v start="$start" -v end="$(date +%s.%N)" 'BEGIN { print end - start }')"
  executions="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  crashes=0
  if [ "$status" -ne 0 ]; then
    crashes=1 # libFuzzer stops at the first crash, leak or timeout
    failed=1
  fi
  printf '%-26s %12s %9.1f %9.0f %8s\n' "$target" "${executions:-?}" "$seconds" \
    "$(awk -v n="${executions:-0}" -v s="$seconds" 'BEGIN { print n / s }')" "$crashes"
  if [ "$status" -ne 0 ]; then
    echo "  $target failed (exit $status); log $log, input in $dir/artifacts/$target/:"
    grep -aE '^(==[0-9]+==ERROR|SUMMARY|terminate called|  what\(\)|.*runtime error)' "$log" | sed -n '1,5s/^/  /p' || true
  fi
done
exit "$failed"
