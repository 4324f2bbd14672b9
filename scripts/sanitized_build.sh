#!/usr/bin/env bash
# Configures and builds the clang-14 tree with AddressSanitizer + UndefinedBehaviorSanitizer
# (fuzz/CMakeLists.txt) in build-fuzz/: the library once, then the given targets (default:
# all of them: the libFuzzer targets and hzdhlip_tests_sanitized). Installs clang-14 and
# libFuzzer's runtime (Debian packages) when missing. The bounded fuzz runs
# (scripts/test_fuzz.sh) and the sanitized unit tests (scripts/test_sanitize.sh) share it.
# Usage: scripts/sanitized_build.sh [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=build-fuzz

packages=(clang-14 libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then as_root=(env); else as_root=(sudo); fi
  "${as_root[@]}" apt-get update -qq
  "${as_root[@]}" DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi

CC=clang-14 CXX=clang++-14 cmake -S fuzz -B "$build_dir" -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" >&2
if [ $# -gt 0 ]; then
  cmake --build "$build_dir" -j"$(nproc)" --target "$@" >&2
else
  cmake --build "$build_dir" -j"$(nproc)" >&2
fi
