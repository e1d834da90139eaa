#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, with AddressSanitizer and UBSan) in build-fuzz/ and runs
# each from its committed corpus (left unchanged: new inputs go to a scratch directory): what the
# command line reads (cdpr_fuzz_inputs, fuzz/corpus) for SECONDS (default 60), then CASPR models
# for import-caspr (cdpr_fuzz_caspr, fuzz/corpus-caspr) for half of that. A crash, a hang (10 s on
# one input), a leak or a sanitizer report fails the run, and the input that caused it is left in
# build-fuzz/ (crash-*, timeout-*, leak-*).
#   scripts/run-fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
bash scripts/install-deps.sh
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCDPR_BUILD_FUZZERS=ON -DCDPR_BUILD_TESTS=OFF -DCDPR_BUILD_BENCHMARKS=OFF \
  -DCDPR_BUILD_PYTHON=OFF > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
cmake --build build-fuzz -j "$(nproc)" --target cdpr_fuzz_inputs cdpr_fuzz_caspr \
  >> build-fuzz.log 2>&1 || { tail -50 build-fuzz.log; exit 1; }
export ASAN_OPTIONS="detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

# fuzz TARGET CORPUS SECONDS: one target's run; its exit status.
fuzz() {
  local scratch status=0
  scratch="$(mktemp -d)"
  "build-fuzz/$1" -max_total_time="$3" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix=build-fuzz/ "$scratch" "$2" > "build-fuzz/$1.log" 2>&1 || status=$?
  rm -rf "$scratch"
  grep -E '^(#[0-9]+[[:space:]]+(INITED|DONE)|stat::(number_of_executed_units|average_exec_per_sec|peak_rss))' \
    "build-fuzz/$1.log" || true
  [ "$status" -eq 0 ] || tail -60 "build-fuzz/$1.log"
  echo "fuzz $1: exit $status after $3 s (log in build-fuzz/$1.log)"
  return "$status"
}

status=0
fuzz cdpr_fuzz_inputs fuzz/corpus "$seconds" || status=$?
fuzz cdpr_fuzz_caspr fuzz/corpus-caspr "$((seconds / 2))" || status=$?
exit "$status"
