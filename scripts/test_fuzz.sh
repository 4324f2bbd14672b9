#!/usr/bin/env bash
# Bounded fuzz runs of every file reader and the number parsing (fuzz/): builds the libFuzzer
# targets with clang-14 (ASan + UBSan) in build-fuzz/ (scripts/sanitized_build.sh), seeds
# each corpus with the bundled files and the regression inputs in fuzz/regressions/TARGET/,
# replays the regressions, then fuzzes each target for FUZZ_SECONDS (default 25 s), one
# target per core at a time. A crash, a leak, a hang (> 10 s on one input), an uncaught
# exception or an out-of-memory fails the run; the input is saved as
# build-fuzz/findings/TARGET/crash-* (add it to fuzz/regressions/TARGET/ with the fix).
# Usage: scripts/test_fuzz.sh [SECONDS] [TARGET...]   (called by scripts/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-${FUZZ_SECONDS:-25}}
shift || true
build_dir=build-fuzz

# The fuzz targets, in the clang ASan + UBSan tree (the library is built once there).
fuzz_targets=($(cd fuzz && ls fuzz_*.cpp | sed 's/\.cpp$//'))
scripts/sanitized_build.sh "${fuzz_targets[@]}"

# Seed corpora: the bundled files each reader reads, plus small gaits cut from a library.
corpus=$build_dir/corpus
rm -rf "$corpus" "$build_dir/findings"
seed() {  # seed TARGET FILE...
  mkdir -p "$corpus/$1"
  local t=$1; shift
  for f in "$@"; do cp "$f" "$corpus/$t/$(basename "$f")"; done
}
seed fuzz_scenario data/scenarios/*.yaml
seed fuzz_sweep data/sweeps/*.yaml
seed fuzz_controller_config data/control/*.yaml
seed fuzz_hzd_config data/hzd/*.yaml
seed fuzz_robot data/models/adam/robot.yaml
mkdir -p "$corpus"/{fuzz_gait_yaml,fuzz_gait_json,fuzz_library_yaml,fuzz_library_json,fuzz_sensors,fuzz_mismatch,fuzz_numbers}
python3 - "$corpus" <<'PY'
import json, sys, yaml, glob, os
corpus = sys.argv[1]
lib = yaml.safe_load(open("data/gaits/synthetic_library.yaml"))
def thin(g):  # every 4th node: small seeds mutate faster
    g = dict(g)
    for k in ("time", "q", "qd", "torque", "com", "com_vel"):
        if k in g: g[k] = g[k][::4]
    return g
gaits = [thin(g) for g in lib["gaits"][:2]]
open(f"{corpus}/fuzz_gait_yaml/gait.yaml", "w").write(yaml.safe_dump(gaits[0], default_flow_style=None))
open(f"{corpus}/fuzz_gait_json/gait.json", "w").write(json.dumps(gaits[0]))
small = dict(lib); small["gaits"] = gaits
open(f"{corpus}/fuzz_library_yaml/library.yaml", "w").write(yaml.safe_dump(small, default_flow_style=None))
open(f"{corpus}/fuzz_library_json/library.json", "w").write(json.dumps(small))
# The scenarios' sensors: and mismatch: blocks, and those of the sweeps' axes values.
n = 0
for f in sorted(glob.glob("data/scenarios/*.yaml")) + sorted(glob.glob("data/sweeps/*.yaml")):
    doc = yaml.safe_load(open(f)) or {}
    sc = doc.get("scenario") if isinstance(doc.get("scenario"), dict) else doc
    for blk in ("sensors", "mismatch"):
        if isinstance(sc, dict) and blk in sc:
            n += 1
            open(f"{corpus}/fuzz_{blk}/{os.path.basename(f)}", "w").write(yaml.safe_dump(sc[blk]))
open(f"{corpus}/fuzz_sensors/default.yaml", "w").write("imu_rate: 800\nimu_latency: 0.002\nmocap_rate: 100\n")
open(f"{corpus}/fuzz_mismatch/default.yaml", "w").write("mass_scale: 1.1\nlink_mass_scale: {torso: 1.2}\n")
open(f"{corpus}/fuzz_numbers/ranges.txt", "w").write("-0.3:0.1:1.2\n0.5\n1e-3:1e-3:0.5\n0:1e-300:1\n-inf\nnan\n0x1p3\n256\n")
PY
for t in "$corpus"/*; do
  name=$(basename "$t")
  [ -d "fuzz/regressions/$name" ] && cp fuzz/regressions/"$name"/* "$t"/ 2>/dev/null || true
done

targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=($(cd "$corpus" && ls))
# The targets' scratch files (fuzz/fuzz_input.hpp) stay inside the build directory.
export TMPDIR=$PWD/$build_dir/tmp
rm -rf "$TMPDIR"; mkdir -p "$TMPDIR"
source scripts/sanitize_env.sh
# fuzz_one TARGET: replays its regression inputs, then fuzzes it; exit 1 on a finding.
fuzz_one() {
  local t=$1 work=$build_dir/work/$1 log=$build_dir/findings/$1
  mkdir -p "$log"
  # The regression inputs first, each once; then fuzzing from the whole corpus.
  if [ -d "fuzz/regressions/$t" ] && ! "$build_dir/$t" -timeout=10 fuzz/regressions/"$t"/* \
      >"$log/regressions.log" 2>&1; then
    echo "fuzz: $t: a regression input fails (build-fuzz/findings/$t/regressions.log)" >&2
    return 1
  fi
  rm -rf "$work"; mkdir -p "$work"
  if "$build_dir/$t" "$work" "$corpus/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$log/" >"$log/fuzz.log" 2>&1; then
    echo "fuzz: $t: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$log/fuzz.log" | grep -o '[0-9]*$') inputs in ${seconds} s, no finding" >&2
  else
    echo "fuzz: $t: FINDING (build-fuzz/findings/$t/):" >&2
    grep -m3 -E "fuzz: a reader|ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|SUMMARY" \
      "$log/fuzz.log" >&2 || tail -5 "$log/fuzz.log" >&2
    return 1
  fi
}

# One target per core at a time (each fuzzer is single-threaded).
declare -A pid_of
failed=()
for t in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$(nproc)" ]; do wait -n || true; done
  fuzz_one "$t" &
  pid_of[$t]=$!
done
for t in "${targets[@]}"; do
  wait "${pid_of[$t]}" || failed+=("$t")
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} targets, ${seconds} s each, no finding" >&2
