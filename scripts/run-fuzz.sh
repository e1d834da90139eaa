#!/usr/bin/env bash
# Builds the libFuzzer target (clang, with AddressSanitizer and UBSan) in build-fuzz/ and runs it
# for SECONDS (default 60) from the committed corpus (fuzz/corpus, left unchanged: new inputs go to
# a scratch directory). A crash, a hang (10 s on one input), a leak or a sanitizer report fails
# the run, and the input that caused it is left in build-fuzz/ (crash-*, timeout-*, leak-*).
#   scripts/run-fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
bash scripts/install-deps.sh
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DCDPR_BUILD_FUZZERS=ON -DCDPR_BUILD_TESTS=OFF -DCDPR_BUILD_BENCHMARKS=OFF \
  > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
cmake --build build-fuzz -j "$(nproc)" --target cdpr_fuzz_inputs >> build-fuzz.log 2>&1 ||
  { tail -50 build-fuzz.log; exit 1; }
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
export ASAN_OPTIONS="detect_leaks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
build-fuzz/cdpr_fuzz_inputs -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix=build-fuzz/ "$scratch" fuzz/corpus \
  > build-fuzz/fuzz.log 2>&1 || status=$?
grep -E '^(#[0-9]+[[:space:]]+(INITED|DONE)|stat::(number_of_executed_units|average_exec_per_sec|peak_rss))' \
  build-fuzz/fuzz.log || true
[ "$status" -eq 0 ] || tail -60 build-fuzz/fuzz.log
echo "fuzz: exit $status after $seconds s (log in build-fuzz/fuzz.log)"
exit "$status"
