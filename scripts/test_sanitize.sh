#!/usr/bin/env bash
# The fast part of the test suite under AddressSanitizer + UndefinedBehaviorSanitizer: the
# unit tests of the library (hzdhlip_tests_sanitized, fuzz/CMakeLists.txt: every test but the
# CLI and viz ones, the Slurm cluster, the closed-loop walks and the IPOPT solves), built with
# clang-14 in build-fuzz/ beside the fuzz targets (scripts/sanitized_build.sh), run in two
# shards. Left out as well: the whole-NLP finite-difference checks (16 s on ADAM in the
# Release build, over 10 min under the sanitizers; the blocks are each checked in HzdDerivatives). Any ASan or UBSan
# report fails the run (UBSan with -fno-sanitize-recover, ASan aborts), and so does a
# failing test.
# Usage: scripts/test_sanitize.sh   (called by scripts/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/sanitized_build.sh hzdhlip_tests_sanitized

# MuJoCo, Mesa and IPOPT are not built with the sanitizers; their allocations at exit are
# not ours (scripts/sanitize.supp lists them).
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_odr_violation=0"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitize.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
filter='-HzdNlp.AssembledDerivatives*'
shards=$(nproc)
log_dir=build-fuzz/sanitized
rm -rf "$log_dir"; mkdir -p "$log_dir"
pids=()
for ((i = 0; i < shards; i++)); do
  GTEST_TOTAL_SHARDS=$shards GTEST_SHARD_INDEX=$i build-fuzz/hzdhlip_tests_sanitized --gtest_filter="$filter" \
    >"$log_dir/shard$i.log" 2>&1 &
  pids+=($!)
done
failed=0
for ((i = 0; i < shards; i++)); do
  if wait "${pids[$i]}"; then
    echo "sanitize: shard $i: $(grep -m1 -o '[0-9]* tests\? from [0-9]* test suites\? ran' "$log_dir/shard$i.log" || echo '?'), passed" >&2
  else
    failed=1
    echo "sanitize: shard $i FAILED (build-fuzz/sanitized/shard$i.log):" >&2
    grep -E "runtime error|ERROR: (AddressSanitizer|LeakSanitizer)|SUMMARY|\[  FAILED  \]" "$log_dir/shard$i.log" | head -10 >&2 || \
      tail -20 "$log_dir/shard$i.log" >&2
  fi
done
exit $failed
