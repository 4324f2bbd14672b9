#!/usr/bin/env bash
# The main job: installs what it needs, builds, and runs the walking demo on the bundled
# robot and gait library. Prints the metrics and where the plots and the video are.
# Usage: scripts/demo.sh [OUT_DIR]   (default: out/demo)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/demo}
scripts/setup.sh build
mkdir -p "$out"
tool=build/hzdhlip

echo "== the robot =="
"$tool" model

scenario=data/scenarios/velocity_tracking.yaml
if "$tool" sim --help >/dev/null 2>&1 && [ -f "$scenario" ]; then
  echo "== walking: $scenario =="
  extra=()
  if "$tool" sim --help 2>/dev/null | grep -q -- "--plots"; then extra+=(--plots "$out/plots"); fi
  if "$tool" sim --help 2>/dev/null | grep -q -- "--video"; then
    extra+=(--video "$out/walk.mp4")
    run=(xvfb-run -a -s "-screen 0 1280x720x24")
  else
    run=()
  fi
  "${run[@]}" "$tool" sim "$scenario" --log "$out/log.csv" "${extra[@]}" --json | tee "$out/metrics.json"
  echo "outputs in $out/"
fi
