#!/usr/bin/env bash
# The fast part of the test suite under AddressSanitizer + UndefinedBehaviorSanitizer:
# builds RelWithDebInfo with HZDHLIP_SANITIZE=ON in build-asan/ and runs every test but the
# long closed-loop sweeps and gait optimisations (SANITIZE_EXCLUDE below). Any ASan or UBSan
# report fails the run (UBSan is built with -fno-sanitize-recover, ASan aborts by default).
# Usage: scripts/test_sanitize.sh [BUILD_DIR]   (called by scripts/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build-asan}

# Long runs that add minutes under the sanitizers and no code path the rest does not cover:
# closed-loop walking over many seconds and seeds, and full IPOPT solves.
SANITIZE_EXCLUDE='SimClosedLoop|SimRobustness|SimHzdLibrary|HzdSolve|HzdBundledLibrary|HzdCli|HzdLibrary'

cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHZDHLIP_SANITIZE=ON \
  -DHZDHLIP_BUILD_BENCHMARKS=OFF >&2
cmake --build "$build_dir" -j"$(nproc)" --target hzdhlip hzdhlip_tests >&2
# MuJoCo, Mesa and IPOPT are not built with the sanitizers; their allocations at exit are
# not ours (scripts/sanitize.supp lists them).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_odr_violation=0"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitize.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build_dir" && ctest --output-on-failure -j"$(nproc)" -E "$SANITIZE_EXCLUDE|^Example\."
