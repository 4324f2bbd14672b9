#!/usr/bin/env bash
# The main job: installs what it needs, builds, and runs the walking demo on the bundled
# robot and gait library: the velocity-tracking scenario (0 -> 0.5 -> -0.3 -> 0 m/s) with
# the figures, a video, a strip of snapshots and the CSV log. Prints the metrics and where
# the files are. Works on a headless machine: the video is rendered offscreen under Xvfb.
#
# Usage: scripts/demo.sh [OUT_DIR]     (default: out/demo)
#   HZDHLIP_BUILD_DIR   build directory (default: build)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/demo}
build_dir=${HZDHLIP_BUILD_DIR:-build}
scenario=data/scenarios/velocity_tracking.yaml
start=$(date +%s)

scripts/setup.sh "$build_dir" hzdhlip   # the tool only: no tests, benchmarks or bindings
tool=$build_dir/hzdhlip
command -v xvfb-run >/dev/null || { echo "demo: xvfb-run not found (install xvfb)" >&2; exit 2; }
mkdir -p "$out"

echo "== the robot =="
"$tool" model

echo "== walking: $scenario =="
echo "(20 s simulated; the video is rendered by software OpenGL under Xvfb: a few minutes)"
# xvfb-run -a: a private X server on a free display number, whether or not DISPLAY is set.
xvfb-run -a -s "-screen 0 1280x1024x24" \
  "$tool" sim "$scenario" --plots "$out/plots" --video "$out/walk.mp4" --tiles "$out/tiles.png" \
  --log "$out/log.csv" --json >"$out/metrics.json"

echo "== metrics ($out/metrics.json) =="
# The scalar metrics of the JSON object, one a line.
grep -E '^  "(fell|fall_reason|sim_time|steps|vx_rmse|vy_rmse|yaw_rate_rmse|distance|realtime_factor|control_us_mean|control_us_max)"' \
  "$out/metrics.json" | sed -e 's/^  "//' -e 's/": /: /' -e 's/,$//'

echo "== files =="
for f in "$out"/plots/*.png "$out/walk.mp4" "$out/tiles.png" "$out/log.csv" "$out/metrics.json"; do
  if [ -e "$f" ]; then printf '  %-44s %10s bytes\n' "$f" "$(stat -c %s "$f")"; fi
done
echo "done in $(( $(date +%s) - start )) s; outputs in $out/"
