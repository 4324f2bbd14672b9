#!/usr/bin/env bash
# The Slurm path of `hzdhlip eval` on a real single-node Slurm cluster (slurm_cluster.sh):
#  1. `eval --slurm --array-size 4 --submit` runs the sweep as a 4-task job array and the
#     merge job after it (--dependency=afterok); its table equals `eval --jobs 2`'s.
#  2. A second submission with one array task cancelled: `eval merge` fails naming that
#     shard; the task resubmitted alone (`sbatch --wait --array=2`, its script resumes) and
#     the merged table equals `eval --jobs 2`'s again.
# Usage: test_slurm_sweep.sh HZDHLIP SWEEP. Exit 77 (CTest: skipped) only when Slurm cannot
# start here, with the reason on stderr. Every wait has a time limit; the daemons are
# stopped and the directory removed on every exit.
set -euo pipefail
hzdhlip=$1
sweep=$2
here=$(cd "$(dirname "$0")" && pwd)
source "$here/slurm_cluster.sh"

tmp=$(mktemp -d /tmp/hzdhlip-slurm-test-XXXXXX)
cleanup() {
  slurm_stop
  if [ -z "${HZDHLIP_TEST_KEEP:-}" ]; then rm -rf "$tmp"; else echo "kept $tmp" >&2; fi
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in "$tmp"/jobs*/logs/*; do [ -f "$f" ] && { echo "--- $f" >&2; tail -n 5 "$f" >&2; }; done
  exit 1
}

if ! slurm_start "$tmp/cluster"; then
  echo "SKIPPED: Slurm could not start on this machine (reason above)" >&2
  exit 77
fi

# Waits (at most $2 s) until job $1 (all its array tasks) has left the queue.
job_ended() { [ -z "$(squeue -h -j "$1" -o %i 2>/dev/null)" ]; }
wait_job() {
  slurm_wait_for "$2" job_ended "$1" || fail "job $1 did not end within $2 s: $(squeue 2>&1 | tail -n 5)"
}

echo "reference: eval --jobs 2" >&2
timeout 300 "$hzdhlip" eval "$sweep" --jobs 2 --out "$tmp/reference.csv" >/dev/null 2>"$tmp/reference.err" ||
  fail "eval --jobs 2: $(tail -n 3 "$tmp/reference.err")"

echo "1. job array of 4 shards and the merge job, submitted by eval --submit" >&2
timeout 60 "$hzdhlip" eval "$sweep" --slurm "$tmp/jobs" --array-size 4 --submit --json >"$tmp/submit.json" ||
  fail "eval --slurm --submit"
merge_job=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["jobs"]["merge"])' "$tmp/submit.json")
wait_job "$merge_job" 300
[ -f "$tmp/jobs/table.csv" ] || fail "the merge job wrote no table.csv"
parts=$(ls "$tmp"/jobs/runs/part_*.jsonl | wc -l)
[ "$parts" -eq 4 ] || fail "expected 4 runs files, got $parts"
cmp "$tmp/reference.csv" "$tmp/jobs/table.csv" || fail "the merged table differs from eval --jobs 2's"
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["runs"] > 0 and len(j["parts"]) == 4' \
  "$tmp/jobs/table.json" || fail "table.json"
echo "   merged table equals eval --jobs 2's" >&2

echo "2. one task cancelled, merge names it, resubmitted with --resume" >&2
timeout 60 "$hzdhlip" eval "$sweep" --slurm "$tmp/jobs2" --array-size 4 >/dev/null || fail "eval --slurm"
array_job=$(timeout 30 sbatch --parsable --hold "$tmp/jobs2/sweep.sbatch")
array_job=${array_job%%;*}
timeout 30 scancel "${array_job}_2" || fail "scancel ${array_job}_2"
timeout 30 scontrol release "$array_job" || fail "scontrol release $array_job"
wait_job "$array_job" 300
[ ! -f "$tmp/jobs2/runs/part_2.jsonl" ] || fail "the cancelled task wrote its runs file"
set +e
timeout 60 "$hzdhlip" eval merge "$sweep" "$tmp"/jobs2/runs/part_*.jsonl >/dev/null 2>"$tmp/merge.err"
code=$?
set -e
[ "$code" -eq 2 ] || fail "merge with a shard missing: expected exit code 2, got $code"
grep -q "shard 2/4" "$tmp/merge.err" || fail "merge did not name shard 2/4: $(cat "$tmp/merge.err")"
echo "   merge: $(cat "$tmp/merge.err")" >&2
timeout 300 sbatch --wait --quiet --array=2 "$tmp/jobs2/sweep.sbatch" || fail "resubmitting task 2"
timeout 60 "$hzdhlip" eval merge "$sweep" "$tmp"/jobs2/runs/part_*.jsonl --out "$tmp/jobs2/table.csv" >/dev/null ||
  fail "merge after the resubmission"
cmp "$tmp/reference.csv" "$tmp/jobs2/table.csv" || fail "the table after the resubmission differs from eval --jobs 2's"
echo "   merged table equals eval --jobs 2's" >&2
echo "PASS" >&2
