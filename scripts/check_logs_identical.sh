#!/usr/bin/env bash
# Checks that a restructuring left the behaviour unchanged: runs
# `hzdhlip sim data/scenarios/NAME.yaml --log F.csv` for every bundled scenario (or the
# names given) with a reference binary and with the new one, and compares the CSV logs and
# the --json results (without the timing fields) byte for byte.
#
#   scripts/check_logs_identical.sh REF_BIN NEW_BIN [NAME...]
#   REF_LOGS=DIR scripts/check_logs_identical.sh - NEW_BIN [NAME...]   # reuse reference logs
#   scripts/check_logs_identical.sh REF_BIN - [NAME...]                 # only make them
#
# The reference logs are kept in $REF_LOGS (default /tmp/hzdhlip_ref_logs) so that a
# reference binary is needed only once. Exit code 0 when every log is identical, 1 otherwise.
set -euo pipefail
ref_bin=${1:?usage: check_logs_identical.sh REF_BIN NEW_BIN [NAME...]}
new_bin=${2:?usage: check_logs_identical.sh REF_BIN NEW_BIN [NAME...]}
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
ref_dir=${REF_LOGS:-/tmp/hzdhlip_ref_logs}
new_dir=$(mktemp -d)
trap 'rm -rf "$new_dir"' EXIT
mkdir -p "$ref_dir"

names=("$@")
if [ ${#names[@]} -eq 0 ]; then
  for f in "$root"/data/scenarios/*.yaml; do names+=("$(basename "$f" .yaml)"); done
fi

# The result without the fields that measure time.
strip_timing() { python3 -c 'import json,sys
d=json.load(sys.stdin)
for k in ("realtime_factor","control_us_mean","control_us_max","outputs"): d.pop(k,None)
print(json.dumps(d,sort_keys=True))'; }

run() {  # BIN NAME DIR
  nice -n 10 "$1" sim "$root/data/scenarios/$2.yaml" --log "$3/$2.csv" --json -q 2>/dev/null \
    | strip_timing > "$3/$2.json"
}

status=0
for name in "${names[@]}"; do
  if [ ! -f "$ref_dir/$name.csv" ]; then
    [ "$ref_bin" = "-" ] && { echo "$name: no reference log in $ref_dir"; status=1; continue; }
    run "$ref_bin" "$name" "$ref_dir"
  fi
  [ "$new_bin" = "-" ] && { echo "$name: reference made"; continue; }
  run "$new_bin" "$name" "$new_dir"
  if cmp -s "$ref_dir/$name.csv" "$new_dir/$name.csv" && cmp -s "$ref_dir/$name.json" "$new_dir/$name.json"; then
    echo "$name: identical ($(wc -l < "$new_dir/$name.csv") log lines)"
  else
    echo "$name: DIFFERENT"
    cmp "$ref_dir/$name.csv" "$new_dir/$name.csv" || true
    diff "$ref_dir/$name.json" "$new_dir/$name.json" || true
    status=1
  fi
done
exit $status
