#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (GoogleTest and command-line) via ctest.
#   --sanitize: the same in build-sanitize/, built with AddressSanitizer (leaks included) and
#   UBSan, every report fatal; nothing is suppressed. That build is made without MPI: OpenMPI
#   does not free what MPI_Init allocates, which LeakSanitizer would report as the project's. Nor
#   the Python module: an instrumented module cannot be loaded by the system's interpreter.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--sanitize" ]; then
  bash scripts/install-deps.sh
  flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCDPR_BUILD_BENCHMARKS=OFF \
    -DCDPR_WITH_MPI=OFF -DCDPR_BUILD_PYTHON=OFF \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    > build-sanitize.log 2>&1 || { cat build-sanitize.log; exit 1; }
  cmake --build build-sanitize -j "$(nproc)" >> build-sanitize.log 2>&1 ||
    { tail -50 build-sanitize.log; exit 1; }
  echo "sanitized build: ok (log in build-sanitize.log)"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  cd build-sanitize
  ctest --output-on-failure -j "$(nproc)" --timeout 1200
  exit
fi
bash scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 600
