#!/usr/bin/env bash
# The fast part of the test suite under AddressSanitizer + UndefinedBehaviorSanitizer:
# hzdhlip_tests_sanitized (fuzz/CMakeLists.txt: the unit tests of the library, and the CLI and
# viz tests on the sanitized tool, the hostile-input table included), built with clang-14 in
# build-fuzz/ beside the fuzz targets (scripts/sanitized_build.sh), run in one shard per core.
# Left out, as the long part of the suite: the Slurm cluster, the closed-loop walks and IPOPT
# solves (left out of the binary), and below, the tests whose time goes into tens of seconds
# of simulated walking (each 35-100 s under the sanitizers, against 1-7 s in the Release
# build) and the whole-NLP finite-difference checks (16 s on ADAM in the Release build, over
# 10 min under the sanitizers; the blocks are each checked in HzdDerivatives). Any ASan or
# UBSan report fails the run (UBSan with -fno-sanitize-recover, ASan aborts), and so does a
# failing test.
# Usage: scripts/test_sanitize.sh   (called by scripts/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/sanitized_build.sh hzdhlip_tests_sanitized

source scripts/sanitize_env.sh
long_walks=(CliSim.ViewWalksWithTheController CliEval.ShardsMergeToTheTableOfOneProcess
            CliEval.AKilledSweepResumesWithoutRerunningFinishedRuns CliEval.ACellEqualsTheSimulationOfItsScenario
            CliEval.PlotsDrawTheTable CliEval.ShortSweepGivesATablePerCell VizCli.ViewAppliesTheScenariosPushes
            VizSimFigures.TerrainTrackingFromARealClimb)
filter="-HzdNlp.AssembledDerivatives*$(printf ':%s' "${long_walks[@]}")"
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
