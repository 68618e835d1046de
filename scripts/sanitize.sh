#!/usr/bin/env bash
# CI's sanitizer stage (docs/reliability.md), after scripts/test.sh:
#  1. build-fuzz/: clang with AddressSanitizer + UndefinedBehaviorSanitizer (and libFuzzer coverage) on
#     every library; the unit tests run there (not the package test, which rebuilds the project), then
#     every fuzz harness over its seed corpus for FUZZ_SECONDS each (default 30; scripts/fuzz.sh).
#  2. build-tsan/: clang with ThreadSanitizer; only the concurrency test (one matcher per thread).
# Any sanitizer report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds="${FUZZ_SECONDS:-30}"
jobs="$(nproc)"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
configure() {  # configure DIR EXTRA_ARGS...
  local dir="$1"
  shift
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" \
    -DPOLARSCAN_BUILD_BENCHMARKS=OFF "${launcher[@]}" "$@"
}

start=$(date +%s)
configure build-fuzz -DPOLARSCAN_BUILD_FUZZERS=ON
cmake --build build-fuzz -j "$jobs"
echo "sanitize: ASan+UBSan build took $(( $(date +%s) - start )) s"
# PCL, VTK and Boost keep allocations alive until exit: leak reports would be theirs, not ours.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-fuzz -E '^package_consumer$' --output-on-failure -j "$jobs"
bash scripts/fuzz.sh "$fuzz_seconds" build-fuzz

start=$(date +%s)
configure build-tsan -DPOLARSCAN_SANITIZERS=thread
cmake --build build-tsan -j "$jobs" --target test_concurrent_matching
echo "sanitize: TSan build took $(( $(date +%s) - start )) s"
TSAN_OPTIONS="halt_on_error=1" build-tsan/test/robust/test_concurrent_matching
