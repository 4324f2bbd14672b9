#!/usr/bin/env bash
# Installs the Debian packages hzdhlip needs (idempotent), configures (CMake, Release) and
# builds the given targets (default: everything).
# Usage: scripts/setup.sh [BUILD_DIR [TARGET...]]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
shift || true
targets=("$@")

packages=(build-essential cmake pkg-config libmujoco-dev coinor-libipopt-dev libeigen3-dev
          libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libgtest-dev
          libbenchmark-dev libglfw3-dev libgl1-mesa-dri libglx-mesa0 xvfb xauth ffmpeg gnuplot-nox fonts-dejavu-core
          python3-dev pybind11-dev python3-numpy python3-pytest slurmctld slurmd slurm-client munge
          libopenblas0-serial)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  # The variable goes after sudo (sudo resets the environment); as root, through env.
  if [ "$(id -u)" -eq 0 ]; then as_root=(env); else as_root=(sudo); fi
  "${as_root[@]}" apt-get update -qq
  "${as_root[@]}" DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

# Debian's python3 (numpy, pytest and pybind11 are its packages), not another one on PATH.
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPython_EXECUTABLE=/usr/bin/python3 >&2
if [ ${#targets[@]} -gt 0 ]; then
  cmake --build "$build_dir" -j"$(nproc)" --target "${targets[@]}" >&2
else
  cmake --build "$build_dir" -j"$(nproc)" >&2
fi
